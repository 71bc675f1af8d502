#include "stylus_panel.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace teleop::vstylus {

namespace {

/// Colour of a force of magnitude `n` against `limit`: green, orange above 60 %, red above 85 %.
QColor force_colour(double n, double limit) {
  const double r = limit > 0.0 ? n / limit : 0.0;
  if (r >= 0.85) return QColor(215, 30, 30);
  if (r >= 0.6) return QColor(235, 140, 0);
  return QColor(40, 150, 60);
}

double norm3(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

void arrow(QPainter& p, QPointF from, QPointF to, const QColor& c) {
  p.setPen(QPen(c, 3, Qt::SolidLine, Qt::RoundCap));
  p.drawLine(from, to);
  const QPointF d = to - from;
  const double len = std::hypot(d.x(), d.y());
  if (len < 4.0) return;
  const QPointF u = d / len, n(-u.y(), u.x());
  const QPointF head[3] = {to, to - 9.0 * u + 5.0 * n, to - 9.0 * u - 5.0 * n};
  p.setBrush(c);
  p.drawPolygon(head, 3);
}

// The stylus marker's outline and fill: green when engaged, grey when clutched out.
void stylus_marker_style(QPainter& p, bool engaged) {
  p.setPen(QPen(Qt::white, 1.5));
  p.setBrush(engaged ? QColor(60, 200, 90) : QColor(150, 150, 150));
}

}  // namespace

/// A widget of the panel that draws (and steers) its state.
class PanelPart : public QWidget {
 public:
  PanelPart(StylusPanel* panel, const QString& name) : QWidget(panel), panel_(panel) {
    setObjectName(name);
  }

 protected:
  /// The wheel moves the target along the board normal, one step per notch.
  void wheel_steps_normal(QWheelEvent* e) {
    panel_->step_normal(e->angleDelta().y() / 120.0);
    e->accept();
  }

  StylusPanel* panel_;
};

/// The board plane (device x right, y up) over the workspace box.
class PadArea : public PanelPart {
 public:
  explicit PadArea(StylusPanel* panel) : PanelPart(panel, QStringLiteral("virtualStylusPad")) {
    setMinimumSize(200, 150);
    setFocusPolicy(Qt::StrongFocus);
    setCursor(Qt::CrossCursor);
    setToolTip(
        tr("Drag with the left button to move the stylus in the board plane; wheel: "
           "board-normal axis"));
  }
  /// Drawing rectangle of the workspace box (keeps the x:y aspect of the box).
  QRectF box() const {
    const PadConfig& c = panel_->config_;
    const double wx = c.workspace[0], wy = c.workspace[1];
    QRectF r = QRectF(rect()).adjusted(8, 8, -8, -8);
    if (wx <= 0 || wy <= 0) return r;
    const double s = std::min(r.width() / wx, r.height() / wy);
    const QSizeF sz(wx * s, wy * s);
    return QRectF(r.center() - QPointF(sz.width() / 2, sz.height() / 2), sz);
  }
  /// Metres (H_b x, y) -> widget point.
  QPointF to_px(double x, double y) const {
    const PadConfig& c = panel_->config_;
    const QRectF b = box();
    return {b.center().x() + (x - c.start[0]) / c.workspace[0] * b.width(),
            b.center().y() - (y - c.start[1]) / c.workspace[1] * b.height()};
  }
  /// Widget point -> metres (H_b x, y).
  std::array<double, 2> to_m(const QPointF& p) const {
    const PadConfig& c = panel_->config_;
    const QRectF b = box();
    return {c.start[0] + (p.x() - b.center().x()) / b.width() * c.workspace[0],
            c.start[1] - (p.y() - b.center().y()) / b.height() * c.workspace[1]};
  }

