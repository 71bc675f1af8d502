#include "net_test_util.h"

#include <algorithm>

#include "alloc_guard.h"
#include "session_run.h"

namespace teleop::test {

namespace {
class ClutchedDevice final : public Device {
 public:
  ClutchedDevice(StylusScript s, ClutchScript c, int rate)
      : s_(std::move(s)), c_(std::move(c)), rate_(rate) {}
  void read(std::int64_t tick, DeviceSample& out) noexcept override {
    const double t = static_cast<double>(tick) / rate_;
    out.stylus.p = s_(t);
    out.stylus.q = Quat::Identity();
    out.engaged = c_(t);
    out.valid = true;
  }
  void write(const Vec3&) noexcept override {}
  double force_limit() const noexcept override { return 3.3; }

 private:
  StylusScript s_;
  ClutchScript c_;
  int rate_;
};
}  // namespace

BlockRegistry clutched_registry(StylusScript script, ClutchScript clutch) {
  BlockRegistry r = builtin_registry(script);
  BlockInfo info;
  info.id = "clutched";
  info.kind = BlockKind::kDevice;
  info.version = "0";
  r.add(info, DeviceFactoryFn([script, clutch](const ParamValues&, const BlockContext& c) {
          return std::make_unique<ClutchedDevice>(script, clutch, c.rate_hz);
        }));
  return r;
}

NetRun run_yaml(const std::string& yaml, const BlockRegistry& reg,
                const std::vector<std::string>& sets) {
  const Scenario sc = load_scenario_text(yaml, "net.yaml", "/", sets, reg);
  Session s(sc, reg);
  NetRun r;
  r.records = tick_to_end(s);
  for (int i = 0; i < s.event_count(); ++i) r.events.push_back(s.event(i));
  r.outcome = s.outcome();
  r.stats = s.link().stats();
  return r;
}

std::size_t allocations_after_warm_up(Session& s) {
  TickRecord rec;
  for (int i = 0; i < 200; ++i) s.tick(rec);
  AllocGuard guard;
  while (!s.finished()) s.tick(rec);
  return guard.count();
}

std::vector<std::int64_t> event_ticks(const NetRun& r, std::uint32_t kind) {
  std::vector<std::int64_t> out;
  for (const auto& e : r.events)
    if (e.kind == kind) out.push_back(e.tick);
  return out;
}

const std::string kPressYaml = press_yaml(6);

Vec3 press_profile(double t) { return press_at(t, -0.04); }

}  // namespace teleop::test
