#pragma once
/// \file The state the pad widget (GUI thread) and the virtual-stylus Device (loop thread) share.
/// Lock-free: three single-writer seqlocks of small PODs. Qt-free.
///
///   GUI  --PadCommand-->  Device     target position, engage button (written by the pad)
///   GUI <--StylusStatus-- Device     stylus position, rendered force, engaged (written by write())
///   GUI <--PadConfig----- factory    start, workspace, limits of the device last created
///
/// One InputState per plugin object: every Device the plugin creates uses it, so the pad keeps
/// driving the stylus when the GUI rebuilds the Session (parameter changes, reset, scenario load).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "teleop/core/seqlock.h"

namespace teleop::vstylus {

/// What the pad commands (device base frame H_b, metres).
struct PadCommand {
  double target[3] = {0, 0, 0};  ///< where the operator wants the stylus
  bool has_target = false;       ///< false until the pad moved once: the stylus holds its start
  bool engaged = false;          ///< the Engage (clutch) button
};

/// What the device reports back, once per tick from write().
struct StylusStatus {
  double stylus[3] = {0, 0, 0};  ///< stylus position after rate limit and workspace clamp (H_b)
  double force[3] = {0, 0, 0};   ///< force rendered this tick (H_b, N), clamped to force_limit
  double force_limit = 0.0;      ///< the device's force limit (N)
  std::int64_t tick = -1;        ///< tick of the last write (-1: no device ran yet)
  bool engaged = false;          ///< DeviceSample.engaged of that tick
};

/// Configuration of the most recently created device (for the pad's scales).
struct PadConfig {
  double start[3] = {0, 0, 0};               ///< start position (H_b, m)
  double workspace[3] = {0.16, 0.12, 0.07};  ///< box extents around the start (m)
  double force_limit = 3.3;                  ///< N
  double normal_step = 0.002;                ///< m per wheel notch or key press on the normal axis
  bool valid = false;                        ///< false until a device was created
};

/// One change of the pad's command, as the device read it at `tick`.
struct CommandChange {
  std::int64_t tick = 0;
  PadCommand command;
};

/// The commands of the current run, so that a Session rebuilt by the GUI (Apply), which is
/// fast-forwarded from t = 0 to the tick the old one reached, replays the operator's input instead
/// of the pad's current one: with unchanged parameters it continues exactly where the old one was.
/// Used by the devices only, on the loop thread (never by the pad). Preallocated; never grows.
struct CommandLog {
  static constexpr std::size_t kCapacity = 1u << 17;  ///< changes (~36 min of dragging at 60 Hz)
  /// kCapacity entries, allocated by the factory that creates the first device (not before: the
  /// plugin object, and so this state, exists in every process that loads the plugin).
  std::vector<CommandChange> changes;  ///< the first `size` entries are valid, ticks increasing
  std::size_t size = 0;
  std::int64_t last_tick = -1;  ///< last tick a live device read (the log covers 0..last_tick)
  bool overflow = false;        ///< full: later changes were not recorded
};

/// The shared state. Each seqlock has exactly one writer thread at a time.
struct InputState {
  Seqlock<PadCommand> command;       ///< written by the pad (GUI thread)
  Seqlock<StylusStatus> status;      ///< written by the Device on the loop thread
  Seqlock<PadConfig> config;         ///< written by the factory (the thread building the Session)
  std::atomic<int> live_devices{0};  ///< devices alive (created by the factory, destroyed anywhere)
  CommandLog log;                    ///< loop thread only (see CommandLog)
};

}  // namespace teleop::vstylus
