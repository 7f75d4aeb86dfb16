#include "core/io/magnetometer_reader.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "core/common/input_error.h"

namespace magcal::io {
namespace {

constexpr double kStandardGravity = 9.80665;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "Magnetometer X (uT)" -> "magnetometerx"; "mag_x" -> "magx".
std::string normalise(const std::string& name) {
  std::string out;
  int depth = 0;
  for (char c : lower(name)) {
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') depth = std::max(0, depth - 1);
    if (depth == 0 && std::isalnum(static_cast<unsigned char>(c))) out += c;
  }
  return out;
}

// Unit written in a column name: "(uT)", "[mG]", "_gauss", ...
std::string unitInName(const std::string& name) {
  const std::string n = lower(name);
  const std::pair<const char*, const char*> known[] = {
      {"(ut)", "uT"},      {"[ut]", "uT"},     {"_ut", "uT"},  {"(µt)", "uT"}, {"(mg)", "mG"},
      {"[mg]", "mG"},      {"_mg", "mG"},      {"(g)", "G"},   {"[g]", "G"},   {"(gauss)", "G"},
      {"_gauss", "G"},     {"(nt)", "nT"},     {"[nt]", "nT"}, {"_nt", "nT"},  {"(m/s^2)", "m/s^2"},
      {"(m/s2)", "m/s^2"}, {"(m/s²)", "m/s^2"}};
  for (const auto& [pattern, unit] : known)
    if (n.size() >= std::string(pattern).size() && n.find(pattern) != std::string::npos)
      return unit;
  return {};
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Does a normalised column name say "<prefix><axis>", perhaps with a unit after it ("magxut")?
bool nameMatches(const std::string& n, const std::string& want) {
  if (n == want) return true;
  for (const std::string suffix : {"ut", "mg", "gauss", "nt", "raw"})
    if (endsWith(n, suffix) && n.substr(0, n.size() - suffix.size()) == want) return true;
  return false;
}

// Index of the column for `axis`, trying the most specific prefixes first.
int findAxis(const Table& table, char axis, const std::vector<std::string>& prefixes) {
  for (const auto& prefix : prefixes)
    for (std::size_t i = 0; i < table.columns.size(); ++i)
      if (nameMatches(normalise(table.columns[i]), prefix + axis)) return static_cast<int>(i);
  return -1;
}

const std::vector<std::string> kMagPrefixes = {
    "magnetometer", "magneticfield", "magnetic", "mag", "compass", "field", "m", "b", ""};
const std::vector<std::string> kAccPrefixes = {"accelerometer", "acceleration", "accel", "acc",
                                               "a"};

bool looksNumeric(const std::string& token) {
  if (token.empty()) return false;
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return *end == '\0';
}

std::string unitFromComments(const std::vector<std::string>& comments) {
  // e.g. BROAD: "# units: mag uT, acc m/s^2, ..."
  for (const auto& c : comments) {
    const std::string l = lower(c);
    const auto pos = l.find("mag ");
    if (l.find("unit") == std::string::npos || pos == std::string::npos) continue;
    std::istringstream rest(c.substr(pos + 4));
    std::string unit;
    rest >> unit;
    while (!unit.empty() && (unit.back() == ',' || unit.back() == ';')) unit.pop_back();
    if (microteslaPerUnit(unit)) return unit == "gauss" ? "G" : unit;
  }
  return "unknown";
}

MagnetometerData parseCsv(Table table, const ReadOptions&) {
  MagnetometerData data;
  data.source = table.source;
  data.format = MagFormat::Csv;
  for (int a = 0; a < 3; ++a) data.magColumn[a] = findAxis(table, "xyz"[a], kMagPrefixes);
  if (data.magColumn[0] < 0 || data.magColumn[1] < 0 || data.magColumn[2] < 0) {
    std::string have;
    for (const auto& c : table.columns) have += (have.empty() ? "" : ", ") + c;
    std::string missing;
    for (int a = 0; a < 3; ++a)
      if (data.magColumn[a] < 0) missing += std::string(missing.empty() ? "" : ", ") + "xyz"[a];
    throw InputError(
        table.source, 1,
        "missing magnetometer column(s) for axis " + missing +
            " (expected e.g. mx,my,mz / mag_x,mag_y,mag_z / x,y,z; header has: " + have + ")");
  }
  std::string unit = unitInName(table.columns[data.magColumn[0]]);
  data.unit = unit.empty() ? unitFromComments(table.comments) : unit;
  int accColumn[3];
  for (int a = 0; a < 3; ++a) accColumn[a] = findAxis(table, "xyz"[a], kAccPrefixes);
  const bool haveAcc = accColumn[0] >= 0 && accColumn[1] >= 0 && accColumn[2] >= 0;
  for (const auto& row : table.rows) {
    Eigen::Vector3d m;
    for (int a = 0; a < 3; ++a)
      m[a] = parseNumber(row.cells[data.magColumn[a]], table.source, row.line,
                         table.columns[data.magColumn[a]]);
    data.mag.push_back(m);
    data.lines.push_back(row.line);
    if (haveAcc) {
      Eigen::Vector3d acc;
      bool ok = true;
      for (int a = 0; a < 3; ++a) {
        char* end = nullptr;
        const std::string& cell = row.cells[accColumn[a]];
        acc[a] = std::strtod(cell.c_str(), &end);
        ok = ok && end != cell.c_str() && *end == '\0' && std::isfinite(acc[a]);
      }
      data.acc.push_back(ok ? acc : Eigen::Vector3d::Constant(std::nan("")));
    }
  }
  if (haveAcc && !data.acc.empty()) {
    // In g or m/s^2? The header may say; otherwise the median magnitude does (1 vs 9.8).
    std::string accUnit = unitInName(table.columns[accColumn[0]]);
    double scale = 1.0;
    if (accUnit == "G") {
      scale = kStandardGravity;
    } else if (accUnit.empty()) {
      std::vector<double> norms;
      for (const auto& a : data.acc)
        if (a.allFinite()) norms.push_back(a.norm());
      if (!norms.empty()) {
        std::nth_element(norms.begin(), norms.begin() + norms.size() / 2, norms.end());
        if (norms[norms.size() / 2] < 3.0) scale = kStandardGravity;
      }
    }
    for (auto& a : data.acc) a *= scale;
  }
  data.table = std::move(table);
  return data;
}

MagnetometerData parseXyz(Table table) {
  MagnetometerData data;
  data.source = table.source;
  data.format = MagFormat::Xyz;
  if (!table.rows.empty() && table.rows.front().cells.size() != 3)
    throw InputError(table.source, table.rows.front().line,
                     "no header, so expected three numbers 'x y z' per line, found " +
                         std::to_string(table.rows.front().cells.size()) +
                         " (add a header naming the columns, e.g. mx,my,mz)");
  table.columns = {"x", "y", "z"};
  for (const auto& row : table.rows) {
    Eigen::Vector3d m;
    for (int a = 0; a < 3; ++a)
      m[a] = parseNumber(row.cells[a], table.source, row.line, table.columns[a]);
    data.mag.push_back(m);
    data.lines.push_back(row.line);
  }
  data.magColumn[0] = 0, data.magColumn[1] = 1, data.magColumn[2] = 2;
  data.table = std::move(table);
  return data;
}

MagnetometerData parseMotionCal(const std::string& text, const std::string& source) {
  // Raw:ax,ay,az,gx,gy,gz,mx,my,mz: integers; the field is in 0.1 uT counts, the acceleration in
  // 1/8192 g. Other lines of the serial log (Cal1:, banners) are not samples.
  MagnetometerData data;
  data.source = source;
  data.format = MagFormat::MotionCalRaw;
  data.unit = "uT";
  data.table.source = source;
  data.table.columns = {"ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"};
  std::istringstream in(text);
  std::string line;
  long lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto pos = line.find("Raw:");
    if (pos == std::string::npos || line.find('#') < pos) continue;
    auto cells = splitLine(line.substr(pos + 4), ',');
    if (cells.size() != 9)
      throw InputError(
          source, lineNo,
          "a Raw: line needs 9 comma-separated integers, found " + std::to_string(cells.size()));
    Eigen::Vector3d m, a;
    for (int i = 0; i < 3; ++i) {
      a[i] =
          parseNumber(cells[i], source, lineNo, data.table.columns[i]) / 8192.0 * kStandardGravity;
      m[i] = parseNumber(cells[6 + i], source, lineNo, data.table.columns[6 + i]) * 0.1;
    }
    for (int i = 3; i < 6; ++i) parseNumber(cells[i], source, lineNo, data.table.columns[i]);
    data.mag.push_back(m);
    data.acc.push_back(a);
    data.lines.push_back(lineNo);
    data.table.rows.push_back({lineNo, std::move(cells)});
  }
  data.magColumn[0] = 6, data.magColumn[1] = 7, data.magColumn[2] = 8;
  return data;
}

}  // namespace

std::string toString(MagFormat format) {
  switch (format) {
    case MagFormat::Csv:
      return "csv";
    case MagFormat::Xyz:
      return "xyz";
    case MagFormat::MotionCalRaw:
      return "motioncal-raw";
  }
  return "?";
}

std::optional<double> microteslaPerUnit(const std::string& unit) {
  const std::string u = lower(unit);
  if (u == "ut" || u == "µt" || u == "microtesla") return 1.0;
  if (u == "mg" || u == "milligauss") return 0.1;
  if (u == "g" || u == "gauss") return 100.0;
  if (u == "nt" || u == "nanotesla") return 0.001;
  return std::nullopt;
}

void checkSampleGeometry(const std::vector<Eigen::Vector3d>& samples,
                         const std::vector<long>& lines, const std::string& source) {
  if (samples.empty()) return;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& s : samples) mean += s;
  mean /= static_cast<double>(samples.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& s : samples) scatter += (s - mean) * (s - mean).transpose();
  scatter /= static_cast<double>(samples.size());
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  const std::string range = lines.empty() ? std::string()
                                          : " (lines " + std::to_string(lines.front()) + "-" +
                                                std::to_string(lines.back()) + ")";
  const double scale = std::max(mean.squaredNorm(), ev[2]);
  if (ev[2] <= 1e-18 * std::max(scale, 1e-300))
    throw InputError(source, 0,
                     "all " + std::to_string(samples.size()) + " samples" + range +
                         " are identical: the sensor was not turned");
  if (ev[1] <= 1e-10 * ev[2])
    throw InputError(source, 0,
                     "all " + std::to_string(samples.size()) + " samples" + range +
                         " lie on one line: the sensor was not turned (or only one axis works)");
}

