#include "core/export/source_code_exports.h"

#include <cctype>
#include <sstream>

#include "core/common/input_error.h"
#include "core/export/export_correction.h"

namespace magcal::exporting {
namespace {

// 9 significant digits round-trip a float32 exactly and keep doubles within 5e-9 relative.
constexpr int kDigits = 9;

bool isCIdentifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string cFloat(double v) {
  std::string s = decimal(v, kDigits);
  if (s.find('.') == std::string::npos) s += ".0";
  return s + "f";
}

}  // namespace

std::string cHeader(const io::CalibrationFile& file, const std::string& prefix,
                    const std::vector<std::string>& comments) {
  if (!isCIdentifier(prefix))
    throw InputError("--name", 0, "'" + prefix + "' is not a C identifier");
  const Calibration& c = file.fit.calibration;
  const std::string guard = upper(prefix) + "_CALIBRATION_H";
  std::ostringstream out;
  out << "/*\n";
  for (auto line : comments) {
    for (auto at = line.find("*/"); at != std::string::npos; at = line.find("*/", at))
      line.replace(at, 2, "* /");  // a file name must not end the comment
    out << " * " << line << "\n";
  }
  out << " *\n * calibrated = W * (raw - b), W = " << prefix
      << "_soft_iron (row-major: [row][col]),\n"
      << " * b = " << prefix << "_hard_iron; raw in " << c.unit << ", calibrated in "
      << file.outputUnit << ",\n * |calibrated| close to " << upper(prefix)
      << "_FIELD_STRENGTH. Axes: x forward, y right, z down.\n */\n"
      << "#ifndef " << guard << "\n#define " << guard << "\n\n";
  out << "#define " << upper(prefix) << "_FIELD_STRENGTH " << cFloat(c.fieldStrength) << "\n\n";
  out << "static const float " << prefix << "_hard_iron[3] = {" << cFloat(c.hardIron.x()) << ", "
      << cFloat(c.hardIron.y()) << ", " << cFloat(c.hardIron.z()) << "};\n\n";
  out << "static const float " << prefix << "_soft_iron[3][3] = {\n";
  for (int r = 0; r < 3; ++r)
    out << "    {" << cFloat(c.softIron(r, 0)) << ", " << cFloat(c.softIron(r, 1)) << ", "
        << cFloat(c.softIron(r, 2)) << "}" << (r < 2 ? "," : "") << "\n";
  out << "};\n\n";
  out << "static inline void " << prefix << "_apply(const float raw[3], float calibrated[3]) {\n"
      << "  const float d[3] = {raw[0] - " << prefix << "_hard_iron[0], raw[1] - " << prefix
      << "_hard_iron[1],\n                        raw[2] - " << prefix << "_hard_iron[2]};\n"
      << "  for (int i = 0; i < 3; ++i)\n"
      << "    calibrated[i] = " << prefix << "_soft_iron[i][0] * d[0] + " << prefix
      << "_soft_iron[i][1] * d[1] +\n                    " << prefix
      << "_soft_iron[i][2] * d[2];\n}\n\n#endif /* " << guard << " */\n";
  return out.str();
}

std::string matlabScript(const io::CalibrationFile& file,
                         const std::vector<std::string>& comments) {
  const Calibration& c = file.fit.calibration;
  const Eigen::Matrix3d a = c.softIron.transpose();
  std::ostringstream out;
  for (const auto& line : comments) out << "% " << line << "\n";
  out << "%\n% MATLAB magcal's convention: C = (D - b) * A with one sample per row of D and C,\n"
      << "% so A = W' for magcal's calibrated = W * (raw - b). D in " << c.unit << ", C in "
      << file.outputUnit << ",\n% |C| close to expmfs. Axes: x forward, y right, z down.\n";
  out << "A = [";
  for (int r = 0; r < 3; ++r)
    out << decimal(a(r, 0), kDigits + 6) << ' ' << decimal(a(r, 1), kDigits + 6) << ' '
        << decimal(a(r, 2), kDigits + 6) << (r < 2 ? "; " : "];\n");
  out << "b = [" << decimal(c.hardIron.x(), kDigits + 6) << ' '
      << decimal(c.hardIron.y(), kDigits + 6) << ' ' << decimal(c.hardIron.z(), kDigits + 6)
      << "];\n";
  out << "expmfs = " << decimal(c.fieldStrength, kDigits + 6) << ";\n";
  return out.str();
}

}  // namespace magcal::exporting