 protected:
  void mousePressEvent(QMouseEvent* e) override {
    if (e->button() == Qt::LeftButton) panel_->set_target_from_pad(e->position());
  }
  void mouseMoveEvent(QMouseEvent* e) override {
    if (e->buttons() & Qt::LeftButton) panel_->set_target_from_pad(e->position());
  }
  void wheelEvent(QWheelEvent* e) override { wheel_steps_normal(e); }
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(30, 34, 40));
    const QRectF b = box();
    p.fillRect(b, QColor(28, 70, 48));  // the board's green
    p.setPen(QPen(QColor(255, 255, 255, 40), 1));
    for (int i = 1; i < 8; ++i) {
      p.drawLine(QPointF(b.left() + b.width() * i / 8, b.top()),
                 QPointF(b.left() + b.width() * i / 8, b.bottom()));
      p.drawLine(QPointF(b.left(), b.top() + b.height() * i / 8),
                 QPointF(b.right(), b.top() + b.height() * i / 8));
    }
    p.setPen(QPen(QColor(160, 110, 60), 2));
    p.setBrush(Qt::NoBrush);
    p.drawRect(b);
    const StylusPanel& s = *panel_;
    // Target: a thin crosshair.
    const QPointF t = to_px(s.target_[0], s.target_[1]);
    p.setPen(QPen(QColor(255, 255, 255, 150), 1, Qt::DashLine));
    p.drawLine(t - QPointF(10, 0), t + QPointF(10, 0));
    p.drawLine(t - QPointF(0, 10), t + QPointF(0, 10));
    // Stylus: filled disc, green when engaged, grey when clutched out.
    const StylusStatus& st = s.status_;
    const QPointF c = to_px(st.stylus[0], st.stylus[1]);
    // Rendered force, in-plane components: 40 % of the pad's height at the force limit.
    const double lim = s.shown_force_limit();
    const double n = norm3(st.force);
    if (n > 1e-6 && lim > 0) {
      const double scale = 0.4 * b.height() / lim;
      arrow(p, c, c + QPointF(st.force[0] * scale, -st.force[1] * scale), force_colour(n, lim));
    }
    stylus_marker_style(p, st.engaged);
    p.drawEllipse(c, 7, 7);
    p.setPen(QColor(230, 230, 230));
    p.drawText(rect().adjusted(10, 4, -10, -4), Qt::AlignTop | Qt::AlignLeft,
               tr("board plane (x →, y ↑)"));
  }
};

/// The board-normal axis (device z, towards the operator = away from the board).
class NormalGauge : public PanelPart {
 public:
  explicit NormalGauge(StylusPanel* panel)
      : PanelPart(panel, QStringLiteral("virtualStylusNormal")) {
    setFixedWidth(46);
    setMinimumHeight(150);
    setFocusPolicy(Qt::StrongFocus);
    setToolTip(tr("Board-normal axis: wheel, PageUp/PageDown or W/S (up = away from the board)"));
  }

 protected:
  void wheelEvent(QWheelEvent* e) override { wheel_steps_normal(e); }
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(30, 34, 40));
    const QRectF bar = QRectF(rect()).adjusted(14, 10, -14, -10);
    p.fillRect(bar, QColor(70, 75, 85));
    const PadConfig& c = panel_->config_;
    auto y_of = [&](double z) {
      const double u = (z - c.start[2]) / c.workspace[2] + 0.5;  // 0 bottom .. 1 top
      return bar.bottom() - std::clamp(u, 0.0, 1.0) * bar.height();
    };
    const StylusStatus& st = panel_->status_;
    const double lim = panel_->shown_force_limit();
    p.setPen(QPen(QColor(255, 255, 255, 160), 1, Qt::DashLine));
    const double ty = y_of(panel_->target_[2]);
    p.drawLine(QPointF(bar.left() - 6, ty), QPointF(bar.right() + 6, ty));
    const double sy = y_of(st.stylus[2]);
    if (std::abs(st.force[2]) > 1e-6 && lim > 0) {  // normal force as a vertical arrow
      const double len = 0.4 * bar.height() * st.force[2] / lim;
      arrow(p, QPointF(bar.center().x(), sy), QPointF(bar.center().x(), sy - len),
            force_colour(norm3(st.force), lim));
    }
    stylus_marker_style(p, st.engaged);
    p.drawRect(QRectF(bar.left() - 4, sy - 4, bar.width() + 8, 8));
  }
};

/// |f| against the device's force limit, with the numbers.
class ForceBar : public PanelPart {
 public:
  explicit ForceBar(StylusPanel* panel)
      : PanelPart(panel, QStringLiteral("virtualStylusForceBar")) {
    setFixedHeight(22);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    const StylusStatus& st = panel_->status_;
    const double lim = panel_->shown_force_limit();
    const double n = norm3(st.force);
    const QRectF r = QRectF(rect()).adjusted(1, 1, -1, -1);
    p.fillRect(r, QColor(60, 64, 72));
    const double frac = lim > 0 ? std::clamp(n / lim, 0.0, 1.0) : 0.0;
    p.fillRect(QRectF(r.left(), r.top(), r.width() * frac, r.height()), force_colour(n, lim));
    p.setPen(Qt::white);
    p.drawText(r, Qt::AlignCenter, tr("|f_h| %1 N / %2 N").arg(n, 0, 'f', 2).arg(lim, 0, 'f', 2));
  }
};

