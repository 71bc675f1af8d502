#pragma once
/// \file Figure kind 5: the master port's energies of one trial run with time-domain passivity
/// (log.csv columns E_in, E_out, E_obs, E_diss; docs/network.md#time-domain-passivity): input
/// and output energy, the observer energy (>= 0: the loop is passive seen from the operator) and
/// the energy the passivity controller dissipated.
#include <QString>
#include <string>

#include "trial_data.h"

namespace teleop::report {

/// True when `log` has the passivity columns (a run with passivity.mode other than off).
bool has_passivity(const TrialLog& log);

/// Writes the energy figure of `log` (a trial of scenario `stem`, described by `trial_label`)
/// to `path`; false if the log has no passivity columns or the PNG failed.
bool write_passivity_figure(const std::string& stem, const QString& trial_label,
                            const TrialLog& log, const QString& path);

}  // namespace teleop::report
