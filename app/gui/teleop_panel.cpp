#include "teleop_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace teleop::gui {

namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;

QDoubleSpinBox* box(double lo, double hi, double step, int decimals, const QString& suffix,
                    const QString& tip) {
  auto* b = new QDoubleSpinBox;
  b->setRange(lo, hi);
  b->setSingleStep(step);
  b->setDecimals(decimals);
  b->setKeyboardTracking(false);
  if (!suffix.isEmpty()) b->setSuffix(QStringLiteral(" ") + suffix);
  b->setToolTip(tip);
  return b;
}

// The parameter-table description of `name` (one source for the tooltips).
QString table_tip(const char* name) {
  for (const ParamSpec& s : TeleopModes::param_table())
    if (s.name == name)
      return QString::fromStdString(s.description) + QStringLiteral("\n(teleop.%1)").arg(name);
  return {};
}
}  // namespace

TeleopStatus teleop_status(const TickRecord& r, bool have, bool stopped) {
  TeleopStatus s;
  if (stopped) {
    s.text = QObject::tr("STOPPED");
    s.colour = QColor(200, 20, 30);
    s.stopped = true;
    return s;
  }
  if (!have) {
    s.text = QObject::tr("NOT STARTED");
    s.colour = QColor(120, 120, 130);
    return s;
  }
  switch (static_cast<TeleopPhase>(r.teleop_phase)) {
    case TeleopPhase::kClutched:
      s.text = QObject::tr("CLUTCHED");
      s.colour = QColor(120, 120, 130);
      break;
    case TeleopPhase::kAligning:
      s.text = QObject::tr("ALIGNING %1°").arg(r.align_error * kDeg, 0, 'f', 0);
      s.colour = QColor(235, 160, 0);
      break;
    case TeleopPhase::kFollowing:
      s.text = QObject::tr("FOLLOWING");
      s.colour = QColor(20, 160, 60);
      break;
  }
  s.saturated = r.sat[0] || r.sat[1] || r.sat[2];
  if (s.saturated) {
    s.text += QObject::tr(" · SATURATED");
    if (static_cast<TeleopPhase>(r.teleop_phase) == TeleopPhase::kFollowing)
      s.colour = QColor(230, 90, 20);
  }
  return s;
}

TeleopPanel::TeleopPanel(QWidget* parent) : QWidget(parent) {
  state_ = new QLabel(this);
  state_->setObjectName(QStringLiteral("teleopState"));
  state_->setAlignment(Qt::AlignCenter);
  state_->setMinimumHeight(34);
  detail_ = new QLabel(this);
  detail_->setWordWrap(true);

  scale_ = box(0.01, 10.0, 0.1, 2, QString(), table_tip("motion_scale"));
  scale_->setPrefix(QStringLiteral("× "));
  lock_t_ = new QCheckBox(tr("Lock translation"));
  lock_t_->setToolTip(table_tip("lock_translation"));
  lock_r_ = new QCheckBox(tr("Lock rotation"));
  lock_r_->setToolTip(table_tip("lock_rotation"));
  feedback_ = box(0.0, 1.0, 0.1, 2, QString(), table_tip("feedback_scale"));
  max_force_ = box(0.0, 1000.0, 1.0, 1, QStringLiteral("N"), table_tip("max_feedback_force"));
  max_force_->setSpecialValueText(tr("no cap"));
  align_tol_ = box(0.0, 180.0, 1.0, 1, QStringLiteral("°"), table_tip("align_tolerance"));
  align_tol_->setSpecialValueText(tr("off"));
  align_rate_ = box(0.0, 360.0, 5.0, 1, QStringLiteral("°/s"), table_tip("align_rate"));
  align_rate_->setSpecialValueText(tr("wait for operator"));
  scale_->setObjectName(QStringLiteral("motionScale"));
  feedback_->setObjectName(QStringLiteral("feedbackScale"));
  align_tol_->setObjectName(QStringLiteral("alignTolerance"));

  auto* modes = new QGroupBox(tr("Modes (applied at the next tick)"), this);
  auto* form = new QFormLayout(modes);
  form->addRow(tr("Motion scale"), scale_);
  form->addRow(lock_t_);
  form->addRow(lock_r_);
  form->addRow(tr("Feedback scale"), feedback_);
  form->addRow(tr("Max rendered force"), max_force_);
  form->addRow(tr("Align within"), align_tol_);
  form->addRow(tr("Catch-up rate"), align_rate_);
  register_ = new QPushButton(tr("Register alignment here"), this);
  register_->setObjectName(QStringLiteral("registerAlignment"));
  register_->setToolTip(
      tr("Take the stylus's and the robot's orientations of now as aligned (sets "
         "teleop.tool_rotation; Save as scenario keeps it). Hold the stylus in its home pose."));
  register_->setEnabled(false);
  connect(register_, &QPushButton::clicked, this, [this] { register_alignment(); });
  form->addRow(register_);
  for (QDoubleSpinBox* b : {scale_, feedback_, max_force_, align_tol_, align_rate_})
    connect(b, &QDoubleSpinBox::valueChanged, this, &TeleopPanel::read_controls);
  for (QCheckBox* c : {lock_t_, lock_r_})
    connect(c, &QCheckBox::toggled, this, &TeleopPanel::read_controls);

  limits_ = new QLabel(this);
  limits_->setWordWrap(true);
  limits_->setToolTip(
      tr("Per-side limits: the robot side stops on the contact force limit, the "
         "device side caps the rendered force (docs/safety.md)"));
  about_ = new QLabel(this);
  about_->setObjectName(QStringLiteral("scenarioAbout"));
  about_->setWordWrap(true);
  about_->setTextFormat(Qt::PlainText);
  about_->setAlignment(Qt::AlignTop | Qt::AlignLeft);

  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(4, 4, 4, 4);
  v->addWidget(state_);
  v->addWidget(detail_);
  v->addWidget(modes);
  v->addWidget(limits_);
  auto* about_box = new QGroupBox(tr("What is this scenario"), this);
  auto* av = new QVBoxLayout(about_box);
  av->addWidget(about_);
  v->addWidget(about_box, 1);
  show_status(teleop_status({}, false, false), {}, false);
}

