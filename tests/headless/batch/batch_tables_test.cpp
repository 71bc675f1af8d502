// Batch tables: quantiles, in-memory trial metrics, results.csv columns, summary.json statistics.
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

TEST(BatchMetrics, InMemoryInOrderWithoutExcludedKeys) {
  RunMetrics m = {
      {"scenario", "\"x\"", std::nullopt, false, {}},
      {"outcome", "\"safety_stop\"", std::nullopt, false, {}},
      {"seed", "3", 3.0, true, {}},
      metric_number("wall_seconds", 0.25),
      metric_number("real_time_factor", 40),
      metric_number("md_N", 1.5),
      metric_number("human_mean_N", -7.25),
      metric_number("peak_force_N", std::nan("")),
      {"traits", "{\"gain\": 0.002}", std::nullopt, false, {metric_number("gain", 2e-3)}},
      {"note", "\"open loop\"", std::nullopt, false, {}},
      {"events", "4", 4.0, true, {}}};
  const std::vector<MetricEntry> e = metric_entries(m);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].first, "md_N");
  EXPECT_DOUBLE_EQ(*e[0].second, 1.5);
  EXPECT_EQ(e[1].first, "peak_force_N");
  EXPECT_FALSE(e[1].second.has_value());  // null in metrics.json: an empty results.csv cell
  EXPECT_EQ(e[2].first, "traits.gain");
  EXPECT_EQ(e[3].first, "events");
  EXPECT_DOUBLE_EQ(*e[3].second, 4.0);
  // metrics.json of the same entries: the text --merge reads back.
  EXPECT_EQ(metrics_json({m[5], m[7], m[8]}),
            "{\n  \"md_N\": 1.5,\n  \"peak_force_N\": null,\n  \"traits\": {\"gain\": 0.002}\n}\n");
}

TEST(BatchMetrics, ResultsCsvMetricColumns) {
  EXPECT_EQ(results_csv_metric_columns("scenario,trial,seed,outcome,md_N,events\nA,0,1,x,1,2\n"),
            (std::vector<std::string>{"md_N", "events"}));
  EXPECT_TRUE(results_csv_metric_columns("scenario,trial,seed,outcome\n").empty());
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
