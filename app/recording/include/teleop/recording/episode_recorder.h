#pragma once
/// \file The HDF5 episode recorder (docs/recording.md): one file per run in the ALOHA/ACT layout
/// (`/observations/{qpos,qvel,effort,ee_pose,ft_wrench}`, `/action`, root attribute `sim`) at a
/// decimated rate, plus every tick under `/raw/`. It is a TickSink: it runs on the run writer's
/// thread, never on the loop thread. Rows are buffered one chunk at a time and the file is
/// flushed (H5Fflush) at least once per second of wall time, so a killed run leaves a file that
/// opens and holds everything up to the last flush.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "teleop/engine/run_writer.h"
#include "teleop/engine/tick_record.h"

namespace teleop::recording {

/// Default decimated rate of the ACT datasets (Hz).
inline constexpr double kDefaultRecordRateHz = 50.0;

/// One camera of `/observations/images/<name>`: frames of height x width x 3 (RGB, uint8).
struct CameraInfo {
  std::string name;  ///< dataset name, e.g. "view"
  int width = 320;
  int height = 240;
  std::string description;  ///< the `description` attribute (where the frames come from)
};

/// What the recorder writes as root attributes.
struct EpisodeInfo {
  std::string scenario_name;
  std::string scenario_yaml;  ///< teleop::to_yaml of the resolved scenario
  std::uint64_t seed = 1;
  int rate_hz = 1000;                            ///< control rate (the /raw/ rate)
  double record_rate_hz = kDefaultRecordRateHz;  ///< ACT rate; must divide rate_hz
  std::string console_version;
  bool sim = true;  ///< the remote is a simulation
  /// Plugin of each section: {"device", "replay 1.0.0"}, ...
  std::vector<std::pair<std::string, std::string>> plugins;
  /// Extra string attributes (e.g. "operator_side": "open loop replay of ep.h5").
  std::vector<std::pair<std::string, std::string>> attributes;
  double flush_interval_s = 1.0;  ///< wall time between H5Fflush calls
  /// Cameras: one frame per ACT row each, given with add_frame() after the row's tick.
  std::vector<CameraInfo> cameras;
};

/// Ticks between two ACT rows: rate_hz / record_rate_hz. Throws std::invalid_argument with a
/// user message when the record rate is not a positive divisor of the control rate.
int decimation(int rate_hz, double record_rate_hz);

/// Writes one episode file.
class EpisodeRecorder final : public TickSink {
 public:
  /// Creates `path` (truncating it) with the /raw/ datasets and the root attributes. Throws
  /// std::runtime_error naming the file.
  EpisodeRecorder(const std::string& path, const EpisodeInfo& info);
  ~EpisodeRecorder() override;
  EpisodeRecorder(const EpisodeRecorder&) = delete;
  EpisodeRecorder& operator=(const EpisodeRecorder&) = delete;

  /// Appends one tick (writer thread); creates the ACT datasets on the first tick (when the
  /// joint count is known). Never throws: an HDF5 failure is remembered and reported by finish().
  void add(const TickRecord& r) noexcept override;
  /// Appends the frame of the latest ACT row for camera `camera` (index into
  /// EpisodeInfo::cameras): `rgb` holds height x width x 3 bytes, or is nullptr to repeat the
  /// previous frame (black before the first) when the GUI could not render this row (counted in
  /// the dataset's `repeated_frames` attribute). `source_tick` is the tick the frame shows.
  /// Frames beyond the ACT row count are ignored. Never throws (errors as for add()).
  void add_frame(size_t camera, const std::uint8_t* rgb, std::int64_t source_tick) noexcept;
  /// Writes what is buffered, the final attributes (`outcome`, `complete` = true, `ticks`) and
  /// closes the file. Throws std::runtime_error naming the file on any earlier write error.
  void finish(const std::string& outcome);

  /// H5Fflush calls so far.
  long long flushes() const noexcept { return flushes_; }
  /// Rows written at the full rate and at the record rate.
  long long raw_rows() const noexcept { return raw_rows_; }
  long long act_rows() const noexcept { return act_rows_; }
  const std::string& path() const noexcept { return path_; }
  /// Frames written for `camera` so far, and how many of them repeat the previous one.
  long long frames(size_t camera) const noexcept;
  long long repeated_frames(size_t camera) const noexcept;

  struct Impl;  ///< HDF5 handles and row buffers (episode_recorder.cpp)

 private:
  void flush() noexcept;
  void maybe_flush() noexcept;  // periodic flush, only when every camera has its frame

  std::string path_;
  std::unique_ptr<Impl> impl_;
  int decimation_ = 20;
  double record_rate_hz_ = kDefaultRecordRateHz;
  std::chrono::steady_clock::duration flush_interval_;
  std::chrono::steady_clock::time_point last_flush_;
  long long flushes_ = 0;
  long long raw_rows_ = 0;
  long long act_rows_ = 0;
  const char* error_ = nullptr;
};

}  // namespace teleop::recording
