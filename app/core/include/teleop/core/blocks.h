#pragma once
/// \file Run-time interfaces of the four pluggable block kinds. Each tick the loop calls, in
/// order: Device::read -> (mapping, filters) -> Controller::step -> Remote::step ->
/// Feedback::step -> Device::write. Every step()/read()/write() is noexcept and must not
/// allocate, lock, log or throw; configuration (which may) happens in the factories.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop {

/// What every factory gets besides its parameter values.
struct BlockContext {
  int rate_hz = 1000;        ///< control rate; dt = 1 / rate_hz
  std::uint64_t seed = 1;    ///< per-run seed; blocks derive their own streams from it
  std::string scenario_dir;  ///< directory of the scenario file (paths are already resolved)
  double duration_s = 0.0;   ///< planned run duration
  std::string resource_dir;  ///< installed resources (share/teleop-console); relative default
                             ///< paths of path parameters resolve against it
};

// ------------------------------------------------------------------------------------------------
/// One sample from a haptic/input device, in the device base frame H_b.
struct DeviceSample {
  Pose stylus;           ///< stylus pose T_He^Hb
  bool engaged = false;  ///< teleoperation clutch: true while the operator drives the robot
  bool valid = false;    ///< false when the device had no fresh, finite sample this tick
};

/// One pen-down stroke a device's user means to write, in the device base frame H_b (the
/// board plane is H_b's x, y). Only simulated operators know their intent.
struct IntendedStroke {
  std::vector<Vec3> points;  ///< polyline, at least two points
  int letter = 0;            ///< index of the character of the text it belongs to
};

/// What a person watching the remote scene sees in one tick: a camera view of the tool. The
/// engine passes it every tick; a device whose user reacts to it delays it as the user would.
struct SceneView {
  bool tool_in_contact = false;     ///< the tool (chalk, pen) touches the environment
  Vec3 tip_surface = Vec3::Zero();  ///< tool tip in the surface frame (z: height above it)
};

/// One trait of the person behind a device, as drawn for this run (a simulated operator's
/// target force, reaction delay, ...): reported with the run's metrics.
struct DeviceTrait {
  std::string name;  ///< e.g. "target_force"
  double value = 0.0;
};

/// An input device (real, replayed or simulated operator).
class Device {
 public:
  virtual ~Device() = default;
  /// The strokes the user intends to write (empty when unknown). Called once, after
  /// construction; may allocate.
  virtual std::vector<IntendedStroke> intended_strokes() const { return {}; }
  /// The traits of the (simulated) person using the device in this run, in a fixed order
  /// (empty for hardware or a replay). Called once, after construction; may allocate.
  virtual std::vector<DeviceTrait> traits() const { return {}; }
  /// What the user sees of the remote scene this tick; called once per tick after the
  /// remote's state arrived and before write(). Devices without a watching user ignore it.
  virtual void observe(const SceneView& /*view*/) noexcept {}
  /// Reads the sample for tick `tick` (time t = tick * dt).
  virtual void read(std::int64_t tick, DeviceSample& out) noexcept = 0;
  /// Renders `force` (device base frame, N) on the stylus; called once per tick after read().
  virtual void write(const Vec3& force) noexcept = 0;
  /// Peak force the device can render (N); the feedback clamps to min(this, its own limit).
  virtual double force_limit() const noexcept { return 1e9; }
  /// Why the last read() returned valid = false, in the device's own words (e.g. the SDK's
  /// error string), or nullptr. Called on the loop thread right after such a read(); the text
  /// stays valid until the next read(). The session logs each new text once as a
  /// `device_error` event (docs/safety.md).
  virtual const char* error_text() const noexcept { return nullptr; }
  /// True for hardware a person moves in real time: headless runs pace such a session to the
  /// wall clock instead of running as fast as possible.
  virtual bool live() const noexcept { return false; }
};

