#pragma once
/// \file The "press into the ideal wall" rig shared by the engine, safety and network tests: a
/// scripted (or other test) device, the admittance controller, the virtualized feedback and the
/// ideal-point remote with a wall at z = 0, the tip starting 20 mm above it.
#include <algorithm>
#include <string>

#include "teleop/core/types.h"

namespace teleop::test {

/// The rig's scenario text: `duration` seconds, the `device` plugin, admittance M_d 2 kg,
/// K_D 80 N s/m, K_P 500 N/m with saturation off, feedback K_h 150 N/m, D_h 2 N s/m, the wall
/// 2·10⁴ N/m. `extra` (whole YAML lines, e.g. a transport section) is appended.
inline std::string press_yaml(int duration, const std::string& device = "scripted",
                              const std::string& extra = "") {
  // The leading newline keeps the line numbers the tests expect in error messages.
  return "\nduration: " + std::to_string(duration) + "\ndevice: { plugin: " + device + R"( }
controller:
  plugin: admittance
  mass: 2
  damping: 80
  stiffness: 500
  saturation: { enabled: false, threshold: 12, env_stiffness: 2.0e4 }
feedback: { plugin: virtual_spring_damper, stiffness: 150, damping: 2 }
remote:
  plugin: ideal_point
  initial_position: [0, 0, 0.02]
  wall: { point: [0, 0, 0], normal: [0, 0, 1], stiffness: 2.0e4 }
)" + extra;
}

/// The rig's stylus press (device z): hold 0.5 s, smoothstep down to `depth` over 3 s, hold.
inline Vec3 press_at(double t, double depth) {
  const double u = std::clamp((t - 0.5) / 3.0, 0.0, 1.0);
  return Vec3(0, 0, depth * u * u * (3 - 2 * u));
}

}  // namespace teleop::test
