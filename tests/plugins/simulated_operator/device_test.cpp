// The simulated operator as a Device: factory validation, determinism, hardware clamping and the
// closed loop (the operator reacts to what is rendered).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "error_text.h"
#include "teleop/operator/simulated_operator.h"

namespace teleop::op {
namespace {

ParamValues defaults() { return ParamValues::defaults(block_info().params); }

std::unique_ptr<SimulatedOperatorDevice> make(const ParamValues& v, std::uint64_t seed) {
  BlockContext ctx;
  ctx.seed = seed;
  std::unique_ptr<Device> d = create_device(v, ctx);
  auto* raw = dynamic_cast<SimulatedOperatorDevice*>(d.get());
  EXPECT_NE(raw, nullptr);
  d.release();
  return std::unique_ptr<SimulatedOperatorDevice>(raw);
}

struct Trace {
  std::vector<DeviceSample> samples;
  std::vector<Vec3> rendered, hand;
};

// Runs `ticks` control periods; `feedback(tick, sample)` is the force commanded after read().
Trace run(SimulatedOperatorDevice& d, int ticks,
          const std::function<Vec3(int, const DeviceSample&)>& feedback) {
  Trace t;
  DeviceSample s;
  for (int k = 0; k < ticks; ++k) {
    d.read(k, s);
    d.write(feedback(k, s));
    t.samples.push_back(s);
    t.rendered.push_back(d.rendered_force());
    t.hand.push_back(d.hand().hand_force());
  }
  return t;
}

// A virtual wall `depth_below_start` under the start point along -z, stiffness k (N/m).
std::function<Vec3(int, const DeviceSample&)> wall(double z_start, double k) {
  return [=](int, const DeviceSample& s) {
    const double depth = (z_start - 0.004) - s.stylus.p.z();
    return Vec3(0.0, 0.0, depth > 0.0 ? k * depth : 0.0);
  };
}

TEST(OperatorDevice, FactoryValidatesAndNamesTheKey) {
  struct BadRange {
    const char* key;
    Vec3 value;
    const char* named;
  };
  const BadRange cases[] = {
      {"population.delay", Vec3(0.3, 0.2, 0.25), "population.delay"},  // low above most likely
      {"population.letter_height", Vec3(0.02, 0.03, 2.0), "letter_height"},  // out of range
      // 6 * 0.25 s: the delayed loop oscillates
      {"population.gain", Vec3(4, 5, 6), "population.gain"},
  };
  for (const BadRange& c : cases) {
    ParamValues v = defaults();
    v.set_vec3(c.key, c.value);
    const std::string msg = test::error_text<ConfigError>([&] { make(v, 1); }, "accepted");
    EXPECT_NE(msg.find(c.named), std::string::npos) << c.key << ": " << msg;
  }
  ParamValues v = defaults();
  v.set_text("font", "gothiceng");  // not a single-stroke font
  EXPECT_THROW(make(v, 1), ConfigError);
}

TEST(OperatorDevice, EngagesAfterSettlingAndSamplesOnTheEncoderGrid) {
  auto d = make(defaults(), 1);
  const double z0 = parse_operator_params(defaults()).writing.start.z();
  const Trace t = run(*d, 3000, wall(z0, 500.0));
  const double res = parse_operator_params(defaults()).device.resolution;
  EXPECT_FALSE(t.samples.front().engaged);
  EXPECT_TRUE(t.samples[400].engaged);
  for (const DeviceSample& s : t.samples) {
    ASSERT_TRUE(s.valid);
    for (int i = 0; i < 3; ++i) {
      const double n = s.stylus.p[i] / res;
      ASSERT_NEAR(n, std::round(n), 1e-6);
    }
  }
  // It writes: the stylus travels in the board plane.
  EXPECT_GT((t.samples.back().stylus.p - t.samples.front().stylus.p).head<2>().norm(), 0.01);
}

TEST(OperatorDevice, WritesTheWholeTextOnAVirtualWall) {
  auto d = make(defaults(), 2);
  const double z0 = parse_operator_params(defaults()).writing.start.z();
  const Trace t = run(*d, 30000, wall(z0, 600.0));
  EXPECT_TRUE(d->hand().done());
  EXPECT_EQ(d->hand().stroke_index(), 5);  // six strokes of "ACG"
  int touching = 0;
  for (const Vec3& f : t.rendered) touching += f.z() > 0.2 ? 1 : 0;
  EXPECT_GT(touching, 3000);  // several seconds on the wall
}

TEST(OperatorDevice, DeterministicPerSeed) {
  const double z0 = parse_operator_params(defaults()).writing.start.z();
  auto a = make(defaults(), 9);
  auto b = make(defaults(), 9);
  auto c = make(defaults(), 10);
  const Trace ta = run(*a, 5000, wall(z0, 500.0));
  const Trace tb = run(*b, 5000, wall(z0, 500.0));
  const Trace tc = run(*c, 5000, wall(z0, 500.0));
  bool differs = false;
  for (std::size_t i = 0; i < ta.samples.size(); ++i) {
    ASSERT_EQ(ta.samples[i].stylus.p, tb.samples[i].stylus.p) << i;
    differs = differs || ta.samples[i].stylus.p != tc.samples[i].stylus.p;
  }
  EXPECT_TRUE(differs);
}

TEST(OperatorDevice, RenderedForceNeverExceedsTheLimit) {
  for (const double peak : {3.3, 1.0}) {
    ParamValues v = defaults();
    v.set_scalar("device.peak_force", peak);
    v.set_scalar("device.continuous_force", std::min(0.88, peak));
    auto d = make(v, 3);
    EXPECT_DOUBLE_EQ(d->force_limit(), peak);
    std::uint64_t s = 12345;
    auto rnd = [&s] {  // LCG in [-1, 1)
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(s >> 11) * 0x1.0p-52 - 1.0;
    };
    const Trace t = run(*d, 20000, [&](int k, const DeviceSample&) {
      if (k % 997 == 0) return Vec3(NAN, 0.0, 0.0);
      return Vec3(50.0 * rnd(), 50.0 * rnd(), 50.0 * rnd());
    });
    for (std::size_t k = 0; k < t.rendered.size(); ++k) {
      ASSERT_LE(t.rendered[k].norm(), peak + 1e-12) << k;
      ASSERT_TRUE(t.rendered[k].allFinite());
      if (k % 997 == 0) {
        ASSERT_EQ(t.rendered[k], Vec3::Zero());
      }
    }
  }
}

TEST(OperatorDevice, SustainedForceFallsToTheContinuousLimit) {
  auto d = make(defaults(), 3);
  const Trace t = run(*d, 120000, [](int, const DeviceSample&) { return Vec3(0.0, 0.0, 3.0); });
  EXPECT_NEAR(t.rendered[10].z(), 3.0, 1e-12);   // peak-rated at first
  EXPECT_LT(t.rendered.back().z(), 0.88 * 1.2);  // thermally limited after two minutes
  EXPECT_GE(t.rendered.back().z(), 0.88 - 1e-9);
}

// Closed loop: on a virtual wall, doubling the rendered force mid-stroke makes the operator
// reduce their push (after the reaction delay) and back off, bringing the felt force back to
// the target. A playback would keep pushing the same.
TEST(OperatorDevice, BacksOffWhenTheRenderedForceRises) {
  ParamValues v = defaults();
  v.set_text("text", "A");
  v.set_vec3("population.speed", Vec3::Constant(0.01));  // a long first stroke (about 2 s)
  // An operator who aims for a force the device renders: 7.5 N * 0.2 = 1.5 N.
  v.set_vec3("population.target_force", Vec3::Constant(7.5));
  v.set_vec3("population.device_force_ratio", Vec3::Constant(0.2));
  const auto p = parse_operator_params(v);
  const double z0 = p.writing.start.z();
  const double k = 600.0;

  auto probe = make(v, 4);
  int t_step = -1;
  run(*probe, 8000, [&](int tick, const DeviceSample& s) {
    if (t_step < 0 && probe->hand().phase() == Phase::kStroke) t_step = tick + 300;
    return wall(z0, k)(tick, s);
  });
  ASSERT_GT(t_step, 0);

  auto a = make(v, 4);
  auto b = make(v, 4);
  const Trace ta = run(*a, t_step + 2000, wall(z0, k));
  const Trace tb = run(*b, t_step + 2000, [&](int tick, const DeviceSample& s) {
    const Vec3 f = wall(z0, k)(tick, s);
    return tick >= t_step ? Vec3(2.0 * f) : f;
  });
  const auto i0 = static_cast<std::size_t>(t_step);
  ASSERT_EQ(b->hand().phase(), Phase::kStroke);
  EXPECT_EQ(ta.samples[i0 - 1].stylus.p, tb.samples[i0 - 1].stylus.p);  // identical until then
  auto mean = [](const std::vector<Vec3>& v, std::size_t from, std::size_t to) {
    double s = 0.0;
    for (std::size_t i = from; i < to; ++i) s += v[i].z();
    return s / static_cast<double>(to - from);
  };
  std::vector<Vec3> zb, za;
  for (const auto& s : tb.samples) zb.push_back(s.stylus.p);
  for (const auto& s : ta.samples) za.push_back(s.stylus.p);
  // Inside the reaction delay the hand is only pushed back mechanically: its spring stretches
  // and it pushes harder (hand force more negative along z) than in the unperturbed run.
  const double push_early = -mean(tb.hand, i0 + 50, i0 + 150);
  const double push_a = -mean(ta.hand, i0 + 50, i0 + 150);
  EXPECT_GT(push_early, push_a + 0.1);
  // After the delay + regulation the operator pushes less and the felt force is back at the
  // target, with the stylus further out than in the unperturbed run: it backed off.
  const double push_late = -mean(tb.hand, i0 + 800, i0 + 1300);
  EXPECT_LT(push_late, push_early - 0.2);
  const double target = b->hand().draw().target_force_device();
  EXPECT_NEAR(mean(tb.rendered, i0 + 800, i0 + 1300), target, 0.1 * target);
  EXPECT_NEAR(mean(ta.rendered, i0 + 800, i0 + 1300), target, 0.1 * target);
  EXPECT_GT(mean(zb, i0 + 800, i0 + 1300), mean(za, i0 + 800, i0 + 1300) + 5e-4);
}

// Physiological tremor: the still, free hand oscillates at 8-12 Hz with 50-100 um amplitude.
TEST(OperatorHand, TremorIsPhysiological) {
  ParamValues v = defaults();
  v.set_scalar("settle_time", 5.0);
  const OperatorParams p = parse_operator_params(v);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const TrialDraw d = draw_trial(p, seed);
    EXPECT_GE(d.tremor_freq, 8.0);
    EXPECT_LE(d.tremor_freq, 12.0);
    HandOperator hand(p, d, layout_hershey_text("A", "futural", 0.03), 0.0, 1.0, 1e-3);
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (int k = 0; k < 4000; ++k) {
      hand.step(Vec3::Zero());
      if (k >= 2000) {  // after the start transient
        lo = lo.cwiseMin(hand.position());
        hi = hi.cwiseMax(hand.position());
      }
    }
    for (int i = 0; i < 3; ++i) {
      const double amp = 0.5 * (hi[i] - lo[i]);
      EXPECT_NEAR(amp, d.tremor_amp, 0.15 * d.tremor_amp) << "seed " << seed << " axis " << i;
      EXPECT_GE(amp, 0.85 * 50e-6);
      EXPECT_LE(amp, 1.15 * 100e-6);
    }
  }
}

}  // namespace
}  // namespace teleop::op
