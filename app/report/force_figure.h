#pragma once
/// \file Figure kind 1: the board-normal end-effector force f_e,z vs time (the paper's force
/// figures): the representative trial bold, the other trials thin and translucent, the freehand
/// reference band, saturation intervals shaded. One figure per scenario, and a stacked figure
/// of several scenarios sharing the time axis and the force range.
#include <QString>
#include <string>
#include <vector>

#include "trial_data.h"

namespace teleop::report {

/// The force curves of one scenario.
struct ScenarioForces {
  std::string stem;              ///< scenario stem
  QString representative_label;  ///< e.g. "seed 3 (representative)"
  TrialLog representative;       ///< its saturation intervals are shaded
  std::vector<TrialLog> others;  ///< the scenario's other trials
};

/// Writes the single-scenario force figure to `path`; false if the PNG could not be written.
bool write_force_figure(const ScenarioForces& forces, const QString& path);

/// Writes `panels` stacked top to bottom with one time axis and one force range; false if the
/// PNG could not be written or `panels` is empty.
bool write_force_stack(const std::vector<const ScenarioForces*>& panels, const QString& path);

}  // namespace teleop::report
