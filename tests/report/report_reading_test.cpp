// The reading layer of teleop-report: CSV by column name with file:line errors, summary.json,
// statistics, chalk strokes, the choice of the representative trial.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "batch_data.h"
#include "csv_table.h"
#include "error_text.h"
#include "report_error.h"
#include "report_figures.h"
#include "trial_data.h"

namespace fs = std::filesystem;
using namespace teleop::report;

namespace {

/// Writes `text` to a fresh file under the test temp dir and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "teleop_report_reading_test";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// The message of the ReportError `f` throws ("" if it does not throw).
template <typename F>
std::string error_of(F f) {
  return teleop::test::error_text<ReportError>(f);
}

const char* const kHeader = "scenario,trial,seed,outcome,md_N,delta_fmax_N\n";

}  // namespace

TEST(CsvTable, ReadsColumnsByNameAndMissingCells) {
  const auto path = write_temp("ok.csv", "b,a,c\n1,x,\n\"4,5\",\"say \"\"hi\"\"\",2.5\r\n\n");
  const CsvTable t = CsvTable::read(path);
  ASSERT_EQ(t.row_count(), 2u);
  EXPECT_EQ(t.text(0, "a"), "x");
  EXPECT_EQ(t.text(1, "b"), "4,5");
  EXPECT_EQ(t.text(1, "a"), "say \"hi\"");
  EXPECT_TRUE(std::isnan(t.number(0, "c")));
  EXPECT_DOUBLE_EQ(t.number(1, "c"), 2.5);
  EXPECT_TRUE(std::isnan(t.number(0, "absent")));
  EXPECT_EQ(t.line_of(1), 3);
}

TEST(CsvTable, KeepsOnlyRequestedColumns) {
  const auto path = write_temp("keep.csv", "t,junk,f\n0,zz,1\n0.001,yy,2\n");
  const CsvTable t = CsvTable::read(path, {"t", "f", "not_there"});
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"t", "f"}));
  EXPECT_EQ(t.numbers("f"), (std::vector<double>{1, 2}));
  EXPECT_FALSE(t.has("junk"));
}

TEST(CsvTable, WrongCellCountNamesTheLine) {
  const auto path = write_temp("short.csv", "a,b,c\n1,2,3\n4,5\n");
  EXPECT_EQ(error_of([&] { CsvTable::read(path); }),
            path + ":3: 2 cells, but the header has 3 columns");
}

TEST(CsvTable, NotANumberNamesLineAndColumn) {
  const auto path = write_temp("nan.csv", "a,b\n1,2\n3,x4\n");
  const CsvTable t = CsvTable::read(path);
  EXPECT_EQ(error_of([&] { t.numbers("b"); }), path + ":3: column 'b': 'x4' is not a number");
}

TEST(CsvTable, UnreadableAndEmptyFiles) {
  EXPECT_NE(error_of([] { CsvTable::read("/nonexistent/results.csv"); }).find("cannot open"),
            std::string::npos);
  const auto empty = write_temp("empty.csv", "");
  EXPECT_NE(error_of([&] { CsvTable::read(empty); }).find("empty file"), std::string::npos);
  const auto quote = write_temp("quote.csv", "a,b\n\"open,1\n");
  EXPECT_EQ(error_of([&] { CsvTable::read(quote); }), quote + ":2: unterminated quote");
}

TEST(Results, ReadsTrialsAndToleratesExtraAndMissingColumns) {
  const auto path =
      write_temp("results.csv", std::string("scenario,trial,seed,outcome,extra,md_N\n") +
                                    "A-x,0,1,success,7,1.5\nA-x,1,2,safety_stop,,\n");
  Batch b;
  read_results(path, b);
  ASSERT_EQ(b.results.size(), 2u);
  EXPECT_EQ(b.results[1].outcome, "safety_stop");
  EXPECT_EQ(b.results[1].seed, 2);
  EXPECT_DOUBLE_EQ(*b.results[0].metric("md_N"), 1.5);
  EXPECT_FALSE(b.results[1].metric("md_N"));
  EXPECT_FALSE(b.results[0].metric("delta_fmax_N"));
  EXPECT_EQ(b.results[0].folder(), "trials/A-x/seed-1");
}

TEST(Results, RejectsBadRowsWithTheirLine) {
  Batch b;
  const auto bad_outcome =
      write_temp("r1.csv", std::string(kHeader) + "A,0,1,success,1,2\nA,1,2,won,1,2\n");
  EXPECT_EQ(error_of([&] { read_results(bad_outcome, b); }),
            bad_outcome + ":3: column 'outcome': unknown outcome 'won'");
  const auto bad_seed = write_temp("r2.csv", std::string(kHeader) + "A,0,1.5,success,1,2\n");
  EXPECT_EQ(error_of([&] { read_results(bad_seed, b); }),
            bad_seed + ":2: column 'seed': '1.5' is not an integer");
  const auto bad_stem = write_temp("r3.csv", std::string(kHeader) + "../etc,0,1,success,1,2\n");
  EXPECT_NE(error_of([&] { read_results(bad_stem, b); }).find(":2: column 'scenario'"),
            std::string::npos);
  const auto no_seed = write_temp("r4.csv", "scenario,trial,outcome\nA,0,success\n");
  EXPECT_EQ(error_of([&] { read_results(no_seed, b); }),
            no_seed + ":1: the header has no 'seed' column");
}

