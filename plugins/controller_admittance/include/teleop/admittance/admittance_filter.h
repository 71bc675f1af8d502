#pragma once
/// \file AdmittanceFilter: the per-axis (diagonal) mass-spring-damper of the paper's admittance
/// model, M_d e'' + K_D e' + K_P e = f_e - f_d, in the end-effector frame R_e, discretised with an
/// exact zero-order hold (see docs/controllers.md, "Discretisation").
#include <array>

#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop::admittance {

/// Exact ZOH transition of one axis: x[k+1] = ad x[k] + bd u[k], x = [e, e'], u = f_e - f_d.
struct AxisTransition {
  double ad[2][2] = {{1.0, 0.0}, {0.0, 1.0}};  ///< e^{A dt}
  double bd[2] = {0.0, 0.0};                   ///< (int_0^dt e^{A s} ds) B
};

/// Diagonal second-order admittance e = p_d - p_c (R_e), driven by the exerted force.
class AdmittanceFilter {
 public:
  /// Immutable parameters (all vectors are diagonals, R_e axes).
  struct Params {
    Vec3 mass = Vec3::Constant(2.0);         ///< M_d (kg), > 0
    Vec3 damping = Vec3::Constant(70.0);     ///< K_D (N s/m), >= 0
    Vec3 stiffness = Vec3::Constant(500.0);  ///< K_P (N/m), >= 0
    Vec3 desired_force = Vec3::Zero();       ///< f_d, desired exerted force (N)
    double dt = 1e-3;                        ///< sample period (s), > 0
  };
  /// Per-tick input.
  struct Inputs {
    Vec3 exerted_force_ee = Vec3::Zero();  ///< f_e = minus the compensated measured force, R_e
  };
  /// Per-tick output: the state after this step, i.e. at t = (k + 1) dt.
  struct Outputs {
    Vec3 error = Vec3::Zero();       ///< e = p~ = p_d - p_c, R_e (m)
    Vec3 error_rate = Vec3::Zero();  ///< e', R_e (m/s)
  };

  /// Parameters owned by this block: mass, damping, stiffness, desired_force.
  static ParamTable param_table();
  /// Reads this block's keys from already range-checked `values`; dt = 1 / rate_hz.
  static Params params_from(const ParamValues& values, double dt);

  /// Validates `p` (throws ConfigError naming the key) and computes the ZOH transitions.
  explicit AdmittanceFilter(const Params& p);

  /// Sets e = e' = 0.
  void reset() noexcept;
  /// Takes e and e' of `previous` (a live retune keeps the filter state).
  void copy_state(const AdmittanceFilter& previous) noexcept {
    e_ = previous.e_;
    e_rate_ = previous.e_rate_;
  }
  /// Advances one sample with the force held constant over it (zero-order hold).
  void step(const Inputs& in, Outputs& out) noexcept;

  /// The parameters in use.
  const Params& params() const noexcept { return params_; }
  /// The discrete transition of axis `axis` (0..2), for tests and docs.
  const AxisTransition& transition(int axis) const noexcept { return zoh_[axis]; }

 private:
  Params params_;
  std::array<AxisTransition, 3> zoh_{};
  Vec3 e_ = Vec3::Zero();
  Vec3 e_rate_ = Vec3::Zero();
};

/// Exact ZOH discretisation of M e'' + D e' + K e = u over `dt` (matrix exponential of the
/// augmented 3x3 system). Exposed for tests.
AxisTransition zoh_transition(double mass, double damping, double stiffness, double dt);

}  // namespace teleop::admittance
