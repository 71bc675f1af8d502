#pragma once
/// \file The batch as teleop-report reads it: results.csv (one row per trial) and summary.json
/// (manifest and per-scenario statistics). Reading is strict: any malformed line or value is a
/// ReportError naming the file and line. Trial folders are read separately (trial_data.h).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "claims_data.h"

namespace teleop::report {

/// The outcomes a trial can have, in the order the report lists them.
inline const std::vector<std::string> kOutcomes = {"success", "safety_stop", "chalk_broken",
                                                   "interrupted", "error"};

/// One row of results.csv.
struct TrialResult {
  std::string scenario;  ///< scenario file stem, e.g. "C-virtual-feedback-saturation"
  int trial = 0;         ///< trial index within the scenario
  long long seed = 0;    ///< the trial's seed (names its folder seed-<seed>)
  std::string outcome;   ///< one of kOutcomes
  int line = 0;          ///< line of results.csv it came from
  std::map<std::string, double> metrics;  ///< every other column; missing cells are absent

  /// The metric `name`, or nullopt if missing.
  std::optional<double> metric(const std::string& name) const;
  /// The folder of this trial relative to the batch directory: trials/<scenario>/seed-<seed>.
  std::string folder() const;
};

/// Median, quartiles and range of one metric over a scenario's trials (summary.json).
struct MetricStats {
  double median = 0, q1 = 0, q3 = 0, iqr = 0, min = 0, max = 0;
  int n = 0;  ///< trials with a value
};

/// Attempts-before-success statistics of a scenario (summary.json "attempts").
struct AttemptStats {
  std::optional<double> to_first_success;  ///< trials up to and including the first success
  std::optional<double> mean_per_success;  ///< trials per success
  double success_rate = 0;
};

/// One scenario of summary.json.
struct ScenarioSummary {
  int trials = 0;
  std::map<std::string, int> outcomes;  ///< outcome -> count (absent = 0)
  AttemptStats attempts;
  std::map<std::string, MetricStats> metrics;
};

/// The "batch" object of summary.json.
struct BatchManifest {
  std::vector<std::string> scenarios;  ///< stems, in run order
  int trials = 0;
  long long base_seed = 0;
  std::string shard;  ///< "i/n", or empty when not sharded
  int jobs = 0;
  std::string version;
};

/// Everything the report needs from the batch directory except the trial folders.
struct Batch {
  std::string dir;  ///< the batch directory as given
  BatchManifest manifest;
  std::map<std::string, ScenarioSummary> summaries;  ///< by stem
  std::vector<TrialResult> results;                  ///< results.csv rows, file order
  std::vector<std::string> metric_columns;           ///< results.csv columns after outcome
  std::vector<ClaimSet> claims;                      ///< summary.json "claims" (may be empty)
  std::vector<std::string> warnings;                 ///< input problems that do not stop the report

  /// The results.csv columns `traits.<name>` (the drawn operator traits), in file order.
  std::vector<std::string> trait_columns() const;
  /// Trials of `scenario` with that outcome: summary.json's count when it has the scenario's
  /// outcomes, else counted in results.csv.
  int outcome_count(const std::string& scenario, const std::string& outcome) const;
  /// The claims' reference value (the paper's) of `metric` for `scenario`: the first claims
  /// entry that has one; nullopt if none has.
  std::optional<double> reference(const std::string& scenario, const std::string& metric) const;

  /// Scenario stems in report order: the manifest's, then any others found in results.csv.
  std::vector<std::string> scenario_order() const;
  /// The results.csv rows of one scenario, file order.
  std::vector<const TrialResult*> trials_of(const std::string& scenario) const;
  /// The statistics of `metric` for `scenario`: from summary.json when present there, else
  /// computed from results.csv; nullopt if no trial has a value.
  std::optional<MetricStats> stats(const std::string& scenario, const std::string& metric) const;
};

/// Reads results.csv and summary.json from `dir`. Throws ReportError on any problem.
Batch read_batch(const std::string& dir);

/// Parses summary.json text (`path` names it in errors) into `batch`. Throws ReportError.
void parse_summary(const std::string& path, const std::string& text, Batch& batch);
/// Reads results.csv at `path` into `batch`. Throws ReportError.
void read_results(const std::string& path, Batch& batch);

/// Median, quartiles (linear interpolation between order statistics) and range of the finite
/// values in `values`; nullopt if there are none.
std::optional<MetricStats> compute_stats(std::vector<double> values);

}  // namespace teleop::report
