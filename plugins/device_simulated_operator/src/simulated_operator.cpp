#include "teleop/operator/simulated_operator.h"

#include <algorithm>
#include <cmath>

#include "block_identity.h"

namespace teleop::op {

BlockInfo block_info() { return declared_block_info(operator_param_table()); }

std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext& ctx) {
  if (ctx.rate_hz <= 0) throw ConfigError("control rate must be positive");
  const OperatorParams p = parse_operator_params(values);
  const TrialDraw d = draw_trial(p, ctx.seed);
  TextLayout layout = layout_hershey_text(p.writing.text, p.writing.font, d.letter_height);
  return std::make_unique<SimulatedOperatorDevice>(p, d, std::move(layout), ctx.rate_hz);
}

SimulatedOperatorDevice::SimulatedOperatorDevice(const OperatorParams& p, const TrialDraw& d,
                                                 TextLayout layout, int rate_hz)
    : device_(p.freehand ? no_device_model(rate_hz) : p.device, 1.0 / rate_hz),
      hand_(p, d, std::move(layout), device_.params().apparent_mass,
            p.freehand ? d.target_force : d.target_force_device(), 1.0 / rate_hz),
      dt_(1.0 / rate_hz),
      sample_every_(std::max<std::int64_t>(1, std::llround(rate_hz / device_.params().rate))),
      freehand_(p.freehand) {
  held_.stylus.p = device_.quantize(hand_.position());
  held_.valid = true;
}

void SimulatedOperatorDevice::read(std::int64_t tick, DeviceSample& out) noexcept {
  // Advance the physics to `tick` (at most a few steps if ticks were skipped).
  std::int64_t steps = last_tick_ < 0 ? 0 : std::clamp<std::int64_t>(tick - last_tick_, 0, 16);
  for (; steps > 0; --steps) {
    const Vec3 f_ext = rendered_ + device_.end_stop_force(hand_.position(), hand_.velocity());
    hand_.step(f_ext);
    stepped_ = true;
  }
  last_tick_ = tick;
  if (tick % sample_every_ == 0) {
    const Vec3 x = hand_.position();
    held_.valid = x.allFinite() && hand_.velocity().allFinite();
    if (held_.valid) held_.stylus.p = device_.quantize(x);
    held_.stylus.q = Quat::Identity();
  }
  held_.engaged = hand_.engaged();
  out = held_;
}

void SimulatedOperatorDevice::write(const Vec3& force) noexcept {
  rendered_ = device_.render(force);
  // Freehand: the pen is rigidly on the board, and this force is the board's reaction to the
  // position read() reported one tick ago. Apply it to the step read() just took instead of the
  // older force, so the hand-board loop matches run_freehand() (one semi-implicit Euler step per
  // tick, force at the current position) up to O((w dt)^2). The next read() predicts with it.
  if (freehand_ && stepped_) hand_.amend_last_force(rendered_);
  stepped_ = false;
}

void SimulatedOperatorDevice::observe(const SceneView& view) noexcept {
  hand_.see(view.tool_in_contact, view.tip_surface.z());
}

std::vector<DeviceTrait> SimulatedOperatorDevice::traits() const {
  std::vector<DeviceTrait> out;
  for (auto& [name, value] : trait_values(hand_.draw())) out.push_back({name, value});
  return out;
}

std::vector<IntendedStroke> SimulatedOperatorDevice::intended_strokes() const {
  std::vector<IntendedStroke> out;
  const double z = hand_.params().writing.start.z();
  for (const Stroke& s : hand_.layout().strokes) {
    IntendedStroke is;
    is.letter = s.glyph;
    for (const Vec2& q : s.points) is.points.emplace_back(q.x(), q.y(), z);
    out.push_back(std::move(is));
  }
  return out;
}

}  // namespace teleop::op
