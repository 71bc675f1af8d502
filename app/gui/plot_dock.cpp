#include "plot_dock.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QPushButton>
#include <QTabWidget>
#include <QTextStream>
#include <QVBoxLayout>

#include "loop_plot.h"
#include "loop_runner.h"
#include "plot_style.h"
#include "wrench_plot.h"

namespace teleop::gui {

namespace {
constexpr double kWindow = 10.0;  // s
// Distance-from-board axis with nothing to show yet (m): a few centimetres around the board.
constexpr double kEmptyPositionRange = 0.02;

QCPGraph* line(QCustomPlot* p, const QString& name, const QColor& c, QCPAxis* y = nullptr) {
  QCPGraph* g = p->addGraph(p->xAxis, y ? y : p->yAxis);
  g->setName(name);
  g->setPen(QPen(c, 0));  // cosmetic 1 px pen: wide pens are slow in the raster engine
  g->setAdaptiveSampling(true);
  return g;
}

QCPGraph* shading(QCustomPlot* p) {
  QCPGraph* g = p->addGraph(p->xAxis, p->yAxis2);
  g->setName(QStringLiteral("saturated"));
  g->setPen(Qt::NoPen);
  g->setBrush(QColor(230, 60, 40, 55));
  g->setLineStyle(QCPGraph::lsStepLeft);
  p->yAxis2->setRange(0, 1);
  p->yAxis2->setVisible(false);
  return g;
}

void style_plot(QCustomPlot* p, const QString& ylabel) { style_time_plot(p, ylabel, 150); }
}  // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent) {
  force_ = new QCustomPlot(this);
  pos_ = new QCustomPlot(this);
  force_->setObjectName(QStringLiteral("forcePlot"));
  style_plot(force_, QStringLiteral("force (N)"));
  style_plot(pos_, QStringLiteral("position (m)"));
  sat_force_ = shading(force_);
  sat_pos_ = shading(pos_);
  f_contact_ = line(force_, QStringLiteral("contact f_ee (normal)"), QColor(20, 90, 200));
  f_device_ = line(force_, QStringLiteral("rendered f_h"), QColor(220, 120, 0));
  p_h_ = line(pos_, QStringLiteral("p_h"), QColor(120, 120, 120));
  p_d_ = line(pos_, QStringLiteral("p_d"), QColor(230, 120, 0));
  p_c_ = line(pos_, QStringLiteral("p_c"), QColor(20, 140, 60));
  sat_force_->removeFromLegend();
  energy_ = new QCustomPlot(this);
  energy_->setObjectName(QStringLiteral("energyPlot"));
  style_plot(energy_, QStringLiteral("energy (J)"));
  e_obs_ = line(energy_, QStringLiteral("E_obs master (>= 0: passive)"), QColor(20, 90, 200));
  e_diss_ = line(energy_, QStringLiteral("E_diss master PC"), QColor(200, 40, 40));
  e_obs_remote_ = line(energy_, QStringLiteral("E_obs remote / kappa (tdpa)"), QColor(20, 140, 60));
  energy_->setVisible(false);
  force_->yAxis->setRange(-16, 4);
  force_->xAxis->setRange(0, kWindow);
  pos_->xAxis->setRange(0, kWindow);
  pos_->yAxis->setRange(-kEmptyPositionRange, kEmptyPositionRange);