// ------------------------------------------------------------------------------------------------
/// Inputs of the robot-side interaction controller.
struct ControllerInputs {
  Vec3 p_h = Vec3::Zero();      ///< filtered desired position, robot base frame R_b
  Quat q_h = Quat::Identity();  ///< filtered desired orientation, R_b
  Wrench sensor;                ///< raw F/T reading in the sensor (= end-effector) frame R_e
  Quat q_e = Quat::Identity();  ///< measured end-effector orientation in R_b
};

/// Outputs of the interaction controller.
struct ControllerOutputs {
  Vec3 p_d = Vec3::Zero();            ///< reference after saturation, R_b
  Vec3 p_c = Vec3::Zero();            ///< commanded compliant position, R_b
  Quat q_c = Quat::Identity();        ///< commanded orientation, R_b
  Vec3 error_ee = Vec3::Zero();       ///< admittance error p~ = p_d - p_c, R_e
  Vec3 error_rate_ee = Vec3::Zero();  ///< d/dt of error_ee, R_e
  Vec3 force_ee = Vec3::Zero();       ///< gravity-compensated measured contact force, R_e
  Vec3 force_base = Vec3::Zero();     ///< the same force in R_b
  AxisFlags saturated{};              ///< per-axis saturation flag (R_b axes)
  int activations = 0;                ///< saturation activations that started this tick
};

/// The robot-side interaction controller (admittance + reference saturation in the paper).
class Controller {
 public:
  virtual ~Controller() = default;
  /// Re-initialises the state so that p_c = p_d = p, q_c = q (called when teleoperation engages).
  virtual void reset(const Pose& current) noexcept = 0;
  virtual void step(const ControllerInputs& in, ControllerOutputs& out) noexcept = 0;
  /// Live retune (Session::retune): this block, freshly built with new parameters, takes over
  /// the run-time state of `previous`, the running block of the same plugin, so that the run
  /// goes on where it was. Called between two ticks: noexcept, no allocation. Returns false
  /// when it cannot (another type, or a block without live parameters): the session rebuilds.
  /// Implement it with RetunableBlock.
  virtual bool take_state(const Controller& previous) noexcept {
    (void)previous;
    return false;
  }
};

// ------------------------------------------------------------------------------------------------
/// Inputs of a force-feedback strategy.
struct FeedbackInputs {
  Vec3 force_ee = Vec3::Zero();        ///< measured contact force (reaction on the tool), R_e
  Quat q_e = Quat::Identity();         ///< end-effector orientation in R_b (R_Re^Rb)
  Vec3 p_h = Vec3::Zero();             ///< unsaturated desired position, R_b
  Vec3 p_c = Vec3::Zero();             ///< commanded compliant position, R_b
  Vec3 error_rate_ee = Vec3::Zero();   ///< admittance error rate, R_e
  Mat3 R_rb_to_hb = Mat3::Identity();  ///< R_Rb^Hb (transpose of the mapping rotation)
  double device_force_limit = 1e9;     ///< the device's own peak force (N)
  Vec3 p_d = Vec3::Zero();             ///< reference after saturation / bound, R_b
  AxisFlags saturated{};               ///< the controller's per-axis saturation flags (R_b)
};

/// Output of a force-feedback strategy.
struct FeedbackOutputs {
  Vec3 force_device = Vec3::Zero();  ///< force to render on the stylus, device frame H_b
  bool clamped = false;              ///< true when the force limit scaled the output down
  /// Energy left in the strategy's energy tank (J), NaN for a strategy without one. Logged as
  /// `tank_J` (docs/experiment.md, "Scenario D").
  double energy_tank_J = std::numeric_limits<double>::quiet_NaN();
};

/// Writes `f` into `out.force_device` scaled down (direction kept) to the smaller of the two
/// limits, setting `out.clamped`; a non-finite `f` renders zero. Every feedback plugin ends with
/// this, so the device limit holds whatever the strategy computes.
inline void clamp_feedback(const Vec3& f, double param_limit, double device_limit,
                           FeedbackOutputs& out) noexcept {
  const double limit = param_limit < device_limit ? param_limit : device_limit;
  const double lim = limit > 0.0 ? limit : 0.0;
  out.clamped = false;
  if (!f.allFinite()) {
    out.force_device.setZero();
    out.clamped = true;
    return;
  }
  const double n = f.norm();
  if (n > lim) {
    out.force_device = n > 0.0 ? Vec3(f * (lim / n)) : Vec3::Zero();
    out.clamped = true;
  } else {
    out.force_device = f;
  }
}

