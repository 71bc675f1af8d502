#pragma once
/// \file The GUI's control-loop thread: runs a Session at its rate with RealTimePacer, never
/// waits on the GUI, publishes every TickRecord into an SPSC ring the GUI drains. Commands from
/// the GUI (start, pause, step, load, reconfigure) go through a mutex-protected queue that the
/// loop reads between ticks only, so Session::tick() is never interrupted.
#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "teleop/core/spsc_ring.h"
#include "teleop/engine/session.h"
#include "teleop/engine/tick_record.h"

namespace teleop::gui {

/// Ring between the loop (producer) and the GUI (consumer): 16 s at 1 kHz.
using TickRing = SpscRing<TickRecord, 16384>;

/// One measured loop period (real-time running only).
struct LoopSample {
  double t = 0.0;            ///< sim time of the tick (s)
  float period_us = 0.0f;    ///< wall-clock time since the previous tick (us)
  std::uint8_t overrun = 0;  ///< 1 when the pacer counted an overrun on this tick
};
/// Ring of loop periods (GUI drains it for the loop-period plot).
using LoopRing = SpscRing<LoopSample, 16384>;

/// Owns the loop thread and the Session running on it.
class LoopRunner {
 public:
  LoopRunner();
  ~LoopRunner();
  LoopRunner(const LoopRunner&) = delete;
  LoopRunner& operator=(const LoopRunner&) = delete;

  /// Replaces the session (the loop pauses; the ring is drained by the GUI as usual).
  void load(std::unique_ptr<Session> session);
  /// Replaces the session by `session` fast-forwarded (unpublished, free-running) to the tick
  /// the current one has reached, so sim time continues; keeps the running/paused state.
  void reconfigure(std::unique_ptr<Session> session);
  /// Starts (true) or pauses (false) real-time running.
  void set_running(bool running);
  /// Runs exactly one tick while paused.
  void step();
  /// Replaces the session's teleop modes at the next tick boundary (Session::set_teleop).
  void set_teleop(const TeleopModes::Params& p);
  /// Swaps a live parameter change in at the next tick boundary (Session::apply_retune); the
  /// replaced blocks are destroyed on the loop thread between ticks, like a replaced session.
  void retune(std::unique_ptr<Retune> r);
  /// Live retunes the session refused (its blocks did not fit: a programming error).
  int retunes_refused() const { return retunes_refused_.load(); }

  /// The published records (GUI thread pops).
  TickRing& ring() { return *ring_; }
  /// The measured loop periods (GUI thread pops).
  LoopRing& periods() { return *periods_; }

  // Statistics, written by the loop, read by anyone.
  bool running() const { return running_.load(); }
  double sim_time() const { return sim_time_.load(); }
  double loop_rate_hz() const { return rate_hz_.load(); }
  std::int64_t overruns() const { return overruns_.load(); }
  std::int64_t ticks() const { return ticks_.load(); }
  std::int64_t max_lateness_us() const { return max_late_us_.load(); }
  /// Outcome of the current session (as int(Outcome)).
  Outcome outcome() const { return static_cast<Outcome>(outcome_.load()); }
  /// Records dropped because the ring was full (the GUI fell behind by > 16 s).
  std::int64_t dropped() const { return dropped_.load(); }
  /// Bumped each time a session is loaded or reconfigured (GUI clears plots on load).
  int generation() const { return generation_.load(); }
  /// Scheduling note for the status bar ("SCHED_FIFO 80" or why not).
  std::string scheduling_note() const;

 private:
  enum class Cmd { kLoad, kReconfigure, kRun, kPause, kStep, kTeleop, kRetune, kQuit };
  struct Command {
    Cmd cmd;
    std::unique_ptr<Session> session;
    TeleopModes::Params teleop{};
    std::unique_ptr<Retune> retune{};
  };
  void push(Command c);
  void thread_main();
  bool handle(Command& c);  // false on quit
  void publish(const TickRecord& r);

  std::mutex mutex_;
  std::deque<Command> queue_;
  std::atomic<bool> has_cmd_{false};
  std::thread thread_;
  // On the heap: the rings are ~8 MB, more than a thread's stack (a LoopRunner on the stack).
  std::unique_ptr<TickRing> ring_ = std::make_unique<TickRing>();
  std::unique_ptr<LoopRing> periods_ = std::make_unique<LoopRing>();

  // Loop-thread-only state.
  std::unique_ptr<Session> session_;
  std::unique_ptr<RealTimePacer> pacer_;
  std::int64_t pace_tick_ = 0;
  std::int64_t overruns_base_ = 0;
  int pending_steps_ = 0;

  std::atomic<bool> running_{false};
  std::atomic<double> sim_time_{0.0};
  std::atomic<double> rate_hz_{0.0};
  std::atomic<std::int64_t> overruns_{0};
  std::atomic<std::int64_t> ticks_{0};
  std::atomic<std::int64_t> max_late_us_{0};
  std::atomic<std::int64_t> dropped_{0};
  std::atomic<int> outcome_{0};
  std::atomic<int> generation_{0};
  std::atomic<int> retunes_refused_{0};
  mutable std::mutex note_mutex_;
  std::string sched_note_;
};

/// Puts the calling thread on SCHED_FIFO `priority` and 1 ns timer slack; returns a note.
std::string make_realtime(int priority);

}  // namespace teleop::gui
