#include "wrench_plot.h"

#include <qcustomplot.h>

#include <QVBoxLayout>
#include <algorithm>

#include "plot_style.h"

namespace teleop::gui {

namespace {
const QColor kAxisColours[3] = {QColor(200, 40, 40), QColor(30, 150, 60), QColor(30, 80, 210)};

QCustomPlot* make_plot(QWidget* parent, const QString& ylabel, QCPGraph* g[3], const char* symbol) {
  auto* p = new QCustomPlot(parent);
  style_time_plot(p, ylabel, 110);
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    g[i] = p->addGraph();
    g[i]->setName(QStringLiteral("%1 %2").arg(QLatin1String(symbol), QLatin1String(axes[i])));
    g[i]->setPen(QPen(kAxisColours[i], 0));
    g[i]->setAdaptiveSampling(true);
  }
  return p;
}

void autoscale(QCustomPlot* p, QCPGraph* const g[3], double min_span) {
  bool any = false;
  QCPRange r(0, 0);
  for (int i = 0; i < 3; ++i) {
    bool found = false;
    const QCPRange v = g[i]->data()->valueRange(found, QCP::sdBoth, p->xAxis->range());
    if (!found) continue;
    if (!any) r = v;
    r.expand(v);
    any = true;
  }
  r.expand(0.0);
  const double pad = std::max(min_span, 0.08 * r.size());
  p->yAxis->setRange(r.lower - pad, r.upper + pad);
}
}  // namespace

WrenchPlot::WrenchPlot(QWidget* parent) : QWidget(parent) {
  force_ = make_plot(this, tr("contact force (N), R_e"), f_, "f_ee");
  torque_ = make_plot(this, tr("contact torque (N m), R_e"), m_, "m_ee");
  device_ = make_plot(this, tr("rendered force (N), H_b"), h_, "f_h");
  force_->setObjectName(QStringLiteral("wrenchForcePlot"));
  torque_->setObjectName(QStringLiteral("wrenchTorquePlot"));
  device_->setObjectName(QStringLiteral("deviceForcePlot"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(force_, 1);
  layout->addWidget(torque_, 1);
  layout->addWidget(device_, 1);
}

void WrenchPlot::add(const TickRecord& r) {
  for (size_t i = 0; i < 3; ++i) {
    f_[i]->addData(r.t, r.f_ee[i]);
    m_[i]->addData(r.t, r.m_ee[i]);
    h_[i]->addData(r.t, r.f_h[i]);
  }
}

void WrenchPlot::clear() {
  for (int i = 0; i < 3; ++i)
    for (QCPGraph* g : {f_[i], m_[i], h_[i]}) g->data()->clear();
}

void WrenchPlot::refresh(double t0, double t1) {
  for (QCustomPlot* p : {force_, torque_, device_}) {
    for (int i = 0; i < p->graphCount(); ++i) p->graph(i)->data()->removeBefore(t0 - 0.5);
    p->xAxis->setRange(t0, t1);
  }
  if (!hold_) {
    autoscale(force_, f_, 0.5);
    autoscale(torque_, m_, 0.02);
    autoscale(device_, h_, 0.2);
  }
  for (QCustomPlot* p : {force_, torque_, device_}) p->replot(QCustomPlot::rpQueuedRefresh);
}

}  // namespace teleop::gui
