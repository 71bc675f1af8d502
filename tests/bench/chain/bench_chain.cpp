// Per-tick cost of the paper's control chain and of a whole session tick.
//   build/default/bin/bench_chain --benchmark_repetitions=10
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "builtin_registry.h"
#include "teleop/admittance/controller.h"
#include "teleop/core/mapping.h"
#include "teleop/core/orientation_filter.h"
#include "teleop/core/tremor_filter.h"
#include "teleop/engine/run_writer.h"
#include "teleop/engine/session.h"
#include "teleop/measured_cosh/measured_cosh.h"
#include "teleop/virtual_spring_damper/virtual_spring_damper.h"

namespace teleop {
namespace {

const std::string kDemo = TELEOP_SOURCE_DIR "/resources/scenarios/ideal-wall-demo.yaml";

// mapping + position filter + Markley filter + admittance with saturation + feedback.
template <bool kVirtual>
void BM_ControlChain(benchmark::State& state) {
  BlockContext ctx;
  const auto map_p = StylusMapping::configure(ParamValues::defaults(StylusMapping::param_table()));
  TremorFilter::Params fp;
  fp.window = 50;
  auto pos_s = TremorFilter::make_state(fp);
  auto rot_s = OrientationFilter::make_state(fp);
  ParamValues cv = ParamValues::defaults(admittance::block_info().params);
  cv.set_flag("saturation.enabled", true);
  auto controller = admittance::make_controller(cv, ctx);
  std::unique_ptr<Feedback> feedback =
      kVirtual ? virtual_spring_damper::make_feedback(
                     ParamValues::defaults(virtual_spring_damper::block_info().params), ctx)
               : measured_cosh::make_feedback(
                     ParamValues::defaults(measured_cosh::block_info().params), ctx);
  const Pose start{Vec3(0, 0, 0.02), Quat(Eigen::AngleAxisd(M_PI, Vec3::UnitX()))};
  auto map_s = StylusMapping::make_state(start);
  controller->reset(start);
  ControllerOutputs co;
  co.p_c = start.p;
  FeedbackOutputs fo;
  long i = 0;
  for (auto _ : state) {
    const double t = 1e-3 * static_cast<double>(i++ % 20000);
    DeviceSample s;
    s.stylus.p =
        Vec3(0.03 * std::sin(t), 0.02 * std::cos(t), -0.03 * (0.5 + 0.5 * std::sin(3 * t)));
    s.stylus.q = Quat(Eigen::AngleAxisd(0.02 * std::sin(t), Vec3::UnitX()));
    StylusMapping::Outputs mo;
    StylusMapping::step(map_p, map_s, {s.stylus, true, start}, mo);
    const Vec3 p_h = TremorFilter::step(fp, pos_s, mo.target.p);
    const Quat q_h = OrientationFilter::step(fp, rot_s, mo.target.q);
    // a stiff wall at z = 0 closes the loop so saturation activates and releases
    ControllerInputs ci{p_h, q_h, {}, start.q};
    const double depth = -co.p_c.z();
    ci.sensor.force = start.q.conjugate() * Vec3(0, 0, depth > 0 ? 2e4 * depth : 0.0);
    controller->step(ci, co);
    FeedbackInputs fi;
    fi.force_ee = co.force_ee;
    fi.q_e = start.q;
    fi.p_h = p_h;
    fi.p_c = co.p_c;
    fi.error_rate_ee = co.error_rate_ee;
    fi.device_force_limit = 3.3;
    feedback->step(fi, fo);
    benchmark::DoNotOptimize(fo);
  }
}
BENCHMARK_TEMPLATE(BM_ControlChain, true)->Name("ControlChain/virtual_spring_damper");
BENCHMARK_TEMPLATE(BM_ControlChain, false)->Name("ControlChain/measured_cosh");

// One full session tick: replay device, chain, ideal remote, contact state, metrics.
void BM_SessionTick(benchmark::State& state) {
  const BlockRegistry reg = test::builtin_registry();
  const Scenario sc = load_scenario(kDemo, {"duration=86400"}, reg);
  Session s(sc, reg);
  TickRecord r;
  for (auto _ : state) {
    s.tick(r);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_SessionTick);

// Formatting and writing one log row (what the writer thread does per tick).
void BM_LogRow(benchmark::State& state) {
  const BlockRegistry reg = test::builtin_registry();
  const Scenario sc = load_scenario(kDemo, {}, reg);
  Session s(sc, reg);
  TickRecord r;
  for (int i = 0; i < 5000; ++i) s.tick(r);  // a record in contact, with realistic numbers
  RunWriter w("/tmp/teleop-bench-logrow", sc);
  for (auto _ : state) w.add(r);
}
BENCHMARK(BM_LogRow);

}  // namespace
}  // namespace teleop

BENCHMARK_MAIN();
