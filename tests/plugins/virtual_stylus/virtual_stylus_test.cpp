#include "teleop/virtual_stylus/virtual_stylus.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "alloc_guard.h"
#include "teleop/core/mapping.h"

namespace teleop::vstylus {
namespace {

constexpr int kRate = 1000;

struct Rig {
  std::shared_ptr<InputState> state = std::make_shared<InputState>();
  std::unique_ptr<Device> dev;
  std::int64_t tick = 0;
  explicit Rig(ParamValues v = ParamValues()) {
    BlockContext ctx;
    ctx.rate_hz = kRate;
    dev = create_device(v, ctx, state);
  }
  void command(const Vec3& t, bool engaged, bool has_target = true) {
    PadCommand c;
    for (int i = 0; i < 3; ++i) c.target[i] = t[i];
    c.has_target = has_target;
    c.engaged = engaged;
    state->command.store(c);
  }
  DeviceSample read() {
    DeviceSample s;
    dev->read(tick++, s);
    dev->write(Vec3::Zero());
    return s;
  }
};

// The values of a pad that moves the stylus at most `max_speed` (m/s) towards its target,
// low-passed over `smoothing` (s).
ParamValues motion_values(double max_speed, double smoothing) {
  ParamValues v;
  v.set_scalar("max_speed", max_speed);
  v.set_scalar("smoothing", smoothing);
  return v;
}

TEST(VirtualStylus, TableDefaultsAndValidation) {
  const ParamTable t = param_table();
  for (const char* k :
       {"start", "workspace", "max_speed", "smoothing", "force_limit", "normal_step"}) {
    EXPECT_NE(find_spec(t, k), nullptr) << k;
  }
  ParamValues bad;
  bad.set_scalar("max_speed", -1.0);
  BlockContext ctx;
  EXPECT_THROW(create_device(bad, ctx, nullptr), ConfigError);
  ParamValues typo;
  typo.set_scalar("max_sped", 1.0);
  try {
    create_device(typo, ctx, nullptr);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("device.virtual_stylus"), std::string::npos);
  }
}

TEST(VirtualStylus, WithoutAPadItHoldsStillAtStartDisengaged) {
  ParamValues v;
  v.set_vec3("start", Vec3(0.01, -0.02, 0.03));
  Rig r(v);
  for (int i = 0; i < 2000; ++i) {
    const DeviceSample s = r.read();
    ASSERT_TRUE(s.valid);
    ASSERT_FALSE(s.engaged);
    ASSERT_EQ(s.stylus.p, Vec3(0.01, -0.02, 0.03));
  }
  PadConfig cfg;
  ASSERT_TRUE(r.state->config.load(cfg));
  EXPECT_TRUE(cfg.valid);
  EXPECT_DOUBLE_EQ(cfg.start[2], 0.03);
  EXPECT_DOUBLE_EQ(cfg.force_limit, 3.3);
}

TEST(VirtualStylus, AMouseJumpIsRateLimited) {
  Rig r(motion_values(0.2, 0.0));
  r.read();
  r.command(Vec3(0.07, 0, 0), false);  // a 7 cm jump of the pad
  Vec3 prev = r.read().stylus.p;
  const double max_step = 0.2 / kRate;
  int ticks = 1;
  while (prev.x() < 0.07 - 1e-12 && ticks < 10000) {
    const Vec3 p = r.read().stylus.p;
    ASSERT_LE((p - prev).norm(), max_step + 1e-12) << "tick " << ticks;
    prev = p;
    ++ticks;
  }
  EXPECT_NEAR(prev.x(), 0.07, 1e-12);
  EXPECT_NEAR(ticks, 0.07 / max_step, 2);  // arrives at the speed limit, no sooner
}

TEST(VirtualStylus, SmoothingFiltersTheTarget) {
  Rig r(motion_values(10.0, 0.05));
  r.read();
  r.command(Vec3(0.01, 0, 0), false);
  Vec3 p;
  for (int i = 0; i < 50; ++i) p = r.read().stylus.p;  // one time constant
  EXPECT_NEAR(p.x(), 0.01 * (1.0 - std::exp(-1.0)), 2e-4);
}

TEST(VirtualStylus, StaysInTheWorkspaceBox) {
  ParamValues v = motion_values(10.0, 0.0);
  v.set_vec3("start", Vec3(0.0, 0.01, 0.0));
  v.set_vec3("workspace", Vec3(0.1, 0.06, 0.04));
  Rig r(v);
  r.read();
  r.command(Vec3(1.0, -1.0, -1.0), true);
  DeviceSample s;
  for (int i = 0; i < 500; ++i) s = r.read();
  EXPECT_NEAR(s.stylus.p.x(), 0.05, 1e-12);
  EXPECT_NEAR(s.stylus.p.y(), 0.01 - 0.03, 1e-12);
  EXPECT_NEAR(s.stylus.p.z(), -0.02, 1e-12);
  r.command(Vec3(NAN, 0, 0), true);  // garbage from the pad: back to the start, never NaN
  for (int i = 0; i < 500; ++i) s = r.read();
  EXPECT_TRUE(s.stylus.p.allFinite());
}

TEST(VirtualStylus, ClutchRepositionsWithoutMovingTheRobot) {
  Rig r(motion_values(10.0, 0.0));
  StylusMapping::Params mp;
  StylusMapping::State ms = StylusMapping::make_state(Pose{});
  Pose robot;
  robot.p = Vec3(0.5, 0.0, 0.4);
  auto tick = [&](const DeviceSample& s) {
    StylusMapping::Outputs out;
    StylusMapping::step(mp, ms, {s.stylus, s.engaged, robot}, out);
    robot = out.target;  // an ideal robot follows its target
    return out;
  };
  r.command(Vec3(0, 0, 0), true);
  auto out = tick(r.read());
  EXPECT_TRUE(out.just_engaged);
  r.command(Vec3(0.02, 0, 0), true);  // engaged: the robot follows 2 cm
  for (int i = 0; i < 100; ++i) out = tick(r.read());
  EXPECT_NEAR(robot.p.x(), 0.52, 1e-9);
  r.command(Vec3(0.02, 0, 0), false);  // clutch out, move the stylus back 4 cm
  tick(r.read());
  r.command(Vec3(-0.02, 0, 0), false);
  for (int i = 0; i < 100; ++i) out = tick(r.read());
  EXPECT_FALSE(out.engaged);
  EXPECT_NEAR(robot.p.x(), 0.52, 1e-9);  // held
  r.command(Vec3(-0.02, 0, 0), true);    // re-engage: the start offsets are captured, no jump
  out = tick(r.read());
  EXPECT_TRUE(out.just_engaged);
  EXPECT_NEAR(robot.p.x(), 0.52, 1e-9);
  r.command(Vec3(0.0, 0, 0), true);  // and it follows relative motion again
  for (int i = 0; i < 100; ++i) out = tick(r.read());
  EXPECT_NEAR(robot.p.x(), 0.54, 1e-9);
}

TEST(VirtualStylus, PublishesTheRenderedForceClampedToTheLimit) {
  ParamValues v;
  v.set_scalar("force_limit", 2.0);
  Rig r(v);
  EXPECT_DOUBLE_EQ(r.dev->force_limit(), 2.0);
  r.command(Vec3(0, 0, 0), true);
  DeviceSample s;
  r.dev->read(0, s);
  r.dev->write(Vec3(0.3, -0.4, 1.2));
  StylusStatus st;
  ASSERT_TRUE(r.state->status.load(st));
  EXPECT_EQ(st.tick, 0);
  EXPECT_TRUE(st.engaged);
  EXPECT_DOUBLE_EQ(st.force[2], 1.2);
  EXPECT_DOUBLE_EQ(st.force_limit, 2.0);
  r.dev->read(1, s);
  r.dev->write(Vec3(0, 0, -8.0));
  ASSERT_TRUE(r.state->status.load(st));
  EXPECT_NEAR(st.force[2], -2.0, 1e-12);
  r.dev->read(2, s);
  r.dev->write(Vec3(NAN, 0, 0));
  ASSERT_TRUE(r.state->status.load(st));
  EXPECT_EQ(st.force[0], 0.0);
}

TEST(VirtualStylus, ReadAndWriteNeverAllocate) {
  Rig r;
  r.command(Vec3(0.01, 0.01, -0.01), true);
  DeviceSample s;
  test::AllocGuard guard;
  for (int i = 0; i < 1000; ++i) {
    r.dev->read(i, s);
    r.dev->write(Vec3(0.1, 0.2, 0.3));
    (void)r.dev->force_limit();
  }
  EXPECT_EQ(guard.count(), 0u);
}

TEST(VirtualStylus, DevicesOfOnePluginShareThePad) {
  auto state = std::make_shared<InputState>();
  BlockContext ctx;
  auto a = create_device({}, ctx, state);
  auto b = create_device({}, ctx, state);  // the GUI rebuilt the Session
  PadCommand c;
  c.target[1] = 0.01;
  c.has_target = true;
  c.engaged = true;
  state->command.store(c);
  DeviceSample s;
  for (int i = 0; i < 200; ++i) b->read(i, s);
  EXPECT_TRUE(s.engaged);
  EXPECT_NEAR(s.stylus.p.y(), 0.01, 1e-4);
}

// The GUI's Apply builds a new Session while the old one runs, then fast-forwards it from t = 0
// to the old one's tick (app/gui/loop_runner.cpp). The new device must replay the operator's
// input, not hold the pad's current command from t = 0, or clutching before Apply jumps the robot.
TEST(VirtualStylus, ARebuiltSessionReplaysTheRunsInput) {
  auto state = std::make_shared<InputState>();
  BlockContext ctx;
  ParamValues v;
  v.set_scalar("smoothing", 0.0);
  auto old_dev = create_device(v, ctx, state);
  auto command = [&](double x, bool engaged) {
    PadCommand c;
    c.target[0] = x;
    c.has_target = true;
    c.engaged = engaged;
    state->command.store(c);
  };
  std::vector<DeviceSample> run;
  DeviceSample s;
  for (std::int64_t k = 0; k < 900; ++k) {  // engage, move, clutch out, move back, re-engage
    if (k == 10) command(0.0, true);
    if (k == 100) command(0.03, true);
    if (k == 400) command(0.03, false);
    if (k == 500) command(-0.03, false);
    if (k == 800) command(-0.03, true);
    old_dev->read(k, s);
    old_dev->write(Vec3::Zero());
    run.push_back(s);
  }
  auto new_dev = create_device(v, ctx, state);  // Apply: built while the old one lives
  for (std::int64_t k = 0; k < 900; ++k) {      // fast-forward
    new_dev->read(k, s);
    new_dev->write(Vec3::Zero());
    ASSERT_EQ(s.stylus.p, run[static_cast<size_t>(k)].stylus.p) << "tick " << k;
    ASSERT_EQ(s.engaged, run[static_cast<size_t>(k)].engaged) << "tick " << k;
  }
  old_dev.reset();  // swapped in; from here the pad drives it live
  command(0.01, true);
  for (std::int64_t k = 900; k < 1200; ++k) new_dev->read(k, s);
  EXPECT_NEAR(s.stylus.p.x(), 0.01, 1e-9);
  EXPECT_TRUE(s.engaged);

  // Reset / scenario load: the old Session is gone before the new one ticks: a new run.
  new_dev.reset();
  auto fresh = create_device(v, ctx, state);
  command(0.02, false);
  fresh->read(0, s);
  EXPECT_EQ(s.stylus.p.x(), 0.0);  // from the start, towards the live command
  for (std::int64_t k = 1; k < 400; ++k) fresh->read(k, s);
  EXPECT_NEAR(s.stylus.p.x(), 0.02, 1e-9);
  EXPECT_FALSE(s.engaged);
}

TEST(Seqlock, ReaderNeverSeesATornValue) {
  struct Triple {
    double a = 0, b = 0, c = 0;
  };
  Seqlock<Triple> slot;
  std::atomic<bool> stop{false};
  std::atomic<long> written{0};
  std::atomic<int> sink{0};
  std::thread writer([&] {
    for (double i = 1; !stop.load(std::memory_order_relaxed); i += 1) {
      slot.store({i, -i, 2 * i});
      written.fetch_add(1, std::memory_order_relaxed);
      // A short pause between writes (the real writers publish at 60 Hz and 1 kHz): a write
      // storm with no gap can make every bounded read attempt overlap a write.
      for (int spin = 0; spin < 200; ++spin) sink.fetch_add(1, std::memory_order_relaxed);
    }
  });
  while (written.load() < 1000) std::this_thread::yield();  // the writer is running
  int torn = 0, reads = 0, changes = 0;
  double last = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
  while (changes < 10000 && std::chrono::steady_clock::now() < until) {
    Triple p;
    if (slot.load(p)) {
      ++reads;
      if (p.b != -p.a || p.c != 2 * p.a) ++torn;
      if (p.a != last) ++changes;
      last = p.a;
    }
  }
  stop = true;
  writer.join();
  EXPECT_EQ(torn, 0);
  EXPECT_GT(reads, 0);
  EXPECT_GT(changes, 0);  // reads ran while the writer wrote (how often depends on the load)
}

}  // namespace
}  // namespace teleop::vstylus
