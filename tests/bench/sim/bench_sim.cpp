// Per-tick cost of the simbody_arm remote, in contact (tip pressed ~10 N on the board while
// writing sideways). Each part is timed alone with the other two run untimed, so the scene
// evolves exactly as in a real run:
//   BM_Tick         the whole Remote::step
//   BM_SimbodyStep  ArmScene::advance (servo + contact forces, integration to the next tick)
//   BM_Ik           ArmScene::update_reference (DLS step, set-points, M(q) refresh)
//   BM_FtRead       ArmScene::measure (pose, contact ground truth, F/T sensor model)
// Arg: 0 = semi-explicit Euler (default), 1 = Runge-Kutta-Merson (accuracy 1e-3).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "teleop/remote_simbody_arm/remote_simbody_arm.h"

namespace {

using teleop::RemoteCommand;
using teleop::RemoteState;
using teleop::Vec3;

struct Fixture {
  explicit Fixture(int integrator) {
    teleop::BlockContext ctx;
    teleop::ParamValues v =
        teleop::ParamValues::defaults(teleop::remote_simbody_arm::block_info().params);
    if (integrator == 1) v.set_text("integrator.method", "runge_kutta_merson");
    cfg = teleop::remote_simbody_arm::scene_config(v, ctx);
    scene = std::make_unique<teleop::sim::ArmScene>(cfg);
    scene->initial_state(s0);
    cmd.pose = s0.ee;
    // Press: p_d 1 cm behind the surface with a K_P = 1000 N/m admittance equivalent
    // (commanded depth K_eq/K_e * 1 cm ~ 0.48 mm), reached in 0.5 s.
    const double gap = (s0.ee.p - cfg.board.point).dot(cfg.board.normal);
    press = s0.ee.p - (gap + 0.01 * 1000.0 / (1000.0 + cfg.board.stiffness)) * cfg.board.normal;
    for (int k = 0; k < 500; ++k) next_command(), scene->step(cmd, s);
  }
  void next_command() {
    ++k;
    const double t = k * 1e-3;
    const double a = std::min(1.0, t / 0.5);
    cmd.pose.p = s0.ee.p + a * (press - s0.ee.p) + Vec3(0, 0.05 * std::sin(t), 0.0);
  }
  teleop::sim::SceneConfig cfg;
  std::unique_ptr<teleop::sim::ArmScene> scene;
  RemoteState s0, s;
  RemoteCommand cmd;
  Vec3 press;
  long long k = 0;
};

void BM_Tick(benchmark::State& st) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    f.next_command();
    f.scene->step(f.cmd, f.s);
    benchmark::DoNotOptimize(f.s);
  }
  st.counters["normal_force_N"] = f.s.normal_force;
  st.counters["x_realtime"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * 1e-3, benchmark::Counter::kIsRate);
}

// The three timed parts of a tick, in the order Remote::step runs them (kIk takes the next
// command first).
enum class Part { kIk, kSimbodyStep, kFtRead };

void run_part(Fixture& f, Part part) {
  switch (part) {
    case Part::kIk:
      f.next_command();
      benchmark::DoNotOptimize(f.scene->update_reference(f.cmd));
      break;
    case Part::kSimbodyStep:
      f.scene->advance();
      break;
    case Part::kFtRead:
      f.scene->measure(f.s);
      benchmark::DoNotOptimize(f.s);
      break;
  }
}

// Runs whole ticks with the clock paused except around `timed` (one PauseTiming/ResumeTiming
// pair for each run of untimed parts).
void time_one_part(benchmark::State& st, Part timed) {
  Fixture f(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    bool paused = false;
    for (Part part : {Part::kIk, Part::kSimbodyStep, Part::kFtRead}) {
      if ((part != timed) != paused) {
        paused ? st.ResumeTiming() : st.PauseTiming();
        paused = !paused;
      }
      run_part(f, part);
    }
    if (paused) st.ResumeTiming();
  }
}

void BM_SimbodyStep(benchmark::State& st) { time_one_part(st, Part::kSimbodyStep); }
void BM_Ik(benchmark::State& st) { time_one_part(st, Part::kIk); }
void BM_FtRead(benchmark::State& st) { time_one_part(st, Part::kFtRead); }

// Cost of one PauseTiming/ResumeTiming pair: subtract it from the split figures above.
void BM_PauseOverhead(benchmark::State& st) {
  for (auto _ : st) {
    st.PauseTiming();
    st.ResumeTiming();
  }
}

BENCHMARK(BM_Tick)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimbodyStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ik)->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FtRead)->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PauseOverhead)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
