#pragma once
/// \file Figure kind 4: per-scenario median MD and median Δf̄ with IQR whiskers, next to the
/// paper's values (two panels, one per metric).
#include <QString>
#include <optional>
#include <string>
#include <vector>

namespace teleop::report {

/// One scenario's bar pair for one metric.
struct BarValue {
  std::optional<double> median, q1, q3;  ///< ours (absent: no trials with a value)
  std::optional<double> paper;           ///< the paper's value, if the paper has this scenario
};

/// The bars of one scenario: MD and Δf̄.
struct ScenarioBars {
  std::string stem;
  BarValue md, delta_fmax;
};

/// Writes the two-panel bar figure to `path`; false if `scenarios` is empty or writing failed.
bool write_bars_figure(const std::vector<ScenarioBars>& scenarios, const QString& path);

}  // namespace teleop::report
