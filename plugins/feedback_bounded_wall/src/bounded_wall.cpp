#include "teleop/bounded_wall/bounded_wall.h"

#include <cmath>

#include "block_identity.h"
#include "teleop/core/param_fields.h"

namespace teleop::bounded_wall {

namespace {
using Params = BoundedWallFeedback::Params;
using TankParams = EnergyTank::Params;

ParamFields<Params> fields() {
  return join<Params>({
      {
          live(field("stiffness", "N/m", &Params::stiffness, 0.0, 1e5,
                     "Haptic stiffness K_h per device axis, on p_h - p_c (p_d - p_c at the "
                     "bound).")),
          live(field("damping", "N s/m", &Params::damping, 0.0, 1e3,
                     "Haptic damping D_h per device axis, on the admittance error rate.")),
          live(field("wall.stiffness", "N/m", &Params::wall_stiffness, 0.0, 1e5,
                     "Stiffness K_w of the virtual wall on p_h - p_d while the bound holds.")),
          live(field("wall.damping", "N s/m", &Params::wall_damping, 0.0, 1e3,
                     "Damping of the wall along its normal (stylus side).")),
          live(field("device_force_limit", "N", &Params::device_force_limit, 0.0, 100.0,
                     "Peak rendered force; the output magnitude is scaled down to it.")),
          field("tank.enabled", &Params::tank,
                "Energy tank on the haptic port (logged as tank_J when set in the scenario)."),
      },
      nested(&Params::tank_params,
             ParamFields<TankParams>{
                 field("tank.initial", "J", &TankParams::initial, 0.0, 100.0,
                       "Energy in the tank at engagement."),
                 field("tank.capacity", "J", &TankParams::capacity, 0.0, 1000.0,
                       "Largest energy the tank holds."),
             }),
  });
}
}  // namespace

BlockInfo block_info() { return declared_block_info(param_table(fields())); }

std::unique_ptr<Feedback> make_feedback(const ParamValues& values, const BlockContext& ctx) {
  Params p = read_params(kBlockId, fields(), values);
  if (ctx.rate_hz <= 0) throw ConfigError("bounded_wall: rate_hz must be positive");
  p.dt = 1.0 / static_cast<double>(ctx.rate_hz);
  return std::make_unique<BoundedWallFeedback>(p);
}

BoundedWallFeedback::BoundedWallFeedback(const Params& p) : params_(p), tank_(p.tank_params) {
  check_params(kBlockId, fields(), p);
  if (!(p.dt > 0.0)) throw ConfigError("bounded_wall: the sample period must be positive");
}

void BoundedWallFeedback::reset() noexcept {
  tank_.reset();
  have_last_ = false;
}

void BoundedWallFeedback::copy_state(const BoundedWallFeedback& previous) noexcept {
  tank_.copy_state(previous.tank_);
  last_p_h_ = previous.last_p_h_;
  have_last_ = previous.have_last_;
}

void BoundedWallFeedback::step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept {
  const Mat3& R = in.R_rb_to_hb;
  const Vec3 p_h = all_finite(in.p_h) ? in.p_h : last_p_h_;
  const Vec3 velocity = have_last_ ? Vec3(R * (p_h - last_p_h_) / params_.dt) : Vec3::Zero();
  last_p_h_ = p_h;
  have_last_ = true;

  const bool held = in.saturated[0] || in.saturated[1] || in.saturated[2];
  const Vec3 err_rate = R * (in.q_e.normalized().toRotationMatrix() * in.error_rate_ee);
  Vec3 f = -params_.damping.cwiseProduct(err_rate);
  if (held) {
    const Vec3 excess = R * (p_h - in.p_d);  // how far the operator is beyond the wall
    const double depth = excess.norm();
    const Vec3 normal = depth > 1e-9 ? Vec3(excess / depth) : Vec3::Zero();
    f -= params_.stiffness.cwiseProduct(R * (in.p_d - in.p_c));
    f -= params_.wall_stiffness * excess + params_.wall_damping * normal.dot(velocity) * normal;
  } else {
    f -= params_.stiffness.cwiseProduct(R * (p_h - in.p_c));
  }
  clamp_feedback(f, params_.device_force_limit, in.device_force_limit, out);
  if (params_.tank) {
    if (tank_.pass(out.force_device, velocity, params_.dt)) out.clamped = true;
    out.energy_tank_J = tank_.level();
  }
}

}  // namespace teleop::bounded_wall
