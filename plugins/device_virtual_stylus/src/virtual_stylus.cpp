#include "teleop/virtual_stylus/virtual_stylus.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "block_identity.h"
#include "teleop/core/param_fields.h"

namespace teleop::vstylus {

namespace {
ParamFields<Params> fields() {
  return {
      field("start", "m", &Params::start, -10.0, 10.0,
            "Stylus start position in the device frame; headless runs (no pad) hold it"),
      field("workspace", "m", &Params::workspace, 0.001, 10.0,
            "Box (x, y, z extents) around the start the stylus stays in (default: a Touch)"),
      field("max_speed", "m/s", &Params::max_speed, 0.001, 10.0,
            "Speed limit of the stylus towards the pad's target: a mouse jump becomes a ramp at "
            "this speed"),
      field("smoothing", "s", &Params::smoothing, 0.0, 2.0,
            "Time constant of the first-order filter on the pad's target (0: none)"),
      field("force_limit", "N", &Params::force_limit, 0.0, 1e6,
            "Peak force the virtual device reports; feedback is clamped to it and the pad turns "
            "red near it"),
      field("normal_step", "m", &Params::normal_step, 1e-5, 0.1,
            "Pad: board-normal (z) step per mouse-wheel notch or PageUp/PageDown/W/S"),
  };
}
}  // namespace

ParamTable param_table() { return teleop::param_table(fields()); }

BlockInfo block_info() { return declared_block_info(param_table()); }

VirtualStylus::VirtualStylus(const Params& p, int rate_hz, std::shared_ptr<InputState> state)
    : p_(p),
      dt_(1.0 / rate_hz),
      alpha_(p.smoothing > 0.0 ? 1.0 - std::exp(-dt_ / p.smoothing) : 1.0),
      state_(std::move(state)),
      pos_(p.start),
      filtered_(p.start) {
  state_->live_devices.fetch_add(1);
}

VirtualStylus::~VirtualStylus() { state_->live_devices.fetch_sub(1); }

void VirtualStylus::next_command(std::int64_t tick) noexcept {
  CommandLog& log = state_->log;
  if (last_tick_ < 0) {
    // First tick. Another live device means the GUI is fast-forwarding a rebuilt Session while
    // the old one (which recorded the run) still exists: replay. Alone: a new run, a new log.
    replaying_ = state_->live_devices.load() > 1 && log.last_tick >= tick;
    replay_at_ = 0;
    if (!replaying_) {
      log.size = 0;
      log.last_tick = -1;
      log.overflow = false;
    }
  }
  if (replaying_ && tick <= log.last_tick) {
    while (replay_at_ < log.size && log.changes[replay_at_].tick <= tick) {
      cmd_ = log.changes[replay_at_++].command;
    }
    return;
  }
  replaying_ = false;  // caught up: live from here on, continuing the same log
  PadCommand c;
  if (state_->command.load(c)) cmd_ = c;  // else keep the previous command (writer busy)
  const PadCommand* prev = log.size > 0 ? &log.changes[log.size - 1].command : nullptr;
  const bool changed = !prev || prev->has_target != cmd_.has_target ||
                       prev->engaged != cmd_.engaged ||
                       std::memcmp(prev->target, cmd_.target, sizeof(cmd_.target)) != 0;
  if (changed && !log.overflow) {
    if (log.size < log.changes.size()) {
      log.changes[log.size++] = {tick, cmd_};
    } else {
      log.overflow = true;  // replays after this point use the pad's live input
    }
  }
  log.last_tick = tick;
}

Vec3 VirtualStylus::clamp_box(const Vec3& v) const noexcept {
  const Vec3 half = 0.5 * p_.workspace;
  return v.cwiseMax(p_.start - half).cwiseMin(p_.start + half);
}

void VirtualStylus::read(std::int64_t tick, DeviceSample& out) noexcept {
  // Ticks may be skipped (overruns): integrate over the elapsed ticks, bounded.
  const std::int64_t steps =
      last_tick_ < 0 ? 0 : std::clamp<std::int64_t>(tick - last_tick_, 0, 1000);
  next_command(tick);  // before last_tick_ moves: it needs to know the first read
  last_tick_ = tick;
  Vec3 target = p_.start;
  if (cmd_.has_target) {
    const Vec3 t(cmd_.target[0], cmd_.target[1], cmd_.target[2]);
    if (t.allFinite()) target = clamp_box(t);
  }
  if (steps > 0) {
    const double a = steps == 1 ? alpha_ : 1.0 - std::pow(1.0 - alpha_, static_cast<double>(steps));
    filtered_ += a * (target - filtered_);
    const Vec3 d = filtered_ - pos_;
    const double max_step = p_.max_speed * dt_ * static_cast<double>(steps);
    const double n = d.norm();
    pos_ = clamp_box(n > max_step ? Vec3(pos_ + d * (max_step / n)) : filtered_);
  }
  engaged_ = cmd_.engaged;
  out.stylus.p = pos_;
  out.stylus.q = Quat::Identity();
  out.engaged = engaged_;
  out.valid = true;
}

void VirtualStylus::write(const Vec3& force) noexcept {
  Vec3 f = force.allFinite() ? force : Vec3::Zero();
  const double n = f.norm();
  if (n > p_.force_limit) f *= p_.force_limit / n;  // last line of defence, as hardware would
  StylusStatus s;
  for (int i = 0; i < 3; ++i) {
    s.stylus[i] = pos_[i];
    s.force[i] = f[i];
  }
  s.force_limit = p_.force_limit;
  s.tick = last_tick_;
  s.engaged = engaged_;
  state_->status.store(s);
}

std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext& ctx,
                                      std::shared_ptr<InputState> state) {
  const Params p = read_params("device.virtual_stylus", fields(), values);
  if (ctx.rate_hz <= 0) throw ConfigError("device.virtual_stylus: control rate must be positive");
  if (!state) state = std::make_shared<InputState>();
  // The first device of this state: no device reads the log yet, so it can be sized here.
  if (state->log.changes.empty()) state->log.changes.resize(CommandLog::kCapacity);
  PadConfig cfg;
  for (int i = 0; i < 3; ++i) {
    cfg.start[i] = p.start[i];
    cfg.workspace[i] = p.workspace[i];
  }
  cfg.force_limit = p.force_limit;
  cfg.normal_step = p.normal_step;
  cfg.valid = true;
  state->config.store(cfg);
  return std::make_unique<VirtualStylus>(p, ctx.rate_hz, std::move(state));
}

}  // namespace teleop::vstylus
