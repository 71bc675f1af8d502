#pragma once
/// \file The `simbody_arm` Remote block: a UR5e-class arm with a chalk tool, a wrist F/T sensor
/// and a blackboard, simulated with Simbody (teleop_sim). Parameters: docs/remote-simbody.md.
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"
#include "teleop/sim/arm_scene.h"

namespace teleop::remote_simbody_arm {

/// Id, kind, version and parameter table of the block.
BlockInfo block_info();

/// Validates `values` against the table and the model (URDF loads, start pose within limits
/// and off the board, sensor rate <= control rate, ...) and converts them. Throws
/// teleop::ConfigError naming the offending key.
sim::SceneConfig scene_config(const ParamValues& values, const BlockContext& ctx);

/// Builds the Remote block (throws ConfigError like scene_config()).
std::unique_ptr<Remote> create(const ParamValues& values, const BlockContext& ctx);

}  // namespace teleop::remote_simbody_arm
