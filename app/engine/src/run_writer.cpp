#include "teleop/engine/run_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "teleop/engine/remote_link.h"

namespace fs = std::filesystem;

namespace teleop {

namespace {
constexpr size_t kBufferBytes = 1 << 20;

std::string join(const std::vector<std::string>& cols) {
  std::string s;
  for (const auto& c : cols) s += (s.empty() ? "" : ",") + c;
  return s;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

const char* event_name(std::uint32_t kind) {
  switch (kind) {
    case kEventWorkspaceLimit:
      return "workspace_limit";
    case kEventProtectiveStop:
      return "protective_stop";
    case kEventChalkBroken:
      return "chalk_broken";
    case kEventNonFinite:
      return "non_finite_command";
    case kEventSafetyStop:
      return "safety_stop";
    case kEventEngaged:
      return "engaged";
    case kEventSaturationOn:
      return "saturation_on";
    case kEventInvalidSample:
      return "invalid_device_sample";
    case kEventDeviceFault:
      return "device_fault";
    case kEventCommandRejected:
      return "command_rejected";
    case kEventPoseLimited:
      return "pose_limited";
    case kEventForceLimited:
      return "force_limited";
    case kEventSafetyReset:
      return "safety_reset";
    case kEventFaultStart:
      return "fault_start";
    case kEventFaultEnd:
      return "fault_end";
    case kEventAligned:
      return "aligned";
    case kEventTeleopSettings:
      return "teleop_settings";
    default:
      return link_event_name(kind) ? link_event_name(kind) : "event";
  }
}

// The specific check (safety events) or fault (fault events) of an event, "" when none.
const char* event_detail(const SessionEventRecord& e) {
  if (e.kind == kEventFaultStart || e.kind == kEventFaultEnd)
    return e.detail < static_cast<int>(FaultKind::kCount)
               ? to_string(static_cast<FaultKind>(e.detail))
               : "?";
  if (e.detail == 0 || e.detail >= static_cast<int>(SafetyCheck::kCount)) return "";
  return to_string(static_cast<SafetyCheck>(e.detail));
}

const char* event_action(const SessionEventRecord& e) {
  if (e.kind == kEventFaultStart) return "fault injected (value: duration, s)";
  if (e.kind == kEventFaultEnd) return "injected fault ended";
  if (e.detail != 0 && e.detail < static_cast<int>(SafetyCheck::kCount))
    return safety_action(static_cast<SafetyCheck>(e.detail));
  switch (e.kind) {
    case kEventSafetyStop:
      return "protective hold, run ended";
    case kEventChalkBroken:
      return "run ended";
    case kEventWorkspaceLimit:
      return "command clamped";
    case kEventSaturationOn:
      return "reference saturated";
    case kEventAligned:
      return "following started (value: alignment angle, rad)";
    case kEventTeleopSettings:
      return "teleop modes changed at a tick boundary (value: motion scale)";
    case kEventLinkStale:
      return "zero force rendered, remote holds its reference";
    case kEventLinkStop:
      return "controlled stop, re-engage to resume";
    default:
      return "none";
  }
}
}  // namespace

const std::vector<std::string>& log_columns() {
  static const std::vector<std::string> cols = {
      "t",     "stylus_x", "stylus_y", "stylus_z", "p_h_x",         "p_h_y",   "p_h_z",  "p_d_x",
      "p_d_y", "p_d_z",    "p_c_x",    "p_c_y",    "p_c_z",         "p_ee_x",  "p_ee_y", "p_ee_z",
      "f_e_x", "f_e_y",    "f_e_z",    "f_ee_x",   "f_ee_y",        "f_ee_z",  "f_h_x",  "f_h_y",
      "f_h_z", "sat_x",    "sat_y",    "sat_z",    "contact_state", "engaged", "events"};
  return cols;
}

const std::vector<std::string>& log_columns(bool passivity) {
  static const std::vector<std::string> with = [] {
    std::vector<std::string> c = log_columns();
    for (const char* n : kPassivityColumns) c.emplace_back(n);
    return c;
  }();
  return passivity ? with : log_columns();
}

static bool passivity_on(const Scenario& s) {
  return s.passivity.contains("mode") && s.passivity.text("mode") != "off";
}

// A feedback with an energy tank (scenario D's bounded_wall) has a `tank.enabled` parameter;
// while it is on, the tank level is logged per tick as the last column, tank_J.
static bool tank_on(const Scenario& s) {
  const ParamValues& v = s.feedback.values;
  return v.contains("tank.enabled") && v.get("tank.enabled").type == ParamType::kBool &&
         v.flag("tank.enabled");
}

static std::string log_header(const Scenario& s) {
  std::string h = join(log_columns(passivity_on(s)));
  return tank_on(s) ? h + ",tank_J" : h;
}

CsvFile::CsvFile(const std::string& path, const std::string& header)
    : path_(path), buf_(kBufferBytes + 256) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  std::setvbuf(f_, nullptr, _IONBF, 0);  // we buffer ourselves; avoid a second copy
  std::memcpy(buf_.data(), header.data(), header.size());
  used_ = header.size();
  buf_[used_++] = '\n';
}

CsvFile::~CsvFile() {
  try {
    close();
  } catch (...) {  // destructor: the error was already reported by an explicit close()
  }
}

void CsvFile::flush_if_full() noexcept {
  if (used_ < kBufferBytes) return;
  if (std::fwrite(buf_.data(), 1, used_, f_) != used_) failed_ = true;
  used_ = 0;
}

size_t format_log_number(double x, char* out) noexcept {
  // Fixed point with 9 decimals (1 nm, 1 nN resolution), trailing zeros trimmed: exact for the
  // log's purpose and ~3x faster than shortest round-trip formatting. Magnitudes outside
  // [1e-9, 1e9) fall back to std::to_chars so nothing is ever truncated.
  const double ax = std::fabs(x);
  if (!(ax < 1e9)) {
    auto [p, ec] = std::to_chars(out, out + 32, x);
    return ec == std::errc() ? static_cast<size_t>(p - out) : 0;
  }
  long long n = std::llround(x * 1e9);
  char* p = out;
  if (n < 0) {
    *p++ = '-';
    n = -n;
  }
  const long long whole = n / 1000000000LL;
  long long frac = n % 1000000000LL;
  p = std::to_chars(p, out + 32, whole).ptr;
  if (frac != 0) {
    char digits[9];
    for (int i = 8; i >= 0; --i) {
      digits[i] = static_cast<char>('0' + frac % 10);
      frac /= 10;
    }
    int len = 9;
    while (digits[len - 1] == '0') --len;
    *p++ = '.';
    for (int i = 0; i < len; ++i) *p++ = digits[i];
  } else if (n == 0) {
    p = out;  // "-0" -> "0"
    *p++ = '0';
  }
  return static_cast<size_t>(p - out);
}

void CsvFile::number(double x, bool last) noexcept {
  used_ += format_log_number(x, buf_.data() + used_);
  buf_[used_++] = last ? '\n' : ',';
  flush_if_full();
}

void CsvFile::integer(long long x, bool last) noexcept {
  auto [ptr, ec] = std::to_chars(buf_.data() + used_, buf_.data() + buf_.size() - 1, x);
  used_ = ec == std::errc() ? static_cast<size_t>(ptr - buf_.data()) : used_;
  buf_[used_++] = last ? '\n' : ',';
  flush_if_full();
}

void CsvFile::close() {
  if (!f_) return;
  if (used_ && std::fwrite(buf_.data(), 1, used_, f_) != used_) failed_ = true;
  used_ = 0;
  if (std::fclose(f_) != 0) failed_ = true;
  f_ = nullptr;
  if (failed_) throw std::runtime_error(path_ + ": write failed (disk full?)");
}

RunWriter::RunWriter(const std::string& out_dir, const Scenario& scenario, LogOptions options)
    : dir_([&] {
        std::error_code ec;
        fs::create_directories(out_dir, ec);
        if (ec)
          throw std::runtime_error(out_dir + ": cannot create output directory: " + ec.message());
        return out_dir;
      }()),
      passivity_(passivity_on(scenario)),
      decimation_(std::max(1, options.decimation)),
      tank_(tank_on(scenario)),
      log_((fs::path(dir_) / "log.csv").string(), log_header(scenario)),
      trace_((fs::path(dir_) / "trace.csv").string(), "t,x,y,normal_force_N") {
  write_text(fs::path(dir_) / "scenario.resolved.yaml", to_yaml(scenario));
}

void RunWriter::add(const TickRecord& r) noexcept {
  handwriting_.add(r);
  if (sink_ != nullptr) sink_->add(r);
  if (ticks_++ % decimation_ != 0) return;
  log_.number(r.t);
  for (const V3* v : {&r.stylus, &r.p_h, &r.p_d, &r.p_c, &r.p_ee, &r.f_e, &r.f_ee, &r.f_h})
    for (double x : *v) log_.number(x);
  for (auto s : r.sat) log_.integer(s);
  log_.integer(r.contact_state);
  log_.integer(r.engaged);
  log_.integer(r.events, !passivity_ && !tank_);
  if (passivity_) {
    for (double x : {r.e_in, r.e_out, r.e_obs, r.e_diss, r.alpha, r.e_obs_remote}) log_.number(x);
    log_.number(r.e_diss_remote, !tank_);
  }
  if (tank_) log_.number(r.tank_J, true);
  if (r.normal_force > kTraceForceThreshold) {
    trace_.number(r.t);
    trace_.number(r.tip_surface[0]);
    trace_.number(r.tip_surface[1]);
    trace_.number(r.normal_force, true);
  }
}

std::string metrics_json(const Session& session, double wall_seconds,
                         const HandwritingSummary* hw) {
  const MetricsSummary m = session.metrics().summary();
  const double sim = static_cast<double>(session.ticks_done()) / session.scenario().rate_hz;
  std::string s = "{\n";
  auto field = [&s](const char* k, const std::string& v, bool last = false) {
    s += "  \"" + std::string(k) + "\": " + v + (last ? "\n" : ",\n");
  };
  auto num = [](double x) { return std::isfinite(x) ? format_double(x) : std::string("null"); };
  field("scenario", json_string(session.scenario().name));
  field("outcome", json_string(to_string(session.outcome())));
  field("seed", std::to_string(session.scenario().seed));
  field("sim_seconds", num(sim));
  field("wall_seconds", num(wall_seconds));
  field("real_time_factor", num(wall_seconds > 0 ? sim / wall_seconds : 0.0));
  field("ticks", std::to_string(session.ticks_done()));
  field("contact_samples", std::to_string(m.contact_samples));
  field("mean_force_N", num(m.mean_force_N));
  field("peak_force_N", num(m.peak_force_N));
  field("md_N", num(m.md_N));
  field("delta_fmax_N", num(m.delta_fmax_N));
  field("execution_mean_force_N", num(m.execution_mean_force_N));
  field("execution_md_N", num(m.execution_md_N));
  field("human_mean_N", num(session.metrics().config().human_mean_N));
  field("human_peak_N", num(session.metrics().config().human_peak_N));
  field("max_force_norm_N", num(m.max_force_norm_N));
  field("max_rendered_force_N", num(m.max_rendered_N));
  field("mean_rendered_force_in_contact_N", num(m.mean_rendered_contact_N));
  field("saturation_activations", std::to_string(m.saturation_activations));
  if (session.passivity_params().mode != Passivity::Mode::kOff) {
    const PassivitySummary& ps = session.passivity_summary();
    field("passivity_mode", json_string(Passivity::to_string(session.passivity_params().mode)));
    field("passivity_min_E_obs_J", num(ps.min_e_obs));
    field("passivity_E_diss_J", num(ps.e_diss));
    field("passivity_E_in_J", num(session.passivity_state().e_in));
    field("passivity_E_out_J", num(session.passivity_state().e_out));
    field("passivity_min_E_obs_remote_J", num(ps.min_e_obs_remote));
    field("passivity_E_diss_remote_J", num(ps.e_diss_remote));
  }
  if (std::isfinite(session.tank_energy())) {  // the feedback's energy tank (scenario D)
    field("tank_min_J", num(session.tank_min_energy()));
    field("tank_final_J", num(session.tank_energy()));
  }
  if (hw != nullptr && hw->available) {
    field("hw_intended_strokes", std::to_string(hw->intended_strokes));
    field("hw_written_segments", std::to_string(hw->written_segments));
    field("hw_stroke_breaks", std::to_string(hw->stroke_breaks));
    field("hw_rms_distance_m", num(hw->rms_distance_m));
    field("hw_coverage", num(hw->coverage));
    field("hw_height_width_ratio", num(hw->height_width_ratio));
    field("hw_intended_height_width_ratio", num(hw->intended_height_width_ratio));
  }
  if (!session.device_traits().empty()) {  // the operator of this trial
    std::string t = "{";
    for (const DeviceTrait& d : session.device_traits())
      t += (t.size() > 1 ? ", " : "") + json_string(d.name) + ": " + num(d.value);
    field("traits", t + "}");
  }
  field("events", std::to_string(session.event_count() + session.events_dropped()), true);
  return s + "}\n";
}

void RunWriter::annotate(const std::string& key, const std::string& text) {
  notes_.emplace_back(key, text);
}

void RunWriter::finish(const Session& session, double wall_seconds) {
  log_.close();
  trace_.close();
  std::string events;
  for (const auto& [key, text] : notes_) {
    events += "{\"t\": 0, \"tick\": 0, \"kind\": " + json_string(key) +
              ", \"value\": 0, \"action\": " + json_string(text) + "}\n";
  }
  const double dt = 1.0 / session.scenario().rate_hz;
  for (int i = 0; i < session.event_count(); ++i) {
    const SessionEventRecord& e = session.event(i);
    events +=
        "{\"t\": " + format_double(static_cast<double>(e.tick) * dt) +
        ", \"tick\": " + std::to_string(e.tick) + ", \"kind\": " + json_string(event_name(e.kind)) +
        ", \"check\": " + json_string(event_detail(e)) + ", \"value\": " + format_double(e.value) +
        ", \"action\": " + json_string(event_action(e));
    const std::string text = session.event_text(i);
    if (!text.empty()) events += ", \"message\": " + json_string(text);
    events += "}\n";
  }
  if (session.events_dropped() > 0) {
    events +=
        "{\"kind\": \"events_dropped\", \"value\": " + std::to_string(session.events_dropped()) +
        "}\n";
  }
  write_text(fs::path(dir_) / "events.jsonl", events);
  const HandwritingSummary hw = handwriting_.summarize(
      session.intended_strokes(), session.mapping_params(), session.mapping_state());
  std::string metrics = metrics_json(session, wall_seconds, &hw);
  std::string notes;
  for (const auto& [key, text] : notes_)
    notes += "  " + json_string(key) + ": " + json_string(text) + ",\n";
  metrics.insert(metrics.rfind("  \"events\": "), notes);
  write_text(fs::path(dir_) / "metrics.json", metrics);
}

}  // namespace teleop
