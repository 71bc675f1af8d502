#pragma once
/// \file ReferenceSaturation: the paper's interaction-force limitation (eq. "saturation"), per
/// axis j of the robot base frame R_b.
///
/// Activation: when |f_j| > f_th,j (f = gravity-compensated measured force in R_b) the axis
/// latches the limit
///   p_bar_j = p_e,j + s_j f_th,j / K_eq,j,   K_eq = K_P K_e / (K_P + K_e),
/// with p_e,j = p_c,j (last commanded compliant position, the paper's approximation of the
/// environment rest position) and s_j = -sign(f_j) the direction INTO the environment (the
/// measured reaction points out of it).
///
/// K_P mapping: K_P is diagonal in R_e but the saturation works on R_b axes; we use
/// K_P^Rb = |R_Re^Rb| diag(K_P) (element-wise absolute value of the rotation), which is exact for
/// axis-aligned tool orientations (e.g. tool pointing down) and a smooth blend otherwise. It is
/// evaluated with the orientation at the activation instant.
///
/// While latched (one-sided clamp): p_d,j = p_bar_j while p_h,j is deeper than p_bar_j, else p_h,j.
/// The reference therefore never jumps, neither at activation nor at release.
///
/// Release (the paper leaves it open): an axis releases when BOTH (a) p_h,j is back on the free
/// side of p_bar_j (so p_d = p_h is continuous) and (b) |f_j| < release_fraction * f_th,j has held
/// for release_hold seconds. Condition (a) alone chatters: because p_e ~ p_c is already inside the
/// surface, the steady force at p_bar is f_th (1 + K_P / (K_P + K_e)) > f_th, so a released axis
/// would re-activate on the next tick. (b) adds hysteresis and a dwell time, so noisy force around
/// f_th never toggles the state. An axis stays latched while p_h is deeper than p_bar even if the
/// force vanishes (e.g. the tool slid off the surface): releasing there would jump p_d.
#include <array>

#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop::admittance {

/// Per-axis (R_b) saturation of the motion reference p_h -> p_d.
class ReferenceSaturation {
 public:
  /// Immutable parameters.
  struct Params {
    bool enabled = true;                                ///< false: p_d = p_h always
    Vec3 threshold = Vec3::Constant(12.0);              ///< f_th per R_b axis (N), > 0
    Vec3 env_stiffness = Vec3::Constant(1e4);           ///< K_e per R_b axis (N/m), > 0
    Vec3 admittance_stiffness = Vec3::Constant(500.0);  ///< K_P diagonal, R_e axes (N/m)
    double release_fraction = 0.8;                      ///< release below this fraction of f_th
    double release_hold_s = 0.05;                       ///< dwell time of the release condition (s)
    double dt = 1e-3;                                   ///< sample period (s)
  };
  /// Per-tick input.
  struct Inputs {
    Vec3 p_h = Vec3::Zero();           ///< unsaturated desired position, R_b
    Vec3 force_base = Vec3::Zero();    ///< compensated measured (reaction) force, R_b
    Vec3 p_c_last = Vec3::Zero();      ///< last commanded compliant position, R_b
    Mat3 R_e_to_b = Mat3::Identity();  ///< R_Re^Rb
  };
  /// Per-tick output.
  struct Outputs {
    Vec3 p_d = Vec3::Zero();    ///< saturated reference, R_b
    Vec3 limit = Vec3::Zero();  ///< p_bar of latched axes (undefined for released axes)
    AxisFlags saturated{};      ///< axis latched
    int activations = 0;        ///< axes that latched this tick
  };

  /// Parameters owned by this block: saturation.* .
  static ParamTable param_table();
  /// Reads this block's keys from range-checked `values`; `kp` is the admittance stiffness.
  static Params params_from(const ParamValues& values, const Vec3& kp, double dt);

  /// Validates `p` (throws ConfigError naming the key).
  explicit ReferenceSaturation(const Params& p);

  /// Releases every axis.
  void reset() noexcept;
  /// Takes the latches of `previous` (a live retune): a latched axis keeps its limit p_bar, the
  /// new f_th and K_eq apply from its next activation on.
  void copy_state(const ReferenceSaturation& previous) noexcept { axes_ = previous.axes_; }
  /// Computes p_d for this tick and updates the latch state.
  void step(const Inputs& in, Outputs& out) noexcept;

  /// The parameters in use.
  const Params& params() const noexcept { return params_; }

 private:
  struct Axis {
    bool latched = false;
    double limit = 0.0;    // p_bar_j
    double into = 0.0;     // s_j: +1 or -1, direction into the environment
    long quiet_ticks = 0;  // consecutive ticks satisfying the release condition
  };
  Params params_;
  long hold_ticks_ = 1;
  std::array<Axis, 3> axes_{};
};

}  // namespace teleop::admittance
