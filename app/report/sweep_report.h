#pragma once
/// \file The report of a swept batch (docs/batch.md "Sweeps", docs/report.md): every metric
/// against every swept key (median and quartiles per scenario, pooled over the other keys), a
/// table of the points with links to each point's own report (the figures of an unswept
/// batch, made in points/point-<p>/), written as BATCH_DIR/report.html and
/// BATCH_DIR/figures/sweep-*.png.
#include <QString>
#include <string>
#include <vector>

#include "report_figures.h"
#include "sweep_data.h"

namespace teleop::report {

/// Draws metric `metric` against key `k` to `path`: one line per scenario through the medians,
/// whiskers from Q1 to Q3; a numeric axis when every value of the key is a number, else one
/// category per value (vectors as written). False if there is nothing to draw or writing failed.
bool write_sweep_figure(const SweepBatch& batch, size_t k, const std::string& metric,
                        const QString& path);

/// Writes every sweep figure into `batch.dir`/figures (created) and lists them.
std::vector<Figure> write_sweep_figures(const SweepBatch& batch);

/// One point's own report, for the point table: its folder and how it went.
struct PointReport {
  int index = 0;
  bool written = false;
  QString message;  ///< the error when not written
};

/// The page of a swept batch.
QString render_sweep_html(const SweepBatch& batch, const std::vector<Figure>& figures,
                          const std::vector<PointReport>& points);

}  // namespace teleop::report
