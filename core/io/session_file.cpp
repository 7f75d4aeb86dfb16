#include "core/io/session_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/input_error.h"
#include "core/evaluation/heading_comparison.h"
#include "core/io/atomic_write.h"
#include "core/io/json_text.h"

namespace magcal::io {

using nlohmann::json;

namespace {

// JSON has no NaN: a missing value (no accelerometer) is written as null and read back as NaN.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json row(const Eigen::Vector3d& v) { return {number(v.x()), number(v.y()), number(v.z())}; }

// Far beyond any training run (the wizard stops at 200), small enough to hold in an int.
constexpr int kMaxEpochs = 1000000;

// Reads with the key path in every message, so an error says exactly what is wrong where.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw InputError(source_, 0, "key '" + where + "': " + problem);
  }
  const json& at(const json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object()) fail(where, "expected an object");
    auto it = j.find(key);
    if (it == j.end()) fail(where.empty() ? key : where + "." + key, "missing");
    return *it;
  }
  std::string text(const json& j, const std::string& key, const std::string& where = {}) const {
    const json& v = at(j, key, where);
    if (!v.is_string()) fail(name(where, key), "expected a string, found " + type(v));
    return v.get<std::string>();
  }
  double value(const json& v, const std::string& where, bool allowNull) const {
    if (allowNull && v.is_null()) return std::nan("");
    if (!v.is_number()) fail(where, "expected a number, found " + type(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where, "not a finite number");
    return d;
  }
  double real(const json& j, const std::string& key, const std::string& where = {}) const {
    return value(at(j, key, where), name(where, key), false);
  }
  bool flag(const json& j, const std::string& key, const std::string& where = {}) const {
    const json& v = at(j, key, where);
    if (!v.is_boolean()) fail(name(where, key), "expected true or false, found " + type(v));
    return v.get<bool>();
  }
  const json& array(const json& j, const std::string& key, const std::string& where = {}) const {
    const json& v = at(j, key, where);
    if (!v.is_array()) fail(name(where, key), "expected an array, found " + type(v));
    return v;
  }
  std::vector<double> reals(const json& j, const std::string& key, const std::string& where,
                            bool allowNull) const {
    std::vector<double> out;
    const json& a = array(j, key, where);
    out.reserve(a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      out.push_back(value(a[i], name(where, key) + "[" + std::to_string(i) + "]", allowNull));
    return out;
  }
  Eigen::Vector3d vector3(const json& v, const std::string& where, bool allowNull) const {
    if (!v.is_array() || v.size() != 3) fail(where, "expected 3 numbers");
    return {value(v[0], where, allowNull), value(v[1], where, allowNull),
            value(v[2], where, allowNull)};
  }
  std::vector<Eigen::Vector3d> vectors(const json& j, const std::string& key,
                                       const std::string& where, bool allowNull) const {
    std::vector<Eigen::Vector3d> out;
    const json& a = array(j, key, where);
    out.reserve(a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      out.push_back(vector3(a[i], name(where, key) + " row " + std::to_string(i + 1), allowNull));
    return out;
  }
  const std::string& source() const { return source_; }
  static std::string name(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

 private:
  static std::string type(const json& v) { return v.type_name(); }
  std::string source_;
};

json deviceJson(const SessionDevice& d) {
  return {{"protocol", d.protocol}, {"port", d.port}, {"baud", d.baud}, {"identity", d.identity}};
}

SessionDevice deviceFrom(const Reader& r, const json& j, const std::string& key) {
  const json& d = r.at(j, key, {});
  SessionDevice out;
  out.protocol = r.text(d, "protocol", key);
  out.port = r.text(d, "port", key);
  const double baud = r.real(d, "baud", key);
  if (baud < 0 || baud != std::floor(baud)) r.fail(key + ".baud", "expected a whole number");
  out.baud = static_cast<int>(baud);
  out.identity = r.text(d, "identity", key);
  return out;
}

bool ascending(const std::vector<double>& t) { return std::is_sorted(t.begin(), t.end()); }

}  // namespace

json toJson(const SessionFile& s) {
  json j;
  j["format"] = kSessionFormat;
  j["version"] = kSessionFileVersion;
  j["created_utc"] = s.createdUtc;
  j["software"] = s.software;
  j["operator"] = s.operatorName;
  j["location"] = s.location;
  j["date_utc"] = s.dateUtc;
  j["expected_field"] = {{"total_ut", s.expected.totalUt},
                         {"dip_deg", s.expected.dipDeg},
                         {"declination_deg", s.expected.declinationDeg}};
  j["devices"] = {{"ahrs", deviceJson(s.ahrs)}, {"reference", deviceJson(s.reference)}};
  // One row per accepted sample: mag, or mag then acc, as the wizard's earlier session files.
  json raw = json::array();
  for (std::size_t i = 0; i < s.raw.size(); ++i) {
    json r = row(s.raw[i]);
    if (i < s.acc.size() && s.acc[i].allFinite())
      for (int k = 0; k < 3; ++k) r.push_back(s.acc[i][k]);
    raw.push_back(std::move(r));
  }
  j["raw_ut"] = std::move(raw);
  j["collection_forced"] = s.collectionForced;
  const auto& h = s.recording;
  auto rows = [](const std::vector<Eigen::Vector3d>& v) {
    json a = json::array();
    for (const auto& x : v) a.push_back(row(x));
    return a;
  };
  json t = json::array(), tRef = json::array(), ref = json::array();
  for (double x : h.t) t.push_back(x);
  for (double x : h.tRef) tRef.push_back(x);
  for (double x : h.refHeadingDeg) ref.push_back(number(x));
  j["heading_recording"] = {{"source", h.source},
                            {"reference_name", h.referenceName},
                            {"t", t},
                            {"mag", rows(h.mag)},
                            {"acc", rows(h.acc)},
                            {"gyr", rows(h.gyr)},
                            {"t_ref", tRef},
                            {"reference_heading_deg", ref}};
  j["calibration"] = s.calibration ? io::toJson(*s.calibration) : json(nullptr);
  j["validation"] = {{"chosen_method", s.chosenMethod},
                     {"passed", s.validationPassed},
                     {"overridden", s.validationOverridden}};
  json loss = json::array();  // [epoch, training, early-stopping (null: none)]
  for (const auto& p : s.trainingLoss)
    loss.push_back(
        {p.epoch, p.train, std::isfinite(p.validation) ? json(p.validation) : json(nullptr)});
  j["training_loss"] = std::move(loss);
  j["training_warnings"] = s.trainingWarnings;
  return j;
}

SessionFile sessionFromJson(const json& j, const std::string& source) {
  const Reader r(source);
  if (!j.is_object()) throw InputError(source, 0, "not a MagCal session (expected a JSON object)");
  if (!j.contains("format") || j["format"] != kSessionFormat)
    throw InputError(
        source, 0,
        std::string("not a MagCal session (key 'format' must be \"") + kSessionFormat + "\")");
  const double version = r.real(j, "version");
  if (version != kSessionFileVersion)
    r.fail("version", "this workstation reads version " + std::to_string(kSessionFileVersion) +
                          ", the file has " + j["version"].dump());
  SessionFile s;
  s.createdUtc = r.text(j, "created_utc");
  s.software = r.text(j, "software");
  s.operatorName = r.text(j, "operator");
  s.location = r.text(j, "location");
  s.dateUtc = r.text(j, "date_utc");
  const json& f = r.at(j, "expected_field", {});
  s.expected.totalUt = r.real(f, "total_ut", "expected_field");
  s.expected.dipDeg = r.real(f, "dip_deg", "expected_field");
  s.expected.declinationDeg = r.real(f, "declination_deg", "expected_field");
  if (s.expected.totalUt <= 0) r.fail("expected_field.total_ut", "must be positive");
  const json& devices = r.at(j, "devices", {});
  s.ahrs = deviceFrom(r, devices, "ahrs");
  s.reference = deviceFrom(r, devices, "reference");

  const json& raw = r.array(j, "raw_ut");
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::string where = "raw_ut row " + std::to_string(i + 1);
    const json& row = raw[i];
    if (!row.is_array() || (row.size() != 3 && row.size() != 6))
      r.fail(where, "expected 3 numbers (mag) or 6 (mag, acc)");
    s.raw.emplace_back(r.value(row[0], where, false), r.value(row[1], where, false),
                       r.value(row[2], where, false));
    s.acc.push_back(row.size() == 6 ? Eigen::Vector3d(r.value(row[3], where, false),
                                                      r.value(row[4], where, false),
                                                      r.value(row[5], where, false))
                                    : Eigen::Vector3d::Constant(std::nan("")));
  }
  s.collectionForced = r.flag(j, "collection_forced");

  const std::string hr = "heading_recording";
  const json& h = r.at(j, hr, {});
  auto& rec = s.recording;
  rec.source = r.text(h, "source", hr);
  rec.referenceName = r.text(h, "reference_name", hr);
  rec.t = r.reals(h, "t", hr, false);
  rec.mag = r.vectors(h, "mag", hr, false);
  rec.acc = r.vectors(h, "acc", hr, true);
  rec.gyr = r.vectors(h, "gyr", hr, true);
  rec.tRef = r.reals(h, "t_ref", hr, false);
  rec.refHeadingDeg = r.reals(h, "reference_heading_deg", hr, true);
  if (rec.mag.size() != rec.t.size() || rec.acc.size() != rec.t.size())
    r.fail(hr, "'t', 'mag' and 'acc' must have the same length (" + std::to_string(rec.t.size()) +
                   ", " + std::to_string(rec.mag.size()) + ", " + std::to_string(rec.acc.size()) +
                   ")");
  if (!rec.gyr.empty() && rec.gyr.size() != rec.t.size())
    r.fail(hr + ".gyr", "must be empty or as long as 't'");
  if (rec.refHeadingDeg.size() != rec.tRef.size())
    r.fail(hr, "'t_ref' and 'reference_heading_deg' must have the same length");
  if (!ascending(rec.t) || !ascending(rec.tRef)) r.fail(hr, "times must be ascending");

  const json& cal = r.at(j, "calibration", {});
  if (!cal.is_null()) {
    s.calibration = io::calibrationFromJson(cal, source + " (key 'calibration')");
    if (s.calibration->headingModel) {
      try {
        (void)evaluation::headingModelsFromJson(*s.calibration->headingModel);
      } catch (const std::exception& e) {
        r.fail("calibration.heading_model", e.what());
      }
    }
  }
  const json& v = r.at(j, "validation", {});
  s.chosenMethod = r.text(v, "chosen_method", "validation");
  s.validationPassed = r.flag(v, "passed", "validation");
  s.validationOverridden = r.flag(v, "overridden", "validation");
  if (j.contains("training_loss")) {  // added later: older sessions have none
    const json& loss = r.array(j, "training_loss");
    for (std::size_t i = 0; i < loss.size(); ++i) {
      const std::string where = "training_loss row " + std::to_string(i + 1);
      if (!loss[i].is_array() || loss[i].size() != 3)
        r.fail(where, "expected [epoch, training, early-stopping]");
      TrainingLossPoint p;
      const double epoch = r.value(loss[i][0], where, false);
      if (epoch < 1 || epoch > kMaxEpochs || epoch != std::floor(epoch))
        r.fail(where, "epoch must be a whole number 1.." + std::to_string(kMaxEpochs));
      p.epoch = static_cast<int>(epoch);
      p.train = r.value(loss[i][1], where, false);
      p.validation = r.value(loss[i][2], where, true);
      s.trainingLoss.push_back(p);
    }
  }
  if (j.contains("training_warnings")) {  // added later: older sessions have none
    const json& warnings = r.array(j, "training_warnings");
    for (std::size_t i = 0; i < warnings.size(); ++i) {
      if (!warnings[i].is_string())
        r.fail("training_warnings item " + std::to_string(i + 1), "expected text");
      s.trainingWarnings.push_back(warnings[i].get<std::string>());
    }
  }
  return s;
}

std::string sessionFileText(const SessionFile& session) { return toJson(session).dump(1) + "\n"; }

void writeSessionFile(const std::string& path, const SessionFile& session) {
  io::writeFileAtomically(path, sessionFileText(session));
}

SessionFile readSessionFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the session file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return sessionFromJson(io::parseJsonText(buffer.str(), path), path);
}

}  // namespace magcal::io
