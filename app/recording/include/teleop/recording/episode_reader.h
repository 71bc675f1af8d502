#pragma once
/// \file Reads an HDF5 episode (docs/recording.md) back into TickRecords, for the GUI's episode
/// timeline: row i of `/raw/` becomes a TickRecord, completed with the joints, orientations and
/// wrist torque of the ACT row at or before it (those are only recorded at the record rate).
/// Camera frames are read on demand. Qt-free.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "teleop/engine/tick_fields.h"
#include "teleop/engine/tick_record.h"
#include "teleop/recording/h5.h"

namespace teleop::recording {

/// One episode file, opened read-only and read into memory (except the camera frames).
class EpisodeReader {
 public:
  /// Opens `path` and reads `/raw/` and the ACT datasets. Throws ConfigError naming the file and
  /// the dataset ("ep.h5: dataset '/raw/p_h' is missing") when the episode is unreadable.
  explicit EpisodeReader(const std::string& path);

  const std::string& path() const { return path_; }
  /// Rows of `/raw/` (ticks recorded).
  size_t size() const { return raw_t_.size(); }
  /// Time of raw row `i` (s).
  double time(size_t i) const { return raw_t_[i]; }
  /// Last raw row with time <= t (0 when t is before the first row).
  size_t index_at(double t) const;
  /// Raw row `i` as a TickRecord (joints, q_ee, q_c and m_ee from act_row(i)).
  TickRecord record(size_t i) const;
  /// The ACT row at or before raw row `i` (by tick), or -1 when there is none.
  long long act_row(size_t i) const;
  /// Rows of the ACT datasets.
  size_t act_rows() const { return act_tick_.size(); }

  /// Root attributes.
  const std::string& scenario_yaml() const { return scenario_yaml_; }
  const std::string& scenario_name() const { return scenario_name_; }
  int rate_hz() const { return rate_hz_; }
  double record_rate_hz() const { return record_rate_hz_; }
  /// True when the recording finished normally (`complete` attribute).
  bool complete() const { return complete_; }

  /// Names of the cameras under `/observations/images` (sorted).
  const std::vector<std::string>& cameras() const { return cameras_; }
  /// Size of a camera's frames; {0, 0} for an unknown camera.
  std::pair<int, int> camera_size(const std::string& camera) const;  // {width, height}
  /// Frame `row` of `camera` as height x width x 3 RGB bytes. Throws ConfigError naming the file
  /// and the dataset when it is missing or `row` is out of range.
  std::vector<std::uint8_t> frame(const std::string& camera, size_t row) const;

 private:
  std::string path_;
  h5::Id file_;
  std::vector<double> raw_t_;
  std::vector<std::int64_t> raw_tick_;
  std::vector<std::pair<const TickField*, h5::Table>> raw_;  ///< per kInRaw field (tick_fields.h)
  std::vector<std::int64_t> act_tick_;
  h5::Table qpos_, ee_pose_, action_, ft_;
  bool qpos_is_joints_ = true;
  std::string scenario_yaml_, scenario_name_;
  int rate_hz_ = 1000;
  double record_rate_hz_ = 50.0;
  bool complete_ = false;
  std::vector<std::string> cameras_;
};

}  // namespace teleop::recording
