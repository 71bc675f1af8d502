#include "passivity_figure.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "figure_style.h"
#include "plot_items.h"

namespace teleop::report {

bool has_passivity(const TrialLog& log) {
  const size_t n = log.t.size();
  return n > 0 && log.e_in.size() == n && log.e_out.size() == n && log.e_obs.size() == n &&
         log.e_diss.size() == n;
}

bool write_passivity_figure(const std::string& stem, const QString& trial_label,
                            const TrialLog& log, const QString& path) {
  if (!has_passivity(log)) return false;
  double lo = 0.0, hi = 0.0, min_obs = 0.0;
  for (const auto* v : {&log.e_in, &log.e_out, &log.e_obs, &log.e_diss}) {
    for (double x : *v) {
      if (!std::isfinite(x)) continue;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  for (double x : log.e_obs)
    if (std::isfinite(x)) min_obs = std::min(min_obs, x);
  const double pad = std::max(1e-6, 0.08 * (hi - lo));
  std::unique_ptr<QCustomPlot> plot(make_plot());
  QCPAxisRect* rect = plot->axisRect();
  style_axis_rect(rect, 16);
  rect->axis(QCPAxis::atBottom)->setRange(log.t.front(), log.t.back());
  rect->axis(QCPAxis::atLeft)->setRange(lo - pad, hi + pad);
  rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("time t [s]"));
  rect->axis(QCPAxis::atLeft)->setLabel(QStringLiteral("energy at the master port [J]"));
  add_reference_line(plot.get(), rect, 0.0, QPen(QColor(120, 120, 120), 1.0, Qt::DashLine),
                     QString(), false);
  add_curve(plot.get(), rect, log.t, log.e_in, QPen(QColor(0x56, 0xB4, 0xE9), 1.6),
            QStringLiteral("E_in: operator → loop"));
  add_curve(plot.get(), rect, log.t, log.e_out, QPen(QColor(0xE6, 0x9F, 0x00), 1.6),
            QStringLiteral("E_out: loop → operator"));
  add_curve(plot.get(), rect, log.t, log.e_obs, QPen(QColor(0x00, 0x72, 0xB2), 2.4),
            QStringLiteral("E_obs observer (min %1 J)").arg(min_obs, 0, 'g', 3));
  add_curve(plot.get(), rect, log.t, log.e_diss, QPen(QColor(0xD5, 0x5E, 0x00), 2.0),
            QStringLiteral("E_diss: dissipated by the passivity controller"));
  style_legend(plot->legend, 13);
  add_title(plot.get(),
            scenario_label(stem) + QStringLiteral(": passivity energies, ") + trial_label);
  place_legend_above(plot.get(), true, 2);
  return save_plot(plot.get(), path);
}

}  // namespace teleop::report
