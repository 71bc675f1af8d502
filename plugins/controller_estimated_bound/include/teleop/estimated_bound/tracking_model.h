#pragma once
/// \file TrackingModel: how the remote arm's tool tip follows the commanded compliant position
/// along the tool axis (scenario D, issue #20; docs/experiment.md, "Scenario D").
///
/// The arm is a position servo: each joint a PD with velocity feed-forward scaled by the
/// joint-space inertia (critically damped, bandwidth w). Seen at the tip along one axis that is
///   x'' = w^2 (s_c - x - c f) + 2 zeta w (s_c' - x'),
/// with s_c the commanded position, x the tip, f the contact force pressing the tip into the
/// surface and c = 1 / (Lambda w^2) the servo's compliance (Lambda: the arm's apparent mass at
/// the tip). A ramp is tracked without lag (velocity feed-forward); a force f holds the tip
/// c f behind the command, 0.1 mm at 10 N on the Simbody arm. bandwidth 0 is ideal tracking.
#include "teleop/core/param.h"

namespace teleop::estimated_bound {

/// Second-order servo with velocity feed-forward and a force compliance, one axis.
class TrackingModel {
 public:
  /// Immutable parameters.
  struct Params {
    double bandwidth_hz = 0.0;   ///< servo natural frequency (Hz); 0: ideal tracking
    double damping_ratio = 1.0;  ///< servo damping ratio
    double compliance = 0.0;     ///< tip deflection per newton of contact force (m/N)
    double dt = 1e-3;            ///< control period (s)
  };
  /// The modelled tip along the axis.
  struct State {
    double x = 0.0;       ///< tip position (m)
    double x_rate = 0.0;  ///< (m/s)
    double s_c = 0.0;     ///< last command (m), for the feed-forward velocity
  };

  /// Parameters owned by this block: tracking.* .
  static ParamTable param_table();
  /// Reads tracking.* from range-checked `values`; dt is set by the caller.
  static Params params_from(const ParamValues& values);

  /// Validates `p` (throws ConfigError naming the key).
  explicit TrackingModel(const Params& p);

  /// The tip at rest at the command `s_c` (no force).
  static State at_rest(double s_c) noexcept { return {s_c, 0.0, s_c}; }
  /// Advances `st` by one period towards the command `s_c` under the contact force `f` (N,
  /// pressing; <= 0 counts as free). Semi-implicit Euler; allocation-free.
  void advance(double s_c, double f, State& st) const noexcept;
  /// The steady-state tip position for a constant command and force: s_c - c max(f, 0).
  double steady_state(double s_c, double f) const noexcept;

  /// The parameters in use.
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  double w_ = 0.0;  // rad/s
};

}  // namespace teleop::estimated_bound
