#include "force_figure.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "figure_style.h"
#include "plot_items.h"

namespace teleop::report {
namespace {

struct Range {
  double lo = 0, hi = 0;
};

const QColor kSaturationColor(230, 159, 0, 60);
const QColor kBandColor(120, 120, 120, 45);
const QPen kBandPen(QColor(70, 70, 70), 1.6, Qt::DashLine);

/// Extends the time and force extent over every curve of `forces`.
void extend(const ScenarioForces& forces, Range& time, Range& force) {
  const auto add = [&](const TrialLog& log) {
    for (size_t i = 0; i < log.t.size() && i < log.f_ee_z.size(); ++i) {
      if (!std::isfinite(log.f_ee_z[i])) continue;
      time.hi = std::max(time.hi, log.t[i]);
      force.lo = std::min(force.lo, log.f_ee_z[i]);
      force.hi = std::max(force.hi, log.f_ee_z[i]);
    }
  };
  add(forces.representative);
  for (const TrialLog& log : forces.others) add(log);
}

/// The force range with the freehand band and zero in view, padded; `headroom` extra space
/// above (a fraction of the span) for panel labels.
Range padded_force_range(Range force, double headroom = 0.0) {
  force.lo = std::min(force.lo, kPaperHumanPeakN);
  force.hi = std::max(force.hi, 0.0);
  const double span = force.hi - force.lo;
  return {force.lo - 0.06 * span, force.hi + (0.06 + headroom) * span};
}

/// Draws one scenario into `rect`: band, saturation shading, curves; legend entries if `legend`.
void draw_panel(QCustomPlot* plot, QCPAxisRect* rect, const ScenarioForces& forces,
                const Range& time, const Range& force, bool legend) {
  rect->axis(QCPAxis::atBottom)->setRange(time.lo, time.hi);
  rect->axis(QCPAxis::atLeft)->setRange(force.lo, force.hi);
  shade_intervals(plot, rect, forces.representative.saturation, force.lo, force.hi,
                  kSaturationColor);
  shade_band(plot, rect, kPaperHumanMeanN, kPaperHumanPeakN, kBandColor);
  add_reference_line(plot, rect, kPaperHumanMeanN, kBandPen,
                     QStringLiteral("freehand mean −7.25 N"), true);
  add_reference_line(plot, rect, kPaperHumanPeakN, kBandPen,
                     QStringLiteral("freehand peak −12.16 N"), true);
  const QColor color = scenario_color(forces.stem);
  const QColor faint(140, 140, 140, 70);  // other trials: grey, so the representative stands out
  for (size_t i = 0; i < forces.others.size(); ++i) {
    const QString name = legend && i == 0
                             ? QStringLiteral("other trials (%1)").arg(forces.others.size())
                             : QString();
    add_curve(plot, rect, forces.others[i].t, forces.others[i].f_ee_z, QPen(faint, 1.0), name);
  }
  add_curve(plot, rect, forces.representative.t, forces.representative.f_ee_z, QPen(color, 2.0),
            legend ? forces.representative_label : QString());
  if (!legend) return;
  add_legend_entry(plot, rect, QStringLiteral("freehand reference band (paper)"), kBandPen,
                   kBandColor);
  if (!forces.representative.saturation.empty()) {
    add_legend_entry(plot, rect, QStringLiteral("saturation active"), Qt::NoPen,
                     QColor(230, 159, 0, 110));
  }
}

}  // namespace

bool write_force_figure(const ScenarioForces& forces, const QString& path) {
  std::unique_ptr<QCustomPlot> plot(make_plot());
  QCPAxisRect* rect = plot->axisRect();
  style_axis_rect(rect, 16);
  Range time, force;
  extend(forces, time, force);
  draw_panel(plot.get(), rect, forces, time, padded_force_range(force), true);
  rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("time t [s]"));
  rect->axis(QCPAxis::atLeft)->setLabel(QStringLiteral("board-normal EE force f_e,z [N]"));
  style_legend(plot->legend, 13);
  add_title(plot.get(), scenario_label(forces.stem) + QStringLiteral(": board-normal force"));
  place_legend_above(plot.get(), true, 4);
  return save_plot(plot.get(), path);
}

bool write_force_stack(const std::vector<const ScenarioForces*>& panels, const QString& path) {
  if (panels.empty()) return false;
  const int height = std::max(kFigureHeight, 340 * static_cast<int>(panels.size()) + 80);
  std::unique_ptr<QCustomPlot> plot(make_plot(kFigureWidth, height));
  Range time, force;
  for (const ScenarioForces* p : panels) extend(*p, time, force);
  const Range y_range = padded_force_range(force, 0.14);
  auto* margins = new QCPMarginGroup(plot.get());
  plot->plotLayout()->clear();
  plot->plotLayout()->setRowSpacing(0);
  for (size_t i = 0; i < panels.size(); ++i) {
    auto* rect = new QCPAxisRect(plot.get());
    plot->plotLayout()->addElement(static_cast<int>(i), 0, rect);
    style_axis_rect(rect, 15);
    rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    const bool last = i + 1 == panels.size();
    rect->axis(QCPAxis::atBottom)->setTickLabels(last);
    if (last) rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("time t [s]"));
    rect->axis(QCPAxis::atLeft)->setLabel(QStringLiteral("f_e,z [N]"));
    draw_panel(plot.get(), rect, *panels[i], time, y_range, false);
    add_panel_tag(
        plot.get(), rect,
        scenario_label(panels[i]->stem) + QStringLiteral(" — ") + panels[i]->representative_label,
        scenario_color(panels[i]->stem).darker(130));
  }
  add_title(plot.get(),
            QStringLiteral("Board-normal force f_e,z of the representative trials (grey band: "
                           "freehand reference; orange: saturation active)"),
            16);
  return save_plot(plot.get(), path, kFigureWidth, height);
}

}  // namespace teleop::report
