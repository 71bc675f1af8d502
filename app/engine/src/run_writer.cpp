#include "teleop/engine/run_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "teleop/engine/remote_link.h"
#include "teleop/engine/tick_fields.h"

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
    case kEventParamsRetuned:
      return "params_retuned";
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
    case kEventParamsRetuned:
      return "live parameters changed at a tick boundary, state kept (value: keys changed)";
    case kEventLinkStale:
      return "zero force rendered, remote holds its reference";
    case kEventLinkStop:
      return "controlled stop, re-engage to resume";
    default:
      return "none";
  }
}
}  // namespace

std::vector<std::string> log_columns(bool passivity, bool tank) {
  std::vector<std::string> cols;
  for (const TickField& f : tick_fields()) {
    if (!f.in(kInLog) && !(passivity && f.in(kInLogPassivity)) && !(tank && f.in(kInLogTank)))
      continue;
    for (std::string& c : log_column_names(f)) cols.push_back(std::move(c));
  }
  return cols;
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

// The log.csv cells of one row: every component of the fields log_columns() names, in order.
static std::vector<RunWriter::LogCell> log_cells(bool passivity, bool tank) {
  std::vector<RunWriter::LogCell> cells;
  for (const TickField& f : tick_fields()) {
    if (!f.in(kInLog) && !(passivity && f.in(kInLogPassivity)) && !(tank && f.in(kInLogTank)))
      continue;
    for (size_t c = 0; c < f.count; ++c) cells.push_back({&f, c});
  }
  return cells;
}

std::string json_quote(const std::string& s, bool short_newline) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (c == '\n' && short_newline) {
      o += "\\n";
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
      decimation_(std::max(1, options.decimation)),
      cells_(log_cells(passivity_on(scenario), tank_on(scenario))),
      log_((fs::path(dir_) / "log.csv").string(),
           join(log_columns(passivity_on(scenario), tank_on(scenario)))),
      trace_((fs::path(dir_) / "trace.csv").string(), "t,x,y,normal_force_N") {
  write_text(fs::path(dir_) / "scenario.resolved.yaml", to_yaml(scenario));
}

void RunWriter::add(const TickRecord& r) noexcept {
  handwriting_.add(r);
  if (sink_ != nullptr) sink_->add(r);
  if (ticks_++ % decimation_ != 0) return;
  for (size_t i = 0; i < cells_.size(); ++i) {
    const LogCell& cell = cells_[i];
    const double x = tick_value(r, *cell.field, cell.component);
    const bool last = i + 1 == cells_.size();
    if (cell.field->type == FieldType::kF64)
      log_.number(x, last);
    else
      log_.integer(static_cast<long long>(x), last);
  }
  if (r.normal_force > kTraceForceThreshold) {
    trace_.number(r.t);
    trace_.number(r.tip_surface[0]);
    trace_.number(r.tip_surface[1]);
    trace_.number(r.normal_force, true);
  }
}

RunMetrics run_metrics(const Session& session, double wall_seconds, const HandwritingSummary* hw) {
  const MetricsSummary m = session.metrics().summary();
  const double sim = static_cast<double>(session.ticks_done()) / session.scenario().rate_hz;
  RunMetrics out;
  auto text = [&out](const char* k, const std::string& v) {
    out.push_back({k, json_quote(v), std::nullopt, false, {}});
  };
  auto num = [&out](const char* k, double x) { out.push_back(metric_number(k, x)); };
  auto count = [&out](const char* k, long long n) {
    out.push_back({k, std::to_string(n), static_cast<double>(n), true, {}});
  };
  text("scenario", session.scenario().name);
  text("outcome", to_string(session.outcome()));
  out.push_back({"seed",
                 std::to_string(session.scenario().seed),
                 static_cast<double>(session.scenario().seed),
                 true,
                 {}});
  num("sim_seconds", sim);
  num("wall_seconds", wall_seconds);
  num("real_time_factor", wall_seconds > 0 ? sim / wall_seconds : 0.0);
  count("ticks", session.ticks_done());
  count("contact_samples", m.contact_samples);
  num("mean_force_N", m.mean_force_N);
  num("peak_force_N", m.peak_force_N);
  num("md_N", m.md_N);
  num("delta_fmax_N", m.delta_fmax_N);
  num("execution_mean_force_N", m.execution_mean_force_N);
  num("execution_md_N", m.execution_md_N);
  num("human_mean_N", session.metrics().config().human_mean_N);
  num("human_peak_N", session.metrics().config().human_peak_N);
  num("max_force_norm_N", m.max_force_norm_N);
  num("max_rendered_force_N", m.max_rendered_N);
  num("mean_rendered_force_in_contact_N", m.mean_rendered_contact_N);
  count("saturation_activations", m.saturation_activations);
  if (session.passivity_params().mode != Passivity::Mode::kOff) {
    const PassivitySummary& ps = session.passivity_summary();
    text("passivity_mode", Passivity::to_string(session.passivity_params().mode));
    num("passivity_min_E_obs_J", ps.min_e_obs);
    num("passivity_E_diss_J", ps.e_diss);
    num("passivity_E_in_J", session.passivity_state().e_in);
    num("passivity_E_out_J", session.passivity_state().e_out);
    num("passivity_min_E_obs_remote_J", ps.min_e_obs_remote);
    num("passivity_E_diss_remote_J", ps.e_diss_remote);
  }
  if (std::isfinite(session.tank_energy())) {  // the feedback's energy tank (scenario D)
    num("tank_min_J", session.tank_min_energy());
    num("tank_final_J", session.tank_energy());
  }
  if (hw != nullptr && hw->available) {
    count("hw_intended_strokes", hw->intended_strokes);
    count("hw_written_segments", hw->written_segments);
    count("hw_stroke_breaks", hw->stroke_breaks);
    num("hw_rms_distance_m", hw->rms_distance_m);
    num("hw_coverage", hw->coverage);
    num("hw_height_width_ratio", hw->height_width_ratio);
    num("hw_intended_height_width_ratio", hw->intended_height_width_ratio);
  }
  if (!session.device_traits().empty()) {  // the operator of this trial
    RunMetric traits{"traits", "{", std::nullopt, false, {}};
    for (const DeviceTrait& d : session.device_traits()) {
      traits.members.push_back(metric_number(d.name, d.value));
      traits.json += (traits.json.size() > 1 ? ", " : "") + json_quote(d.name) + ": " +
                     traits.members.back().json;
    }
    traits.json += "}";
    out.push_back(std::move(traits));
  }
  count("events", session.event_count() + session.events_dropped());
  return out;
}

RunMetric metric_number(const std::string& key, double x) {
  if (!std::isfinite(x)) return {key, "null", std::nullopt, true, {}};
  return {key, format_double(x), x, true, {}};
}

std::string metrics_json(const RunMetrics& metrics) {
  std::string s = "{\n";
  for (size_t i = 0; i < metrics.size(); ++i) {
    s += "  " + json_quote(metrics[i].key) + ": " + metrics[i].json +
         (i + 1 == metrics.size() ? "\n" : ",\n");
  }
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
    events += "{\"t\": 0, \"tick\": 0, \"kind\": " + json_quote(key) +
              ", \"value\": 0, \"action\": " + json_quote(text) + "}\n";
  }
  const double dt = 1.0 / session.scenario().rate_hz;
  for (int i = 0; i < session.event_count(); ++i) {
    const SessionEventRecord& e = session.event(i);
    events +=
        "{\"t\": " + format_double(static_cast<double>(e.tick) * dt) +
        ", \"tick\": " + std::to_string(e.tick) + ", \"kind\": " + json_quote(event_name(e.kind)) +
        ", \"check\": " + json_quote(event_detail(e)) + ", \"value\": " + format_double(e.value) +
        ", \"action\": " + json_quote(event_action(e));
    const std::string text = session.event_text(i);
    if (!text.empty()) events += ", \"message\": " + json_quote(text);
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
  metrics_ = run_metrics(session, wall_seconds, &hw);
  auto at = metrics_.end() - 1;  // the notes go before the last entry, "events"
  for (const auto& [key, text] : notes_)
    at = metrics_.insert(at, RunMetric{key, json_quote(text), std::nullopt, false, {}}) + 1;
  write_text(fs::path(dir_) / "metrics.json", metrics_json(metrics_));
}

}  // namespace teleop
