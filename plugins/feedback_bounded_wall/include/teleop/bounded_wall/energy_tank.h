#pragma once
/// \file EnergyTank: bounds the energy a haptic rendering can deliver to the operator by what it
/// absorbed from them (plus an initial budget), so the rendering stays passive at its port even
/// when its anchor moves (scenario D's wall follows a governed reference; issue #20).
///
/// Per tick, with the force f about to be rendered and the port velocity v (same frame):
///   e = f . v dt  (> 0: energy delivered to the operator, < 0: absorbed from them)
///   e > T: f is scaled by T / e (direction kept), so exactly T leaves and the tank is empty;
///   T <- min(capacity, T - f . v dt).
/// T never goes below 0 (the invariant the unit tests check).
#include "teleop/core/types.h"

namespace teleop::bounded_wall {

/// Energy tank on one haptic port.
class EnergyTank {
 public:
  /// Immutable parameters.
  struct Params {
    double initial = 0.05;  ///< T at reset (J), >= 0
    double capacity = 0.5;  ///< largest T (J), >= initial
  };

  /// Validates `p` (throws ConfigError naming the key).
  explicit EnergyTank(const Params& p);
  /// T = initial.
  void reset() noexcept;
  /// Takes the level of `previous` (a live retune of the feedback around it).
  void copy_state(const EnergyTank& previous) noexcept { level_ = previous.level_; }
  /// Books one tick: scales `force` down if it would deliver more than the tank holds, returns
  /// true when it did. `velocity` is the port velocity, `dt` the tick (s). Allocation-free.
  bool pass(Vec3& force, const Vec3& velocity, double dt) noexcept;
  /// Energy in the tank (J), >= 0.
  double level() const noexcept { return level_; }

 private:
  Params params_;
  double level_ = 0.0;
};

}  // namespace teleop::bounded_wall
