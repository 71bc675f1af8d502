#pragma once
/// \file The "virtual_spring_damper" feedback (paper, eq. "force-feedback"): the contact force is
/// virtualised from the admittance motion error instead of the F/T measurement.
///
///   p~_h^Hb  = R_Rb^Hb (p_h - p_c)            (UNSATURATED error: p_h, not p_d)
///   p~_h'^Hb = R_Rb^Hb R_Re^Rb e'^Re          (admittance error rate)
///   f^Hb     = -(K_h p~_h + D_h p~_h')
///
/// Sign: the paper writes f_h = K_h p~_h + D_h p~_h', the operator-side reaction. The force
/// rendered ON THE STYLUS is its opposite, which restores the stylus toward the robot's compliant
/// position (pressing into a surface pushes the stylus back out). The result is scaled (direction
/// kept) to min(device_force_limit, the device's own limit).
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"

namespace teleop::virtual_spring_damper {

/// Identity (plugin.json) and parameters.
teleop::BlockInfo block_info();

/// Validates `values` (throws ConfigError naming the key) and builds the block.
std::unique_ptr<teleop::Feedback> make_feedback(const ParamValues& values, const BlockContext& ctx);

/// The virtual spring-damper; step() is allocation-free.
class VirtualSpringDamperFeedback final
    : public teleop::RetunableBlock<VirtualSpringDamperFeedback, teleop::Feedback> {
 public:
  /// Immutable parameters (diagonals in the device frame H_b).
  struct Params {
    Vec3 stiffness = Vec3::Constant(120.0);  ///< K_h (N/m), >= 0
    Vec3 damping = Vec3::Constant(1.0);      ///< D_h (N s/m), >= 0
    double device_force_limit = 3.3;         ///< output magnitude limit (N)
  };
  /// Validates `p` (throws ConfigError naming the key).
  explicit VirtualSpringDamperFeedback(const Params& p);
  /// Renders -(K_h p~_h + D_h p~_h'), clamped.
  void step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept override;

 private:
  Params params_;
};

}  // namespace teleop::virtual_spring_damper
