#pragma once
/// \file The figures over a population of operators (issue 17): per scenario the distribution
/// of a metric over the trials (strip + box, the paper's value marked), the paired per-operator
/// view of two scenarios, and the outcome counts. The data is prepared by population_report.h.
#include <QString>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace teleop::report {

/// One trial's value of a metric and the trial's outcome.
struct StripPoint {
  double value = 0;
  std::string outcome;
};

/// One scenario's column of a distribution panel.
struct StripColumn {
  QString label;                    ///< category axis label (short)
  std::vector<StripPoint> points;   ///< every trial with a value
  std::optional<double> reference;  ///< the paper's value, if known
};

/// One metric's panel: a column per scenario.
struct StripPanel {
  QString title;       ///< above the panel, e.g. "mean deviation MD"
  QString axis_label;  ///< value axis, e.g. "MD [N]"
  std::vector<StripColumn> columns;
};

/// Writes the distribution panels side by side to `path`; false if there is no point at all
/// or writing failed.
bool write_distribution_figure(const std::vector<StripPanel>& panels, const QString& title,
                               const QString& path);

/// One operator in a paired comparison.
struct PairedPoint {
  long long seed = 0;
  double left = 0;   ///< the metric in the left scenario (the one compared against)
  double right = 0;  ///< the metric in the right scenario
};

/// A per-operator comparison of one metric between two scenarios.
struct PairedView {
  QString left_label, right_label;  ///< scenario short labels
  QString metric_label;             ///< e.g. "MD [N]"
  QString metric_name;              ///< e.g. "MD", for the title
  std::vector<PairedPoint> points;
};

/// Writes a slope chart (a line per operator from left to right) and a scatter of right vs
/// left with the diagonal; false if `view` has no point or writing failed.
bool write_paired_figure(const PairedView& view, const QString& path);

/// One scenario's outcome counts, by outcome group (kOutcomeGroups).
struct OutcomeColumn {
  QString label;
  std::map<std::string, int> counts;
};

/// Writes stacked bars of the outcome counts per scenario; false if there is no trial or
/// writing failed.
bool write_outcome_figure(const std::vector<OutcomeColumn>& columns, const QString& path);

}  // namespace teleop::report
