#include "teleop/sim/chalk.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace teleop::sim {

double ChalkParams::lateral_break_force() const noexcept {
  return flexural_strength * std::numbers::pi * diameter * diameter * diameter /
         (32.0 * protrusion);
}

double ChalkParams::axial_break_force() const noexcept {
  return compressive_strength * std::numbers::pi * diameter * diameter / 4.0;
}

double ChalkParams::impact_break_speed() const noexcept {
  return compressive_strength / std::sqrt(youngs_modulus * density);
}

double ChalkLoad::utilisation() const noexcept { return std::max({bending, crushing, impact}); }

ChalkFailure ChalkLoad::failure() const noexcept {
  if (utilisation() < 1.0) return ChalkFailure::kNone;
  if (bending >= crushing && bending >= impact) return ChalkFailure::kBending;
  return crushing >= impact ? ChalkFailure::kCrushing : ChalkFailure::kImpact;
}

ChalkLoad chalk_load(const ChalkParams& c, const Vec3& tip_force, const Vec3& axis,
                     double approach_speed) noexcept {
  ChalkLoad out;
  // The board pushes the tip back towards the holder: compression is -F . axis.
  out.axial_force = -tip_force.dot(axis);
  out.lateral_force = (tip_force + out.axial_force * axis).norm();
  out.bending = out.lateral_force / c.lateral_break_force();
  out.crushing = std::max(0.0, out.axial_force) / c.axial_break_force();
  out.impact = std::max(0.0, approach_speed) / c.impact_break_speed();
  return out;
}

const char* to_string(ChalkFailure f) noexcept {
  switch (f) {
    case ChalkFailure::kBending:
      return "bending";
    case ChalkFailure::kCrushing:
      return "crushing";
    case ChalkFailure::kImpact:
      return "impact";
    case ChalkFailure::kNone:
      break;
  }
  return "none";
}

}  // namespace teleop::sim
