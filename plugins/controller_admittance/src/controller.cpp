#include "teleop/admittance/controller.h"

#include "block_identity.h"

namespace teleop::admittance {

namespace {
// The keys this controller takes while running (copy_state keeps its state). They are marked
// here, not in the sub-blocks' rows: estimated_bound shares the admittance filter's table and
// does not take new parameters while running.
const char* const kLiveKeys[] = {"mass",
                                 "damping",
                                 "stiffness",
                                 "desired_force",
                                 "saturation.threshold",
                                 "saturation.env_stiffness",
                                 "saturation.release_fraction",
                                 "saturation.release_hold"};

double period(const BlockContext& ctx) {
  if (ctx.rate_hz <= 0) throw ConfigError("admittance: rate_hz must be positive");
  return 1.0 / static_cast<double>(ctx.rate_hz);
}
}  // namespace

BlockInfo block_info() {
  BlockInfo info = declared_block_info();
  for (auto table : {AdmittanceFilter::param_table(), ToolGravityCompensation::param_table(),
                     ReferenceSaturation::param_table()}) {
    info.params.insert(info.params.end(), table.begin(), table.end());
  }
  for (ParamSpec& spec : info.params)
    for (const char* key : kLiveKeys) spec.live = spec.live || spec.name == key;
  return info;
}

std::unique_ptr<Controller> make_controller(const ParamValues& values, const BlockContext& ctx) {
  const ParamValues resolved = resolve_params("admittance", block_info().params, values);
  return std::make_unique<AdmittanceController>(resolved, ctx);
}

AdmittanceController::AdmittanceController(const ParamValues& resolved, const BlockContext& ctx)
    : gravity_(ToolGravityCompensation::params_from(resolved)),
      filter_(AdmittanceFilter::params_from(resolved, period(ctx))),
      saturation_(
          ReferenceSaturation::params_from(resolved, resolved.vec3("stiffness"), period(ctx))) {}

void AdmittanceController::reset(const Pose& current) noexcept {
  filter_.reset();
  saturation_.reset();
  p_c_ = current.p;
  held_ = {current.p, current.q, current.q.normalized().toRotationMatrix(), Vec3::Zero()};
}

void AdmittanceController::copy_state(const AdmittanceController& previous) noexcept {
  filter_.copy_state(previous.filter_);
  saturation_.copy_state(previous.saturation_);
  p_c_ = previous.p_c_;
  held_ = previous.held_;
}

void AdmittanceController::step(const ControllerInputs& in, ControllerOutputs& out) noexcept {
  held_.update(in, gravity_);
  const Mat3& R = held_.R;
  const Vec3 force_ee = held_.force_ee;
  const Vec3 force_base = R * force_ee;

  ReferenceSaturation::Outputs sat;
  saturation_.step({held_.p_h, force_base, p_c_, R}, sat);

  AdmittanceFilter::Outputs adm;
  filter_.step({-force_ee}, adm);  // exerted force = - measured reaction
  p_c_ = sat.p_d - R * adm.error;

  out.p_d = sat.p_d;
  out.p_c = p_c_;
  out.q_c = held_.q_h;
  out.error_ee = adm.error;
  out.error_rate_ee = adm.error_rate;
  out.force_ee = force_ee;
  out.force_base = force_base;
  out.saturated = sat.saturated;
  out.activations = sat.activations;
}

}  // namespace teleop::admittance