StylusPanel::StylusPanel(std::shared_ptr<InputState> state, QWidget* parent)
    : QWidget(parent), state_(std::move(state)) {
  setObjectName(QStringLiteral("virtualStylusPanel"));
  pad_ = new PadArea(this);
  gauge_ = new NormalGauge(this);
  bar_ = new ForceBar(this);
  engage_ = new QPushButton(tr("Engage (E)"), this);
  engage_->setObjectName(QStringLiteral("virtualStylusEngage"));
  engage_->setCheckable(true);
  engage_->setShortcut(Qt::Key_E);
  engage_->setFocusPolicy(Qt::NoFocus);  // Space stays Start/Pause
  engage_->setToolTip(
      tr("Clutch: the robot follows the stylus while engaged; disengage to "
         "reposition the stylus without moving the robot"));
  connect(engage_, &QPushButton::toggled, this, [this](bool on) {
    engaged_ = on;
    engage_->setText(on ? tr("Engaged — press E to disengage") : tr("Engage (E)"));
    engage_->setShortcut(Qt::Key_E);  // setText() replaces the shortcut by the text's mnemonic
    engage_->setStyleSheet(on ? QStringLiteral("background: #2e9e4a; color: white; "
                                               "font-weight: bold")
                              : QString());
    publish();
  });
  readout_ = new QLabel(this);
  readout_->setObjectName(QStringLiteral("virtualStylusReadout"));
  readout_->setWordWrap(true);
  auto* help =
      new QLabel(tr("Drag: board plane · wheel, PgUp/PgDn, W/S: normal axis · E: engage"), this);
  help->setWordWrap(true);
  help->setStyleSheet(QStringLiteral("color: gray"));
  auto* row = new QHBoxLayout;
  row->addWidget(pad_, 1);
  row->addWidget(gauge_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(row, 1);
  layout->addWidget(bar_);
  layout->addWidget(readout_);
  layout->addWidget(engage_);
  layout->addWidget(help);
  PadConfig c;
  if (state_->config.load(c) && c.valid) adopt_config(c);
  timer_ = new QTimer(this);
  connect(timer_, &QTimer::timeout, this, &StylusPanel::refresh);
  timer_->start(33);
  refresh();
}

StylusPanel::~StylusPanel() = default;

void StylusPanel::adopt_config(const PadConfig& c) {
  const bool moved = !config_.valid || !std::equal(c.start, c.start + 3, config_.start) ||
                     !std::equal(c.workspace, c.workspace + 3, config_.workspace);
  config_ = c;
  if (moved) {  // a different device box: start over from its start position
    std::copy(c.start, c.start + 3, target_.begin());
    has_target_ = false;
    publish();
  }
}

void StylusPanel::publish() {
  PadCommand cmd;
  std::copy(target_.begin(), target_.end(), cmd.target);
  cmd.has_target = has_target_;
  cmd.engaged = engaged_;
  state_->command.store(cmd);
  update();
  pad_->update();
  gauge_->update();
}

void StylusPanel::set_target_from_pad(const QPointF& pos) {
  const auto m = pad_->to_m(pos);
  for (int i = 0; i < 2; ++i) {
    const double h = 0.5 * config_.workspace[i];
    target_[static_cast<size_t>(i)] =
        std::clamp(m[static_cast<size_t>(i)], config_.start[i] - h, config_.start[i] + h);
  }
  has_target_ = true;
  publish();
}

void StylusPanel::step_normal(double notches) {
  const double h = 0.5 * config_.workspace[2];
  target_[2] = std::clamp(target_[2] + notches * config_.normal_step, config_.start[2] - h,
                          config_.start[2] + h);
  has_target_ = true;
  publish();
}

void StylusPanel::set_engaged(bool on) {
  if (engage_->isChecked() != on) engage_->setChecked(on);  // toggled() publishes
}

void StylusPanel::keyPressEvent(QKeyEvent* e) {
  switch (e->key()) {
    case Qt::Key_PageUp:
    case Qt::Key_W:
      step_normal(1.0);
      break;
    case Qt::Key_PageDown:
    case Qt::Key_S:
      step_normal(-1.0);
      break;
    default:
      QWidget::keyPressEvent(e);
      return;
  }
  e->accept();
}

void StylusPanel::refresh() {
  PadConfig c;
  if (state_->config.load(c) && c.valid) adopt_config(c);
  StylusStatus s;
  if (state_->status.load(s)) status_ = s;
  const double n = norm3(status_.force);
  setProperty("force_norm", n);  // for tests and accessibility tools
  readout_->setText(tr("stylus %1, %2, %3 mm · f_h %4, %5, %6 N · %7")
                        .arg(status_.stylus[0] * 1e3, 0, 'f', 1)
                        .arg(status_.stylus[1] * 1e3, 0, 'f', 1)
                        .arg(status_.stylus[2] * 1e3, 0, 'f', 1)
                        .arg(status_.force[0], 0, 'f', 2)
                        .arg(status_.force[1], 0, 'f', 2)
                        .arg(status_.force[2], 0, 'f', 2)
                        .arg(status_.tick < 0  ? tr("not running")
                             : status_.engaged ? tr("engaged")
                                               : tr("disengaged")));
  pad_->update();
  gauge_->update();
  bar_->update();
}

}  // namespace teleop::vstylus
