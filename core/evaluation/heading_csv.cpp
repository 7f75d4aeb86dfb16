#include "core/evaluation/heading_csv.h"

#include <cmath>
#include <limits>

#include "core/common/input_error.h"
#include "core/io/table.h"

namespace magcal::evaluation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isMissing(const std::string& cell) { return cell.empty() || cell == "nan" || cell == "NaN"; }

}  // namespace

HeadingRecording parseHeadingCsv(const std::string& text, const std::string& source,
                                 const HeadingCsvOptions& o) {
  const io::Table table = io::parseTable(text, source, true);
  auto need = [&](const std::string& name) {
    const int c = table.column(name);
    if (c < 0) throw InputError(source, 0, "missing column '" + name + "'");
    return c;
  };
  const int ct = need("t");
  const int cm[3] = {need("mag_x"), need("mag_y"), need("mag_z")};
  const int ca[3] = {need("acc_x"), need("acc_y"), need("acc_z")};
  const bool haveGyro = table.column("gyr_x") >= 0;
  int cg[3] = {-1, -1, -1};
  if (haveGyro) cg[0] = need("gyr_x"), cg[1] = need("gyr_y"), cg[2] = need("gyr_z");
  const int cref = table.column(o.referenceColumn);
  const bool quat = cref < 0 && table.column("ref_qw") >= 0;
  int cq[4] = {-1, -1, -1, -1};
  if (quat)
    cq[0] = need("ref_qw"), cq[1] = need("ref_qx"), cq[2] = need("ref_qy"), cq[3] = need("ref_qz");
  if (cref < 0 && !quat)
    throw InputError(source, 0,
                     "missing reference column '" + o.referenceColumn +
                         "' (or ref_qw,ref_qx,ref_qy,ref_qz); name it with --reference-column");

  HeadingRecording r;
  r.source = source;
  r.referenceName = quat ? "ref_qw..ref_qz" : o.referenceColumn;
  const Eigen::Matrix3d toFrd = heading::bodyToFrd(o.body);
  auto number = [&](const io::TableRow& row, int c) {
    return io::parseNumber(row.cells[c], source, row.line, table.columns[c]);
  };
  auto vec = [&](const io::TableRow& row, const int* c) -> Eigen::Vector3d {
    return toFrd * Eigen::Vector3d(number(row, c[0]), number(row, c[1]), number(row, c[2]));
  };
  double lastT = -std::numeric_limits<double>::infinity();
  for (const io::TableRow& row : table.rows) {
    const double t = number(row, ct);
    if (t < lastT) throw InputError(source, row.line, "column 't': time goes backwards");
    lastT = t;
    if (!isMissing(row.cells[cm[0]])) {
      r.t.push_back(t);
      r.mag.push_back(vec(row, cm));
      r.acc.push_back(vec(row, ca));
      if (haveGyro) r.gyr.push_back(vec(row, cg));
    }
    double ref = kNaN;
    if (quat) {
      if (!isMissing(row.cells[cq[0]])) {
        const Eigen::Quaterniond q(number(row, cq[0]), number(row, cq[1]), number(row, cq[2]),
                                   number(row, cq[3]));
        if (q.norm() < 0.5 || q.norm() > 1.5)
          throw InputError(source, row.line, "ref_qw..ref_qz is not a unit quaternion");
        // Heading of the body x axis: the same whatever the body's y/z convention.
        ref = heading::headingDeg(heading::toFrdNed(q, o.referenceWorld, o.body));
      }
    } else if (!isMissing(row.cells[cref])) {
      ref = number(row, cref);
    }
    if (std::isfinite(ref)) r.tRef.push_back(t), r.refHeadingDeg.push_back(ref);
  }
  return r;
}

HeadingRecording readHeadingCsv(const std::string& path, const HeadingCsvOptions& o) {
  return parseHeadingCsv(io::readTextFile(path), path, o);
}

}  // namespace magcal::evaluation