void TeleopPanel::set_scenario(const Scenario& sc) {
  params_ = TeleopModes::configure(sc.teleop, sc.rate_hz);
  R_hb_to_rb_ = StylusMapping::configure(sc.mapping).R_hb_to_rb;
  write_controls();
  const double force_limit = sc.safety.scalar("force_limit");
  const double render_limit = sc.safety.scalar("render_force_limit");
  limits_->setText(tr("Robot side: protective stop above %1 N contact force, F/T range %2 N / "
                      "%3 N m.\nDevice side: rendered force capped at %4 N (and the device's own "
                      "peak force).")
                       .arg(force_limit, 0, 'g', 4)
                       .arg(sc.safety.scalar("ft_force_range"), 0, 'g', 4)
                       .arg(sc.safety.scalar("ft_torque_range"), 0, 'g', 4)
                       .arg(render_limit, 0, 'g', 4));
  const QString d = QString::fromStdString(sc.description).trimmed();
  about_->setText(QStringLiteral("%1\n\n%2")
                      .arg(QString::fromStdString(sc.name),
                           d.isEmpty() ? tr("(the scenario file has no description)") : d));
}

void TeleopPanel::show_status(const TeleopStatus& s, const TickRecord& r, bool have) {
  last_ = r;
  register_->setEnabled(have);
  if (state_->text() == s.text && state_->property("colour").value<QColor>() == s.colour &&
      have == shown_have_ && r.teleop_phase == shown_phase_)
    return;  // 60 Hz: only repaint on a change (a style sheet re-polishes the widget)
  shown_have_ = have;
  shown_phase_ = r.teleop_phase;
  state_->setProperty("colour", s.colour);
  state_->setText(s.text);
  state_->setStyleSheet(QStringLiteral("QLabel { background: %1; color: white; font-size: 14pt; "
                                       "font-weight: bold; border-radius: 4px; }")
                            .arg(s.colour.name()));
  const bool engaged = have && static_cast<TeleopPhase>(r.teleop_phase) != TeleopPhase::kClutched;
  QString d = engaged ? tr("Engaged (clutch closed)") : tr("Not engaged: the robot holds");
  if (have && static_cast<TeleopPhase>(r.teleop_phase) == TeleopPhase::kAligning) {
    d = tr("Engaged, aligning: the robot holds until the stylus matches the tool within %1°")
            .arg(params_.align_tolerance * kDeg, 0, 'f', 1);
  }
  if (s.saturated) d += tr("; reference saturated on the board normal");
  if (s.stopped) d = tr("Run stopped by the safety supervisor or a broken chalk: Reset (Ctrl+R).");
  detail_->setText(d);
}

QString TeleopPanel::state_text() const { return state_->text(); }

bool TeleopPanel::register_alignment() {
  if (!register_->isEnabled()) return false;
  // TickRecord quaternions are stored x, y, z, w, as Eigen's array constructor reads them.
  const Quat stylus = Quat(last_.stylus_q.data()).normalized();
  const Quat robot = Quat(last_.q_ee.data()).normalized();
  params_.tool_rotation =
      Quat(TeleopModes::registered_tool_rotation(R_hb_to_rb_, stylus, robot)).normalized();
  emit changed(params_);
  return true;
}

void TeleopPanel::set_params(const TeleopModes::Params& p) {
  params_ = p;
  write_controls();
  emit changed(params_);
}

void TeleopPanel::write_controls() {
  writing_ = true;
  scale_->setValue(params_.motion_scale);
  lock_t_->setChecked(params_.lock_translation);
  lock_r_->setChecked(params_.lock_rotation);
  feedback_->setValue(params_.feedback_scale);
  max_force_->setValue(params_.max_feedback_force);
  align_tol_->setValue(params_.align_tolerance * kDeg);
  align_rate_->setValue(params_.align_rate * kDeg);
  writing_ = false;
}

void TeleopPanel::read_controls() {
  if (writing_) return;
  TeleopModes::Params p = params_;
  p.motion_scale = scale_->value();
  p.lock_translation = lock_t_->isChecked();
  p.lock_rotation = lock_r_->isChecked();
  p.feedback_scale = feedback_->value();
  p.max_feedback_force = max_force_->value();
  p.align_tolerance = align_tol_->value() / kDeg;
  p.align_rate = align_rate_->value() / kDeg;
  params_ = p;
  emit changed(params_);
}

}  // namespace teleop::gui
