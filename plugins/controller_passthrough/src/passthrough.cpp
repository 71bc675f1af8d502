#include "teleop/passthrough/passthrough.h"

#include "teleop/admittance/gravity_compensation.h"

namespace teleop::passthrough {

namespace {

using admittance::ToolGravityCompensation;

/// p_c = p_d = p_h, q_c = q_h; gravity-compensated force in R_e and R_b. Allocation-free.
class PassthroughController final : public Controller {
 public:
  explicit PassthroughController(const ToolGravityCompensation::Params& p) : gravity_(p) {}

  void reset(const Pose& current) noexcept override {
    last_p_ = current.p;
    last_q_ = current.q.normalized();
    last_R_ = last_q_.toRotationMatrix();
    last_force_.setZero();
  }

  void step(const ControllerInputs& in, ControllerOutputs& out) noexcept override {
    // Non-finite inputs are replaced by the last finite ones (as the admittance controller does).
    if (in.q_e.coeffs().allFinite() && in.q_e.squaredNorm() > 1e-12) {
      last_R_ = in.q_e.normalized().toRotationMatrix();
    }
    if (all_finite(in.p_h)) last_p_ = in.p_h;
    if (in.q_h.coeffs().allFinite() && in.q_h.squaredNorm() > 1e-12) last_q_ = in.q_h.normalized();
    const Wrench comp = gravity_.compensate(in.sensor, last_R_);
    if (all_finite(comp.force)) last_force_ = comp.force;

    out.p_d = last_p_;
    out.p_c = last_p_;
    out.q_c = last_q_;
    out.error_ee.setZero();
    out.error_rate_ee.setZero();
    out.force_ee = last_force_;
    out.force_base = last_R_ * last_force_;
    out.saturated = {false, false, false};
    out.activations = 0;
  }

 private:
  ToolGravityCompensation gravity_;
  Vec3 last_p_ = Vec3::Zero();
  Quat last_q_ = Quat::Identity();
  Mat3 last_R_ = Mat3::Identity();
  Vec3 last_force_ = Vec3::Zero();
};

}  // namespace

BlockInfo block_info() {
  BlockInfo info;
  info.id = "passthrough";
  info.kind = BlockKind::kController;
  info.version = "1.0.0";
  info.description =
      "No interaction control: the command is the operator's pose (p_c = p_d = p_h); reports the "
      "gravity-compensated measured force.";
  info.params = ToolGravityCompensation::param_table();
  return info;
}

std::unique_ptr<Controller> make_controller(const ParamValues& values, const BlockContext&) {
  const ParamValues v = resolve_params("passthrough", block_info().params, values);
  return std::make_unique<PassthroughController>(ToolGravityCompensation::params_from(v));
}

}  // namespace teleop::passthrough
