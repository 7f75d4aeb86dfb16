#include "core/io/calibration_file.h"

#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <limits>

#include "core/common/input_error.h"
#include "core/io/atomic_write.h"
#include "core/io/json_text.h"
#include "core/io/table.h"

namespace magcal::io {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json mat(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(json::array({m(r, 0), m(r, 1), m(r, 2)}));
  return rows;
}

// Validating accessors: every complaint names the key path.
class Reader {
 public:
  /// Largest count a file may hold (2^53: every integer up to it is exact in a double).
  static constexpr double kMaxCount = 9007199254740992.0;

  Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(source_, 0, "key '" + key + "': " + problem);
  }
  const json& get(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(path.empty() ? key : path + "." + key, "missing");
    return *it;
  }
  double number(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "not finite");
    return d;
  }
  double number(const json& obj, const std::string& key, const std::string& path) const {
    return number(get(obj, key, path), path.empty() ? key : path + "." + key);
  }
  /// A count: a whole number from 0 to `max`. Checked before any conversion, because casting a
  /// double outside the target's range (1e300 samples) is undefined behaviour.
  std::size_t count(const json& v, const std::string& key, double max = kMaxCount) const {
    const double d = number(v, key);
    if (d < 0 || d != std::floor(d) || d > max)
      fail(key, "expected a whole number from 0 to " + std::to_string(static_cast<long long>(max)));
    return static_cast<std::size_t>(d);
  }
  std::optional<double> optionalNumber(const json& obj, const std::string& key) const {
    return obj.contains(key) ? std::optional<double>(number(obj.at(key), key)) : std::nullopt;
  }
  Eigen::Vector3d vec3(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 3) fail(key, "expected an array of 3 numbers");
    return {number(v[0], key + "[0]"), number(v[1], key + "[1]"), number(v[2], key + "[2]")};
  }
  Eigen::Matrix3d mat3(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 3) fail(key, "expected 3 rows of 3 numbers (row-major)");
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) m.row(r) = vec3(v[r], key + "[" + std::to_string(r) + "]");
    return m;
  }
  std::string string(const json& v, const std::string& key) const {
    if (!v.is_string()) fail(key, "expected a string");
    return v.get<std::string>();
  }
  bool boolean(const json& v, const std::string& key) const {
    if (!v.is_boolean()) fail(key, "expected true or false");
    return v.get<bool>();
  }
  std::vector<std::string> strings(const json& v, const std::string& key) const {
    if (!v.is_array()) fail(key, "expected an array of strings");
    std::vector<std::string> out;
    for (const auto& s : v) out.push_back(string(s, key + "[]"));
    return out;
  }

 private:
  std::string source_;
};

// Optional block (written when the joint dip fit was used; files without it read as before).
void readAlignment(const Reader& r, const json& j, FitResult& f) {
  const std::string k = "accelerometer_alignment";
  AccelerometerAlignment& a = f.accelerometerAlignment;
  a.used = true;
  a.rotation = r.mat3(r.get(j, "rotation", k), k + ".rotation");
  if (!((a.rotation.transpose() * a.rotation - Eigen::Matrix3d::Identity()).norm() < 1e-6) ||
      !(a.rotation.determinant() > 0))
    r.fail(k + ".rotation", "expected a rotation matrix (orthonormal, determinant +1)");
  a.rotationDeg = r.vec3(r.get(j, "rotation_deg", k), k + ".rotation_deg");
  a.rotationSigmaDeg = r.vec3(r.get(j, "rotation_sigma_deg", k), k + ".rotation_sigma_deg");
  a.dipDeg = r.number(j, "dip_deg", k);
  if (a.dipDeg < 0 || a.dipDeg > 90) r.fail(k + ".dip_deg", "must be 0..90");
  a.dipSigmaDeg = r.number(j, "dip_sigma_deg", k);
  a.verticalComponent = r.number(j, "vertical_component", k);
  a.gravity = r.number(j, "gravity", k);
  if (j.contains("downweighted")) {
    a.downweighted = r.count(j["downweighted"], k + ".downweighted");
  }
  const auto& s = r.get(j, "residual_sigma", k);
  a.verticalSigma = r.number(s, "vertical", k + ".residual_sigma");
  a.horizontalSigma = r.number(s, "horizontal", k + ".residual_sigma");
  if (j.contains("correlation_samples")) {
    const auto& c = j["correlation_samples"];
    a.verticalCorrelation = r.number(c, "vertical", k + ".correlation_samples");
    a.horizontalCorrelation = r.number(c, "horizontal", k + ".correlation_samples");
  }
  if (a.rotationSigmaDeg.minCoeff() < 0 || a.dipSigmaDeg < 0 || a.verticalSigma < 0 ||
      a.horizontalSigma < 0 || a.verticalCorrelation < 1 || a.horizontalCorrelation < 1)
    r.fail(k, "sigmas must be non-negative and correlation times at least 1");
}

