#include "builtin_registry.h"

#include <algorithm>

#include "teleop/admittance/controller.h"
#include "teleop/ideal_point/ideal_point.h"
#include "teleop/measured_cosh/measured_cosh.h"
#include "teleop/no_feedback/no_feedback.h"
#include "teleop/replay/replay_device.h"
#include "teleop/virtual_spring_damper/virtual_spring_damper.h"

namespace teleop::test {

namespace {

class ScriptedDevice final : public Device {
 public:
  ScriptedDevice(StylusScript script, int rate_hz)
      : script_(std::move(script)), rate_hz_(rate_hz) {}
  void read(std::int64_t tick, DeviceSample& out) noexcept override {
    out.stylus.p = script_(static_cast<double>(tick) / rate_hz_);
    out.stylus.q = Quat::Identity();
    out.engaged = true;
    out.valid = true;
  }
  void write(const Vec3& f) noexcept override { last_force = f; }
  double force_limit() const noexcept override { return 3.3; }
  std::vector<DeviceTrait> traits() const override { return {{"reach", 0.5}}; }
  void observe(const SceneView& view) noexcept override {
    ObservedScene& o = scripted_observations();
    ++o.views;
    o.touching += view.tool_in_contact ? 1 : 0;
    o.lowest_tip = std::min(o.lowest_tip, view.tip_surface.z());
  }
  Vec3 last_force = Vec3::Zero();

 private:
  StylusScript script_;
  int rate_hz_;
};

}  // namespace

ObservedScene& scripted_observations() {
  static ObservedScene o;
  return o;
}

BlockRegistry builtin_registry(StylusScript script) {
  BlockRegistry r;
  r.add(replay::block_info(), DeviceFactoryFn(replay::make_device));
  r.add(ideal_point::block_info(), RemoteFactoryFn(ideal_point::make_remote));
  r.add(admittance::block_info(), ControllerFactoryFn(admittance::make_controller));
  r.add(measured_cosh::block_info(), FeedbackFactoryFn(measured_cosh::make_feedback));
  r.add(virtual_spring_damper::block_info(),
        FeedbackFactoryFn(virtual_spring_damper::make_feedback));
  r.add(no_feedback::block_info(), FeedbackFactoryFn(no_feedback::make_feedback));
  if (!script) script = [](double) { return Vec3::Zero(); };
  BlockInfo info;
  info.id = "scripted";
  info.kind = BlockKind::kDevice;
  info.version = "0";
  r.add(info, DeviceFactoryFn([script](const ParamValues&, const BlockContext& c) {
          return std::make_unique<ScriptedDevice>(script, c.rate_hz);
        }));
  return r;
}

}  // namespace teleop::test
