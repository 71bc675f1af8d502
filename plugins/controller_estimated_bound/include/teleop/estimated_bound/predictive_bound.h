#pragma once
/// \file PredictiveBound: a reference governor that keeps the contact force below a bound in
/// every contact state, transitions included (scenario D, issue #20; docs/experiment.md).
///
/// Along the tool axis (s, positive into the surface) the robot side is modelled as the
/// admittance M e'' + K_D e' + K_P e = f, the compliant position s_c = s_d - e, the arm's
/// tracking of s_c (TrackingModel: its position servo and the compliance that holds the tip
/// behind the command under the contact force), and the surface f = k max(0, x - s0). Each tick the
/// governor picks the reference s_d closest to the operator's s_h such that, if s_d were then HELD,
/// the predicted force would stay below f_lim = force - margin over the horizon (a forward
/// simulation from the current state). Holding the previous s_d was safe last tick, so a safe
/// choice always exists while the model holds (invariance); if a new estimate makes it unsafe, s_d
/// backs off at most retract_speed.
///
/// Anticipation: the reference approaches the estimated surface at most at
/// approach_speed + d / approach_time (d: distance to the surface), and at unknown_speed while no
/// surface has been seen. Conservative fallback: while the estimator's confidence is below
/// `confidence`, the prediction assumes the stiffest plausible surface, anchored on the (low-
/// passed) measured force in contact (s0 = x - f / k) and fallback_margin closer than estimated
/// out of contact. A confident estimate (rest - 2 sigma) is used in contact unless the measured
/// force, low-passed over anchor_time (the arm's inertial and stick-slip spikes are a few ms),
/// is above anchor_force and says the surface is closer: then the prediction starts from the
/// measured force (s0 = x - f_lp / k), so it never predicts less force than is measured. Below
/// anchor_force the F/T's non-contact part (5.3 N at the 99.9th percentile on the Simbody arm)
/// is as large as the force, and anchoring there let light touches derail the estimate.
#include "teleop/core/param.h"
#include "teleop/estimated_bound/tracking_model.h"

namespace teleop::estimated_bound {

/// Per-tick reference governor along one axis.
class PredictiveBound {
 public:
  /// Immutable parameters.
  struct Params {
    double force = 12.0;              ///< bound on the contact force (N)
    double margin = 1.0;              ///< the prediction must stay below force - margin (N)
    double horizon_s = 0.25;          ///< prediction horizon (s)
    double approach_speed = 0.02;     ///< reference speed at the estimated surface (m/s)
    double approach_time = 0.05;      ///< extra speed d / approach_time away from it (s)
    double unknown_speed = 0.05;      ///< reference approach speed before any contact (m/s)
    double retract_speed = 0.1;       ///< fastest back-off when the hold became unsafe (m/s)
    double fallback_margin = 1e-3;    ///< surface moved closer while not confident (m)
    double confidence = 0.5;          ///< estimator confidence needed to use the estimate
    double contact_damping = 300.0;   ///< K_D near and in contact (the prediction's damping)
    double damping_distance = 2e-3;   ///< contact damping within this of the surface (m)
    double anchor_time = 0.02;        ///< time constant of the measured force anchor (s)
    double anchor_force = 5.0;        ///< the anchor acts from this measured force on (N)
    TrackingModel::Params tracking;   ///< the arm's tracking (tracking.*)
    double fallback_stiffness = 2e5;  ///< k assumed while not confident (estimator.stiffness_max)
    double mass = 2.0;                ///< admittance M_d along the axis (kg)
    double damping = 99.0;            ///< K_D of the prediction (N s/m; contact_damping)
    double stiffness = 2500.0;        ///< K_P (N/m)
    double dt = 1e-3;                 ///< control period (s)
  };
  /// The surface the prediction uses, as estimated (SurfaceEstimator::Estimate's fields).
  struct Surface {
    bool known = false;       ///< a contact has been seen
    double stiffness = 2e4;   ///< k (N/m)
    double rest = 0.0;        ///< s0 at the current point (m)
    double rest_std = 0.0;    ///< its standard deviation (m)
    double confidence = 0.0;  ///< in [0, 1]
  };
  /// The robot-side state along the axis after the last tick.
  struct State {
    double e = 0.0;             ///< admittance error (m)
    double e_rate = 0.0;        ///< (m/s)
    TrackingModel::State tip;   ///< modelled tool tip (m, m/s)
    double force = 0.0;         ///< measured pressing force, fast attack / slow release (N)
    double anchor_force = 0.0;  ///< measured pressing force, low-passed over anchor_time (N)
  };
  /// Result of one tick.
  struct Outputs {
    double s_d = 0.0;             ///< governed reference (m)
    bool force_limited = false;   ///< the force bound (not only the speed cap) moved s_d back
    bool fallback = false;        ///< the conservative surface was used
    double predicted_peak = 0.0;  ///< predicted peak force for the chosen s_d (N)
  };

  /// Measured force above which the tool counts as in contact (N).
  static constexpr double kContactForce = 0.5;

  /// Parameters owned by this block: bound.* (the admittance values come from the filter).
  static ParamTable param_table();
  /// Reads bound.* and tracking.* from range-checked `values`; mass/damping/stiffness/dt (and
  /// tracking.dt) are set by the caller.
  static Params params_from(const ParamValues& values);

  /// Validates `p` (throws ConfigError naming the key).
  explicit PredictiveBound(const Params& p);

  /// Sets the previous reference (no motion yet).
  void reset(double s_d) noexcept;
  /// Picks s_d for this tick from the operator's s_h. Allocation-free.
  void step(double s_h, const Surface& surface, const State& state, Outputs& out) noexcept;

  /// Peak of the predicted force over the horizon for a reference held at `s_d` from `state`
  /// against the surface (k, s0); stops early once it exceeds `stop_above`. Exposed for tests.
  double predict_peak(double s_d, const State& state, double k, double s0,
                      double stop_above) const noexcept;

  /// Advances the modelled tip by one tick towards the compliant position s_c under the
  /// measured (anchor) force.
  void advance_tracking(double s_c, State& state) const noexcept;
  /// The tracking model in use.
  const TrackingModel& tracking() const noexcept { return tracking_; }

  /// The parameters in use.
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  TrackingModel tracking_;
  int horizon_ticks_ = 250;
  double s_d_prev_ = 0.0;
};

}  // namespace teleop::estimated_bound
