#pragma once
/// \file `device_replay`: plays back a recorded stylus stream (CSV) as a Device. Samples between
/// rows are held (zero-order hold), never interpolated: the device reports what was recorded.
/// CSV format: header `t,x,y,z,qx,qy,qz,qw` (s, m, unit quaternion, device base frame),
/// strictly increasing t. The device is engaged from `engage_at` seconds on.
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
};

/// Parses a stylus CSV. Throws ConfigError naming the file, the line and the column on any
/// malformed, non-finite, out-of-order or non-unit row.
std::vector<StylusRow> read_stylus_csv(const std::string& path);
/// Same, from text (`name` is used in error messages).
std::vector<StylusRow> parse_stylus_csv(const std::string& text, const std::string& name);

/// Identity and parameters of the replay device.
BlockInfo block_info();
/// Builds the device; reads the file (throws ConfigError).
std::unique_ptr<Device> make_device(const ParamValues& values, const BlockContext& ctx);

}  // namespace teleop::replay
