#pragma once
/// \file The `openhaptics` Device: a 3D Systems Touch, Touch X or Phantom through the OpenHaptics
/// HD API (docs/devices.md). The SDK's scheduler runs our servo callback at its rate (1 kHz):
/// it reads HD_CURRENT_TRANSFORM (mm) and the buttons, checks the calibration and renders the
/// newest force command; the tick side only exchanges plain data with it through a ServoLink,
/// so read()/write() never call the SDK. Built only when the SDK is found (-DOPENHAPTICS_ROOT).
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"
#include "teleop/core/servo_link.h"

namespace teleop::openhaptics {

/// Identity (plugin.json) and the parameter table.
BlockInfo block_info();

/// What tests replace (the fake SDK in tests/plugins/haptic_sdks uses them).
struct Hooks {
  ServoLink::Clock clock = &ServoLink::steady_seconds;  ///< the servo link's clock
};

/// Validates `values`, opens the device (hdInitDevice), enables force output, schedules the
/// servo callback and waits (at most 1 s) for its first cycle. Throws ConfigError naming the key
/// for bad values, and "device.openhaptics: ..." with the SDK's error text when the device is
/// absent or fails, or with the calibration hint when it needs calibration. A second device in
/// the same process shares the open connection (the GUI builds a new Session before it drops the
/// old one); with other connection settings it is refused.
std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext& ctx,
                                      const Hooks& hooks = {});

/// The stylus pose in H_b from HD_CURRENT_TRANSFORM: a column-major 4x4 with the translation in
/// millimetres. The HD frame of the Touch (x right, y up, z towards the user) is H_b, so only
/// mm -> m; the rotation is re-normalised.
Pose pose_from_hd_transform(const double m[16]) noexcept;

}  // namespace teleop::openhaptics
