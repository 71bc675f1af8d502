// The GUI's loop runner must publish exactly the records a headless run of the same scenario and
// seed produces (real-time pacing, commands between ticks and the ring must not change the
// physics). Regression test for the freehand force flicker in the GUI (#4).
#include "loop_runner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "teleop/engine/scenario.h"
#include "teleop/engine/session.h"
#include "teleop/host/plugin_host.h"

namespace teleop::gui {
namespace {

struct Env {
  host::PluginHost host;
  BlockRegistry registry;
  Env() { host.load_all(host::PluginHost::search_path({}), registry); }
};

Env& env() {
  static Env e;
  return e;
}

Scenario load(const char* name) {
  const std::string path = std::string(TELEOP_SOURCE_SCENARIO_DIR) + "/" + name;
  return load_scenario(path, {}, env().registry);
}

std::vector<TickRecord> headless(const Scenario& sc, std::int64_t ticks) {
  Session s(sc, env().registry, host::resource_dir().toStdString());
  std::vector<TickRecord> out;
  TickRecord r;
  while (static_cast<std::int64_t>(out.size()) < ticks && !s.finished()) {
    s.tick(r);
    out.push_back(r);
  }
  return out;
}

void expect_same(const std::vector<TickRecord>& gui, const std::vector<TickRecord>& ref) {
  ASSERT_FALSE(gui.empty());
  ASSERT_LE(gui.size(), ref.size());
  int mismatches = 0;
  for (size_t i = 0; i < gui.size(); ++i) {
    ASSERT_EQ(gui[i].tick, static_cast<std::int64_t>(i)) << "a tick is missing or repeated";
    for (int a = 0; a < 3; ++a) {
      if (gui[i].f_ee[a] != ref[i].f_ee[a] || gui[i].p_h[a] != ref[i].p_h[a]) {
        if (mismatches++ < 5) {
          ADD_FAILURE() << "tick " << i << " axis " << a << ": GUI f_ee " << gui[i].f_ee[a]
                        << " p_h " << gui[i].p_h[a] << ", headless f_ee " << ref[i].f_ee[a]
                        << " p_h " << ref[i].p_h[a];
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

// Runs `sc` in the loop runner: real time for `run_ms`, interleaved with pauses and single steps
// (commands between ticks), and returns every published record.
std::vector<TickRecord> run_gui(const Scenario& sc, int run_ms) {
  LoopRunner runner;
  runner.load(std::make_unique<Session>(sc, env().registry, host::resource_dir().toStdString()));
  std::vector<TickRecord> got;
  TickRecord r;
  auto drain = [&] {
    while (runner.ring().pop(r)) got.push_back(r);
  };
  runner.set_running(true);
  for (int elapsed = 0; elapsed < run_ms; elapsed += 16) {
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
    drain();
    if (elapsed % 400 == 0 && elapsed > 0) {  // pause, single-step twice, resume
      runner.set_running(false);
      runner.step();
      runner.step();
      runner.set_running(true);
    }
  }
  runner.set_running(false);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  drain();
  return got;
}

TEST(LoopRunner, FreehandMatchesHeadlessTickForTick) {
  const Scenario sc = load("freehand.yaml");
  const std::vector<TickRecord> gui = run_gui(sc, 2500);
  ASSERT_GT(gui.size(), 1000u);
  expect_same(gui, headless(sc, static_cast<std::int64_t>(gui.size())));
}

TEST(LoopRunner, ReconfigureKeepsTheFreehandRunIdentical) {
  const Scenario sc = load("freehand.yaml");
  LoopRunner runner;
  runner.load(std::make_unique<Session>(sc, env().registry, host::resource_dir().toStdString()));
  std::vector<TickRecord> got;
  TickRecord r;
  runner.set_running(true);
  for (int i = 0; i < 80; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
    while (runner.ring().pop(r)) got.push_back(r);
    if (i == 40) {  // same parameters: the rebuilt session must continue the same trajectory
      runner.reconfigure(
          std::make_unique<Session>(sc, env().registry, host::resource_dir().toStdString()));
    }
  }
  runner.set_running(false);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  while (runner.ring().pop(r)) got.push_back(r);
  expect_same(got, headless(sc, static_cast<std::int64_t>(got.size())));
}

}  // namespace
}  // namespace teleop::gui
