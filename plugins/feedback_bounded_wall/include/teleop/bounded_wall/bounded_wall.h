#pragma once
/// \file The "bounded_wall" feedback (scenario D, issue #20): the operator feels the force bound.
///
/// Free of the bound it is the paper's virtualized feedback on the UNSATURATED error, as in C:
///   f = -(K_h p~_h + D_h p~_h'),   p~_h = R_Rb^Hb (p_h - p_c).
/// While the controller holds the reference (a `saturated` flag), the spring acts on what the
/// robot does, the saturated error p_d - p_c, and a stiff virtual wall at the bound renders the
/// operator's excess p_h - p_d:
///   f = -(K_h R (p_d - p_c) + K_w R (p_h - p_d) + D_w v_n + D_h p~_h'),
/// v_n the stylus-side velocity along the wall normal. The paper chose the unsaturated error "to
/// explore the full range of forces of the HD"; with it the operator feels nothing change when
/// the saturation holds the robot, and keeps pushing (docs/experiment.md, "Scenario D").
/// The force is clamped to the device range, then an EnergyTank keeps the port passive (the
/// wall's anchor p_d moves with the governed reference and could otherwise inject energy); the
/// tank level is reported in FeedbackOutputs::energy_tank_J.
#include <memory>

#include "teleop/bounded_wall/energy_tank.h"
#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"

namespace teleop::bounded_wall {

/// Identity (plugin.json) and parameters.
teleop::BlockInfo block_info();

/// Validates `values` (throws ConfigError naming the key) and builds the block.
std::unique_ptr<teleop::Feedback> make_feedback(const ParamValues& values, const BlockContext& ctx);

/// The bounded-wall feedback; step() is allocation-free.
class BoundedWallFeedback final
    : public teleop::RetunableBlock<BoundedWallFeedback, teleop::Feedback> {
 public:
  /// Immutable parameters (diagonals in the device frame H_b).
  struct Params {
    Vec3 stiffness = Vec3::Constant(25.0);  ///< K_h (N/m)
    Vec3 damping = Vec3::Constant(2.0);     ///< D_h (N s/m)
    double wall_stiffness = 1000.0;         ///< K_w (N/m)
    double wall_damping = 5.0;              ///< D_w (N s/m)
    double device_force_limit = 3.3;        ///< output magnitude limit (N)
    bool tank = true;                       ///< energy tank on
    EnergyTank::Params tank_params;
    double dt = 1e-3;  ///< control period (s)
  };
  /// Validates `p` (throws ConfigError naming the key).
  explicit BoundedWallFeedback(const Params& p);
  /// Tank back to its initial level, velocity estimate restarted.
  void reset() noexcept override;
  /// Renders the spring-damper, the wall while saturated, clamped and tank-limited.
  void step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept override;
  /// Live retune: takes the tank level and the velocity estimate of `previous` (the tank's
  /// own parameters are not live, so the level stays within its capacity).
  void copy_state(const BoundedWallFeedback& previous) noexcept;

 private:
  Params params_;
  EnergyTank tank_;
  Vec3 last_p_h_ = Vec3::Zero();
  bool have_last_ = false;
};

}  // namespace teleop::bounded_wall
