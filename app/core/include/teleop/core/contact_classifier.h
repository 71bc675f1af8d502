#pragma once
/// \file Classifies the robot/environment interaction into the paper's four contact states.
/// Rules (the paper names the states but gives no detector):
///  - contact begins when |f| > contact_threshold and ends when |f| < release_threshold
///    (hysteresis, so sensor noise near the threshold cannot toggle the state);
///  - within `collision_window` seconds of contact onset the state is `collision` (the impact
///    transient), afterwards `penetration`;
///  - `saturation` whenever any reference axis is saturated while in contact.
#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop {

/// The contact-state classifier block.
class ContactClassifier {
 public:
  /// Validated parameters.
  struct Params {
    double contact_threshold = 0.5;  ///< N
    double release_threshold = 0.3;  ///< N
    int collision_ticks = 50;        ///< collision window in ticks
  };
  /// Per-run state.
  struct State {
    bool in_contact = false;
    int ticks_in_contact = 0;
  };

  /// The parameter table of the `contact:` scenario section.
  static ParamTable param_table();
  /// Validates values; throws ConfigError.
  static Params configure(const ParamValues& values, int rate_hz);
  static ContactState step(const Params& p, State& s, const Vec3& force,
                           const AxisFlags& saturated) noexcept;
};

}  // namespace teleop