json rejectionJson(const RejectionSummary& x) {
  json ranges = json::array();
  for (const auto& g : x.ranges) ranges.push_back({g.begin, g.end, g.samples});
  return {{"robust", x.robust},
          {"robust_reason", x.robustWhy},
          {"tail_fraction", x.tailFraction},
          {"count", x.count},
          {"fraction", x.fraction},
          {"warn_above", x.warnAbove},
          {"fail_above", x.failAbove},
          {"range_unit", x.rangesInSeconds ? "s" : "sample"},
          {"ranges", ranges}};
}

void readRejection(Reader& r, const json& j, RejectionSummary& x) {
  const std::string k = "rejection";
  if (!j.is_object()) r.fail(k, "expected an object");
  if (j.contains("robust")) x.robust = r.boolean(j["robust"], k + ".robust");
  if (j.contains("robust_reason")) x.robustWhy = r.string(j["robust_reason"], k + ".robust_reason");
  x.tailFraction = r.optionalNumber(j, "tail_fraction").value_or(0.0);
  x.count = static_cast<std::size_t>(r.optionalNumber(j, "count").value_or(0.0));
  x.fraction = r.optionalNumber(j, "fraction").value_or(0.0);
  x.warnAbove = r.optionalNumber(j, "warn_above").value_or(x.warnAbove);
  x.failAbove = r.optionalNumber(j, "fail_above").value_or(x.failAbove);
  if (!(x.fraction >= 0 && x.fraction <= 1 && x.warnAbove >= 0 && x.warnAbove <= x.failAbove &&
        x.failAbove <= 1))
    r.fail(k, "fractions must lie in 0..1 with warn_above <= fail_above");
  if (j.contains("range_unit"))
    x.rangesInSeconds = r.string(j["range_unit"], k + ".range_unit") == "s";
  if (j.contains("ranges")) {
    if (!j["ranges"].is_array())
      r.fail(k + ".ranges", "expected an array of [begin, end, samples]");
    for (const auto& g : j["ranges"]) {
      if (!g.is_array() || g.size() != 3 || !g[0].is_number() || !g[1].is_number() ||
          !g[2].is_number())
        r.fail(k + ".ranges", "expected an array of [begin, end, samples]");
      x.ranges.push_back({g[0].get<double>(), g[1].get<double>(), g[2].get<std::size_t>()});
    }
  }
}

}  // namespace

