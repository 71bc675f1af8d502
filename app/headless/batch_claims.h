#pragma once
/// \file Claims: statements about a batch's population of trials, declared as data in a YAML
/// file (resources/claims/*.yaml) and checked against the batch's results: "A's median MD is at
/// least 20 N", "C's MD is below B's for every operator", ... A claims file names the scenarios
/// it speaks about; it applies to every batch that runs all of them. The file also carries
/// reference values (the paper's single human) that the report marks on the distributions.
/// Qt-free; the format is documented in docs/batch.md.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "batch_results.h"

namespace teleop::app {

/// A claims file that cannot be used: the message names the file, line and key.
class ClaimsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A statistic of one metric over one scenario's trials.
struct ClaimQuantity {
  std::string scenario;  ///< scenario stem
  std::string metric;    ///< results.csv column (empty for outcome fractions)
  /// median | quantile | spread (quantile q_high - quantile q_low) | fraction (of trials whose
  /// outcome is in `outcomes`) | paired (fraction of trials, matched by seed with `other`,
  /// where metric relation(other's metric) holds).
  std::string stat = "median";
  double q = 0.5, q_high = 0.9;       ///< quantile levels (quantile, spread)
  std::vector<std::string> outcomes;  ///< fraction
  bool successful_only = false;       ///< only trials with outcome "success"
  std::string other;                  ///< paired: the other scenario's stem
  std::string relation = "below";     ///< paired: below | above | at_most | at_least
};

/// One claim: `value` compared with a number or with another quantity.
struct Claim {
  std::string text;  ///< what the claim says, for people
  ClaimQuantity value;
  std::string op;                           ///< at_least | at_most | above | below | between
  std::optional<double> bound, bound_high;  ///< numbers (between: both)
  std::optional<ClaimQuantity> bound_of;    ///< or a quantity of the same batch
};

/// A parsed claims file.
struct ClaimSet {
  std::string file;                              ///< path, for messages
  std::string name;                              ///< title
  std::map<std::string, std::string> scenarios;  ///< short name -> scenario stem
  std::vector<std::string> scenario_order;       ///< short names in file order
  /// scenario stem -> metric -> the reference value (the paper's one attempt).
  std::map<std::string, std::map<std::string, double>> reference;
  std::vector<Claim> claims;
};

/// The outcome of one claim on a batch.
struct ClaimResult {
  const Claim* claim = nullptr;
  double value = 0.0;       ///< NaN when no trial qualified
  double bound = 0.0;       ///< the number it was compared with (resolved)
  double bound_high = 0.0;  ///< between: the upper end
  int n = 0;                ///< trials that entered `value`
  bool met = false;
};

/// Parses a claims file. Throws ClaimsError "<file>:<line>:<col>: key '<key>': <what>".
ClaimSet load_claims(const std::string& path);

/// True when every scenario the set names is among `stems`.
bool claims_apply(const ClaimSet& set, const std::vector<std::string>& stems);

/// Evaluates every claim on `results`.
std::vector<ClaimResult> evaluate_claims(const ClaimSet& set,
                                         const std::vector<TrialResult>& results);

/// The "claims" entry of summary.json for `set` and its results (deterministic text).
std::string claims_json(const ClaimSet& set, const std::vector<ClaimResult>& results);

/// One line per claim for the console: "met  A is unsafe: median MD >= 20 N  (20.06)".
std::string claims_text(const std::vector<ClaimResult>& results);

}  // namespace teleop::app
