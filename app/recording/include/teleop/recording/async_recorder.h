#pragma once
/// \file An EpisodeRecorder on its own writer thread, fed by one producer thread (the GUI): tick
/// records and camera frames go through a mutex-protected queue, in order, so HDF5 and deflate
/// never run on the producer. The producer is not real time (the GUI thread drains copies of the
/// loop's records from the loop's SPSC ring), so a mutex is fine here. Qt-free.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "teleop/recording/episode_recorder.h"

namespace teleop::recording {

/// Records one episode in the background.
class AsyncEpisodeRecorder {
 public:
  /// Frames waiting in the queue beyond this many bytes are replaced by "repeat the previous
  /// frame" markers (counted by dropped_frames()), so a slow disk cannot exhaust memory.
  static constexpr std::size_t kMaxQueuedFrameBytes = 64u << 20;

  /// Creates the file (throws std::runtime_error naming it, as EpisodeRecorder) and starts the
  /// writer thread.
  AsyncEpisodeRecorder(const std::string& path, const EpisodeInfo& info);
  /// Finishes with outcome "abandoned" if finish() was not called (errors are swallowed).
  ~AsyncEpisodeRecorder();
  AsyncEpisodeRecorder(const AsyncEpisodeRecorder&) = delete;
  AsyncEpisodeRecorder& operator=(const AsyncEpisodeRecorder&) = delete;

  /// Queues one tick (producer thread).
  void push(const TickRecord& r);
  /// Queues the frame of the latest ACT row for `camera` (EpisodeRecorder::add_frame); an empty
  /// `rgb` repeats the previous frame.
  void push_frame(size_t camera, std::vector<std::uint8_t> rgb, std::int64_t source_tick);
  /// Writes everything queued, stops the thread, finalizes the file (EpisodeRecorder::finish).
  /// Throws std::runtime_error naming the file on a write error.
  void finish(const std::string& outcome);

  /// Counters (any thread).
  long long ticks() const;
  long long act_rows() const;
  long long frames(size_t camera) const;
  long long repeated_frames(size_t camera) const;
  long long dropped_frames() const;
  const std::string& path() const { return path_; }

 private:
  struct Item {
    bool frame = false;
    TickRecord record{};
    size_t camera = 0;
    std::int64_t tick = 0;
    std::vector<std::uint8_t> rgb;
  };
  void run();

  std::string path_;
  EpisodeRecorder rec_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Item> queue_;
  std::size_t queued_bytes_ = 0;
  bool closing_ = false;
  bool finished_ = false;
  long long dropped_ = 0;
  long long ticks_ = 0, act_rows_ = 0;
  std::vector<long long> frames_, repeated_;
  std::thread thread_;
};

}  // namespace teleop::recording
