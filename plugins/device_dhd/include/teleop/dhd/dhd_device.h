#pragma once
/// \file The `dhd` Device: a Force Dimension omega.x, delta.x or sigma.x, or a Novint Falcon,
/// through the Force Dimension SDK's DHD API (calibration through DRD). DHD has no scheduler:
/// the adapter runs its own servo thread (SCHED_FIFO when permitted) at `servo_rate`, reading
/// the position (m) and orientation frame and rendering the newest force command; the tick side
/// exchanges plain data with it through a ServoLink. DHD's base frame (x towards the user, y
/// right, z up) is converted to H_b (x right, y up, z towards the user). Built only when the SDK
/// is found (-DFORCEDIMENSION_ROOT).
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"
#include "teleop/core/servo_link.h"

namespace teleop::dhd {

/// Identity (plugin.json) and the parameter table.
BlockInfo block_info();

/// What tests replace.
struct Hooks {
  ServoLink::Clock clock = &ServoLink::steady_seconds;  ///< the servo link's clock
  /// No servo thread: the test runs the cycles with run_servo_cycles() (the factory runs one).
  bool manual_servo = false;
};

/// Validates `values`, opens the device (drdOpen / drdOpenID), checks (or with `calibration:
/// auto` performs) its calibration, sets the force limit and starts the servo thread. Throws
/// ConfigError naming the key for bad values, and "device.dhd: ..." with the SDK's error text
/// (dhdErrorGetLastStr) when the device is absent, not calibrated or fails. A second device in
/// the same process shares the open connection (GUI rebuilds); other connection settings are
/// refused.
std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext& ctx,
                                      const Hooks& hooks = {});

/// Runs `n` servo cycles on the calling thread of a device made with Hooks::manual_servo.
/// Returns false when `device` is not such a device. Tests only.
bool run_servo_cycles(Device& device, int n);

/// The stylus pose in H_b from DHD's position (m) and orientation frame (row-major 3x3, the
/// end-effector axes in DHD's base frame): p_Hb = P p, R_Hb = P R P^T with
/// P = [[0,1,0],[0,0,1],[1,0,0]].
Pose pose_from_dhd(const double p[3], const double r[3][3]) noexcept;
/// A force in H_b as DHD wants it: f_dhd = P^T f_Hb.
Vec3 force_to_dhd(const Vec3& f_hb) noexcept;

/// The datasheet force (N) for a DHD device type when the SDK reports no limit, 0 if unknown.
double nominal_force(int system_type) noexcept;

}  // namespace teleop::dhd