json toJson(const CalibrationFile& file) {
  const FitResult& f = file.fit;
  const Calibration& c = f.calibration;
  const PhysicalParameters& p = f.physical;
  const ParameterUncertainty& u = f.uncertainty;
  json j;
  j["format"] = "magcal-calibration";
  j["version"] = kCalibrationFileVersion;
  j["model"] = toString(f.model);
  j["robust"] = file.robust;
  j["input_unit"] = c.unit;
  j["output_unit"] = file.outputUnit;
  j["hard_iron"] = vec(c.hardIron);
  j["soft_iron"] = mat(c.softIron);
  j["field_strength"] = c.fieldStrength;
  j["residual_rms"] = f.residualRms;
  j["residual_rms_percent"] = f.residualRmsPercent;
  j["magnitude_spread_before"] = f.magnitudeSpreadBefore;
  j["magnitude_spread_after"] = f.magnitudeSpreadAfter;
  j["coverage"] = f.coverage.fraction;
  j["coverage_detail"] = {{"gaps_percent", f.coverage.gapsPercent},
                          {"variance_percent", f.coverage.variancePercent},
                          {"wobble_percent", f.coverage.wobblePercent},
                          {"fit_error_percent", f.coverage.fitErrorPercent},
                          {"region_counts", f.coverage.regionCounts}};
  json cov = json::array();
  for (int r = 0; r < 9; ++r) {
    json row = json::array();
    for (int k = 0; k < 9; ++k) row.push_back(u.covariance(r, k));
    cov.push_back(row);
  }
  j["uncertainty"] = {{"hard_iron", vec(u.hardIron)},
                      {"soft_iron", mat(u.softIron)},
                      {"field_strength", u.fieldStrength},
                      {"covariance", cov},
                      {"predicted_heading_error_deg", f.predictedHeadingErrorDeg},
                      {"predicted_heading_parts_deg",
                       {{"noise", f.heading.noiseDeg},
                        {"coverage", f.heading.coverageDeg},
                        {"model", f.heading.modelDeg}}}};
  j["physical"] = {
      {"scale", vec(p.scale)},
      {"nonorthogonality_deg", {{"alpha", p.alphaDeg}, {"beta", p.betaDeg}, {"gamma", p.gammaDeg}}},
      {"scale_sigma", vec(p.scaleSigma)},
      {"nonorthogonality_sigma_deg",
       {{"alpha", p.alphaSigmaDeg}, {"beta", p.betaSigmaDeg}, {"gamma", p.gammaSigmaDeg}}},
      {"upper_triangular", mat(p.upperTriangular)},
      {"rotation_to_symmetric", mat(p.rotationToSymmetric)}};
  if (const AccelerometerAlignment& a = f.accelerometerAlignment; a.used)
    j["accelerometer_alignment"] = {
        {"rotation", mat(a.rotation)},
        {"rotation_deg", vec(a.rotationDeg)},
        {"rotation_sigma_deg", vec(a.rotationSigmaDeg)},
        {"dip_deg", a.dipDeg},
        {"dip_sigma_deg", a.dipSigmaDeg},
        {"vertical_component", a.verticalComponent},
        {"gravity", a.gravity},
        {"downweighted", a.downweighted},
        {"residual_sigma", {{"vertical", a.verticalSigma}, {"horizontal", a.horizontalSigma}}},
        {"correlation_samples",
         {{"vertical", a.verticalCorrelation}, {"horizontal", a.horizontalCorrelation}}}};
  j["verdict"] = {{"pass", f.verdict.pass},
                  {"summary", f.verdict.summary},
                  {"reasons", f.verdict.reasons},
                  {"warnings", f.verdict.warnings}};
  j["rejection"] = rejectionJson(f.rejection);
  json candidates = json::array();
  for (const auto& m : f.candidates) {
    candidates.push_back({{"model", toString(m.model)},
                          {"held_out_rms", m.heldOutRms},
                          {"train_rms", m.trainRms},
                          {"chosen", m.chosen},
                          {"note", m.note},
                          {"gyroscope_prior", m.gyroscopePrior},
                          {"heading_change_deg", m.headingChangeDeg},
                          {"heading_sigma_deg", m.headingSigmaDeg},
                          {"heading_bias_deg", m.headingBiasDeg},
                          {"expected_heading_error_deg", m.expectedHeadingErrorDeg}});
    if (m.gyroHeadingRmsDeg) {
      candidates.back()["gyroscope_heading_rms_deg"] = *m.gyroHeadingRmsDeg;
      candidates.back()["gyroscope_heading_t"] = m.gyroHeadingT.value_or(0.0);
    }
  }
  j["candidates"] = candidates;
  j["solver"] = {{"iterations", f.iterations},
                 {"termination", f.terminationReason},
                 {"outliers_downweighted", f.outliersDownweighted}};
  if (file.expectedFieldStrength) {
    json e = {{"field_strength_uT", *file.expectedFieldStrength}};
    if (file.expectedInclinationDeg) e["inclination_deg"] = *file.expectedInclinationDeg;
    if (file.expectedDeclinationDeg) e["declination_deg"] = *file.expectedDeclinationDeg;
    j["expected_field"] = e;
  }
  const Provenance& pr = file.provenance;
  j["provenance"] = {{"input_file", pr.inputFile},
                     {"input_sha256", pr.inputSha256},
                     {"sample_count", pr.sampleCount},
                     {"created_utc", pr.createdUtc},
                     {"software", pr.software}};
  if (pr.location) j["provenance"]["location"] = *pr.location;
  if (pr.date) j["provenance"]["date"] = *pr.date;
  if (file.headingModel) j["heading_model"] = *file.headingModel;
  return j;
}

