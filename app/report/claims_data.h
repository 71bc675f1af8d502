#pragma once
/// \file The "claims" list of summary.json (issue 17): per claims file, the scenarios' short
/// names, the paper's reference values, the paired per-operator comparisons and each claim's
/// result, as app/headless/batch_claims.cpp writes them (docs/batch.md). Reading is lenient: a
/// malformed entry or field is skipped and recorded as a problem, never an error of the report.
#include <map>
#include <optional>
#include <string>
#include <vector>

class QJsonValue;

namespace teleop::report {

/// One claim's result: "A: median MD >= 20 N", value 20.05 at_least 20, met.
struct ClaimOutcome {
  std::string text;
  std::string op;                    ///< at_least, at_most, above, below or between
  std::optional<double> value;       ///< nullopt: the batch had no data for it (JSON null)
  std::optional<double> bound;       ///< the bound (the low one for between)
  std::optional<double> bound_high;  ///< between only
  int n = 0;                         ///< trials (or operator pairs) the value used
  bool met = false;
};

/// A per-operator comparison: `metric` of `scenario` against `other`, trials paired by seed.
struct PairedComparison {
  std::string scenario, other;  ///< stems
  std::string metric;
};

/// One claims file's entry of summary.json "claims".
struct ClaimSet {
  std::string name;
  std::map<std::string, std::string> scenarios;                    ///< short name -> stem
  std::map<std::string, std::map<std::string, double>> reference;  ///< stem -> metric -> value
  std::vector<PairedComparison> paired;
  std::vector<ClaimOutcome> results;

  /// The short name of `stem` ("A" for "A-measured-feedback"), or nullopt if not named.
  std::optional<std::string> short_name(const std::string& stem) const;
  /// How many results are met.
  int met_count() const;
};

/// Reads the value of summary.json's "claims" key (`path` names the file in problems). Bad
/// entries or fields are left out and described in `problems` ("summary.json: key
/// 'claims[0].results[2].value': expected a number or null; claim left out").
std::vector<ClaimSet> parse_claims(const QJsonValue& claims, const std::string& path,
                                   std::vector<std::string>& problems);

}  // namespace teleop::report
