#include "teleop/estimated_bound/controller.h"

#include <algorithm>
#include <cmath>

#include "block_identity.h"

namespace teleop::estimated_bound {

using teleop::admittance::AdmittanceFilter;
using teleop::admittance::ToolGravityCompensation;

namespace {
double period(const BlockContext& ctx) {
  if (ctx.rate_hz <= 0) throw ConfigError("estimated_bound: rate_hz must be positive");
  return 1.0 / static_cast<double>(ctx.rate_hz);
}

// The governor's admittance model is the filter's along the tool axis (EE z).
PredictiveBound::Params bound_params(const ParamValues& v, double dt) {
  PredictiveBound::Params p = PredictiveBound::params_from(v);
  p.mass = v.vec3("mass").z();
  p.damping = p.contact_damping;  // the damping near and in contact
  p.stiffness = v.vec3("stiffness").z();
  p.fallback_stiffness = v.scalar("estimator.stiffness_max");
  p.dt = dt;
  p.tracking.dt = dt;
  return p;
}
}  // namespace

BlockInfo block_info() {
  BlockInfo info = declared_block_info();
  for (auto table : {AdmittanceFilter::param_table(), ToolGravityCompensation::param_table(),
                     SurfaceEstimator::param_table(), PredictiveBound::param_table(),
                     TrackingModel::param_table()}) {
    info.params.insert(info.params.end(), table.begin(), table.end());
  }
  return info;
}

std::unique_ptr<Controller> make_controller(const ParamValues& values, const BlockContext& ctx) {
  const ParamValues resolved = resolve_params("estimated_bound", block_info().params, values);
  return std::make_unique<EstimatedBoundController>(resolved, ctx);
}

EstimatedBoundController::EstimatedBoundController(const ParamValues& resolved,
                                                   const BlockContext& ctx)
    : gravity_(ToolGravityCompensation::params_from(resolved)),
      filter_(AdmittanceFilter::params_from(resolved, period(ctx))),
      estimator_(SurfaceEstimator::params_from(resolved)),
      bound_(bound_params(resolved, period(ctx))) {
  const Vec3 m = resolved.vec3("mass"), d = resolved.vec3("damping"),
             k = resolved.vec3("stiffness");
  z_free_ = teleop::admittance::zoh_transition(m.z(), d.z(), k.z(), period(ctx));
  z_contact_ = teleop::admittance::zoh_transition(m.z(), bound_.params().contact_damping, k.z(),
                                                  period(ctx));
  damping_distance_ = bound_.params().damping_distance;
}

void EstimatedBoundController::reset(const Pose& current) noexcept {
  filter_.reset();
  z_e_ = z_rate_ = 0.0;
  estimator_.reset();
  contact_ticks_ = 0;
  p_c_ = current.p;
  last_p_h_ = current.p;
  last_q_h_ = current.q;
  last_R_ = current.q.normalized().toRotationMatrix();
  last_force_.setZero();
  const Vec3 axis = last_R_.col(2);
  axis_ = {};
  axis_.tip = TrackingModel::at_rest(axis.dot(current.p));
  bound_.reset(axis_.tip.x);
  last_s_d_ = axis_.tip.x;
  holding_ = false;
  diag_ = {};
}

void EstimatedBoundController::step(const ControllerInputs& in, ControllerOutputs& out) noexcept {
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

  // Tool-axis frame: a into the surface, (u, w) in its plane. The reaction on the tool points
  // out of the surface, so the pressing force is -a . f.
  const Vec3 a = R.col(2);
  const double u = R.col(0).dot(p_c_);
  const double w = R.col(1).dot(p_c_);
  const double pressing = -a.dot(force_base);
  // A contact must last kContactTicks before it teaches the estimator: an engagement jerk or an
  // inertial spike of the arm is no surface.
  contact_ticks_ = pressing > estimator_.params().contact_force ? contact_ticks_ + 1 : 0;
  // The estimator learns the surface at the modelled tip, not at the command the tip lags.
  const double x = axis_.tip.x;
  if (contact_ticks_ >= kContactTicks) estimator_.update({x, u, w, pressing});
  if (pressing < 0.5 * estimator_.params().contact_force) {  // free space where it predicts contact
    const SurfaceEstimator::Estimate free = estimator_.at(u, w);
    if (free.has_surface && x > free.rest + kContradiction) estimator_.contradict(x, u, w);
  }
  // The governor's measured force: fast attack, slow release (10 ms), so its anchor ignores
  // sensor noise but never lags a rising force.
  constexpr double kForceRelease = 0.01;
  const double alpha = std::min(1.0, bound_.params().dt / kForceRelease);
  axis_.force = pressing > axis_.force ? pressing : axis_.force + alpha * (pressing - axis_.force);
  // The anchor and the tip's deflection use the force low-passed over anchor_time: the arm's
  // inertial and stick-slip spikes last a few ms.
  const double beta = std::min(1.0, bound_.params().dt / bound_.params().anchor_time);
  axis_.anchor_force += beta * (std::max(0.0, pressing) - axis_.anchor_force);
  const SurfaceEstimator::Estimate est = estimator_.at(u, w);

  // While the first contact is being confirmed (kContactTicks), the reference does not advance.
  const bool pending = !est.has_surface && contact_ticks_ > 0;
  const double s_h = pending ? std::min(a.dot(last_p_h_), last_s_d_) : a.dot(last_p_h_);
  PredictiveBound::Outputs gov;
  bound_.step(s_h, {est.has_surface, est.stiffness, est.rest, est.rest_std, est.confidence}, axis_,
              gov);
  const Vec3 p_d = last_p_h_ + (gov.s_d - a.dot(last_p_h_)) * a;
  last_s_d_ = gov.s_d;

  AdmittanceFilter::Outputs adm;
  filter_.step({-force_ee}, adm);  // exerted force = - measured reaction
  // Tool axis: the same model with the damping scheduled on the distance to the surface.
  const bool near = est.has_surface && (axis_.force > PredictiveBound::kContactForce ||
                                        est.rest - axis_.tip.x < damping_distance_);
  const teleop::admittance::AxisTransition& t = near ? z_contact_ : z_free_;
  const double u_z = -force_ee.z() - filter_.params().desired_force.z();
  const double e_z = t.ad[0][0] * z_e_ + t.ad[0][1] * z_rate_ + t.bd[0] * u_z;
  z_rate_ = t.ad[1][0] * z_e_ + t.ad[1][1] * z_rate_ + t.bd[1] * u_z;
  z_e_ = e_z;
  adm.error.z() = z_e_;
  adm.error_rate.z() = z_rate_;
  p_c_ = p_d - R * adm.error;
  axis_.e = adm.error.z();
  axis_.e_rate = adm.error_rate.z();
  bound_.advance_tracking(a.dot(p_c_), axis_);

  // The bound holds the reference from the tick the force limit acts until the operator is
  // back on the free side of it (as the paper's saturation latches).
  const bool was_holding = holding_;
  holding_ = gov.force_limited || (holding_ && a.dot(last_p_h_) > gov.s_d + 1e-6);
  int axis_index = 0;
  a.cwiseAbs().maxCoeff(&axis_index);
  out.saturated = {false, false, false};
  out.saturated[static_cast<size_t>(axis_index)] = holding_;
  out.activations = holding_ && !was_holding ? 1 : 0;

  out.p_d = p_d;
  out.p_c = p_c_;
  out.q_c = last_q_h_;
  out.error_ee = adm.error;
  out.error_rate_ee = adm.error_rate;
  out.force_ee = force_ee;
  out.force_base = force_base;
  diag_ = {est, gov, a.dot(last_p_h_)};
}

}  // namespace teleop::estimated_bound