CalibrationFile calibrationFromJson(const json& j, const std::string& source) {
  Reader r(source);
  if (!j.is_object()) r.fail("(top level)", "expected a JSON object");
  if (j.contains("format") && r.string(j["format"], "format") != "magcal-calibration")
    r.fail("format", "not a magcal calibration file");
  const auto& versionValue = r.get(j, "version", "");
  if (!versionValue.is_number_integer()) r.fail("version", "expected an integer");
  // Compared as a 64-bit number: get<int>() would wrap 4294967297 round to 1.
  const std::int64_t version =
      versionValue.is_number_unsigned() && versionValue.get<std::uint64_t>() > INT64_MAX
          ? INT64_MAX
          : versionValue.get<std::int64_t>();
  if (version < 1 || version > kCalibrationFileVersion)
    r.fail("version", std::to_string(version) + " is not supported (this program reads 1 to " +
                          std::to_string(kCalibrationFileVersion) + ")");
  CalibrationFile file;
  FitResult& f = file.fit;
  try {
    f.model = fitModelFromString(r.string(r.get(j, "model", ""), "model"));
  } catch (const std::invalid_argument&) {
    r.fail("model", "expected sphere, diag, full, auto or keep");
  }
  f.calibration.hardIron = r.vec3(r.get(j, "hard_iron", ""), "hard_iron");
  f.calibration.softIron = r.mat3(r.get(j, "soft_iron", ""), "soft_iron");
  f.calibration.fieldStrength = r.number(j, "field_strength", "");
  if (f.calibration.fieldStrength <= 0) r.fail("field_strength", "must be positive");
  if (!(f.calibration.softIron.determinant() > 0))
    r.fail("soft_iron", "must be invertible with a positive determinant");
  if (j.contains("input_unit")) f.calibration.unit = r.string(j["input_unit"], "input_unit");
  if (j.contains("output_unit")) file.outputUnit = r.string(j["output_unit"], "output_unit");
  if (j.contains("robust")) file.robust = r.boolean(j["robust"], "robust");
  f.residualRms = r.number(j, "residual_rms", "");
  f.residualRmsPercent = r.optionalNumber(j, "residual_rms_percent").value_or(0.0);
  f.magnitudeSpreadBefore = r.optionalNumber(j, "magnitude_spread_before").value_or(0.0);
  f.magnitudeSpreadAfter = r.optionalNumber(j, "magnitude_spread_after").value_or(0.0);
  f.coverage.fraction = r.number(j, "coverage", "");
  if (f.coverage.fraction < 0 || f.coverage.fraction > 1) r.fail("coverage", "must be 0..1");
  f.coverage.regionCounts.fill(0);
  if (j.contains("coverage_detail")) {
    const auto& d = j["coverage_detail"];
    f.coverage.gapsPercent = r.number(d, "gaps_percent", "coverage_detail");
    f.coverage.variancePercent = r.number(d, "variance_percent", "coverage_detail");
    f.coverage.wobblePercent = r.number(d, "wobble_percent", "coverage_detail");
    f.coverage.fitErrorPercent = r.number(d, "fit_error_percent", "coverage_detail");
    if (d.contains("region_counts")) {
      const auto& counts = d["region_counts"];
      if (!counts.is_array() || counts.size() != 100)
        r.fail("coverage_detail.region_counts", "expected 100 integers");
      for (int i = 0; i < 100; ++i) {
        if (!counts[i].is_number_integer())
          r.fail("coverage_detail.region_counts", "expected non-negative integers");
        f.coverage.regionCounts[i] = static_cast<int>(
            r.count(counts[i], "coverage_detail.region_counts", std::numeric_limits<int>::max()));
      }
    }
  }
  const auto& u = r.get(j, "uncertainty", "");
  f.uncertainty.hardIron = r.vec3(r.get(u, "hard_iron", "uncertainty"), "uncertainty.hard_iron");
  if (u.contains("soft_iron"))
    f.uncertainty.softIron = r.mat3(u["soft_iron"], "uncertainty.soft_iron");
  f.uncertainty.fieldStrength = r.number(u, "field_strength", "uncertainty");
  if (u.contains("covariance")) {
    const auto& c = u["covariance"];
    if (!c.is_array() || c.size() != 9) r.fail("uncertainty.covariance", "expected 9x9 numbers");
    for (int i = 0; i < 9; ++i) {
      if (!c[i].is_array() || c[i].size() != 9)
        r.fail("uncertainty.covariance", "expected 9x9 numbers");
      for (int k = 0; k < 9; ++k)
        f.uncertainty.covariance(i, k) = r.number(c[i][k], "uncertainty.covariance");
    }
  }
  f.predictedHeadingErrorDeg = r.optionalNumber(u, "predicted_heading_error_deg").value_or(0.0);
  if (u.contains("predicted_heading_parts_deg")) {
    const auto& h = u["predicted_heading_parts_deg"];
    f.heading.noiseDeg = r.number(h, "noise", "uncertainty.predicted_heading_parts_deg");
    f.heading.coverageDeg = r.number(h, "coverage", "uncertainty.predicted_heading_parts_deg");
    f.heading.modelDeg = r.number(h, "model", "uncertainty.predicted_heading_parts_deg");
    f.heading.totalDeg = f.predictedHeadingErrorDeg;
  }
  const auto& p = r.get(j, "physical", "");
  f.physical.scale = r.vec3(r.get(p, "scale", "physical"), "physical.scale");
  const auto& no = r.get(p, "nonorthogonality_deg", "physical");
  f.physical.alphaDeg = r.number(no, "alpha", "physical.nonorthogonality_deg");
  f.physical.betaDeg = r.number(no, "beta", "physical.nonorthogonality_deg");
  f.physical.gammaDeg = r.number(no, "gamma", "physical.nonorthogonality_deg");
  if (p.contains("scale_sigma"))
    f.physical.scaleSigma = r.vec3(p["scale_sigma"], "physical.scale_sigma");
  if (p.contains("nonorthogonality_sigma_deg")) {
    const auto& s = p["nonorthogonality_sigma_deg"];
    f.physical.alphaSigmaDeg = r.number(s, "alpha", "physical.nonorthogonality_sigma_deg");
    f.physical.betaSigmaDeg = r.number(s, "beta", "physical.nonorthogonality_sigma_deg");
    f.physical.gammaSigmaDeg = r.number(s, "gamma", "physical.nonorthogonality_sigma_deg");
  }
  if (p.contains("upper_triangular"))
    f.physical.upperTriangular = r.mat3(p["upper_triangular"], "physical.upper_triangular");
  if (p.contains("rotation_to_symmetric"))
    f.physical.rotationToSymmetric =
        r.mat3(p["rotation_to_symmetric"], "physical.rotation_to_symmetric");
  if (j.contains("accelerometer_alignment")) readAlignment(r, j["accelerometer_alignment"], f);
  const auto& v = r.get(j, "verdict", "");
  f.verdict.pass = r.boolean(r.get(v, "pass", "verdict"), "verdict.pass");
  f.verdict.reasons = r.strings(r.get(v, "reasons", "verdict"), "verdict.reasons");
  if (v.contains("warnings")) f.verdict.warnings = r.strings(v["warnings"], "verdict.warnings");
  if (v.contains("summary")) f.verdict.summary = r.string(v["summary"], "verdict.summary");
  if (j.contains("rejection")) readRejection(r, j["rejection"], f.rejection);
  if (j.contains("candidates")) {
    if (!j["candidates"].is_array()) r.fail("candidates", "expected an array");
    for (const auto& c : j["candidates"]) {
      ModelCandidate m;
      try {
        m.model =
            fitModelFromString(r.string(r.get(c, "model", "candidates[]"), "candidates[].model"));
      } catch (const std::invalid_argument&) {
        r.fail("candidates[].model", "expected sphere, diag, full, auto or keep");
      }
      m.heldOutRms = r.number(c, "held_out_rms", "candidates[]");
      m.trainRms = r.number(c, "train_rms", "candidates[]");
      m.chosen = r.boolean(r.get(c, "chosen", "candidates[]"), "candidates[].chosen");
      if (c.contains("note")) m.note = r.string(c["note"], "candidates[].note");
      if (c.contains("gyroscope_prior"))
        m.gyroscopePrior = r.boolean(c["gyroscope_prior"], "candidates[].gyroscope_prior");
      m.headingChangeDeg = r.optionalNumber(c, "heading_change_deg").value_or(0.0);
      m.headingSigmaDeg = r.optionalNumber(c, "heading_sigma_deg").value_or(0.0);
      m.headingBiasDeg = r.optionalNumber(c, "heading_bias_deg").value_or(0.0);
      m.expectedHeadingErrorDeg = r.optionalNumber(c, "expected_heading_error_deg").value_or(0.0);
      m.gyroHeadingRmsDeg = r.optionalNumber(c, "gyroscope_heading_rms_deg");
      m.gyroHeadingT = r.optionalNumber(c, "gyroscope_heading_t");
      f.candidates.push_back(m);
    }
  }
  if (j.contains("solver")) {
    const auto& s = j["solver"];
    if (s.contains("iterations"))
      f.iterations = static_cast<int>(
          r.count(s["iterations"], "solver.iterations", std::numeric_limits<int>::max()));
    if (s.contains("termination"))
      f.terminationReason = r.string(s["termination"], "solver.termination");
    if (s.contains("outliers_downweighted"))
      f.outliersDownweighted = r.count(s["outliers_downweighted"], "solver.outliers_downweighted");
  }
  if (j.contains("expected_field")) {
    const auto& e = j["expected_field"];
    file.expectedFieldStrength = r.number(e, "field_strength_uT", "expected_field");
    file.expectedInclinationDeg = r.optionalNumber(e, "inclination_deg");
    file.expectedDeclinationDeg = r.optionalNumber(e, "declination_deg");
  }
  const auto& pr = r.get(j, "provenance", "");
  file.provenance.inputFile =
      r.string(r.get(pr, "input_file", "provenance"), "provenance.input_file");
  file.provenance.inputSha256 =
      r.string(r.get(pr, "input_sha256", "provenance"), "provenance.input_sha256");
  if (file.provenance.inputSha256.size() != 64 ||
      file.provenance.inputSha256.find_first_not_of("0123456789abcdef") != std::string::npos)
    r.fail("provenance.input_sha256", "expected 64 lower-case hex digits");
  file.provenance.sampleCount =
      r.count(r.get(pr, "sample_count", "provenance"), "provenance.sample_count");
  f.sampleCount = file.provenance.sampleCount;
  file.provenance.createdUtc =
      r.string(r.get(pr, "created_utc", "provenance"), "provenance.created_utc");
  file.provenance.software = r.string(r.get(pr, "software", "provenance"), "provenance.software");
  if (pr.contains("location")) {
    const Eigen::Vector3d l = r.vec3(pr["location"], "provenance.location");
    file.provenance.location = std::array<double, 3>{l.x(), l.y(), l.z()};
  }
  if (pr.contains("date")) file.provenance.date = r.string(pr["date"], "provenance.date");
  if (j.contains("heading_model")) {
    if (!j["heading_model"].is_object()) r.fail("heading_model", "expected an object");
    file.headingModel = j["heading_model"];
  }
  return file;
}

std::string calibrationFileText(const CalibrationFile& file) { return toJson(file).dump(2) + "\n"; }

void writeCalibrationFile(const std::string& path, const CalibrationFile& file) {
  writeFileAtomically(path, calibrationFileText(file));
}

CalibrationFile readCalibrationFile(const std::string& path) {
  return calibrationFromJson(parseJsonText(readTextFile(path), path), path);
}

std::string utcNowIso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

}  // namespace magcal::io
