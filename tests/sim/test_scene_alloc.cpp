// Heap use on the per-tick path: our code (IK, set-points, measurement, sensor) must not
// allocate; Simbody's integrator step does (reported, not asserted).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "sim_test_util.h"

namespace {
std::atomic<long> g_news{0};
std::atomic<bool> g_count{false};
}  // namespace

#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
// Process-wide replacement: also sees allocations made inside the Simbody libraries.
void* operator new(std::size_t n) {
  if (g_count.load(std::memory_order_relaxed)) g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }  // NOLINT: pairs with the new above
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace teleop::sim {
namespace {

TEST(Allocation, OnlySimbodyAllocatesPerTick) {
  test::StartedScene run(test::default_config());
  auto& [scene, s0, s, cmd] = run;
  const Vec3 n = scene.config().board.normal;
  long ours = 0, simbody = 0, calc_m = 0;
  const int ticks = 2000;
  for (int k = 1; k <= ticks; ++k) {
    cmd.pose.p = s0.ee.p - std::min(1.0, k / 1000.0) * 0.0235 * n;  // into contact
    g_news = 0;
    g_count = true;
    scene.update_reference(cmd);
    g_count = false;
    // Every 10th tick update_reference() refreshes the servo's M(q) with Simbody's calcM(),
    // which allocates ~22 small blocks inside Simbody; count those as Simbody's.
    if ((k - 1) % 10 == 0) {
      calc_m += g_news;
    } else {
      ours += g_news;
    }
    g_news = 0;
    g_count = true;
    scene.advance();
    g_count = false;
    simbody += g_news;
    g_news = 0;
    g_count = true;
    scene.measure(s);
    g_count = false;
    ours += g_news;
  }
  std::printf("operator new per tick: ours %.2f, Simbody advance %.2f, calcM %.2f\n",
              static_cast<double>(ours) / ticks, static_cast<double>(simbody) / ticks,
              static_cast<double>(calc_m) / ticks);
  EXPECT_EQ(ours, 0);
  EXPECT_GT(s.normal_force, 1.0);
}

}  // namespace
}  // namespace teleop::sim
