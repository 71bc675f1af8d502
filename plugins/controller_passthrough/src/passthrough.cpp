#include "teleop/passthrough/passthrough.h"

#include "block_identity.h"
#include "teleop/admittance/held_inputs.h"

namespace teleop::passthrough {

namespace {

using admittance::ToolGravityCompensation;

/// p_c = p_d = p_h, q_c = q_h; gravity-compensated force in R_e and R_b. Allocation-free.
class PassthroughController final : public Controller {
 public:
  explicit PassthroughController(const ToolGravityCompensation::Params& p) : gravity_(p) {}

  void reset(const Pose& current) noexcept override {
    const Quat q = current.q.normalized();
    held_ = {current.p, q, q.toRotationMatrix(), Vec3::Zero()};
  }

  void step(const ControllerInputs& in, ControllerOutputs& out) noexcept override {
    // Non-finite inputs are replaced by the last finite ones (as the admittance controller does).
    held_.update(in, gravity_);
    out.p_d = held_.p_h;
    out.p_c = held_.p_h;
    out.q_c = held_.q_h;
    out.error_ee.setZero();
    out.error_rate_ee.setZero();
    out.force_ee = held_.force_ee;
    out.force_base = held_.R * held_.force_ee;
    out.saturated = {false, false, false};
    out.activations = 0;
  }

 private:
  ToolGravityCompensation gravity_;
  admittance::HeldInputs held_;
};

}  // namespace

BlockInfo block_info() { return declared_block_info(ToolGravityCompensation::param_table()); }

std::unique_ptr<Controller> make_controller(const ParamValues& values, const BlockContext&) {
  const ParamValues v = resolve_params("passthrough", block_info().params, values);
  return std::make_unique<PassthroughController>(ToolGravityCompensation::params_from(v));
}

}  // namespace teleop::passthrough