TEST(Summary, ParsesManifestOutcomesAttemptsAndMetrics) {
  Batch b;
  parse_summary("summary.json", R"({"batch": {"scenarios": ["A-x", "C-y"], "trials": 3,
      "base_seed": 10, "shard": null, "jobs": 2, "version": "0.1.0"},
    "scenarios": {"A-x": {"trials": 3, "outcomes": {"success": 1, "safety_stop": 2},
      "attempts": {"to_first_success": 3, "mean_per_success": 3.0, "success_rate": 0.33},
      "metrics": {"md_N": {"median": 4, "q1": 3, "q3": 5, "iqr": 2, "min": 1, "max": 9, "n": 3},
                  "hw_coverage": {"median": null, "q1": null, "q3": null, "n": 0}}}}})",
                b);
  EXPECT_EQ(b.manifest.scenarios, (std::vector<std::string>{"A-x", "C-y"}));
  EXPECT_EQ(b.manifest.base_seed, 10);
  EXPECT_TRUE(b.manifest.shard.empty());
  const ScenarioSummary& a = b.summaries.at("A-x");
  EXPECT_EQ(a.outcomes.at("safety_stop"), 2);
  EXPECT_EQ(*a.attempts.to_first_success, 3);
  EXPECT_DOUBLE_EQ(a.metrics.at("md_N").q3, 5);
  EXPECT_FALSE(a.metrics.contains("hw_coverage"));
}

TEST(Summary, ErrorsNameTheLineOrTheKey) {
  Batch b;
  EXPECT_EQ(error_of([&] {
              parse_summary("s.json", "{\n\"batch\": {\n  \"trials\": ,\n}}", b);
            }).substr(0, 9),
            "s.json:3:");
  EXPECT_EQ(error_of([&] {
              parse_summary("s.json", R"({"batch": {"scenarios": [], "trials": "x"}})", b);
            }),
            "s.json: key 'batch.trials': expected a number");
}

TEST(Stats, MedianAndQuartilesInterpolate) {
  const auto s = compute_stats({4, 1, 3, 2, kMissing});
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->median, 2.5);
  EXPECT_DOUBLE_EQ(s->q1, 1.75);
  EXPECT_DOUBLE_EQ(s->q3, 3.25);
  EXPECT_EQ(s->n, 4);
  EXPECT_FALSE(compute_stats({kMissing}));
}

TEST(Trace, SplitsStrokesAtTimeGaps) {
  const auto path =
      write_temp("trace.csv",
                 "t,x,y,normal_force_N\n1.000,0,0,5\n1.001,0.001,0,5\n1.002,0.002,0,5\n"
                 "1.010,0.01,0,5\n1.011,0.011,0,\n");
  const Strokes s = read_trace(path);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].size(), 3u);
  EXPECT_EQ(s[1].size(), 2u);
  EXPECT_EQ(s[1][1].normal_force, 0.0);  // missing force: drawn faint
}

TEST(Trace, DecimatedTraceSplitsOnlyAtRealGaps) {
  const auto path = write_temp("trace10.csv",
                               "t,x,y,normal_force_N\n0.00,0,0,5\n0.01,1,0,5\n0.02,2,0,5\n"
                               "0.50,3,0,5\n0.51,4,0,5\n");
  EXPECT_EQ(read_trace(path).size(), 2u);
}

TEST(TrialLog, SaturationIntervalsFromAnyAxis) {
  const auto path = write_temp("log.csv",
                               "t,f_ee_z,sat_x,sat_z,other\n0,0,0,0,a\n0.001,-1,0,1,b\n"
                               "0.002,-2,1,0,c\n0.003,-3,0,0,d\n0.004,-4,1,1,e\n");
  const TrialLog log = read_trial_log(path);
  ASSERT_EQ(log.saturation.size(), 2u);
  EXPECT_DOUBLE_EQ(log.saturation[0].begin, 0.001);
  EXPECT_DOUBLE_EQ(log.saturation[0].end, 0.002);
  EXPECT_DOUBLE_EQ(log.saturation[1].begin, 0.004);
  EXPECT_TRUE(log.f_h_x.empty());
}

TEST(Representative, SuccessClosestToTheMedianElseFirst) {
  Batch b;
  const auto path = write_temp("rep.csv", std::string(kHeader) +
                                              "A,0,1,safety_stop,5.0,1\nA,1,2,success,1.0,1\n"
                                              "A,2,3,success,4.0,1\nA,3,4,success,9.0,1\n"
                                              "B,0,7,safety_stop,1,1\nB,1,8,error,,\n");
  read_results(path, b);
  // md_N of A: 5, 1, 4, 9 -> median 4.5; closest success: seed 3.
  EXPECT_EQ(choose_representative(b, "A")->seed, 3);
  EXPECT_EQ(choose_representative(b, "B")->seed, 7);  // no success: the first trial
  EXPECT_EQ(choose_representative(b, "none"), nullptr);
}

TEST(CsvTable, GarbageNeverCrashes) {
  const std::string inputs[] = {
      std::string("\0\1\2,\xff\xfe\n\"\n", 9), "scenario\n",        ",,,,\n,,\n",
      "a\n" + std::string(200000, 'x') + "\n", "\"a\"\"b,c\n1,2\n", "a,b\n1,2,3,4,5\n"};
  int i = 0;
  for (const std::string& text : inputs) {
    const auto path = write_temp("garbage" + std::to_string(i++) + ".csv", text);
    Batch b;
    EXPECT_NE(error_of([&] { read_results(path, b); }), "") << text.substr(0, 20);
    EXPECT_NO_FATAL_FAILURE({
      try {
        read_trace(path);
      } catch (const ReportError&) {
      }
    });
  }
}
