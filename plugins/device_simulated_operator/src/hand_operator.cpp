#include "teleop/operator/hand_operator.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace teleop::op {

double minimum_jerk(double u) noexcept {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}

HandOperator::HandOperator(const OperatorParams& p, const TrialDraw& d, TextLayout layout,
                           double extra_mass, double target_force, double dt)
    : p_(p),
      draw_(d),
      layout_(std::move(layout)),
      dt_(dt),
      mass_(p.hand.mass + extra_mass),
      target_(target_force),
      plan_omega_(2.0 * std::numbers::pi * 6.0) {
  // Tremor is a muscle-force oscillation; its amplitude is set so that the free hand moves by
  // draw_.tremor_amp: |F| = A |K - M w^2 + i B w|.
  const double w = 2.0 * std::numbers::pi * d.tremor_freq;
  tremor_force_ = d.tremor_amp * std::abs(std::complex<double>(d.hand_stiffness - mass_ * w * w,
                                                               d.hand_damping * w));
  // The layout is relative to the text's baseline-left corner; place it at the start point.
  const Vec2 origin = p.writing.start.head<2>();
  for (Stroke& s : layout_.strokes) {
    for (Vec2& q : s.points) q += origin;
  }
  for (GlyphBox& b : layout_.boxes) {
    b.min += origin;
    b.max += origin;
  }
  const auto delay_ticks = static_cast<std::size_t>(std::lround(d.delay / dt));
  felt_ring_.assign(delay_ticks + 1, 0.0);
  z_ring_.assign(delay_ticks + 1, p.writing.start.z());
  const auto vision_ticks = static_cast<std::size_t>(std::lround(d.vision_delay / dt));
  seen_ring_.assign(vision_ticks + 1, 0);
  seen_z_ring_.assign(vision_ticks + 1, p.writing.start.z());
  seen_z_ = p.writing.start.z();
  seen_h_ring_.assign(vision_ticks + 1, 1.0);
  x_ = p.writing.start;
  v_ = Vec3::Zero();
  r_ = x_.head<2>();
  rd_ = Vec2::Zero();
  travel_from_ = travel_to_ = r_;
  z_eq_ = x_.z();
  z_surface_ = x_.z();
}

double HandOperator::planned_duration() const noexcept {
  double total = p_.writing.settle_time;
  Vec2 at = p_.writing.start.head<2>();
  for (const Stroke& s : layout_.strokes) {
    total += std::max(0.15, (s.points.front() - at).norm() / draw_.speed) + 0.5 +
             p_.writing.dwell_time + std::max(0.1, s.length() / draw_.speed) + 0.3;
    at = s.points.back();
  }
  return total;
}

void HandOperator::enter(Phase ph) noexcept {
  phase_ = ph;
  phase_t_ = 0.0;
  const auto& strokes = layout_.strokes;
  switch (ph) {
    case Phase::kTravel:
      travel_from_ = r_;
      travel_to_ = strokes[static_cast<std::size_t>(stroke_)].points.front();
      phase_T_ = std::max(0.15, (travel_to_ - travel_from_).norm() / draw_.speed);
      break;
    case Phase::kStroke:
      phase_T_ = std::max(0.1, strokes[static_cast<std::size_t>(stroke_)].length() / draw_.speed);
      break;
    case Phase::kLift:
      lift_free_ = false;
      break;
    default:
      phase_T_ = 0.0;
  }
}

void HandOperator::regulate_force(double felt_delayed, double approach_limit) noexcept {
  // Integral regulation of the felt force through the intended point: the operator moves the
  // equilibrium point into the surface while the (delayed) felt force is below the target and
  // backs off when it is above. Rate bounded both ways. The rate is meant in force per second
  // at the relaxed grip: a stiffened grip pushes harder for the same intended motion.
  const double rate = std::clamp(draw_.gain * (target_ - felt_delayed) / draw_.hand_stiffness,
                                 -p_.press.retract_speed, approach_limit);
  z_eq_ -= rate * dt_;
  // Max push: the equilibrium never sits deeper than what max_push can hold (no wind-up).
  z_eq_ = std::max(z_eq_, x_.z() - draw_.max_push / (draw_.hand_stiffness * grip_));
}

