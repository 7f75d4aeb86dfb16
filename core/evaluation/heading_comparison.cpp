#include "core/evaluation/heading_comparison.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/common/input_error.h"
#include "core/evaluation/training_coverage.h"
#include "core/heading/angles.h"

namespace magcal::evaluation {
namespace {

void gather(const HeadingData& d, const std::vector<std::size_t>& idx,
            std::vector<neural::HeadingInput>& in, std::vector<double>& target,
            std::vector<double>& h) {
  for (std::size_t i : idx) {
    if (!d.usable[i]) continue;
    in.push_back(d.inputs[i]);
    h.push_back(d.magneticHeadingDeg[i]);
    target.push_back(heading::wrap180(d.referenceDeg[i] - d.magneticHeadingDeg[i]));
  }
}

heading::FieldRefinement fitFieldStage(const HeadingData& d,
                                       const std::vector<neural::HeadingInput>& in,
                                       const std::vector<double>& target,
                                       const ComparisonOptions& o) {
  std::vector<Eigen::Vector3d> field;
  std::vector<heading::Tilt> tilt;
  for (const auto& x : in) field.push_back(x.field), tilt.push_back({x.rollRad, x.pitchRad});
  const double span = d.t.back() - d.t.front();
  const double rateHz = span > 0 ? double(d.t.size() - 1) / span : 1.0;
  return heading::FieldRefinement::fit(field, tilt, target, rateHz, o.fieldRefinement);
}

std::string cell(double v) {
  char buf[32];
  if (std::isfinite(v))
    std::snprintf(buf, sizeof buf, "%9.2f", v);
  else
    std::snprintf(buf, sizeof buf, "%9s", "-");
  return buf;
}

}  // namespace

const HeadingMetrics& HeadingComparison::of(const std::string& name) const {
  for (const auto& m : methods)
    if (m.name == name) return m.metrics;
  throw std::out_of_range("no method '" + name + "' in comparison");
}

HeadingModels trainHeadingModels(const HeadingData& data, const neural::TimeSplit& split,
                                 const ComparisonOptions& o) {
  std::vector<neural::HeadingInput> in, valIn;
  std::vector<double> target, valTarget, h, valH;
  gather(data, split.train, in, target, h);
  gather(data, split.validation, valIn, valTarget, valH);
  const std::size_t needed = std::size_t(4 * (1 + 2 * o.fourierOrder));
  if (in.size() < std::max<std::size_t>(needed, 50))
    throw InputError("training data", 0,
                     "only " + std::to_string(in.size()) +
                         " training samples with a reference after the time-block split");
  HeadingModels m;
  m.warnings = trainingCoverage(data, split.train).warnings;
  m.deviationTable = FourierCorrection::deviationTable(h, target);
  m.fourier = FourierCorrection::fit(h, target, o.fourierOrder, o.fourierRidge);
  // The network learns what its first stage leaves (tilt dependence, higher harmonics), so it
  // starts from a classic correction instead of rediscovering it from random weights. The first
  // stage is few parameters (13 for the field refinement, 5 for the table) rather than the
  // order-6 series: on held-out seeds of the motion family the series also fits heading-correlated
  // tilt errors of its own recording. The field refinement rather than the table: a table learned
  // at one recording's tilts misses a body-fixed error at another's (the vehicle's mounting).
  using FirstStage = ComparisonOptions::FirstStage;
  const std::vector<double> firstStage =
      o.networkFirstStage == FirstStage::kDeviationTable ? m.deviationTable.coefficients()
      : o.networkFirstStage == FirstStage::kFourier      ? m.fourier.coefficients()
                                                         : std::vector<double>{};
  heading::FieldRefinement fieldStage;
  if (o.networkFirstStage == FirstStage::kField) fieldStage = fitFieldStage(data, in, target, o);
  m.network = neural::HeadingModel::train(in, target, valIn, valTarget, o.network, &m.report,
                                          firstStage, fieldStage);
  return m;
}

std::vector<double> correctedHeadingDeg(const HeadingData& d, const HeadingModels& m,
                                        const std::string& method) {
  const std::size_t n = d.t.size();
  std::vector<double> out(n);
  if (method == "network") {
    const std::vector<double> c = m.network.correctionDeg(d.inputs);
    for (std::size_t i = 0; i < n; ++i) out[i] = heading::wrap360(d.magneticHeadingDeg[i] + c[i]);
    return out;
  }
  const FourierCorrection* f = method == "deviation_table" ? &m.deviationTable
                               : method == "fourier"       ? &m.fourier
                                                           : nullptr;
  if (!f && method != "none") throw std::invalid_argument("unknown method '" + method + "'");
  for (std::size_t i = 0; i < n; ++i)
    out[i] = heading::wrap360(d.magneticHeadingDeg[i] +
                              (f ? f->correctionDeg(d.magneticHeadingDeg[i]) : 0.0));
  return out;
}

HeadingComparison compareHeadingMethods(const HeadingData& d, const HeadingModels& m,
                                        const std::vector<std::size_t>& indices, double blockS) {
  HeadingComparison c;
  c.timeOffsetS = d.alignment.offsetS;
  c.timeOffsetConfidence = d.alignment.confidence;
  std::vector<std::size_t> kept;  // reference present and tilt converged
  for (std::size_t i : indices) {
    if (d.usable[i]) kept.push_back(i);
    c.excludedBeforeConvergence +=
        !d.converged.empty() && !d.converged[i] && std::isfinite(d.referenceDeg[i]);
  }
  c.samples = kept.size();
  std::vector<std::string> names{"none", "deviation_table", "fourier"};
  if (!m.network.empty()) names.push_back("network");
  for (const std::string& name : names)
    c.methods.push_back(
        {name, computeHeadingMetrics(d.t, d.referenceDeg, correctedHeadingDeg(d, m, name), kept,
                                     blockS)});
  return c;
}

nlohmann::json toJson(const HeadingComparison& c) {
  nlohmann::json methods = nlohmann::json::object();
  for (const auto& m : c.methods) methods[m.name] = toJson(m.metrics);
  return {{"methods", methods},
          {"time_offset_s", c.timeOffsetS},
          {"time_offset_confidence", c.timeOffsetConfidence},
          {"samples", c.samples},
          {"excluded_before_convergence", c.excludedBeforeConvergence}};
}

std::string formatComparison(const HeadingComparison& c) {
  std::ostringstream s;
  s << "held-out samples: " << c.samples << ", time offset " << c.timeOffsetS << " s (confidence "
    << c.timeOffsetConfidence << ")\n";
  s << "samples before the tilt filter converged (left out of every figure): "
    << c.excludedBeforeConvergence << "\n\n";
  s << "reference";
  for (const auto& m : c.methods) s << " " << (m.name.size() > 9 ? m.name.substr(0, 9) : m.name);
  s << "\n";
  for (std::size_t row = 0; row < 13; ++row) {
    s << cell(30.0 * double(row));
    for (const auto& m : c.methods) s << " " << cell(m.metrics.table[row][1]);
    s << "\n";
  }
  s << "\n1 s block means (deg)      rms      max      p95 | per sample rms      max\n";
  for (const auto& m : c.methods) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%-22s %8.3f %8.3f %8.3f |        %8.3f %8.3f\n", m.name.c_str(),
                  m.metrics.blocks.rmsDeg, m.metrics.blocks.maxAbsDeg, m.metrics.blocks.p95Deg,
                  m.metrics.samples.rmsDeg, m.metrics.samples.maxAbsDeg);
    s << buf;
  }
  return s.str();
}

