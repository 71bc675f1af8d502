#pragma once
/// \file `device_replay`: plays back a recorded stylus stream (CSV or HDF5 episode) as a Device.
/// Samples between rows are held (zero-order hold), never interpolated: the device reports what
/// was recorded. CSV format: header `t,x,y,z,qx,qy,qz,qw` (s, m, unit quaternion, device base
/// frame), strictly increasing t; the device is engaged from `engage_at` seconds on. A `file`
/// ending in `.h5`/`.hdf5` is an episode (docs/recording.md): `/raw/t` and `/raw/stylus`, plus
/// `/raw/stylus_q` (identity when absent), `/raw/engaged` (else `engage_at`) and `/raw/events`
/// (ticks flagged invalid_device_sample replay as invalid samples) when present.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"

namespace teleop::replay {

/// One recorded stylus sample.
struct StylusRow {
  double t = 0.0;
  Pose pose;
  std::int8_t engaged = -1;  ///< recorded clutch state; -1: unknown (use `engage_at`)
  bool valid = true;         ///< false: the recorded device had no valid sample at this row
};

/// Parses a stylus CSV. Throws ConfigError naming the file, the line and the column on any
/// malformed, non-finite, out-of-order or non-unit row.
std::vector<StylusRow> read_stylus_csv(const std::string& path);
/// Same, from text (`name` is used in error messages).
std::vector<StylusRow> parse_stylus_csv(const std::string& text, const std::string& name);

/// Reads the stylus stream of an HDF5 episode. Throws ConfigError naming the file and the
/// dataset (missing, wrong shape, unreadable, non-finite, out of order, non-unit quaternion).
std::vector<StylusRow> read_stylus_h5(const std::string& path);

/// Identity (plugin.json) and parameters of the replay device.
BlockInfo block_info();
/// Builds the device; reads the file (throws ConfigError).
std::unique_ptr<Device> make_device(const ParamValues& values, const BlockContext& ctx);

}  // namespace teleop::replay