void HandOperator::update_grip(double felt_now) noexcept {
  // Felt vibration: count the reversals of the felt force by more than the hysteresis (a
  // peak detector), averaged over vibration_time. The grip co-contracts between onset and full.
  const auto& e = p_.perception;
  double reversals = 0.0;
  if (swing_ * (felt_now - extremum_) > 0.0) {
    extremum_ = felt_now;  // still going the same way
  } else if (std::abs(felt_now - extremum_) > e.vibration_hysteresis) {
    swing_ = -swing_;
    extremum_ = felt_now;
    reversals = 1.0;
  }
  reversal_rate_ += (reversals / dt_ - reversal_rate_) * std::min(1.0, dt_ / e.vibration_time);
  const double level = std::clamp(
      (reversal_rate_ - e.vibration_onset) / (e.vibration_full - e.vibration_onset), 0.0, 1.0);
  grip_ = 1.0 + (draw_.grip_stiffening - 1.0) * level;
}

double HandOperator::approach_limit() const noexcept {
  if (!ever_seen_) return p_.press.approach_speed;
  const auto& e = p_.perception;
  return std::min(p_.press.approach_speed,
                  e.touchdown_speed + std::max(0.0, seen_height_) / e.approach_time);
}

void HandOperator::see(bool tool_touching, double tip_height) noexcept {
  if (!p_.perception.vision) return;
  seen_ring_[seen_pos_] = tool_touching ? 1 : 0;
  seen_z_ring_[seen_pos_] = x_.z();
  seen_h_ring_[seen_pos_] = std::isfinite(tip_height) ? tip_height : 1.0;
  seen_pos_ = (seen_pos_ + 1) % seen_ring_.size();
  seen_touching_ = seen_ring_[seen_pos_] != 0;  // oldest frame = vision delay ago
  seen_z_ = seen_z_ring_[seen_pos_];
  seen_height_ = seen_h_ring_[seen_pos_];
  ever_seen_ = true;
}

void HandOperator::move_eq_towards(double z_goal) noexcept {
  const double dz = z_goal - z_eq_;
  z_eq_ += std::clamp(dz, -p_.press.approach_speed * dt_, p_.press.retract_speed * dt_);
}

