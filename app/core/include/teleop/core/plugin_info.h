#pragma once
/// \file Self-description of a block implementation: the source of a plugin's JSON metadata.
#include <functional>
#include <memory>
#include <string>

#include "teleop/core/blocks.h"
#include "teleop/core/param.h"

namespace teleop {

/// The plugin kinds the console knows.
enum class BlockKind { kDevice, kController, kFeedback, kRemote };

/// "device", "controller", "feedback", "remote".
const char* to_string(BlockKind k) noexcept;
/// Inverse of to_string(BlockKind); throws std::invalid_argument.
BlockKind block_kind_from_string(const std::string& s);

/// Version of the block interfaces in blocks.h. Bump on any change to them; plugins built
/// against another version are rejected before they are instantiated.
/// 2: Device::error_text() and Device::live().
inline constexpr int kBlockApiVersion = 2;

/// Identity and parameter table of one block implementation.
struct BlockInfo {
  std::string id;           ///< short id used in scenarios, e.g. "admittance"
  BlockKind kind = BlockKind::kController;
  std::string version;      ///< semantic version of the implementation
  std::string description;  ///< one sentence
  ParamTable params;        ///< parameters accepted in the scenario section
};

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
