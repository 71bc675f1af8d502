#pragma once
/// \file Parameter sweeps of a batch (`--sweep KEY=V1,V2,...`, docs/batch.md "Sweeps"): the
/// grid of sweep points (cartesian product of the lists, or the lists paired with
/// `--sweep-zip`), the overrides of each point, and where a point's files go. Qt-free.
#include <stdexcept>
#include <string>
#include <vector>

namespace teleop::app {

/// Bad --sweep input (exit code 2); the message names the option and the key.
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One `--sweep KEY=V1,V2,...`: the scenario key and its values as YAML text.
struct SweepList {
  std::string key;
  std::vector<std::string> values;
};

/// Parses `KEY=V1,V2,...`. Values are split at the commas outside brackets, braces and quotes,
/// so `controller.stiffness=[1,2,3],[4,5,6]` has two values; each is trimmed. Throws
/// SweepError on a missing '=', an empty key or value, or unbalanced brackets or quotes.
SweepList parse_sweep_list(const std::string& text);

/// The sweep of a batch: its keys and, per point, one value per key.
struct Sweep {
  bool zip = false;                              ///< lists paired, not multiplied
  std::vector<std::string> keys;                 ///< in --sweep order
  std::vector<std::vector<std::string>> points;  ///< points[p][j]: value of keys[j]

  /// False for a batch without --sweep (one implicit point, today's layout).
  bool active() const { return !keys.empty(); }
  /// Number of points (1 without a sweep).
  int point_count() const { return active() ? static_cast<int>(points.size()) : 1; }
  /// The overrides of point `p`: "key=value" per key, in key order (none without a sweep).
  std::vector<std::string> overrides(int p) const;
  /// "k1=v1 k2=v2", for messages.
  std::string describe(int p) const;
};

/// Builds the grid from the lists: the cartesian product (the first list varies slowest), or,
/// with `zip`, the i-th values of every list (all lists the same length). Throws SweepError on
/// a key given twice, `seed` (trial k always runs with seed BASE + k), or unequal zip lists.
Sweep make_sweep(const std::vector<SweepList>& lists, bool zip);

/// The folder of point `p` inside a batch folder, "points/point-<p>"; "" without a sweep
/// (the point's files are the batch folder's own).
std::string point_folder(const Sweep& sweep, int p);

/// `text` as a CSV cell: quoted ("" for a quote) when it holds a comma, quote or newline.
std::string csv_cell(const std::string& text);

}  // namespace teleop::app
