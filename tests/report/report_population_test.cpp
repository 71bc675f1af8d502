// The population part of teleop-report (issue 17): summary.json "claims" read leniently, the
// claims and operators tables, the scenario labels, the pairing by seed, and the population
// figures written for a synthetic batch folder (results.csv + summary.json, no trials/).
#include <gtest/gtest.h>

#include <QApplication>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "batch_data.h"
#include "html_population.h"
#include "html_report.h"
#include "plausible_png.h"
#include "population_report.h"
#include "report_figures.h"

namespace fs = std::filesystem;
using namespace teleop::report;

namespace {

const char* const kManifest = R"("batch": {"scenarios": ["A-measured-feedback",
    "B-virtual-feedback", "C-virtual-feedback-saturation", "freehand"], "trials": 3,
    "base_seed": 1, "shard": null, "jobs": 1, "version": "0.1.0"}, "scenarios": {})";

const char* const kClaims = R"("claims": [{"name": "Paper <test>",
    "scenarios": {"A": "A-measured-feedback", "B": "B-virtual-feedback",
                  "C": "C-virtual-feedback-saturation", "human": "freehand"},
    "reference": {"A-measured-feedback": {"md_N": 48.32, "delta_fmax_N": 80.4,
                                          "peak_force_N": -92.56},
                  "freehand": {"md_N": 0, "peak_force_N": -12.16}},
    "paired": [{"scenario": "C-virtual-feedback-saturation", "other": "B-virtual-feedback",
                "metric": "md_N"},
               {"scenario": "C-virtual-feedback-saturation", "other": "nowhere",
                "metric": "md_N"}],
    "results": [
      {"text": "A: median MD >= 20 N", "op": "at_least", "value": 20.056, "bound": 20, "n": 3,
       "met": true},
      {"text": "freehand: mean <b>in</b> 10 %", "op": "between", "value": -7.398,
       "bound": -7.975, "bound_high": -6.525, "n": 3, "met": true},
      {"text": "C: peak above -20 N", "op": "at_least", "value": -21.05, "bound": -20, "n": 3,
       "met": false},
      {"text": "no data", "op": "below", "value": null, "bound": 1, "n": 0, "met": false}]}])";

std::string summary(const std::string& claims) {
  return "{" + std::string(kManifest) + (claims.empty() ? "" : ", " + claims) + "}";
}

Batch parsed(const std::string& claims) {
  Batch b;
  parse_summary("summary.json", summary(claims), b);
  return b;
}

TrialResult trial(const std::string& stem, long long seed, const std::string& outcome,
                  std::map<std::string, double> metrics) {
  TrialResult r;
  r.scenario = stem;
  r.seed = seed;
  r.trial = static_cast<int>(seed - 1);
  r.outcome = outcome;
  r.metrics = std::move(metrics);
  return r;
}

/// A QApplication for the whole test program (QCustomPlot is a QWidget), off screen; deleted
/// by gtest before static destruction.
class QtEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
    app_ = std::make_unique<QApplication>(argc_, argv_);
  }
  void TearDown() override { app_.reset(); }

 private:
  int argc_ = 1;
  char name_[13] = "report_tests";
  char* argv_[2] = {name_, nullptr};
  std::unique_ptr<QApplication> app_;
};
[[maybe_unused]] ::testing::Environment* const kQt =
    ::testing::AddGlobalTestEnvironment(new QtEnvironment);

/// A batch folder with results.csv (A, B, C with 6 operators each, a one-trial freehand, every
/// outcome) and summary.json with `claims`; no trials/.
std::string synthetic_batch(const std::string& name, const std::string& claims) {
  const fs::path dir = fs::temp_directory_path() / "teleop_report_population_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << summary(claims);
  std::ofstream csv(dir / "results.csv");
  csv << "scenario,trial,seed,outcome,md_N,delta_fmax_N,peak_force_N,traits.delay,"
         "traits.mystery\n";
  const char* outcomes[] = {"success",     "safety_stop", "chalk_broken",
                            "interrupted", "error",       "success"};
  for (int k = 0; k < 6; ++k) {
    const int seed = k + 1;
    const double b = 10.0 + 5.0 * k;
    csv << "A-measured-feedback," << k << ',' << seed << ',' << outcomes[k] << ',' << 15 + k << ','
        << 60 + 4 * k << ',' << -72 - 4 * k << ',' << 0.15 + 0.01 * k << ",7\n";
    csv << "B-virtual-feedback," << k << ',' << seed << ",success," << b << ',' << 3 * b << ','
        << -12 - 3 * b << ',' << 0.15 + 0.01 * k << ",7\n";
    // Operator 4 does worse in C than in B: the paired view must show it.
    const double c = seed == 4 ? b + 3.0 : 2.0 + 0.3 * k;
    csv << "C-virtual-feedback-saturation," << k << ',' << seed << ",success," << c << ',' << 2 * c
        << ',' << -14 - 2 * c << ',' << 0.15 + 0.01 * k << ",7\n";
  }
  csv << "freehand,0,1,success,0.6,1.5,-11.8,0.15,7\n";
  return dir.string();
}

