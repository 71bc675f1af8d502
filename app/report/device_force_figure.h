#pragma once
/// \file Figure kind 2: the force rendered on the haptic device (f_h, device frame) vs time for
/// one trial, its components and magnitude, with the device's force limit (3.3 N) and the
/// saturation intervals shaded.
#include <QString>
#include <string>

#include "trial_data.h"

namespace teleop::report {

/// Writes the rendered-force figure of `log` (a trial of scenario `stem`, described by
/// `trial_label`) to `path`; false if the log has no f_h columns or the PNG failed.
bool write_device_force_figure(const std::string& stem, const QString& trial_label,
                               const TrialLog& log, const QString& path);

}  // namespace teleop::report