/// A force-feedback strategy (measured cosh mapping, virtual spring-damper, none, ...).
class Feedback {
 public:
  virtual ~Feedback() = default;
  virtual void reset() noexcept {}
  virtual void step(const FeedbackInputs& in, FeedbackOutputs& out) noexcept = 0;
  /// Live retune: as Controller::take_state.
  virtual bool take_state(const Feedback& previous) noexcept {
    (void)previous;
    return false;
  }
};

// ------------------------------------------------------------------------------------------------
/// The generic half of a live retune for a block class `Derived` deriving from `Base`
/// (Controller or Feedback): take_state() accepts a previous block of the same class and calls
/// `Derived::copy_state(const Derived&) noexcept`, which copies the run-time state (filter
/// states, latches, tank level) and nothing derived from the parameters. A block without
/// run-time state declares no copy_state(). (blocks.h stays C++17: sim/ includes it.) Usage:
///   class MyFeedback final : public RetunableBlock<MyFeedback, Feedback> { ... };
template <class Derived, class Base>
class RetunableBlock : public Base {
 public:
  bool take_state(const Base& previous) noexcept override {
    const auto* same = dynamic_cast<const Derived*>(&previous);
    if (same == nullptr) return false;
    static_cast<Derived*>(this)->copy_state(*same);  // Derived's own, or the no-op below
    return true;
  }
  /// A block without run-time state has nothing to copy; a block with state hides this.
  void copy_state(const Derived& /*previous*/) noexcept {}
};

// ------------------------------------------------------------------------------------------------
/// Bits of RemoteState::events.
enum RemoteEvent : std::uint32_t {
  kEventNone = 0,
  kEventWorkspaceLimit = 1u << 0,  ///< IK clamped the command (outside workspace / singular)
  kEventProtectiveStop = 1u << 1,  ///< the remote stopped itself on a force limit
  kEventChalkBroken = 1u << 2,     ///< tool broke (tip force above its break limit)
  kEventNonFinite = 1u << 3,       ///< a non-finite command was rejected
};

/// Command sent to the remote robot.
struct RemoteCommand {
  Pose pose;          ///< commanded end-effector pose, R_b
  bool hold = false;  ///< protective hold: keep the current pose, ignore `pose`
};

/// What the remote robot reports after a step.
struct RemoteState {
  Pose ee;        ///< measured end-effector (tool tip) pose, R_b
  Wrench sensor;  ///< raw wrist F/T reading in the sensor (= end-effector) frame
  Vec3 contact_force_base = Vec3::Zero();  ///< ground-truth contact force on the tool, R_b
  Vec3 tip_position = Vec3::Zero();        ///< tool tip position, R_b
  Vec3 tip_surface = Vec3::Zero();  ///< tip in the contact surface's frame: x, y in its plane,
                                    ///< z along its outward normal (what the chalk trace records)
  double normal_force = 0.0;        ///< ground-truth normal force magnitude at the tip (N)
  bool in_contact = false;          ///< ground-truth contact flag
  /// Measured joint positions (rad) of an articulated remote, for the 3D view and recordings.
  static constexpr int kMaxJoints = 7;
  std::array<double, kMaxJoints> joint_positions{};
  int joint_count = 0;                ///< 0 for a remote without joints (e.g. the ideal point)
  std::uint32_t events = kEventNone;  ///< RemoteEvent bits raised this tick
};

/// The robot side: a plant that takes the commanded pose and returns measurements.
class Remote {
 public:
  virtual ~Remote() = default;
  /// State before the first step (used to capture the mapping's start offsets).
  virtual void initial_state(RemoteState& out) const noexcept = 0;
  virtual void step(const RemoteCommand& cmd, RemoteState& out) noexcept = 0;
};

}  // namespace teleop
