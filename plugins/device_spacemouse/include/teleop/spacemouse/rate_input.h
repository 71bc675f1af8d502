#pragma once
/// \file Rate control for a 6-DoF puck (SpaceMouse): deflection -> velocity -> integrated stylus
/// pose, with a deadband, scale parameters, a workspace box and an engage button. Knows nothing
/// of libspnav, so it is tested without a device.
///
/// Input axes are libspnav's (x right, y up, z away from the user; rotations about them), raw
/// counts. They are converted to the device frame H_b of the console (x right, y up, z towards the
/// user, right-handed), as libspnav's own spnav_posrot_moveobj() does: (x, y, -z), (rx, ry, -rz).
#include <array>

#include "teleop/core/param_fields.h"
#include "teleop/core/types.h"

namespace teleop::spacemouse {

/// Parameters of the rate controller.
struct RateParams {
  double full_scale = 350.0;             ///< counts at full deflection (SpaceMouse: about +-350)
  double deadband = 0.08;                ///< fraction of full scale ignored around rest, per axis
  double translation_speed = 0.05;       ///< m/s at full deflection
  double rotation_speed = 0.5;           ///< rad/s at full deflection (0 locks the orientation)
  Vec3 workspace = Vec3(0.3, 0.3, 0.3);  ///< box extents around the start position (m)
  int engage_button = 0;                 ///< button number that engages teleoperation
  bool toggle = true;                    ///< true: press toggles; false: engaged while held
};

/// The parameters of the rate controller (names, units, ranges, descriptions) bound to RateParams,
/// whose initialisers are the defaults.
ParamFields<RateParams> rate_fields();

/// Rate integrator. All methods are noexcept and allocation-free.
class RateInput {
 public:
  explicit RateInput(const RateParams& p) noexcept : p_(p) {}

  /// Latest deflection (raw libspnav counts x, y, z, rx, ry, rz); held until the next event.
  void on_motion(const std::array<int, 6>& counts) noexcept;
  /// A button press (press = true) or release.
  void on_button(int number, bool press) noexcept;
  /// Integrates the held deflection over dt seconds (only while engaged).
  void advance(double dt) noexcept;

  /// Shaped deflection in [-1, 1] per axis after deadband (H_b axes: translation, rotation).
  Vec3 translation_command() const noexcept { return lin_; }
  Vec3 rotation_command() const noexcept { return ang_; }
  /// Integrated stylus pose in H_b (starts at the origin, identity).
  const Pose& pose() const noexcept { return pose_; }
  bool engaged() const noexcept { return engaged_; }

  /// Deadband with rescaling: 0 inside |u| <= d, then linear to 1 at full scale, clamped.
  static double shape(double counts, double full_scale, double deadband) noexcept;

 private:
  RateParams p_;
  Vec3 lin_ = Vec3::Zero(), ang_ = Vec3::Zero();
  Pose pose_;
  bool engaged_ = false;
};

}  // namespace teleop::spacemouse
