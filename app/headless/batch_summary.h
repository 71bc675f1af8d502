#pragma once
/// \file Batch statistics: quantiles and summary.json (per scenario: outcome counts, attempts
/// before success, median/IQR of every metric). Deterministic: the same results give the same
/// bytes. Qt-free.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "batch_results.h"

namespace teleop::app {

/// Quantile `p` (0..1) of `sorted` (ascending, non-empty) by linear interpolation between order
/// statistics, Hyndman & Fan type 7 (numpy.quantile's default, R's default): h = (n-1) p,
/// Q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]). Returns NaN when empty.
double quantile_sorted(const std::vector<double>& sorted, double p);

/// The "batch" header of summary.json.
struct BatchInfo {
  std::vector<std::string> scenarios;  ///< stems, in --scenarios order
  int trials = 0;                      ///< trials per scenario (--trials)
  std::uint64_t base_seed = 1;
  std::optional<std::string> shard;  ///< "i/n", or nullopt (whole batch or merge)
  std::string version;
};

/// The outcomes counted in summary.json, in order.
const std::vector<std::string>& summary_outcomes();

/// summary.json text for `results` (sorted by sort_results()). Metric statistics use every
/// trial that produced a value (whatever its outcome); "success_only" repeats median and n of
/// md_N and delta_fmax_N over successful trials only.
/// `claims`: the "claims" entries (claims_json() texts, batch_claims.h), written as a list after
/// the scenarios when not empty.
std::string summary_json(const BatchInfo& info, const std::vector<TrialResult>& results,
                         const std::vector<std::string>& claims = {});

/// summary.json text of a swept batch: the "batch" header with "sweep" (mode, keys, number of
/// points), then "points": per point its index, folder, values (key -> value text),
/// "scenarios" as in summary_json() over the point's trials, and the point's `claims[p]`.
std::string sweep_summary_json(const BatchInfo& info, const Sweep& sweep,
                               const std::vector<TrialResult>& results,
                               const std::vector<std::vector<std::string>>& claims);

/// `s` as a JSON string literal (quotes and escapes).
std::string json_quote(const std::string& s);

}  // namespace teleop::app