bool has_figure(const ReportFigures& f, const QString& file) {
  return std::any_of(f.figures.begin(), f.figures.end(),
                     [&](const Figure& x) { return x.file == QStringLiteral("figures/") + file; });
}

}  // namespace

TEST(Claims, ReadsNamesReferencePairedAndResults) {
  const Batch b = parsed(kClaims);
  EXPECT_TRUE(b.warnings.empty());
  ASSERT_EQ(b.claims.size(), 1u);
  const ClaimSet& set = b.claims[0];
  EXPECT_EQ(set.name, "Paper <test>");
  EXPECT_EQ(set.scenarios.at("human"), "freehand");
  EXPECT_EQ(set.short_name("B-virtual-feedback"), "B");
  EXPECT_FALSE(set.short_name("elsewhere"));
  EXPECT_DOUBLE_EQ(*b.reference("A-measured-feedback", "peak_force_N"), -92.56);
  EXPECT_FALSE(b.reference("B-virtual-feedback", "md_N"));
  ASSERT_EQ(set.paired.size(), 2u);
  EXPECT_EQ(set.paired[0].other, "B-virtual-feedback");
  ASSERT_EQ(set.results.size(), 4u);
  EXPECT_EQ(set.met_count(), 2);
  EXPECT_EQ(set.results[1].op, "between");
  EXPECT_DOUBLE_EQ(*set.results[1].bound_high, -6.525);
  EXPECT_FALSE(set.results[3].value);  // null: no data
}

TEST(Claims, NoClaimsKeyMeansNoClaimsAndNoProblems) {
  const Batch b = parsed("");
  EXPECT_TRUE(b.claims.empty());
  EXPECT_TRUE(b.warnings.empty());
}

TEST(Claims, MalformedClaimsAreRecordedNotFatal) {
  Batch b;
  EXPECT_NO_THROW(b = parsed(R"("claims": 5)"));
  EXPECT_TRUE(b.claims.empty());
  ASSERT_EQ(b.warnings.size(), 1u);
  EXPECT_EQ(b.warnings[0],
            "summary.json: key 'claims': expected an array of claims entries; claims left out");

  b = parsed(R"("claims": [7, {"name": "x", "scenarios": {"A": 3},
      "reference": {"A-x": {"md_N": "big"}}, "paired": [{"scenario": "C"}],
      "results": [{"text": 1}, {"text": "t", "op": "near", "met": true},
                  {"text": "t", "op": "at_most", "value": "x", "bound": 1, "met": true},
                  {"text": "t", "op": "at_most", "value": 1, "bound": 2, "met": "yes"},
                  {"text": "kept", "op": "at_most", "value": 1, "bound": 2, "n": 4,
                   "met": true}]}])");
  ASSERT_EQ(b.claims.size(), 1u);
  ASSERT_EQ(b.claims[0].results.size(), 1u);
  EXPECT_EQ(b.claims[0].results[0].text, "kept");
  EXPECT_TRUE(b.claims[0].scenarios.empty());
  EXPECT_TRUE(b.claims[0].reference.empty());
  EXPECT_TRUE(b.claims[0].paired.empty());
  const std::vector<std::string> keys = {"'claims[0]'",
                                         "'claims[1].scenarios.A'",
                                         "'claims[1].reference.A-x.md_N'",
                                         "'claims[1].paired[0]'",
                                         "'claims[1].results[0].text'",
                                         "'claims[1].results[1].op'",
                                         "'claims[1].results[2].value'",
                                         "'claims[1].results[3].met'"};
  ASSERT_EQ(b.warnings.size(), keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    EXPECT_NE(b.warnings[i].find("summary.json: key " + keys[i]), std::string::npos)
        << b.warnings[i];
  }

  b = parsed(R"("claims": [{"name": "no results"}])");
  ASSERT_EQ(b.claims.size(), 1u);
  EXPECT_NE(b.warnings.at(0).find("'claims[0].results': expected an array"), std::string::npos);
}

