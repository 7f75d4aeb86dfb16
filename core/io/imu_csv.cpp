#include "core/io/imu_csv.h"

#include "core/common/input_error.h"
#include "core/io/table.h"

namespace magcal::io {
namespace {

bool isMissing(const std::string& cell) {
  return cell.empty() || cell == "nan" || cell == "NaN" || cell == "NAN";
}

}  // namespace

ImuRecording parseImuCsv(const std::string& text, const std::string& source) {
  const Table table = parseTable(text, source, true);
  auto need = [&](const std::string& name) {
    const int c = table.column(name);
    if (c < 0) throw InputError(source, 0, "missing column '" + name + "'");
    return c;
  };
  const int ct = table.column("t") >= 0 ? table.column("t") : table.column("t_s");
  if (ct < 0) throw InputError(source, 0, "missing time column 't' (seconds)");
  const int cm[3] = {need("mag_x"), need("mag_y"), need("mag_z")};
  const int ca[3] = {need("acc_x"), need("acc_y"), need("acc_z")};
  const int cg[3] = {need("gyr_x"), need("gyr_y"), need("gyr_z")};

  ImuRecording r;
  r.source = source;
  for (const TableRow& row : table.rows) {
    auto number = [&](int c) {
      return parseNumber(row.cells[c], source, row.line, table.columns[c]);
    };
    auto vec = [&](const int* c) {
      return Eigen::Vector3d(number(c[0]), number(c[1]), number(c[2]));
    };
    const double t = number(ct);
    if (!r.t.empty() && !(t > r.t.back()))
      throw InputError(source, row.line,
                       "column '" + table.columns[ct] + "': time does not increase");
    r.lines.push_back(row.line);
    r.t.push_back(t);
    r.acc.push_back(vec(ca));
    r.gyr.push_back(vec(cg));
    if (isMissing(row.cells[cm[0]]) || isMissing(row.cells[cm[1]]) || isMissing(row.cells[cm[2]]))
      r.mag.emplace_back();
    else
      r.mag.emplace_back(vec(cm));
  }
  if (r.t.size() < 2) throw InputError(source, 0, "fewer than two samples");
  return r;
}

ImuRecording readImuCsv(const std::string& path) { return parseImuCsv(readTextFile(path), path); }

}  // namespace magcal::io
