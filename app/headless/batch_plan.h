#pragma once
/// \file The plan of a batch, checked before any trial runs: scenario tokens resolved to
/// files, the shard, and the trial list (QtCore).
#include <QString>
#include <QStringList>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace teleop::app {

/// Bad batch input (exit code 2); the message is printed as is.
class BatchInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One scenario of the batch.
struct BatchScenario {
  QString token;  ///< as given in --scenarios
  QString path;   ///< resolved file
  QString stem;   ///< file name without .yaml: the name used in every output
};

/// Scenario stems found in host::scenario_search_path() (user folder first), sorted, unique.
QStringList available_scenario_stems();

/// Resolves one --scenarios token: first host::resolve_scenario() (path, or bare name with
/// optional .yaml); if no file matches, a token that is the prefix of exactly one available
/// stem followed by '-' ("A" -> A-measured-feedback). Throws BatchInputError listing the
/// available stems when the token is unknown or ambiguous.
BatchScenario resolve_scenario_token(const QString& token);

/// Resolves a comma-separated --scenarios list; throws BatchInputError on an empty list, an
/// empty token, a bad token or two tokens naming the same stem.
std::vector<BatchScenario> resolve_scenario_list(const QString& list);

/// A --shard i/n (1-based).
struct Shard {
  int index = 1;
  int count = 1;
};

/// Parses "i/n" with 1 <= i <= n; throws BatchInputError.
Shard parse_shard(const QString& text);

/// One trial of the plan.
struct PlannedTrial {
  int scenario_index = 0;
  int trial = 0;  ///< k: seed = base_seed + k
  std::uint64_t seed = 0;
  int global_index = 0;  ///< position in the unsharded list (point-, then scenario-major)
  int point = 0;         ///< sweep point (0 without a sweep)
};

/// The trial list: for each sweep point, for each scenario in order, k = 0..trials-1 with
/// seed = base_seed + k (every point sees the same operators); with a shard, only the global
/// indices g with g % n == i - 1.
std::vector<PlannedTrial> plan_trials(int scenario_count, int trials, std::uint64_t base_seed,
                                      const Shard& shard, int points = 1);

}  // namespace teleop::app
