#include "device_force_figure.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "figure_style.h"
#include "plot_items.h"

namespace teleop::report {

bool write_device_force_figure(const std::string& stem, const QString& trial_label,
                               const TrialLog& log, const QString& path) {
  const size_t n = log.t.size();
  if (log.f_h_x.size() != n || log.f_h_y.size() != n || log.f_h_z.size() != n || n == 0) {
    return false;
  }
  std::vector<double> norm(n);
  double peak = 0;
  for (size_t i = 0; i < n; ++i) {
    norm[i] = std::sqrt(log.f_h_x[i] * log.f_h_x[i] + log.f_h_y[i] * log.f_h_y[i] +
                        log.f_h_z[i] * log.f_h_z[i]);
    if (std::isfinite(norm[i])) peak = std::max(peak, norm[i]);
  }
  std::unique_ptr<QCustomPlot> plot(make_plot());
  QCPAxisRect* rect = plot->axisRect();
  style_axis_rect(rect, 16);
  const double y_max = 1.15 * std::max(kDeviceForceLimitN, peak);
  rect->axis(QCPAxis::atBottom)->setRange(log.t.front(), log.t.back());
  rect->axis(QCPAxis::atLeft)->setRange(-y_max, y_max);
  rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("time t [s]"));
  rect->axis(QCPAxis::atLeft)
      ->setLabel(QStringLiteral("force rendered on the device f_h, device frame [N]"));

  shade_intervals(plot.get(), rect, log.saturation, -y_max, y_max, QColor(230, 159, 0, 60));
  const QPen limit_pen(QColor(180, 30, 30), 1.8, Qt::DashLine);
  add_reference_line(plot.get(), rect, kDeviceForceLimitN, limit_pen,
                     QStringLiteral("device limit 3.3 N"), true);
  add_reference_line(plot.get(), rect, -kDeviceForceLimitN, limit_pen, QStringLiteral("−3.3 N"),
                     false);
  add_curve(plot.get(), rect, log.t, log.f_h_x, QPen(QColor(0x56, 0xB4, 0xE9), 1.3),
            QStringLiteral("x component"));
  add_curve(plot.get(), rect, log.t, log.f_h_y, QPen(QColor(0xCC, 0x79, 0xA7), 1.3),
            QStringLiteral("y component"));
  add_curve(plot.get(), rect, log.t, log.f_h_z, QPen(QColor(0x00, 0x72, 0xB2), 1.3),
            QStringLiteral("z component"));
  add_curve(plot.get(), rect, log.t, norm, QPen(QColor(20, 20, 20), 2.0),
            QStringLiteral("magnitude (peak %1 N)").arg(peak, 0, 'f', 2));
  add_legend_entry(plot.get(), rect, QStringLiteral("device force limit"), limit_pen, Qt::NoBrush);
  if (!log.saturation.empty()) {
    add_legend_entry(plot.get(), rect, QStringLiteral("saturation active"), Qt::NoPen,
                     QColor(230, 159, 0, 110));
  }
  style_legend(plot->legend, 13);
  add_title(plot.get(), scenario_label(stem) + QStringLiteral(": force rendered on the device, ") +
                            trial_label);
  place_legend_above(plot.get(), true, 6);
  return save_plot(plot.get(), path);
}

}  // namespace teleop::report
