#pragma once
/// \file Parameter tables: every block declares its parameters once (name, type, unit, range,
/// default, description). Scenario files, validation, resolved-YAML output, plugin metadata and
/// GUI editors are all generated from these tables.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "teleop/core/types.h"

namespace teleop {

/// The value kinds a parameter can take.
enum class ParamType {
  kScalar,  ///< one real number
  kInt,     ///< an integer
  kBool,    ///< true/false
  kVec3,    ///< three real numbers [x, y, z]
  kMat3,    ///< a 3x3 matrix, given as three rows
  kString,  ///< free text, or one of `choices`
  kPath,    ///< a file path; relative paths resolve against the scenario file
};

/// Name of a ParamType as used in metadata JSON ("scalar", "vec3", ...).
const char* to_string(ParamType t) noexcept;
/// Inverse of to_string(ParamType); throws std::invalid_argument for an unknown name.
ParamType param_type_from_string(const std::string& name);

/// Declaration of one parameter.
struct ParamSpec {
  std::string name;  ///< dotted key inside the block's section, e.g. "saturation.threshold"
  ParamType type = ParamType::kScalar;
  std::string unit;                     ///< SI unit ("N/m", "kg", "") shown in the GUI and docs
  double min = -1e300;                  ///< inclusive lower bound of every numeric element
  double max = 1e300;                   ///< inclusive upper bound of every numeric element
  std::vector<double> default_numbers;  ///< default for numeric/bool types (1, 3 or 9 numbers)
  std::string default_text;             ///< default for string/path types
  std::string description;              ///< one sentence, used for tooltips and docs
  std::vector<std::string> choices;     ///< allowed values of a string parameter (empty: any)
  /// True when a running session may take a new value between two ticks without a rebuild
  /// (Session::retune; gains and thresholds): the block keeps its state (docs/architecture.md).
  bool live = false;

  /// Number of numeric elements this type holds (1, 3, 9; 0 for text types).
  int element_count() const noexcept;
};

/// A block's parameter table.
using ParamTable = std::vector<ParamSpec>;

/// A concrete parameter value (numbers for numeric types, text for string/path types).
struct ParamValue {
  ParamType type = ParamType::kScalar;
  std::vector<double> numbers;
  std::string text;
};

/// Same type, numbers and text (what a retune compares to find the changed keys).
bool operator==(const ParamValue& a, const ParamValue& b);

/// Raised by configure()/validation with a message meant for the user.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A complete, validated set of parameter values for one block, keyed by ParamSpec::name.
/// Getters throw ConfigError when the key is absent or has another type (a programming error
/// caught by tests, never reached from user input because the loader validates first).
class ParamValues {
 public:
  ParamValues() = default;
  /// All defaults of `table`.
  static ParamValues defaults(const ParamTable& table);

  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }
  bool contains(const std::string& name) const { return values_.count(name) != 0; }
  const ParamValue& get(const std::string& name) const;

  double scalar(const std::string& name) const;
  long long integer(const std::string& name) const;
  bool flag(const std::string& name) const;
  Vec3 vec3(const std::string& name) const;
  Mat3 mat3(const std::string& name) const;
  const std::string& text(const std::string& name) const;

  /// Convenience setters used by tests and the GUI.
  void set_scalar(const std::string& name, double v);
  void set_vec3(const std::string& name, const Vec3& v);
  void set_text(const std::string& name, const std::string& v, ParamType t = ParamType::kString);
  void set_flag(const std::string& name, bool v);

  const std::map<std::string, ParamValue>& all() const { return values_; }

 private:
  std::map<std::string, ParamValue> values_;
};

/// Checks `v` against `spec` (element count, range, choices); returns "" when valid, otherwise a
/// sentence saying what was expected.
std::string check_value(const ParamSpec& spec, const ParamValue& v);

/// Overlays `values` on the defaults of `table`, rejecting unknown keys (with a "did you mean")
/// and checking every value: what a block factory calls first. Throws ConfigError
/// "<block>: parameter '<key>': <reason>" or "<block>: unknown parameter '<key>'".
ParamValues resolve_params(const std::string& block, const ParamTable& table,
                           const ParamValues& values);

/// Finds a spec by name, or nullptr.
const ParamSpec* find_spec(const ParamTable& table, const std::string& name);

/// The closest name in `candidates` to `word` (Levenshtein), or "" when none is close enough.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

/// Helpers to write tables compactly.
ParamSpec scalar_param(std::string name, std::string unit, double def, double min, double max,
                       std::string description);
ParamSpec int_param(std::string name, std::string unit, long long def, long long min, long long max,
                    std::string description);
ParamSpec bool_param(std::string name, bool def, std::string description);
ParamSpec vec3_param(std::string name, std::string unit, Vec3 def, double min, double max,
                     std::string description);
ParamSpec mat3_param(std::string name, std::string unit, const Mat3& def, double min, double max,
                     std::string description);
ParamSpec string_param(std::string name, std::string def, std::vector<std::string> choices,
                       std::string description);
ParamSpec path_param(std::string name, std::string def, std::string description);

}  // namespace teleop