  pause_ = new QPushButton(tr("Pause plots"), this);
  pause_->setToolTip(tr("Freeze the plots (the run continues)"));
  hold_box_ = new QCheckBox(tr("Hold scale"), this);
  hold_box_->setObjectName(QStringLiteral("holdScale"));
  hold_box_->setToolTip(
      tr("Keep the value axes where they are (zoom with the wheel, drag to pan); off: the axes "
         "follow the visible data and keep the freehand band in view"));
  connect(hold_box_, &QCheckBox::toggled, this, &PlotPanel::set_hold_scale);
  pause_->setCheckable(true);
  connect(pause_, &QPushButton::toggled, this, &PlotPanel::set_paused);
  auto* png = new QPushButton(tr("Export PNG…"), this);
  auto* csv = new QPushButton(tr("Export CSV…"), this);
  connect(png, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(
        this, tr("Export plots"), QStringLiteral("plots.png"), tr("PNG images (*.png)"));
    if (!f.isEmpty()) export_png(f);
  });
  connect(csv, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export visible data"),
                                                   QStringLiteral("plots.csv"), tr("CSV (*.csv)"));
    if (!f.isEmpty()) export_csv(f);
  });
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(pause_);
  buttons->addWidget(hold_box_);
  buttons->addWidget(png);
  buttons->addWidget(csv);
  buttons->addStretch();
  auto* main_tab = new QWidget(this);
  auto* main_layout = new QVBoxLayout(main_tab);
  main_layout->setContentsMargins(0, 0, 0, 0);
  main_layout->addWidget(force_, 3);
  main_layout->addWidget(pos_, 2);
  main_layout->addWidget(energy_, 2);
  wrench_ = new WrenchPlot(this);
  loop_ = new LoopPlot(this);
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName(QStringLiteral("plotTabs"));
  tabs_->addTab(main_tab, tr("Force && position"));
  tabs_->addTab(wrench_, tr("Wrench"));
  tabs_->addTab(loop_, tr("Loop"));
  tabs_->setTabToolTip(0, tr("Contact force on the board normal with the freehand band, rendered "
                             "device force, positions on the normal, saturation shading"));
  tabs_->setTabToolTip(1, tr("Contact wrench (force and torque, end-effector frame) and the force "
                             "rendered on the device"));
  connect(tabs_, &QTabWidget::currentChanged, this, [this] {  // a tab shows what it missed
    dirty_ = true;
    refresh();
  });
  tabs_->setTabToolTip(2, tr("Loop period histogram and overruns over time"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(buttons);
  layout->addWidget(tabs_, 1);
  configure(2, {0, 0, 1}, {0, 0, 0}, {0, 0, 1}, -7.25, -12.16);
}

void PlotPanel::apply_band(double mean, double peak) {
  band_lo_ = std::min(mean, peak);
  band_hi_ = std::max(mean, peak);
  force_->clearItems();
  auto* band = new QCPItemRect(force_);
  band->topLeft->setTypeX(QCPItemPosition::ptAxisRectRatio);
  band->bottomRight->setTypeX(QCPItemPosition::ptAxisRectRatio);
  band->topLeft->setCoords(0, std::max(mean, peak));
  band->bottomRight->setCoords(1, std::min(mean, peak));
  band->setPen(Qt::NoPen);
  band->setBrush(QColor(60, 160, 90, 40));
  band->setLayer(QStringLiteral("background"));
  const double values[2] = {mean, peak};
  const char* names[2] = {"freehand mean %1 N", "freehand peak %1 N"};
  for (int i = 0; i < 2; ++i) {
    auto* l = new QCPItemStraightLine(force_);
    l->point1->setCoords(0, values[i]);
    l->point2->setCoords(1, values[i]);
    l->setPen(QPen(QColor(40, 140, 70), 1.2, i == 0 ? Qt::DashLine : Qt::DotLine));
    auto* label = new QCPItemText(force_);
    label->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
    label->position->setCoords(0.99, values[i]);
    label->setPositionAlignment(Qt::AlignRight | Qt::AlignBottom);
    label->setText(QString::fromLatin1(names[i]).arg(values[i], 0, 'f', 2));
    label->setColor(QColor(40, 120, 60));
    label->setFont(QFont(font().family(), 8));
  }
}

double PlotPanel::along(const V3& p) const {
  return (p[0] - point_[0]) * normal_[0] + (p[1] - point_[1]) * normal_[1] +
         (p[2] - point_[2]) * normal_[2];
}

double PlotPanel::device_force(const V3& f) const {
  return f[0] * device_normal_[0] + f[1] * device_normal_[1] + f[2] * device_normal_[2];
}

void PlotPanel::configure(int axis, const V3& normal, const V3& point, const V3& device_normal,
                          double mean, double peak) {
  axis_ = std::clamp(axis, 0, 2);
  normal_ = normal;
  point_ = point;
  device_normal_ = device_normal;
  const char* n = axis_ == 0 ? "x" : axis_ == 1 ? "y" : "z";
  f_contact_->setName(QStringLiteral("contact f_ee %1 (normal)").arg(QLatin1String(n)));
  f_device_->setName(QStringLiteral("rendered f_h (normal)"));
  p_h_->setName(QStringLiteral("p_h"));
  p_d_->setName(QStringLiteral("p_d"));
  p_c_->setName(QStringLiteral("p_c"));
  pos_->yAxis->setLabel(QStringLiteral("distance from board (m)"));
  apply_band(mean, peak);
  clear();
}

void PlotPanel::set_passivity(bool on, double power_scale) {
  passivity_ = on;
  kappa_ = power_scale > 0.0 ? power_scale : 1.0;
  energy_->setVisible(on);
  clear();
}

void PlotPanel::clear() {
  for (QCPGraph* g : {f_contact_, f_device_, sat_force_, sat_pos_, p_h_, p_d_, p_c_, e_obs_,
                      e_diss_, e_obs_remote_})
    g->data()->clear();
  history_.clear();
  wrench_->clear();
  loop_->clear();
  last_t_ = 0.0;
  last_sat_ = 0.0;
  force_->xAxis->setRange(0, kWindow);
  pos_->xAxis->setRange(0, kWindow);
  energy_->xAxis->setRange(0, kWindow);
  dirty_ = true;
  refresh();
}

void PlotPanel::add(const TickRecord& r) {
  history_.push_back(r);
  while (!history_.empty() && history_.front().t < r.t - kWindow - 0.5) history_.pop_front();
  last_t_ = r.t;
  if (r.tick % 2 != 0) return;  // 500 Hz is plenty for a ~1000 px wide plot
  const auto a = static_cast<size_t>(axis_);
  const double sat = (r.sat[0] || r.sat[1] || r.sat[2]) ? 1.0 : 0.0;
  f_contact_->addData(r.t, r.f_ee[a]);
  f_device_->addData(r.t, device_force(r.f_h));
  if (sat != last_sat_ || sat_force_->data()->isEmpty()) {  // step graph: transitions only
    sat_force_->addData(r.t, sat);
    sat_pos_->addData(r.t, sat);
    last_sat_ = sat;
  }
  p_h_->addData(r.t, along(r.p_h));
  p_d_->addData(r.t, along(r.p_d));
  p_c_->addData(r.t, along(r.p_c));
  wrench_->add(r);
  if (passivity_) {
    e_obs_->addData(r.t, r.e_obs);
    e_diss_->addData(r.t, r.e_diss);
    e_obs_remote_->addData(r.t, r.e_obs_remote / kappa_);
  }
  dirty_ = true;
}

void PlotPanel::add_period(const LoopSample& s) { loop_->add(s); }

void PlotPanel::set_hold_scale(bool hold) {
  hold_ = hold;
  if (hold_box_->isChecked() != hold) hold_box_->setChecked(hold);
  wrench_->set_hold_scale(hold);
  dirty_ = true;
}

std::pair<double, double> PlotPanel::force_range() const {
  return {force_->yAxis->range().lower, force_->yAxis->range().upper};
}

std::pair<double, double> PlotPanel::position_range() const {
  return {pos_->yAxis->range().lower, pos_->yAxis->range().upper};
}

namespace {
// Expands `r` (valid when `any`) by the value range of `g`: inside `window` when given, else over
// all of its data.
void expand_by(QCPGraph* g, const QCPRange* window, QCPRange& r, bool& any) {
  bool found = false;
  const QCPRange v =
      window ? g->data()->valueRange(found, QCP::sdBoth, *window) : g->data()->valueRange(found);
  if (!found) return;
  if (any) {
    r.expand(v);
  } else {
    r = v;
    any = true;
  }
}
}  // namespace

// Value axes follow the data in the visible window; the force axis keeps 0 and the freehand
// band in view, so the reference never scrolls away.
void PlotPanel::autoscale() {
  const QCPRange window = force_->xAxis->range();
  bool any = true;
  QCPRange fr(std::min(0.0, band_lo_), std::max(0.0, band_hi_));
  for (QCPGraph* g : {f_contact_, f_device_}) expand_by(g, &window, fr, any);
  const double fpad = std::max(0.5, 0.08 * fr.size());
  force_->yAxis->setRange(fr.lower - fpad, fr.upper + fpad);
  any = false;
  QCPRange pr;
  for (QCPGraph* g : {p_h_, p_d_, p_c_}) expand_by(g, &window, pr, any);
  if (any) {
    const double pad = std::max(1e-3, 0.1 * pr.size());
    pos_->yAxis->setRange(pr.lower - pad, pr.upper + pad);
  } else {
    pos_->yAxis->setRange(-kEmptyPositionRange, kEmptyPositionRange);
  }
}

int PlotPanel::point_count() const { return f_contact_->dataCount(); }

void PlotPanel::set_paused(bool paused) {
  paused_ = paused;
  if (pause_->isChecked() != paused) pause_->setChecked(paused);
}

void PlotPanel::refresh() {
  if (paused_ || !dirty_) return;
  dirty_ = false;
  const double t0 = std::max(0.0, last_t_ - kWindow);
  for (QCPGraph* g : {f_contact_, f_device_, sat_force_, sat_pos_, p_h_, p_d_, p_c_, e_obs_,
                      e_diss_, e_obs_remote_}) {
    g->data()->removeBefore(t0 - 0.5);
  }
  if (!sat_force_->data()->isEmpty()) {  // extend the current saturation state to now
    sat_force_->addData(last_t_, last_sat_);
    sat_pos_->addData(last_t_, last_sat_);
  }
  force_->xAxis->setRange(t0, t0 + kWindow);
  pos_->xAxis->setRange(t0, t0 + kWindow);
  if (!hold_) autoscale();
  if (passivity_) {
    energy_->xAxis->setRange(t0, t0 + kWindow);
    bool any = false;
    QCPRange er;
    for (QCPGraph* g : {e_obs_, e_diss_, e_obs_remote_}) expand_by(g, nullptr, er, any);
    if (any) {
      er.expand(0.0);
      const double pad = std::max(1e-6, 0.1 * er.size());
      energy_->yAxis->setRange(er.lower - pad, er.upper + pad);
    }
  }
  QElapsedTimer timer;
  timer.start();
  force_->replot(QCustomPlot::rpQueuedRefresh);
  pos_->replot(QCustomPlot::rpQueuedRefresh);
  if (passivity_) energy_->replot(QCustomPlot::rpQueuedRefresh);
  // Only the visible tab's extra plots are redrawn.
  if (tabs_->currentWidget() == wrench_) wrench_->refresh(t0, t0 + kWindow);
  if (tabs_->currentWidget() == loop_) loop_->refresh();
  const double ms = timer.nsecsElapsed() * 1e-6;
  replot_ms_ = replot_ms_ == 0.0 ? ms : 0.9 * replot_ms_ + 0.1 * ms;
}

bool PlotPanel::export_png(const QString& path) {
  force_->replot();
  pos_->replot();
  if (passivity_) energy_->replot();
  const double t0 = std::max(0.0, last_t_ - kWindow);
  wrench_->refresh(t0, t0 + kWindow);
  loop_->refresh();
  return grab().save(path, "PNG");
}

bool PlotPanel::export_csv(const QString& path) const {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) return false;
  QTextStream out(&f);
  const QCPRange range = force_->xAxis->range();
  const auto a = static_cast<size_t>(axis_);
  out << "t,f_ee_axis,f_h_normal,p_h_dist,p_d_dist,p_c_dist,saturated,contact_state\n";
  for (const TickRecord& r : history_) {
    if (r.t < range.lower || r.t > range.upper) continue;
    out << QString::number(r.t, 'f', 4) << ',' << r.f_ee[a] << ',' << device_force(r.f_h) << ','
        << along(r.p_h) << ',' << along(r.p_d) << ',' << along(r.p_c) << ','
        << int(r.sat[0] || r.sat[1] || r.sat[2]) << ',' << int(r.contact_state) << '\n';
  }
  return f.error() == QFile::NoError;
}

}  // namespace teleop::gui
