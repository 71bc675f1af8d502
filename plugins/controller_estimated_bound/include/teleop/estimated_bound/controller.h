#pragma once
/// \file The "estimated_bound" controller (scenario D, issue #20): the admittance controller of
/// the paper (tool gravity compensation -> admittance filter, the same blocks and conventions as
/// the "admittance" plugin) whose reference saturation is replaced by
///  - a SurfaceEstimator: the surface's stiffness and (tilted-plane) rest position along the
///    tool axis, from the F/T and commanded-position streams, with a confidence measure;
///  - a PredictiveBound: a reference governor that keeps the predicted contact force below
///    bound.force in every contact state (approach, touchdown, sliding, release), with an
///    approach-speed limit near the estimated surface and a conservative fallback while the
///    estimate is not confident.
/// Only the tool-axis component of p_h is governed; the in-plane components pass through.
/// Variable admittance: along the tool axis the damping rises from K_D to bound.contact_damping
/// within bound.damping_distance of the estimated surface and in contact (the contact mode of
/// M_d, K_P and the board is lightly damped, zeta ~0.2 with C's K_D, and rings at every change
/// of the reference). Only the damping varies; M_d and K_P are constant, so with the storage
/// V = M e'^2 / 2 + K_P e^2 / 2, dV/dt = e' f - K_D(t) e'^2 <= e' f for any K_D(t) >= 0: the
/// admittance stays passive whatever the schedule (no tank needed on this side).
/// `saturated` flags the base axis closest to the tool axis while the force bound holds the
/// reference behind the operator (the feedback renders a wall there), `activations` counts its
/// onsets. See docs/experiment.md, "Scenario D".
#include <memory>

#include "teleop/admittance/admittance_filter.h"
#include "teleop/admittance/gravity_compensation.h"
#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"
#include "teleop/estimated_bound/predictive_bound.h"
#include "teleop/estimated_bound/surface_estimator.h"

namespace teleop::estimated_bound {

/// Identity (plugin.json) and parameter table.
teleop::BlockInfo block_info();

/// Validates `values` (unknown keys, ranges, cross-checks; throws ConfigError naming the key)
/// and builds an EstimatedBoundController. Missing keys take defaults.
std::unique_ptr<teleop::Controller> make_controller(const ParamValues& values,
                                                    const BlockContext& ctx);

/// What the controller knows about the surface and the bound after a tick (diagnostics, tests).
struct BoundDiagnostics {
  SurfaceEstimator::Estimate estimate;  ///< at the current in-plane point
  PredictiveBound::Outputs bound;       ///< the governor's decision
  double s_h = 0.0;                     ///< operator's reference along the tool axis (m)
};

/// The composed controller; step() is allocation-free.
class EstimatedBoundController final : public teleop::Controller {
 public:
  /// Builds the blocks from fully resolved, validated values.
  EstimatedBoundController(const ParamValues& resolved, const BlockContext& ctx);

  /// e = e' = 0, p_d = p_c = current.p, the estimator forgets the surface, bound released.
  void reset(const Pose& current) noexcept override;
  /// One control tick. Non-finite inputs are replaced by the last finite ones.
  void step(const ControllerInputs& in, ControllerOutputs& out) noexcept override;

  /// The last tick's estimate and governor decision.
  const BoundDiagnostics& diagnostics() const noexcept { return diag_; }
  /// The estimator (for tests).
  const SurfaceEstimator& estimator() const noexcept { return estimator_; }

 private:
  teleop::admittance::ToolGravityCompensation gravity_;
  teleop::admittance::AdmittanceFilter filter_;  // x, y (its z is replaced below)
  teleop::admittance::AxisTransition z_free_{}, z_contact_{};
  double z_e_ = 0.0, z_rate_ = 0.0;
  double damping_distance_ = 2e-3;
  SurfaceEstimator estimator_;
  PredictiveBound bound_;
  PredictiveBound::State axis_{};
  BoundDiagnostics diag_{};
  bool holding_ = false;
  static constexpr int kContactTicks = 10;  ///< a contact lasting this long teaches the estimator
  int contact_ticks_ = 0;
  double last_s_d_ = 0.0;
  static constexpr double kContradiction = 0.5e-3;  ///< free space this far inside the estimate
  Vec3 p_c_ = Vec3::Zero();
  Vec3 last_p_h_ = Vec3::Zero();
  Quat last_q_h_ = Quat::Identity();
  Mat3 last_R_ = Mat3::Identity();
  Vec3 last_force_ = Vec3::Zero();
};

}  // namespace teleop::estimated_bound
