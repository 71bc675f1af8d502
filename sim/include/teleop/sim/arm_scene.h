#pragma once
/// \file The remote scene: a URDF arm simulated in Simbody, tracking a commanded tool-tip pose
/// through differential IK and a joint position servo, carrying a chalk tool with a wrist F/T
/// sensor, writing on a blackboard. Simbody stays behind a pimpl: this header is Simbody-free.
#include <cstdint>
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/sim/arm_model.h"
#include "teleop/sim/board_contact.h"
#include "teleop/sim/chalk.h"
#include "teleop/sim/dls_ik.h"
#include "teleop/sim/ft_sensor.h"
#include "teleop/sim/kinematics.h"

namespace teleop::sim {

/// Joint position servo, PD + model gravity compensation, gains from the mass-matrix diagonal.
struct ServoParams {
  double bandwidth_hz = 30.0;  ///< natural frequency of each joint loop
  double damping_ratio = 1.0;  ///< damping ratio of each joint loop
};

/// Time integration methods (see docs/remote-simbody.md for the measurements).
enum class IntegratorKind {
  kSemiExplicitEuler,  ///< fixed step = control period (default)
  kRungeKuttaMerson,   ///< error-controlled, `accuracy`
};

/// Everything the scene needs; built and validated by the plugin from its parameters.
struct SceneConfig {
  ArmModel model;
  Vec6 q0 = Vec6::Zero();  ///< initial joint positions (rad)
  ToolParams tool;
  BoardParams board;
  SensorParams sensor;
  IkParams ik;
  ServoParams servo;
  double dt = 1e-3;   ///< control period (s)
  ChalkParams chalk;  ///< the chalk stick: when it breaks
  std::uint64_t seed = 1;
  IntegratorKind integrator = IntegratorKind::kSemiExplicitEuler;
  double accuracy = 1e-3;            ///< for error-controlled integrators
  Vec3 gravity = Vec3(0, 0, -9.81);  ///< base frame (m/s^2)
};

/// The simulated robot cell. step() is the Remote interface; update_reference(), advance()
/// and measure() are its three parts, public so that the benchmark can time them.
class ArmScene {
 public:
  /// Builds the Simbody system. Throws std::runtime_error if Simbody rejects the model.
  explicit ArmScene(const SceneConfig& config);
  ~ArmScene();
  ArmScene(const ArmScene&) = delete;
  ArmScene& operator=(const ArmScene&) = delete;

  /// Measurements at t = 0 (arm at rest at q0; no noise).
  void initial_state(RemoteState& out) const noexcept;
  /// One control tick: IK + servo set-points, integrate dt, read sensors.
  void step(const RemoteCommand& cmd, RemoteState& out) noexcept;

  /// IK step for `cmd` (or hold); returns the RemoteEvent bits it raised.
  std::uint32_t update_reference(const RemoteCommand& cmd) noexcept;
  /// Integrates the multibody system to the next tick.
  void advance() noexcept;
  /// Reads pose, F/T sensor and ground truth at the current time; events from this tick's
  /// update_reference() are included.
  void measure(RemoteState& out) noexcept;

  double time() const noexcept;
  /// Simulated joint positions.
  Vec6 joint_positions() const noexcept;
  /// The servo's joint set-points (the IK state).
  const Vec6& joint_reference() const noexcept;
  /// Tool tip pose computed by Simbody (tests compare it with the Eigen chain).
  Pose simbody_tip_pose() const noexcept;
  /// The Eigen kinematic model used by the IK.
  const Chain& chain() const noexcept;
  const SceneConfig& config() const noexcept;
  /// Number of integrator steps taken so far (for integrator comparisons).
  long long integrator_steps() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace teleop::sim
