#include "teleop/bounded_wall/energy_tank.h"

#include <algorithm>
#include <cmath>

#include "teleop/core/param.h"

namespace teleop::bounded_wall {

EnergyTank::EnergyTank(const Params& p) : params_(p) {
  if (!(p.initial >= 0.0) || !std::isfinite(p.initial)) {
    throw ConfigError("bounded_wall: parameter 'tank.initial' must be a finite value >= 0");
  }
  if (!(p.capacity >= p.initial) || !std::isfinite(p.capacity)) {
    throw ConfigError("bounded_wall: parameter 'tank.capacity' must be >= tank.initial");
  }
  reset();
}

void EnergyTank::reset() noexcept { level_ = params_.initial; }

bool EnergyTank::pass(Vec3& force, const Vec3& velocity, double dt) noexcept {
  if (!force.allFinite() || !velocity.allFinite() || !(dt > 0.0)) {
    force.setZero();
    return true;
  }
  const double out = force.dot(velocity) * dt;
  bool limited = false;
  if (out > level_) {  // would deliver more than stored: deliver exactly what is left
    force *= level_ / out;
    limited = true;
    level_ = 0.0;
  } else {
    level_ = std::min(params_.capacity, level_ - out);
  }
  level_ = std::max(0.0, level_);  // rounding of the scaled product
  return limited;
}

}  // namespace teleop::bounded_wall
