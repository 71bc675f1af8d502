#pragma once
/// \file The tables of report.html, as HTML fragments (escaped): manifest, paper vs ours,
/// handwriting metrics, per-trial results.
#include <QString>

#include "batch_data.h"
#include "report_figures.h"

namespace teleop::report {

/// A number with `decimals` decimals, or an em dash if absent or not finite.
QString format_number(std::optional<double> value, int decimals = 2);
/// The batch manifest as a two-column table.
QString manifest_table(const Batch& batch);
/// Paper vs ours per scenario: MD, Δf̄, mean and peak force, outcomes, attempts.
QString comparison_table(const Batch& batch);
/// Median [Q1, Q3] of every hw_* column per scenario; empty if there are no hw_* columns.
QString handwriting_table(const Batch& batch);
/// One row per trial with a link to its folder; the representative trials are marked.
QString trials_table(const Batch& batch, const ReportFigures& figures);

}  // namespace teleop::report
