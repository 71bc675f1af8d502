// Batch tables: quantiles, metrics.json parsing, results.csv columns, summary.json statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "batch_results.h"
#include "batch_summary.h"

namespace teleop::app {
namespace {

TEST(BatchQuantile, Type7KnownValues) {
  // numpy.quantile([1, 2, 3, 4], [0, .25, .5, .75, 1]) = 1, 1.75, 2.5, 3.25, 4
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 1.0), 4.0);
  // numpy.quantile([0.5, 1, 7, 10, 20], [.25, .5, .75, .1]) = 1, 7, 10, 0.7
  const std::vector<double> w = {0.5, 1, 7, 10, 20};
  EXPECT_DOUBLE_EQ(quantile_sorted(w, 0.25), 1.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(w, 0.5), 7.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(w, 0.75), 10.0);
  EXPECT_NEAR(quantile_sorted(w, 0.1), 0.7, 1e-12);
}

TEST(BatchQuantile, EdgeCases) {
  EXPECT_TRUE(std::isnan(quantile_sorted({}, 0.5)));
  EXPECT_DOUBLE_EQ(quantile_sorted({3.5}, 0.25), 3.5);
  EXPECT_DOUBLE_EQ(quantile_sorted({1, 3}, 0.5), 2.0);
}

TEST(BatchMetrics, ParsesInOrderWithoutExcludedKeys) {
  const ParsedMetrics m = parse_metrics_json(
      "{\n  \"scenario\": \"x\",\n  \"outcome\": \"safety_stop\",\n  \"seed\": 3,\n"
      "  \"wall_seconds\": 0.25,\n  \"real_time_factor\": 40,\n  \"md_N\": 1.5,\n"
      "  \"human_mean_N\": -7.25,\n  \"peak_force_N\": null,\n  \"hw\": {\"rms_m\": 2e-3},\n"
      "  \"list\": [1, 2], \"flag\": true, \"events\": 4\n}\n");
  EXPECT_EQ(m.outcome, "safety_stop");
  ASSERT_TRUE(m.wall_seconds.has_value());
  EXPECT_DOUBLE_EQ(*m.wall_seconds, 0.25);
  ASSERT_EQ(m.metrics.size(), 4u);
  EXPECT_EQ(m.metrics[0].first, "md_N");
  EXPECT_EQ(m.metrics[1].first, "peak_force_N");
  EXPECT_FALSE(m.metrics[1].second.has_value());
  EXPECT_EQ(m.metrics[2].first, "hw.rms_m");
  EXPECT_EQ(m.metrics[3].first, "events");
  EXPECT_THROW(parse_metrics_json("{\"a\": }"), std::runtime_error);
}

TrialResult result(int s, const char* stem, int k, const char* outcome,
                   std::vector<MetricEntry> metrics) {
  TrialResult r;
  r.scenario_index = s;
  r.scenario = stem;
  r.trial = k;
  r.seed = 1 + static_cast<std::uint64_t>(k);
  r.outcome = outcome;
  r.metrics = std::move(metrics);
  return r;
}

TEST(BatchTables, ColumnsAreTheUnionInFirstSeenOrder) {
  std::vector<TrialResult> rs = {result(1, "B", 0, "success", {{"md_N", 2.0}, {"hw_x", 1.0}}),
                                 result(0, "A", 1, "success", {{"md_N", 1.25}}),
                                 result(0, "A", 0, "error", {})};
  sort_results(rs);
  EXPECT_EQ(results_csv(rs),
            "scenario,trial,seed,outcome,md_N,hw_x\n"
            "A,0,1,error,,\n"
            "A,1,2,success,1.25,\n"
            "B,0,1,success,2,1\n");
}

TEST(BatchSummary, AttemptsOutcomesAndSuccessOnlyMedians) {
  std::vector<TrialResult> rs = {result(0, "A", 0, "safety_stop", {{"md_N", 40.0}}),
                                 result(0, "A", 1, "safety_stop", {{"md_N", 30.0}}),
                                 result(0, "A", 2, "success", {{"md_N", 2.0}}),
                                 result(0, "A", 3, "success", {{"md_N", 4.0}})};
  BatchInfo info;
  info.scenarios = {"A"};
  info.trials = 4;
  info.version = "1.2.3";
  const std::string js = summary_json(info, rs);
  EXPECT_NE(js.find("\"outcomes\": {\"success\": 2, \"safety_stop\": 2, \"chalk_broken\": 0, "
                    "\"interrupted\": 0, \"error\": 0}"),
            std::string::npos)
      << js;
  EXPECT_NE(js.find("\"to_first_success\": 3, \"mean_per_success\": 2, \"success_rate\": 0.5"),
            std::string::npos)
      << js;
  // All trials: 2, 4, 30, 40 -> median 17, q1 3.5, q3 32.5.
  EXPECT_NE(js.find("\"md_N\": {\"median\": 17, \"q1\": 3.5, \"q3\": 32.5, \"iqr\": 29, "
                    "\"min\": 2, \"max\": 40, \"n\": 4}"),
            std::string::npos)
      << js;
  EXPECT_NE(js.find("\"success_only\": {\"md_N\": {\"median\": 3, \"n\": 2}, \"delta_fmax_N\": "
                    "{\"median\": null, \"n\": 0}}"),
            std::string::npos)
      << js;
  EXPECT_EQ(js, summary_json(info, rs));
}

}  // namespace
}  // namespace teleop::app
