#pragma once
/// \file The `simulated_operator` Device block: a simulated human writing text on a Touch-class
/// haptic device, feeling and reacting to the rendered force (closed loop).
#include <cstdint>
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"
#include "teleop/operator/hand_operator.h"
#include "teleop/operator/haptic_device.h"

namespace teleop::op {

/// Identity (plugin.json) and parameter table of the block (source of the plugin metadata).
BlockInfo block_info();

/// Validates `values` (throws ConfigError naming the key) and builds the device.
std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext& ctx);

/// Device implementation. Each tick: read() advances the hand + stylus by one control period with
/// the force rendered at the previous write(), then samples the encoders (at device.rate, held in
/// between); write() clamps the commanded force as the hardware would. With p.freehand the device
/// model is replaced by no_device_model() (a pen on a force-sensed board: nothing clamped,
/// quantised or held, force_limit() = 1e9) and the operator aims for the freehand target force;
/// write() then also amends the step read() just integrated with the force it brings (the board
/// reaction of the pen position, delivered one tick late by the engine), see docs/operator.md.
class SimulatedOperatorDevice final : public Device {
 public:
  SimulatedOperatorDevice(const OperatorParams& p, const TrialDraw& d, TextLayout layout,
                          int rate_hz);
  void read(std::int64_t tick, DeviceSample& out) noexcept override;
  void write(const Vec3& force) noexcept override;
  double force_limit() const noexcept override { return device_.params().peak_force; }
  /// The Hershey strokes of the text, placed at the start point (z = start z).
  std::vector<IntendedStroke> intended_strokes() const override;
  /// The drawn operator (population.h trait_values()).
  std::vector<DeviceTrait> traits() const override;
  /// The operator watches the tool: passed to HandOperator::see().
  void observe(const SceneView& view) noexcept override;

  /// The simulated human (for tests and logging).
  const HandOperator& hand() const noexcept { return hand_; }
  /// Force rendered on the stylus at the last write() (after clamping), H_b.
  const Vec3& rendered_force() const noexcept { return rendered_; }
  /// True when the last write() was clamped.
  bool clamped() const noexcept { return device_.clamped(); }

 private:
  HapticDeviceModel device_;
  HandOperator hand_;
  double dt_;
  std::int64_t last_tick_ = -1;
  std::int64_t sample_every_ = 1;  ///< control ticks per device sample
  bool freehand_ = false;          ///< late-force correction of the last step (freehand mode)
  bool stepped_ = false;           ///< read() integrated a step since the last write()
  Vec3 rendered_ = Vec3::Zero();
  DeviceSample held_;
};

}  // namespace teleop::op
