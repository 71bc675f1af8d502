#pragma once
/// \file Moves log formatting and disk writes off the loop thread: the loop pushes TickRecords
/// into an SPSC ring, a writer thread drains it into a RunWriter. Nothing is ever dropped: when
/// the ring is full (only when running faster than the disk, i.e. headless) the loop waits.
#include <atomic>
#include <thread>

#include "teleop/core/spsc_ring.h"
#include "teleop/engine/run_writer.h"

namespace teleop {

/// Background writer of one run's records.
class AsyncRunWriter {
 public:
  /// Starts the writer thread; `writer` must outlive this object.
  explicit AsyncRunWriter(RunWriter& writer);
  /// Drains and joins (if close() was not called).
  ~AsyncRunWriter();
  AsyncRunWriter(const AsyncRunWriter&) = delete;
  AsyncRunWriter& operator=(const AsyncRunWriter&) = delete;

  /// Queues one record (loop thread). Never allocates; waits only if the ring is full.
  void push(const TickRecord& r) noexcept;
  /// Writes everything queued and stops the thread.
  void close();
  /// Times push() found the ring full and had to wait.
  long long waits() const noexcept { return waits_; }

 private:
  void drain_loop();

  RunWriter& writer_;
  SpscRing<TickRecord, 4096> ring_;
  std::atomic<bool> closing_{false};
  long long waits_ = 0;
  std::thread thread_;
};

}  // namespace teleop
