#include "bars_figure.h"

#include <qcustomplot.h>

#include <algorithm>
#include <memory>
#include <tuple>

#include "figure_style.h"
#include "plot_items.h"

namespace teleop::report {
namespace {

constexpr double kBarWidth = 0.36;

void add_value_label(QCustomPlot* plot, QCPAxisRect* rect, double key, double top, double value) {
  auto* label = new QCPItemText(plot);
  label->setClipAxisRect(rect);
  label->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  label->position->setCoords(key, top);
  label->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);
  label->setText(QString::number(value, 'f', value < 10 ? 2 : 1));
  label->setFont(figure_font(11));
  label->setColor(QColor(40, 40, 40));
  label->setPadding(QMargins(0, 0, 0, 4));
}

/// Fills one panel with ours-vs-paper bars of one metric.
void draw_metric(QCustomPlot* plot, QCPAxisRect* rect, const std::vector<ScenarioBars>& scenarios,
                 BarValue ScenarioBars::*metric, const QString& title, bool legend) {
  QCPAxis* x = rect->axis(QCPAxis::atBottom);
  QCPAxis* y = rect->axis(QCPAxis::atLeft);
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  double top = 1.0;
  auto* paper = new QCPBars(x, y);
  paper->setWidth(kBarWidth);
  paper->setPen(QPen(QColor(90, 90, 90), 1.2));
  paper->setBrush(QBrush(QColor(150, 150, 150), Qt::BDiagPattern));
  if (legend) {
    auto* ours_entry = new QCPBars(x, y);  // legend only: ours are drawn in scenario colours
    ours_entry->setPen(QPen(QColor(40, 40, 40), 1.2));
    ours_entry->setBrush(QColor(110, 110, 110));
    ours_entry->setName(QStringLiteral("ours: median over trials, whiskers Q1–Q3"));
    paper->setName(QStringLiteral("paper (Pagliara et al.)"));
  }
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const double key = static_cast<double>(i);
    const BarValue& v = scenarios[i].*metric;
    ticker->addTick(key, scenario_tick_label(scenarios[i].stem));
    if (v.median) {
      auto* ours = new QCPBars(x, y);
      ours->setWidth(kBarWidth);
      const QColor color = scenario_color(scenarios[i].stem);
      ours->setPen(QPen(color.darker(140), 1.2));
      ours->setBrush(color);
      ours->addData(key - kBarWidth / 2, *v.median);
      auto* whiskers = new QCPErrorBars(x, y);
      whiskers->removeFromLegend();
      whiskers->setDataPlottable(ours);
      whiskers->setPen(QPen(QColor(20, 20, 20), 1.6));
      whiskers->setWhiskerWidth(14);
      whiskers->setData(QVector<double>{*v.median - v.q1.value_or(*v.median)},
                        QVector<double>{v.q3.value_or(*v.median) - *v.median});
      const double whisker_top = std::max(*v.median, v.q3.value_or(*v.median));
      add_value_label(plot, rect, key - kBarWidth / 2, whisker_top, *v.median);
      top = std::max(top, whisker_top);
    }
    if (v.paper) {
      paper->addData(key + kBarWidth / 2, *v.paper);
      add_value_label(plot, rect, key + kBarWidth / 2, *v.paper, *v.paper);
      top = std::max(top, *v.paper);
    }
  }
  x->setTicker(ticker);
  x->setSubTicks(false);
  x->setTickLabelFont(figure_font(13));
  x->setTickLength(0, 0);
  x->grid()->setVisible(false);
  x->setRange(-0.6, static_cast<double>(scenarios.size()) - 0.4);
  y->setRange(0, top * 1.15);
  y->setLabel(title);
  rect->axis(QCPAxis::atTop)->setTicks(false);
}

}  // namespace

bool write_bars_figure(const std::vector<ScenarioBars>& scenarios, const QString& path) {
  if (scenarios.empty()) return false;
  std::unique_ptr<QCustomPlot> plot(make_plot());
  QCPAxisRect *left = nullptr, *right = nullptr;
  std::tie(left, right) = two_panel_layout(
      plot.get(), QStringLiteral("Deviation from the freehand reference: ours vs the paper"));
  draw_metric(plot.get(), left, scenarios, &ScenarioBars::md,
              QStringLiteral("MD: |mean force − freehand mean| [N]"), true);
  draw_metric(plot.get(), right, scenarios, &ScenarioBars::delta_fmax,
              QStringLiteral("Δf̄: |peak force − freehand peak| [N]"), false);
  auto* legend = new QCPLegend;
  left->insetLayout()->addElement(legend, Qt::AlignLeft | Qt::AlignTop);
  legend->setLayer(QStringLiteral("legend"));
  for (int i = 0; i < plot->plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot->plottable(i);
    if (p->keyAxis()->axisRect() == left && !p->name().isEmpty() &&
        !qobject_cast<QCPErrorBars*>(p) && legend->itemCount() < 2) {
      legend->addItem(new QCPPlottableLegendItem(legend, p));
    }
  }
  style_legend(legend, 13);
  return save_plot(plot.get(), path);
}

}  // namespace teleop::report