TEST(ClaimsHtml, TableShowsMetAndNotMetNearTheTop) {
  Batch b = parsed(kClaims);
  const QString html = render_html(b, {});
  EXPECT_TRUE(html.contains(QStringLiteral("<h2>Claims</h2>")));
  EXPECT_LT(html.indexOf(QStringLiteral("<h2>Claims")), html.indexOf(QStringLiteral("Paper vs")));
  EXPECT_GT(html.indexOf(QStringLiteral("<h2>Claims")), html.indexOf(QStringLiteral("<h2>Batch")));
  EXPECT_TRUE(
      html.contains(QStringLiteral("Paper &lt;test&gt; — <span class=\"notmet\">2 of 4 "
                                   "met</span>")));
  EXPECT_EQ(html.count(QStringLiteral("✓ met")), 2);
  EXPECT_EQ(html.count(QStringLiteral("✗ not met")), 2);
  EXPECT_TRUE(html.contains(QStringLiteral("<td>20.06</td><td>≥ 20</td><td>3</td>")));
  EXPECT_TRUE(html.contains(QStringLiteral("in [−7.975, −6.525]")));
  EXPECT_TRUE(html.contains(QStringLiteral("<td>—</td><td>&lt; 1</td><td>0</td>")));
  EXPECT_TRUE(html.contains(QStringLiteral("mean &lt;b&gt;in&lt;/b&gt; 10 %")));
  EXPECT_TRUE(html.contains(QStringLiteral("C = <code>C-virtual-feedback-saturation</code>")));
}

TEST(ClaimsHtml, NoClaimsNoSection) {
  const QString html = render_html(parsed(""), {});
  EXPECT_FALSE(html.contains(QStringLiteral("<h2>Claims")));
  EXPECT_FALSE(html.contains(QStringLiteral("met</")));
  EXPECT_FALSE(html.contains(QStringLiteral("<h2>Operators")));
}

TEST(ClaimsHtml, UnreadableClaimsAreListed) {
  const QString html = render_html(parsed(R"("claims": {"oops": 1})"), {});
  EXPECT_TRUE(html.contains(QStringLiteral("<h2>Claims")));
  EXPECT_TRUE(html.contains(QStringLiteral("could not be read")));
  EXPECT_TRUE(html.contains(QStringLiteral("key &#39;claims&#39;: expected an array")));
}

TEST(ClaimsHtml, ValueAndBoundAreToldApart) {
  EXPECT_EQ(format_claim_number(20.055280005, 20.0), QStringLiteral("20.06"));
  EXPECT_EQ(format_claim_number(20.00004, 20.0), QStringLiteral("20.00004"));
  EXPECT_EQ(format_claim_number(-21.048236743), QStringLiteral("−21.05"));
  EXPECT_EQ(format_claim_number(0.000912607), QStringLiteral("0.0009126"));
  EXPECT_EQ(format_claim_number(std::nullopt), QStringLiteral("—"));
}

TEST(OperatorsHtml, TraitMedianAndRangeOverOperatorsInDisplayUnits) {
  Batch b;
  b.metric_columns = {"md_N", "traits.delay", "traits.mystery"};
  // Seeds 1-3 in two scenarios: the traits are the seed's, each operator counts once.
  for (const std::string stem : {"A-x", "B-y"}) {
    for (int seed = 1; seed <= 3; ++seed) {
      b.results.push_back(
          trial(stem, seed, "success", {{"traits.delay", 0.1 * seed}, {"traits.mystery", 5}}));
    }
  }
  EXPECT_EQ(b.trait_columns(), (std::vector<std::string>{"traits.delay", "traits.mystery"}));
  const QString html = population_table(b);
  EXPECT_TRUE(html.contains(QStringLiteral("The 3 simulated operators")));
  EXPECT_TRUE(html.contains(QStringLiteral(
      "<td class=\"name\">delay</td><td class=\"unit\">ms</td><td>200</td><td>100</td>"
      "<td>300</td><td>3</td>")));
  EXPECT_TRUE(
      html.contains(QStringLiteral("<td class=\"name\">mystery</td><td class=\"unit\">"
                                   "</td><td>5.00</td>")));
  EXPECT_TRUE(render_html(b, {}).contains(QStringLiteral("<h2>Operators")));
}

TEST(Population, LabelsAreShortAndUnambiguous) {
  const Batch with_claims = parsed(kClaims);
  EXPECT_EQ(population_label(with_claims, "A-measured-feedback"), QStringLiteral("A"));
  EXPECT_EQ(population_label(with_claims, "freehand"), QStringLiteral("freehand"));
  Batch plain;
  plain.manifest.scenarios = {"A-measured-feedback", "B-one", "B-two-of-them", "freehand"};
  EXPECT_EQ(population_label(plain, "A-measured-feedback"), QStringLiteral("A"));
  EXPECT_EQ(population_label(plain, "B-two-of-them"), QStringLiteral("B-two-of-\nthem"));
  EXPECT_EQ(population_label(plain, "freehand"), QStringLiteral("freehand"));
  EXPECT_EQ(label_key(plain), QStringLiteral(" Scenarios: A = A-measured-feedback."));
}