nlohmann::json toJson(const HeadingModels& m) {
  nlohmann::json j{{"deviation_table", m.deviationTable.toJson()}, {"fourier", m.fourier.toJson()}};
  if (!m.network.empty()) {
    j["network"] = m.network.toJson();
    const neural::DeviceArray a = m.network.toDeviceArray();
    j["device_array"] = {{"values", a.values}, {"layout", a.layout}};
    j["training"] = {{"epochs", m.report.epochs},
                     {"train_mse", m.report.trainMse},
                     {"validation_mse", m.report.validationMse},
                     {"stop_reason", m.report.stopReason}};
  }
  j["warnings"] = m.warnings;
  return j;
}

HeadingModels headingModelsFromJson(const nlohmann::json& j) {
  for (const char* key : {"deviation_table", "fourier"})
    if (!j.contains(key))
      throw std::invalid_argument(std::string("heading model: missing '") + key + "'");
  HeadingModels m;
  m.deviationTable = FourierCorrection::fromJson(j.at("deviation_table"));
  m.fourier = FourierCorrection::fromJson(j.at("fourier"));
  if (j.contains("network")) m.network = neural::HeadingModel::fromJson(j.at("network"));
  if (j.contains("warnings")) m.warnings = j.at("warnings").get<std::vector<std::string>>();
  return m;
}

HeadingModels headingModelsFromJson(const nlohmann::json& j, const std::string& source) {
  // Only the refusals of the readers (invalid_argument, wrong JSON types) are bad input; anything
  // else (bad_alloc, out_of_range) would be a bug and stays what it is.
  try {
    return headingModelsFromJson(j);
  } catch (const std::invalid_argument& e) {
    throw InputError(source, 0, std::string("heading_model: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, 0, std::string("heading_model: ") + e.what());
  }
}

}  // namespace magcal::evaluation
