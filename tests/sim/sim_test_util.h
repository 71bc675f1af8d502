#pragma once
// Shared helpers of the scene tests: default configuration from the block's own table.
#include <memory>

#include "teleop/remote_simbody_arm/remote_simbody_arm.h"
#include "teleop/sim/arm_scene.h"

namespace teleop::sim::test {

/// Default parameter values of the simbody_arm block.
ParamValues default_values();
/// Scene configuration from default_values() (optionally edited) at 1 kHz.
SceneConfig default_config(const ParamValues& values = default_values(), std::uint64_t seed = 1);
/// Tool gravity compensation as the controller does it: f - m R^T g, tau - com x (m R^T g).
Wrench compensate(const Wrench& w, const Quat& q_e, const ToolParams& tool, const Vec3& g);

/// A scene at its initial state s0, the state `s` to step into and a command holding s0's pose:
///   test::StartedScene run(config);
///   auto& [scene, s0, s, cmd] = run;
struct StartedScene {
  explicit StartedScene(const SceneConfig& c) : scene(c) {
    scene.initial_state(s0);
    cmd.pose = s0.ee;
  }
  ArmScene scene;
  RemoteState s0, s;
  RemoteCommand cmd;
};

}  // namespace teleop::sim::test
