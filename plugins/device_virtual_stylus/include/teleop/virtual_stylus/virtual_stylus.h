#pragma once
/// \file The `virtual_stylus` Device: a stylus driven from the operator GUI's pad (mouse drag for
/// the board plane, wheel/keys for the normal axis, an Engage button) for users without haptic
/// hardware. Qt-free. The pad writes a target into the shared InputState; read() moves the stylus
/// towards it through a first-order smoothing filter and a speed limit, inside a workspace box
/// around the start position, so a mouse jump never jumps the stylus. write() publishes the
/// rendered force for display (nothing is felt). Without a pad (headless) nothing writes the
/// target: the stylus holds still at `start`, disengaged. The commands of the run are logged, so
/// a Session the GUI rebuilds and fast-forwards (Apply) replays the operator's input.
#include <cstdint>
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"
#include "teleop/virtual_stylus/input_state.h"

namespace teleop::vstylus {

/// Validated parameters of the virtual stylus.
struct Params {
  Vec3 start = Vec3::Zero();                ///< start (and headless hold) position, H_b (m)
  Vec3 workspace = Vec3(0.16, 0.12, 0.07);  ///< box extents around `start` (Touch-like, m)
  double max_speed = 0.3;                   ///< speed limit of the stylus (m/s)
  double smoothing = 0.02;                  ///< time constant of the target filter (s; 0 off)
  double force_limit = 3.3;                 ///< force_limit() (N): feedback clamps to it
  double normal_step = 0.002;               ///< pad: metres per wheel notch / key press
};

/// The parameter table (one source for validation, docs and the GUI editors), bound to Params,
/// whose initialisers are the defaults.
ParamTable param_table();
/// Identity (plugin.json) and the parameter table.
BlockInfo block_info();

/// The Device. read()/write()/force_limit() are noexcept and never allocate, lock, log or throw.
class VirtualStylus final : public Device {
 public:
  /// `state` is shared with the pad (and with later devices of the same plugin object).
  VirtualStylus(const Params& p, int rate_hz, std::shared_ptr<InputState> state);
  ~VirtualStylus() override;

  void read(std::int64_t tick, DeviceSample& out) noexcept override;
  void write(const Vec3& force) noexcept override;
  double force_limit() const noexcept override { return p_.force_limit; }

  /// Current stylus position (H_b).
  const Vec3& position() const noexcept { return pos_; }

 private:
  Vec3 clamp_box(const Vec3& v) const noexcept;

  Params p_;
  double dt_;
  double alpha_;  ///< smoothing gain per tick, 1 - exp(-dt / smoothing)
  std::shared_ptr<InputState> state_;
  Vec3 pos_;       ///< stylus position (rate-limited)
  Vec3 filtered_;  ///< smoothed target
  /// The command for `tick`: replayed from the log while this device re-runs ticks another live
  /// device already ran (a rebuilt Session being fast-forwarded), else the pad's, recorded.
  void next_command(std::int64_t tick) noexcept;

  PadCommand cmd_;
  bool engaged_ = false;
  std::int64_t last_tick_ = -1;
  bool replaying_ = false;     ///< decided at the first read()
  std::size_t replay_at_ = 0;  ///< next log entry to apply while replaying
};

/// Validates `values`, publishes the pad configuration into `state` and builds the device.
/// Throws ConfigError "device.virtual_stylus: ..." for bad values.
std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext& ctx,
                                      std::shared_ptr<InputState> state);

}  // namespace teleop::vstylus
