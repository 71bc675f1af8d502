#include "teleop/replay/replay_device.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "block_identity.h"
#include "teleop/core/param_fields.h"
#include "teleop/recording/h5.h"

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
    const StylusRow& row = rows_[next_ - 1];
    out.stylus = row.pose;
    out.valid = row.valid;
    out.engaged = row.engaged >= 0 ? row.engaged != 0 : t >= engage_at_;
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
      if (line != kHeader)
        fail(std::string("expected the header '") + kHeader + "', got '" + line + "'");
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    double v[8];
    size_t pos = 0;
    for (int c = 0; c < 8; ++c) {
      size_t end = line.find(',', pos);
      if (c < 7 && end == std::string::npos)
        fail("expected 8 columns, got " + std::to_string(c + 1));
      if (c == 7) {
        if (end != std::string::npos) fail("expected 8 columns, got more");
        end = line.size();
      }
      const std::string cell = trim(line.substr(pos, end - pos));
      const char* b = cell.data();
      auto [ptr, ec] = std::from_chars(b, b + cell.size(), v[c]);
      if (ec != std::errc() || ptr != b + cell.size() || cell.empty() || !std::isfinite(v[c])) {
        fail(std::string("column '") + kColumns[c] + "': expected a finite number, got '" + cell +
             "'");
      }
      pos = end + 1;
    }
    if (!rows.empty() && !(v[0] > rows.back().t)) fail("column 't': times must increase strictly");
    Quat q(v[7], v[4], v[5], v[6]);
    const double n = q.norm();
    if (std::abs(n - 1.0) > 1e-3)
      fail("quaternion (qx, qy, qz, qw) is not unit length (norm " + std::to_string(n) + ")");
    q.normalize();
    rows.push_back({v[0], Pose{Vec3(v[1], v[2], v[3]), q}});
  }
  if (lineno == 0)
    throw ConfigError(name + ": empty file (expected the header '" + std::string(kHeader) + "')");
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

std::vector<StylusRow> read_stylus_h5(const std::string& path) {
  constexpr std::uint32_t kInvalidSampleBit = 1u << 19;  // SessionEvent kEventInvalidSample
  h5::Id f = h5::open_read(path);
  const h5::Table t = h5::read_table(f.get(), path, "/raw/t", 1);
  const h5::Table p = h5::read_table(f.get(), path, "/raw/stylus", 3);
  auto optional = [&](const char* name, size_t cols) {
    h5::Table tab;
    if (h5::has_dataset(f.get(), name)) tab = h5::read_table(f.get(), path, name, cols);
    if (tab.rows != 0) h5::require_rows(tab, path, name, t.rows, "/raw/t");
    return tab;
  };
  const h5::Table q = optional("/raw/stylus_q", 4);
  const h5::Table engaged = optional("/raw/engaged", 1);
  const h5::Table events = optional("/raw/events", 1);
  h5::require_rows(p, path, "/raw/stylus", t.rows, "/raw/t");
  if (t.rows == 0) throw ConfigError(path + ": dataset '/raw/t' is empty (no samples)");
  std::vector<StylusRow> rows(t.rows);
  for (size_t i = 0; i < t.rows; ++i) {
    auto fail = [&](const std::string& name, const std::string& msg) {
      throw ConfigError(path + ": dataset '" + name + "' row " + std::to_string(i) + ": " + msg);
    };
    StylusRow& r = rows[i];
    r.t = t.at(i);
    if (!std::isfinite(r.t)) fail("/raw/t", "not a finite number");
    if (i > 0 && !(r.t > rows[i - 1].t)) fail("/raw/t", "times must increase strictly");
    r.pose.p = Vec3(p.at(i, 0), p.at(i, 1), p.at(i, 2));
    if (!r.pose.p.allFinite()) fail("/raw/stylus", "not finite");
    if (q.rows != 0) {
      // Kept bit for bit when already unit (a replay must reproduce the recorded run exactly).
      r.pose.q = Quat(q.at(i, 3), q.at(i, 0), q.at(i, 1), q.at(i, 2));
      const double n = r.pose.q.norm();
      if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-3) {
        fail("/raw/stylus_q", "quaternion (qx, qy, qz, qw) is not unit length");
      }
      if (std::abs(n - 1.0) > 1e-12) r.pose.q.normalize();
    }
    if (engaged.rows != 0) {
      if (!std::isfinite(engaged.at(i))) fail("/raw/engaged", "not a finite number");
      r.engaged = engaged.at(i) != 0.0 ? 1 : 0;
    }
    if (events.rows != 0) {
      const double e = events.at(i);  // event bits: an integer in [0, 2^32)
      if (!(e >= 0.0 && e < 4294967296.0) || e != std::floor(e)) {
        fail("/raw/events", "not an event bit set (an integer in [0, 2^32))");
      }
      r.valid = (static_cast<std::uint32_t>(e) & kInvalidSampleBit) == 0;
    }
  }
  return rows;
}

namespace {
bool is_episode(const std::string& file) {
  auto ends = [&](const std::string& s) {
    return file.size() >= s.size() && file.compare(file.size() - s.size(), s.size(), s) == 0;
  };
  return ends(".h5") || ends(".hdf5");
}

/// The block's parameters.
struct Settings {
  std::string file;
  double engage_at = 0.0;
};

ParamFields<Settings> fields() {
  return {
      path_field("file", &Settings::file,
                 "stylus CSV recording or HDF5 episode (.h5); relative paths resolve against the "
                 "scenario"),
      field("engage_at", "s", &Settings::engage_at, 0.0, 86400.0,
            "time from which teleoperation is engaged (an episode with /raw/engaged replays its "
            "recorded clutch instead)"),
  };
}
}  // namespace

BlockInfo block_info() { return declared_block_info(param_table(fields())); }

std::unique_ptr<Device> make_device(const ParamValues& values, const BlockContext& ctx) {
  // Before read_params(): its check of an empty path would say less.
  if (!values.contains("file") || values.text("file").empty())
    throw ConfigError("device.file: a stylus CSV file or HDF5 episode is required");
  const Settings s = read_params("device.replay", fields(), values);
  return std::make_unique<ReplayDevice>(
      is_episode(s.file) ? read_stylus_h5(s.file) : read_stylus_csv(s.file), s.engage_at,
      ctx.rate_hz);
}

}  // namespace teleop::replay