MagnetometerData parseMagnetometer(const std::string& text, const std::string& source,
                                   const ReadOptions& options) {
  MagnetometerData data;
  if (text.find("Raw:") != std::string::npos) {
    data = parseMotionCal(text, source);
  } else {
    // The first line that is not a comment decides: names make a header, numbers make x y z.
    std::istringstream in(text);
    std::string line;
    bool header = false, found = false;
    while (!found && std::getline(in, line)) {
      const auto b = line.find_first_not_of(" \t\r");
      if (b == std::string::npos || line[b] == '#') continue;
      found = true;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const char d = detectDelimiter(line);
      for (const auto& cell : splitLine(line, d))
        if (!looksNumeric(cell)) header = true;
      // Magneto-style text may mix blanks and tabs: numbers split on any blank are still data.
      if (header && d == '\t') {
        header = false;
        for (const auto& cell : splitLine(line, ' '))
          if (!looksNumeric(cell)) header = true;
      }
    }
    if (!found) throw InputError(source, 0, "no samples (the file is empty or only comments)");
    const bool blankSeparated =
        text.find(',') == std::string::npos && text.find(';') == std::string::npos;
    Table table = parseTable(text, source, header, !header && blankSeparated ? ' ' : 0);
    data = header ? parseCsv(std::move(table), options) : parseXyz(std::move(table));
  }
  if (data.mag.size() < options.minSamples)
    throw InputError(source, data.lines.empty() ? 0 : data.lines.back(),
                     "too few samples: " + std::to_string(data.mag.size()) + " (need at least " +
                         std::to_string(options.minSamples) + ")");
  if (options.checkGeometry) checkSampleGeometry(data.mag, data.lines, source);
  return data;
}

MagnetometerData readMagnetometerFile(const std::string& path, const ReadOptions& options) {
  return parseMagnetometer(readTextFile(path), path, options);
}

}  // namespace magcal::io
