#pragma once
/// \file Freehand reference: the simulated operator writing directly on a force-sensed board
/// (spring-damper, no robot, no device, no device limits). The board force is what they feel.
#include <cstdint>
#include <vector>

#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop::op {

/// The force-sensed board. Its surface is the plane z = start.z - gap of the device frame; the
/// contact is unilateral (the board only pushes).
struct FreehandBoard {
  double gap = 0.01;           ///< distance from the start point down to the surface (m)
  double stiffness = 5.0e4;    ///< contact stiffness of pen tip + board + sensor (N/m)
  double damping = 40.0;       ///< contact damping (N s/m)
  double contact_force = 0.2;  ///< force above which a sample counts as "in contact" (N)
};

/// One freehand trial.
struct FreehandResult {
  double dt = 0.001;
  /// Board-normal force on the pen in a frame whose z points INTO the board (pressing gives
  /// negative values, like the paper's f_{e,z}); one sample per tick.
  std::vector<double> force_normal;
  std::vector<Vec3> pen;      ///< pen tip in the device frame
  std::vector<bool> contact;  ///< |force| above FreehandBoard::contact_force
  double mean_contact = 0.0;  ///< mean force_normal over the contact samples (N)
  double peak = 0.0;          ///< most negative force_normal (N)
  std::size_t contact_samples = 0;
  bool finished = false;  ///< the operator wrote the whole text within max_duration
};

/// Runs the operator configured by `values` (the plugin's parameter table; the freehand target
/// press.target_force is used) with trial seed `seed` on `board` at `rate_hz`.
/// Throws ConfigError for invalid values.
FreehandResult run_freehand(const ParamValues& values, std::uint64_t seed,
                            const FreehandBoard& board = {}, int rate_hz = 1000,
                            double max_duration = 60.0);

}  // namespace teleop::op
