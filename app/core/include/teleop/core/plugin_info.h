#pragma once
/// \file Self-description of a block implementation: the source of a plugin's JSON metadata.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "teleop/core/blocks.h"
#include "teleop/core/param.h"

namespace teleop {

/// The plugin kinds the console knows. A transport is the master <-> remote link (`local`
/// in process, `dds` over the network); its factory lives in the engine (registry.h).
enum class BlockKind { kDevice, kController, kFeedback, kRemote, kTransport };

/// "device", "controller", "feedback", "remote", "transport".
const char* to_string(BlockKind k) noexcept;
/// Inverse of to_string(BlockKind); throws std::invalid_argument.
BlockKind block_kind_from_string(const std::string& s);

/// Version of the block interfaces in blocks.h. Bump on any change to them; plugins built
/// against another version are rejected before they are instantiated.
/// 2: Device::error_text() and Device::live().
/// 3: FeedbackInputs p_d/saturated, FeedbackOutputs energy_tank_J (scenario D), capabilities,
///    transport plugins.
/// 4: Controller::take_state / Feedback::take_state (live retune), ParamSpec::live.
inline constexpr int kBlockApiVersion = 4;

/// Identity and parameter table of one block implementation. The members left out of a
/// designated initializer ({.id = ..., .params = ...}) are empty (the `{}`s keep
/// -Wmissing-field-initializers quiet for them).
struct BlockInfo {
  std::string id;  ///< short id used in scenarios, e.g. "admittance"
  BlockKind kind = BlockKind::kController;
  std::string version;      ///< semantic version of the implementation
  std::string description;  ///< one sentence
  ParamTable params{};      ///< parameters accepted in the scenario section
  /// What front ends may ask of the block without knowing its id (keys in `capability`); in the
  /// metadata JSON as "capabilities". A block without a key simply lacks that capability.
  std::map<std::string, std::string> capabilities{};
};

/// Capability keys a block may declare (BlockInfo::capabilities), with what the value means.
namespace capability {
/// "true" for a simulated plant or device (an episode's `sim` attribute), absent for hardware.
inline constexpr std::string_view kSimulated = "simulated";
/// The name of the vec3 parameter holding a point of the contact surface (base frame).
inline constexpr std::string_view kSurfacePoint = "surface.point";
/// The name of the vec3 parameter holding the contact surface's outward normal (base frame).
inline constexpr std::string_view kSurfaceNormal = "surface.normal";
/// The name of the path parameter holding the robot's URDF, for a front end that draws the arm.
inline constexpr std::string_view kRobotDescription = "robot_description";
}  // namespace capability

/// The value of capability `key` of `info`, or an empty string when it lacks it.
std::string capability_of(const BlockInfo& info, std::string_view key);

/// Factories for each kind; they validate values and may throw ConfigError.
using DeviceFactoryFn =
    std::function<std::unique_ptr<Device>(const ParamValues&, const BlockContext&)>;
using ControllerFactoryFn =
    std::function<std::unique_ptr<Controller>(const ParamValues&, const BlockContext&)>;
using FeedbackFactoryFn =
    std::function<std::unique_ptr<Feedback>(const ParamValues&, const BlockContext&)>;
using RemoteFactoryFn =
    std::function<std::unique_ptr<Remote>(const ParamValues&, const BlockContext&)>;

}  // namespace teleop
