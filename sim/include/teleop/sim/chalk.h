#pragma once
/// \file When the chalk breaks: a brittle stick of diameter d held in the tool's jaws with a free
/// length L, loaded at its tip by the board. It snaps in bending at the jaws (the lateral tip
/// load, mostly friction, times L), crushes under axial compression, or shatters on an end-on
/// impact (the elastic stress wave of a rod stopped at speed v). Values and sources:
/// docs/remote-simbody.md. A pure function, shared by the scene and its tests.
#include "teleop/core/types.h"

namespace teleop::sim {

/// The chalk stick and its material.
struct ChalkParams {
  double diameter = 0.010;               ///< stick diameter d (m)
  double protrusion = 0.010;             ///< free length L from the holder's jaws to the tip (m)
  double flexural_strength = 4.0e6;      ///< modulus of rupture sigma_f (Pa)
  double compressive_strength = 10.0e6;  ///< sigma_c (Pa)
  double density = 1400.0;               ///< rho (kg/m^3)
  double youngs_modulus = 3.0e9;         ///< E (Pa)

  /// Lateral tip force that snaps the stick at the jaws: sigma_f pi d^3 / (32 L) (N).
  double lateral_break_force() const noexcept;
  /// Axial tip force that crushes it: sigma_c pi d^2 / 4 (N).
  double axial_break_force() const noexcept;
  /// End-on impact speed whose stress wave sqrt(E rho) v reaches sigma_c (m/s).
  double impact_break_speed() const noexcept;
};

/// Which failure a load reaches first.
enum class ChalkFailure : unsigned char { kNone, kBending, kCrushing, kImpact };

/// The load on the stick at one instant, as fractions of what breaks it (>= 1 breaks).
struct ChalkLoad {
  double lateral_force = 0.0;  ///< tip force across the stick (N)
  double axial_force = 0.0;    ///< tip force along the stick, > 0 pushing it into the holder (N)
  double bending = 0.0;        ///< bending stress at the jaws / sigma_f
  double crushing = 0.0;       ///< axial compressive stress / sigma_c
  double impact = 0.0;         ///< stress wave of the approach speed / sigma_c
  /// The largest of the three ratios.
  double utilisation() const noexcept;
  /// The failure mode whose ratio reached 1 first (largest ratio), or kNone.
  ChalkFailure failure() const noexcept;
};

/// Load of the stick whose axis `axis` (unit, base frame, from the holder towards the tip) takes
/// the board's force `tip_force` (on the tool, base frame) while its tip moves into the board at
/// `approach_speed` (m/s, > 0 towards the board; 0 when not touching).
ChalkLoad chalk_load(const ChalkParams& c, const Vec3& tip_force, const Vec3& axis,
                     double approach_speed) noexcept;

/// "bending", "crushing", "impact" or "none".
const char* to_string(ChalkFailure f) noexcept;

}  // namespace teleop::sim
