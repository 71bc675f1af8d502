// MetricsAccumulator against hand-computed figures: the paper's MD over the contact samples,
// and over the execution window (first to last contact sample, pen-up samples included).
#include "teleop/engine/metrics.h"

#include <gtest/gtest.h>

namespace teleop {
namespace {

TickRecord sample(double f_normal, bool contact) {
  TickRecord r;
  r.f_ee = {0.0, 0.0, f_normal};
  r.contact_state = contact ? 1 : 0;
  return r;
}

TEST(Metrics, ContactAndExecutionMeansOfTwoStrokes) {
  MetricsAccumulator m;                                        // human mean -7.25 N, peak -12.16 N
  for (int i = 0; i < 50; ++i) m.add(sample(0.1, false), 0);   // approach: outside the window
  for (int i = 0; i < 10; ++i) m.add(sample(-10.0, true), 0);  // stroke 1
  for (int i = 0; i < 10; ++i) m.add(sample(0.0, false), 0);   // pen up between the strokes
  for (int i = 0; i < 9; ++i) m.add(sample(-10.0, true), 0);   // stroke 2 ...
  m.add(sample(-14.0, true), 1);                               // ... with its peak
  for (int i = 0; i < 40; ++i) m.add(sample(0.2, false), 0);   // done: outside the window
  const MetricsSummary s = m.summary();
  EXPECT_EQ(s.samples, 120);
  EXPECT_EQ(s.contact_samples, 20);
  EXPECT_DOUBLE_EQ(s.mean_force_N, -204.0 / 20.0);
  EXPECT_DOUBLE_EQ(s.md_N, 10.2 - 7.25);
  EXPECT_DOUBLE_EQ(s.execution_mean_force_N, -204.0 / 30.0);
  EXPECT_NEAR(s.execution_md_N, 7.25 - 6.8, 1e-12);
  EXPECT_DOUBLE_EQ(s.peak_force_N, -14.0);
  EXPECT_NEAR(s.delta_fmax_N, 14.0 - 12.16, 1e-12);
  EXPECT_EQ(s.saturation_activations, 1);
}

TEST(Metrics, NoContactGivesZeroMeans) {
  MetricsAccumulator m;
  for (int i = 0; i < 10; ++i) m.add(sample(0.3, false), 0);
  const MetricsSummary s = m.summary();
  EXPECT_EQ(s.contact_samples, 0);
  EXPECT_EQ(s.mean_force_N, 0.0);
  EXPECT_EQ(s.execution_mean_force_N, 0.0);
}

}  // namespace
}  // namespace teleop
