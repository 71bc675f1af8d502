#pragma once
/// \file A swept batch as the report reads it (docs/batch.md "Sweeps"): summary.json's sweep
/// header and points, and results.csv with its `point` and swept-key columns. Each point's
/// folder (points/point-<p>/) is an ordinary batch folder the usual report is made for.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace teleop::report {

/// One point of the sweep.
struct SweepPoint {
  int index = 0;
  std::string folder;               ///< relative to the batch folder, e.g. "points/point-0"
  std::vector<std::string> values;  ///< one per key, as given on the command line
};

/// One results.csv row of a swept batch.
struct SweepRow {
  std::string scenario;
  int point = 0;
  std::string outcome;
  std::map<std::string, double> metrics;  ///< finite values only
};

/// The whole swept batch.
struct SweepBatch {
  std::string dir;
  std::string mode;  ///< "product" or "zip"
  std::vector<std::string> scenarios;
  std::vector<std::string> keys;
  std::vector<SweepPoint> points;
  std::vector<std::string> metrics;  ///< metric columns, results.csv order, no traits.*
  std::vector<SweepRow> rows;
};

/// Whether `dir`/summary.json is a swept batch's (has "points"). False when unreadable.
bool is_sweep_batch(const std::string& dir);

/// Reads summary.json and results.csv of a swept batch. Throws ReportError naming the file.
SweepBatch read_sweep_batch(const std::string& dir);

/// Median and quartiles (type 7) of one group of values.
struct Quartiles {
  double q1 = 0, median = 0, q3 = 0;
  int n = 0;
};

/// One scenario's curve of a metric against one swept key: per distinct value of the key (in
/// first-seen point order), the quartiles over every trial at a point with that value (pooled
/// over the other keys).
struct SweepCurve {
  std::string scenario;
  std::vector<int> x;  ///< index into SweepAxis::values
  std::vector<Quartiles> stats;
};

/// The values one key takes, and whether they are all numbers (then plotted on a numeric axis).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
  std::vector<double> numbers;  ///< parsed values when `numeric`
  bool numeric = false;
};

/// The axis of key `k`.
SweepAxis sweep_axis(const SweepBatch& batch, size_t k);

/// The curves of `metric` against key `k`, one per scenario with values; empty if none.
std::vector<SweepCurve> sweep_curves(const SweepBatch& batch, size_t k, const std::string& metric);

/// Whether `metric` varies at all over the batch (a constant, e.g. sim_seconds, is not plotted).
bool metric_varies(const SweepBatch& batch, const std::string& metric);

}  // namespace teleop::report
