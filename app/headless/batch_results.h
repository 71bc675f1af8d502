#pragma once
/// \file Batch results: one TrialResult per trial, from the trial's RunWriter metrics, and the
/// deterministic tables written from them (results.csv, timing.csv). Qt-free.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "batch_sweep.h"
#include "teleop/engine/run_writer.h"

namespace teleop::app {

/// A metric of metrics.json: key (nested objects flattened as "a.b") and value
/// (nullopt for JSON null).
using MetricEntry = std::pair<std::string, std::optional<double>>;

/// What one trial produced.
struct TrialResult {
  int scenario_index = 0;  ///< position of the scenario in the batch's --scenarios list
  int point = 0;           ///< sweep point (0 without a sweep)
  std::string scenario;    ///< scenario file stem
  int trial = 0;           ///< k, 0-based index within the scenario (seed = base + k)
  std::uint64_t seed = 0;
  std::string outcome;                 ///< metrics.json's outcome, or "error" when the trial threw
  std::string error;                   ///< the message when outcome == "error"
  std::vector<MetricEntry> metrics;    ///< per-trial metrics, in metrics.json order
  std::optional<double> wall_seconds;  ///< loop wall time (timing.csv only)
};

/// Keys of metrics.json that are not results.csv columns: wall-clock dependent values and
/// per-run constants (the seed, already a column; the freehand reference figures).
const std::vector<std::string>& excluded_metric_keys();

/// The results.csv metrics of a run, from what its RunWriter wrote to metrics.json: every
/// numeric or null entry in order (an object's members as "key.member"), without
/// excluded_metric_keys().
std::vector<MetricEntry> metric_entries(const RunMetrics& metrics);

/// Sorts results by sweep point, then scenario order, then seed.
void sort_results(std::vector<TrialResult>& results);

/// Metric column names: the union of every result's metric keys, in first-seen order over
/// the (sorted) results.
std::vector<std::string> metric_columns(const std::vector<TrialResult>& results);

/// Formats a number as the CSV logs do (teleop::format_log_number); "" for nullopt or
/// non-finite values.
std::string format_number(std::optional<double> x);

/// results.csv text: `scenario,trial,seed,outcome,<metric columns>`, one row per result; with
/// an active `sweep`, `point` and one column per swept key (the value as given) follow
/// `outcome`.
std::string results_csv(const std::vector<TrialResult>& results, const Sweep& sweep = {});

/// timing.csv text: `scenario,seed,wall_seconds`; with an active `sweep`,
/// `scenario,point,seed,wall_seconds`.
std::string timing_csv(const std::vector<TrialResult>& results, const Sweep& sweep = {});

/// One row of a results.csv as read back by --merge.
struct ResultsRow {
  std::string scenario;
  int trial = 0;
  std::uint64_t seed = 0;
  std::string outcome;
  int point = 0;  ///< set by the reader from the point folder the file is in
};

/// The metric columns of results.csv text (its header after scenario,trial,seed,outcome).
std::vector<std::string> results_csv_metric_columns(const std::string& text);

/// Parses results.csv text (only the first four columns). Throws std::runtime_error naming
/// `name` and the line on malformed input.
std::vector<ResultsRow> parse_results_csv(const std::string& text, const std::string& name);

/// Parses timing.csv text into (scenario, seed, wall seconds) rows; throws like
/// parse_results_csv().
std::vector<std::pair<std::pair<std::string, std::uint64_t>, std::optional<double>>>
parse_timing_csv(const std::string& text, const std::string& name);

/// Reads a whole file; throws std::runtime_error naming it when it cannot be read.
std::string read_text_file(const std::string& path);

/// Writes a whole file; throws std::runtime_error naming it on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace teleop::app