void HandOperator::step(const Vec3& f_ext) noexcept {
  // Reaction delay line of the felt normal force.
  felt_ring_[ring_pos_] = std::isfinite(f_ext.z()) ? f_ext.z() : 0.0;
  z_ring_[ring_pos_] = x_.z();
  ring_pos_ = (ring_pos_ + 1) % felt_ring_.size();
  const double felt = felt_ring_[ring_pos_];  // oldest sample = delay ticks ago
  const double z_felt = z_ring_[ring_pos_];   // where the hand was when that force acted
  update_grip(felt_ring_[(ring_pos_ + felt_ring_.size() - 1) % felt_ring_.size()]);
  const bool watching = ever_seen_;  // a camera view of the remote tool arrives

  const auto& strokes = layout_.strokes;
  const auto n_strokes = static_cast<int>(strokes.size());
  const double z_up = (surface_known_ ? z_surface_ : p_.writing.start.z()) + p_.writing.lift_height;
  Vec2 plan = r_;
  switch (phase_) {
    case Phase::kSettle:
      plan = p_.writing.start.head<2>();
      if (t_ >= p_.writing.settle_time) enter(Phase::kTravel);
      break;
    case Phase::kTravel: {
      const double u = minimum_jerk(phase_t_ / phase_T_);
      plan = travel_from_ + u * (travel_to_ - travel_from_);
      move_eq_towards(surface_known_ ? z_up : p_.writing.start.z());
      if (phase_t_ >= phase_T_) enter(Phase::kDescend);
      break;
    }
    case Phase::kDescend:
      plan = strokes[static_cast<std::size_t>(stroke_)].points.front();
      regulate_force(felt, approach_limit());
      if (felt >= p_.press.contact_threshold || (watching && seen_touching_)) {
        z_surface_ = x_.z();
        surface_known_ = true;
        enter(Phase::kDwell);
      }
      break;
    case Phase::kDwell:
      plan = strokes[static_cast<std::size_t>(stroke_)].points.front();
      regulate_force(felt, p_.press.approach_speed);
      if (phase_t_ >= p_.writing.dwell_time) enter(Phase::kStroke);
      break;
    case Phase::kStroke: {
      const Stroke& s = strokes[static_cast<std::size_t>(stroke_)];
      plan = s.at(s.length() * minimum_jerk(phase_t_ / phase_T_));
      regulate_force(felt, p_.press.approach_speed);
      if (phase_t_ >= phase_T_) enter(Phase::kLift);
      break;
    }
    case Phase::kLift:
      plan = strokes[static_cast<std::size_t>(stroke_)].points.back();
      // Lift until the board is no longer felt at all and the tool is seen off the surface,
      // then lift_height more: a soft rendered contact fades before the tool leaves the board.
      if (!lift_free_ && felt < kFreeFraction * p_.press.contact_threshold &&
          !(watching && seen_touching_)) {
        lift_free_ = true;
        // The release point, as the hand remembers it (the later of the two cues).
        z_surface_ = watching ? std::max(z_felt, seen_z_) : z_felt;
      }
      move_eq_towards(lift_free_ ? z_surface_ + p_.writing.lift_height : z_eq_ + 1.0);
      if ((lift_free_ && x_.z() >= z_surface_ + 0.5 * p_.writing.lift_height) || phase_t_ > 1.5) {
        if (stroke_ + 1 < n_strokes) {
          ++stroke_;
          enter(Phase::kTravel);
        } else if (p_.writing.repeat) {
          stroke_ = 0;
          enter(Phase::kTravel);
        } else {
          enter(Phase::kDone);
        }
      }
      break;
    case Phase::kDone:  // back to the rest posture the text was started from
      move_eq_towards(std::max(z_up, p_.writing.start.z()));
      break;
  }

  // Motor-plan smoothing: critically damped second order, gives the feedforward acceleration.
  const double w = plan_omega_;
  const Vec2 rdd = w * w * (plan - r_) - 2.0 * w * rd_;
  rd_ += rdd * dt_;
  r_ += rd_ * dt_;

  // Hand-arm impedance around the intended point, with an internal-model feedforward in the
  // board plane; tremor as a muscle-force oscillation on every axis.
  const double K = draw_.hand_stiffness * grip_;
  const double B = draw_.hand_damping * std::sqrt(grip_);  // co-contraction: damping ratio kept
  const double tw = 2.0 * std::numbers::pi * draw_.tremor_freq * t_;
  Vec3 tremor;
  for (int i = 0; i < 3; ++i) tremor[i] = tremor_force_ * std::sin(tw + draw_.tremor_phase[i]);
  f_hand_.head<2>() = mass_ * rdd + B * (rd_ - v_.head<2>()) + K * (r_ - x_.head<2>());
  f_hand_.z() = std::clamp(K * (z_eq_ - x_.z()) - B * v_.z(), -draw_.max_push, draw_.max_push);
  f_hand_ += tremor;

  last_f_ext_ = f_ext.allFinite() ? f_ext : Vec3::Zero();
  const Vec3 f_total = f_hand_ + last_f_ext_;
  v_ += (f_total / mass_) * dt_;
  x_ += v_ * dt_;
  t_ += dt_;
  phase_t_ += dt_;
}

void HandOperator::amend_last_force(const Vec3& f_ext) noexcept {
  const Vec3 f = f_ext.allFinite() ? f_ext : Vec3::Zero();
  const Vec3 dv = ((f - last_f_ext_) / mass_) * dt_;
  v_ += dv;
  x_ += dv * dt_;
  last_f_ext_ = f;
  const std::size_t n = felt_ring_.size();
  felt_ring_[(ring_pos_ + n - 1) % n] = f.z();
}

}  // namespace teleop::op
