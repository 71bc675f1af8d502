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
  tremor_force_ = d.tremor_amp * std::abs(std::complex<double>(p.hand.stiffness - mass_ * w * w,
                                                               p.hand.damping * w));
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

void HandOperator::regulate_force(double felt_delayed) noexcept {
  // Integral regulation of the felt force through the intended point: the operator moves the
  // equilibrium point into the surface while the (delayed) felt force is below the target and
  // backs off when it is above. Rate bounded both ways.
  const double rate = std::clamp(p_.press.gain * (target_ - felt_delayed) / p_.hand.stiffness,
                                 -p_.press.retract_speed, p_.press.approach_speed);
  z_eq_ -= rate * dt_;
  // Max push: the equilibrium never sits deeper than what max_push can hold (no wind-up).
  z_eq_ = std::max(z_eq_, x_.z() - p_.press.max_push / p_.hand.stiffness);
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
      regulate_force(felt);
      if (felt >= p_.press.contact_threshold) {
        z_surface_ = x_.z();
        surface_known_ = true;
        enter(Phase::kDwell);
      }
      break;
    case Phase::kDwell:
      plan = strokes[static_cast<std::size_t>(stroke_)].points.front();
      regulate_force(felt);
      if (phase_t_ >= p_.writing.dwell_time) enter(Phase::kStroke);
      break;
    case Phase::kStroke: {
      const Stroke& s = strokes[static_cast<std::size_t>(stroke_)];
      plan = s.at(s.length() * minimum_jerk(phase_t_ / phase_T_));
      regulate_force(felt);
      if (phase_t_ >= phase_T_) enter(Phase::kLift);
      break;
    }
    case Phase::kLift:
      plan = strokes[static_cast<std::size_t>(stroke_)].points.back();
      // Lift until the board is no longer felt at all, then lift_height more: with a soft
      // rendered contact the force fades long after the first touch was felt.
      if (!lift_free_ && felt < kFreeFraction * p_.press.contact_threshold) {
        lift_free_ = true;
        z_surface_ = z_felt;  // the release point, as the hand remembers it
      }
      move_eq_towards(lift_free_ ? z_surface_ + p_.writing.lift_height : z_eq_ + 1.0);
      if ((lift_free_ && x_.z() >= z_surface_ + 0.5 * p_.writing.lift_height) ||
          phase_t_ > 1.5) {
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
  const auto& h = p_.hand;
  const double tw = 2.0 * std::numbers::pi * draw_.tremor_freq * t_;
  Vec3 tremor;
  for (int i = 0; i < 3; ++i) tremor[i] = tremor_force_ * std::sin(tw + draw_.tremor_phase[i]);
  f_hand_.head<2>() =
      mass_ * rdd + h.damping * (rd_ - v_.head<2>()) + h.stiffness * (r_ - x_.head<2>());
  f_hand_.z() = std::clamp(h.stiffness * (z_eq_ - x_.z()) - h.damping * v_.z(), -p_.press.max_push,
                           p_.press.max_push);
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
