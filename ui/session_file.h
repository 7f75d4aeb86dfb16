#pragma once
// The workstation session (core/io/session_file.h) and the wizard's side of it.
#include "core/io/session_file.h"
#include "ui/expected_field.h"

namespace magcal::ui {

struct WizardState;

using io::kSessionFileVersion;
using io::kSessionFormat;
using io::readSessionFile;
using io::SessionDevice;
using io::SessionFile;
using io::sessionFromJson;
using io::toJson;
using io::writeSessionFile;

/// The two below live in ui/wizard/session_wizard.cpp (they need the widgets).
/// What the wizard has produced so far, as a session (the calibration only once fitted).
[[nodiscard]] SessionFile sessionFromWizard(const WizardState& state);
/// Puts a session's samples, recording, fit and decisions back into a wizard's state.
void restoreWizard(const SessionFile& session, WizardState& state);

}  // namespace magcal::ui