TEST(Population, ReferenceFromClaimsElseThePapersTable) {
  const Batch with_claims = parsed(kClaims);
  EXPECT_DOUBLE_EQ(*paper_reference(with_claims, "A-measured-feedback", "md_N"), 48.32);
  const Batch plain;
  EXPECT_DOUBLE_EQ(*paper_reference(plain, "B-virtual-feedback", "peak_force_N"), -149.37);
  EXPECT_DOUBLE_EQ(*paper_reference(plain, "freehand", "peak_force_N"), -12.16);
  EXPECT_FALSE(paper_reference(plain, "other", "md_N"));
}

TEST(Population, PairedViewMatchesOperatorsBySeed) {
  Batch b = parsed(kClaims);
  for (int seed : {1, 2, 3})
    b.results.push_back(trial("B-virtual-feedback", seed, "success", {{"md_N", 10.0 * seed}}));
  for (int seed : {2, 3, 4})
    b.results.push_back(
        trial("C-virtual-feedback-saturation", seed, "success", {{"md_N", 1.0 * seed}}));
  b.results.push_back(trial("C-virtual-feedback-saturation", 5, "error", {}));
  const auto comparisons = paired_comparisons(b);
  ASSERT_EQ(comparisons.size(), 2u);
  const PairedView v = paired_view(b, comparisons[0]);
  EXPECT_EQ(v.left_label, QStringLiteral("B"));
  EXPECT_EQ(v.right_label, QStringLiteral("C"));
  ASSERT_EQ(v.points.size(), 2u);
  EXPECT_EQ(v.points[0].seed, 2);
  EXPECT_DOUBLE_EQ(v.points[0].left, 20.0);
  EXPECT_DOUBLE_EQ(v.points[0].right, 2.0);
  EXPECT_TRUE(paired_view(b, comparisons[1]).points.empty());
}

TEST(PopulationFigures, WrittenForASyntheticBatchWithClaims) {
  const std::string dir = synthetic_batch("claims", kClaims);
  const Batch batch = read_batch(dir);
  const ReportFigures f = write_figures(batch);
  for (const char* file : {"population-distributions.png",
                           "paired-md_N-C-virtual-feedback-saturation-vs-B-virtual-feedback.png",
                           "outcome-counts.png"}) {
    EXPECT_TRUE(has_figure(f, QString::fromLatin1(file))) << file;
    test::expect_plausible_png(QString::fromStdString(dir + "/figures/" + file));
  }
  // The paired entry naming a scenario the batch did not run is listed as not drawn.
  EXPECT_TRUE(std::any_of(f.missing.begin(), f.missing.end(), [](const QString& m) {
    return m.contains(QStringLiteral("no operator (seed) has md_N in both"));
  }));
  const QString html = render_html(batch, f);
  EXPECT_TRUE(html.contains(QStringLiteral("<h2>Claims")));
  EXPECT_TRUE(html.contains(QStringLiteral("<h2>Operators")));
  EXPECT_TRUE(html.contains(QStringLiteral("src=\"figures/population-distributions.png\"")));
}

TEST(PopulationFigures, NoClaimsNoPairedFigureButDistributionsAndOutcomes) {
  const std::string dir = synthetic_batch("plain", "");
  const Batch batch = read_batch(dir);
  const ReportFigures f = write_figures(batch);
  EXPECT_TRUE(has_figure(f, QStringLiteral("population-distributions.png")));
  EXPECT_TRUE(has_figure(f, QStringLiteral("outcome-counts.png")));
  for (const Figure& fig : f.figures) EXPECT_FALSE(fig.file.contains(QStringLiteral("paired")));
  EXPECT_FALSE(fs::exists(dir + "/figures/paired-md_N-C-virtual-feedback-saturation-vs-"
                                "B-virtual-feedback.png"));
  EXPECT_FALSE(render_html(batch, f).contains(QStringLiteral("<h2>Claims")));
}

TEST(PopulationFigures, BatchWithoutMetricsHasNoDistributions) {
  Batch b;
  b.dir = (fs::temp_directory_path() / "teleop_report_population_test" / "empty").string();
  fs::create_directories(b.dir + "/figures");
  b.results.push_back(trial("A-x", 1, "error", {}));
  ReportFigures f;
  write_population_figures(b, f);
  EXPECT_TRUE(has_figure(f, QStringLiteral("outcome-counts.png")));
  EXPECT_FALSE(has_figure(f, QStringLiteral("population-distributions.png")));
  EXPECT_TRUE(std::any_of(f.missing.begin(), f.missing.end(), [](const QString& m) {
    return m.contains(QStringLiteral("no trial has MD"));
  }));
}
