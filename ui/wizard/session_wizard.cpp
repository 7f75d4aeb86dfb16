// The wizard's side of the session file: its state as a session and back (needs the widgets, so
// it stays out of the Qt-free session reader the report library uses).
#include <cmath>

#include "core/io/sha256.h"
#include "ui/device_link.h"
#include "ui/device_session.h"
#include "ui/session_file.h"
#include "ui/wizard/wizard_state.h"

namespace magcal::ui {

SessionFile sessionFromWizard(const WizardState& st) {
  SessionFile s;
  s.createdUtc = io::utcNowIso8601();
  s.dateUtc = s.createdUtc;
  s.expected = st.expected;
  s.raw = st.raw;
  s.acc = st.acc;
  s.acc.resize(s.raw.size(), Eigen::Vector3d::Constant(std::nan("")));
  s.collectionForced = st.collectionForced;
  s.recording = st.recording;
  if (st.fit) {
    io::CalibrationFile file;
    file.fit = *st.fit;
    file.outputUnit = "uT";
    file.expectedFieldStrength = st.expected.totalUt;
    file.expectedInclinationDeg = st.expected.dipDeg;
    file.expectedDeclinationDeg = st.expected.declinationDeg;
    file.provenance.inputFile = "magcal-workstation session";
    file.provenance.sampleCount = st.raw.size();
    // The fit's input is the accepted samples: their bytes identify it, as a file's hash would.
    file.provenance.inputSha256 = io::sha256Hex(std::string(
        reinterpret_cast<const char*>(st.raw.data()), st.raw.size() * sizeof(Eigen::Vector3d)));
    file.provenance.createdUtc = s.createdUtc;
    file.provenance.software = s.software;
    if (st.models) file.headingModel = evaluation::toJson(*st.models);
    s.calibration = file;
  }
  s.chosenMethod = st.chosenMethod.toStdString();
  s.validationPassed = st.validationPassed;
  s.validationOverridden = st.validationOverridden;
  for (const auto& p : st.trainingLoss)
    s.trainingLoss.push_back({p.epoch, p.trainMse, p.validationMse});
  s.trainingWarnings = st.trainingWarnings;
  s.ahrs.identity = st.deviceIdentity.toStdString();
  if (st.session) {
    for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
      SessionDevice& d = role == DeviceRole::Ahrs ? s.ahrs : s.reference;
      if (auto c = st.session->lastChoice(role)) {
        d.protocol = c->protocol.toStdString();
        d.port = c->port.toStdString();
        d.baud = c->baud;
      }
      if (d.identity.empty())
        if (auto* l = st.session->link(role)) d.identity = l->identity();
    }
  }
  return s;
}

void restoreWizard(const SessionFile& s, WizardState& st) {
  st.expected = s.expected;
  st.raw = s.raw;
  st.acc = s.acc;
  st.collectionForced = s.collectionForced;
  st.recording = s.recording;
  st.fit.reset();
  st.models.reset();
  if (s.calibration) {
    st.fit = s.calibration->fit;
    if (s.calibration->headingModel)
      st.models = evaluation::headingModelsFromJson(*s.calibration->headingModel);
  }
  st.chosenMethod = QString::fromStdString(s.chosenMethod);
  st.validationPassed = s.validationPassed;
  st.validationOverridden = s.validationOverridden;
  st.trainingLoss.clear();
  for (const auto& p : s.trainingLoss) st.trainingLoss.push_back({p.epoch, p.train, p.validation});
  st.trainingWarnings = s.trainingWarnings;
  st.deviceIdentity = QString::fromStdString(s.ahrs.identity);
  // A session made without a reference continues on the magnetometer-only path (the wizard then
  // starts at the fit and goes on to the held-out check, not to the heading pages).
  st.path = s.reference.protocol.empty() && s.recording.t.empty() ? WizardPath::MagnetometerOnly
                                                                  : WizardPath::WithReference;
  st.pathFromSession = true;
}

}  // namespace magcal::ui
