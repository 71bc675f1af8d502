#include "teleop/admittance/controller.h"

namespace teleop::admittance {

namespace {
double period(const BlockContext& ctx) {
  if (ctx.rate_hz <= 0) throw ConfigError("admittance: rate_hz must be positive");
  return 1.0 / static_cast<double>(ctx.rate_hz);
}
}  // namespace

BlockInfo block_info() {
  BlockInfo info;
  info.id = "admittance";
  info.kind = BlockKind::kController;
  info.version = "1.0.0";
  info.description =
      "Admittance control with tool gravity compensation and per-axis reference saturation.";
  for (auto table : {AdmittanceFilter::param_table(), ToolGravityCompensation::param_table(),
                     ReferenceSaturation::param_table()}) {
    info.params.insert(info.params.end(), table.begin(), table.end());
  }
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
  last_p_h_ = current.p;
  last_q_h_ = current.q;
  last_R_ = current.q.normalized().toRotationMatrix();
  last_force_.setZero();
}

void AdmittanceController::step(const ControllerInputs& in, ControllerOutputs& out) noexcept {
  if (in.q_e.coeffs().allFinite() && in.q_e.squaredNorm() > 1e-12) {
    last_R_ = in.q_e.normalized().toRotationMatrix();
  }
  const Mat3& R = last_R_;
  if (all_finite(in.p_h)) last_p_h_ = in.p_h;
  if (in.q_h.coeffs().allFinite() && in.q_h.squaredNorm() > 1e-12) last_q_h_ = in.q_h.normalized();

  const Wrench comp = gravity_.compensate(in.sensor, R);
  if (all_finite(comp.force)) last_force_ = comp.force;
  const Vec3 force_ee = last_force_;
  const Vec3 force_base = R * force_ee;

  ReferenceSaturation::Outputs sat;
  saturation_.step({last_p_h_, force_base, p_c_, R}, sat);

  AdmittanceFilter::Outputs adm;
  filter_.step({-force_ee}, adm);  // exerted force = - measured reaction
  p_c_ = sat.p_d - R * adm.error;

  out.p_d = sat.p_d;
  out.p_c = p_c_;
  out.q_c = last_q_h_;
  out.error_ee = adm.error;
  out.error_rate_ee = adm.error_rate;
  out.force_ee = force_ee;
  out.force_base = force_base;
  out.saturated = sat.saturated;
  out.activations = sat.activations;
}

}  // namespace teleop::admittance
