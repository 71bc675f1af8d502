#include "teleop/replay/replay_device.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace teleop::replay {

namespace {

constexpr const char* kHeader = "t,x,y,z,qx,qy,qz,qw";
constexpr const char* kColumns[] = {"t", "x", "y", "z", "qx", "qy", "qz", "qw"};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

class ReplayDevice final : public Device {
 public:
  ReplayDevice(std::vector<StylusRow> rows, double engage_at, int rate_hz)
      : rows_(std::move(rows)), engage_at_(engage_at), rate_hz_(rate_hz) {}

  void read(std::int64_t tick, DeviceSample& out) noexcept override {
    const double t = static_cast<double>(tick) / rate_hz_;
    while (next_ < rows_.size() && rows_[next_].t <= t) ++next_;
    if (next_ == 0) {  // before the first recorded sample
      out.valid = false;
      out.engaged = false;
      return;
    }
    out.stylus = rows_[next_ - 1].pose;
    out.valid = true;
    out.engaged = t >= engage_at_;
  }
  void write(const Vec3&) noexcept override {}  // a recording cannot feel the force

 private:
  std::vector<StylusRow> rows_;
  double engage_at_;
  int rate_hz_;
  size_t next_ = 0;
};

}  // namespace

std::vector<StylusRow> parse_stylus_csv(const std::string& text, const std::string& name) {
  std::vector<StylusRow> rows;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  auto fail = [&](const std::string& msg) {
    throw ConfigError(name + ":" + std::to_string(lineno) + ": " + msg);
  };
  while (std::getline(in, line)) {
    ++lineno;
    line = trim(line);
    if (lineno == 1) {
      if (line != kHeader) fail(std::string("expected the header '") + kHeader + "', got '" + line + "'");
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    double v[8];
    size_t pos = 0;
    for (int c = 0; c < 8; ++c) {
      size_t end = line.find(',', pos);
      if (c < 7 && end == std::string::npos) fail("expected 8 columns, got " + std::to_string(c + 1));
      if (c == 7) {
        if (end != std::string::npos) fail("expected 8 columns, got more");
        end = line.size();
      }
      const std::string cell = trim(line.substr(pos, end - pos));
      const char* b = cell.data();
      auto [ptr, ec] = std::from_chars(b, b + cell.size(), v[c]);
      if (ec != std::errc() || ptr != b + cell.size() || cell.empty() || !std::isfinite(v[c])) {
        fail(std::string("column '") + kColumns[c] + "': expected a finite number, got '" + cell + "'");
      }
      pos = end + 1;
    }
    if (!rows.empty() && !(v[0] > rows.back().t)) fail("column 't': times must increase strictly");
    Quat q(v[7], v[4], v[5], v[6]);
    const double n = q.norm();
    if (std::abs(n - 1.0) > 1e-3) fail("quaternion (qx, qy, qz, qw) is not unit length (norm " + std::to_string(n) + ")");
    q.normalize();
    rows.push_back({v[0], Pose{Vec3(v[1], v[2], v[3]), q}});
  }
  if (lineno == 0) throw ConfigError(name + ": empty file (expected the header '" + std::string(kHeader) + "')");
  if (rows.empty()) throw ConfigError(name + ": no samples after the header");
  return rows;
}

std::vector<StylusRow> read_stylus_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the stylus file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_stylus_csv(ss.str(), path);
}

BlockInfo block_info() {
  BlockInfo info;
  info.id = "replay";
  info.kind = BlockKind::kDevice;
  info.version = "1.0.0";
  info.description = "Plays back a recorded stylus stream (CSV t,x,y,z,qx,qy,qz,qw), sample-and-hold";
  info.params = {
      path_param("file", "", "stylus CSV recording; relative paths resolve against the scenario"),
      scalar_param("engage_at", "s", 0.0, 0.0, 86400.0, "time from which teleoperation is engaged"),
  };
  return info;
}

std::unique_ptr<Device> make_device(const ParamValues& values, const BlockContext& ctx) {
  const std::string& file = values.text("file");
  if (file.empty()) throw ConfigError("device.file: a stylus CSV file is required");
  return std::make_unique<ReplayDevice>(read_stylus_csv(file), values.scalar("engage_at"), ctx.rate_hz);
}

}  // namespace teleop::replay
