#pragma once
// Private helper: overlays `values` on the defaults of `table` and range-checks every entry.
#include <string>
#include <vector>

#include "teleop/core/param.h"

namespace teleop::admittance::detail {

// Throws ConfigError "<block>: parameter '<key>': <reason>" or "<block>: unknown parameter".
inline ParamValues resolve_params(const std::string& block, const ParamTable& table,
                                  const ParamValues& values) {
  std::vector<std::string> names;
  for (const ParamSpec& s : table) names.push_back(s.name);
  ParamValues out = ParamValues::defaults(table);
  for (const auto& [name, value] : values.all()) {
    const ParamSpec* spec = find_spec(table, name);
    if (spec == nullptr) {
      std::string msg = block + ": unknown parameter '" + name + "'";
      const std::string near = closest_match(name, names);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      throw ConfigError(msg);
    }
    const std::string why = check_value(*spec, value);
    if (!why.empty()) throw ConfigError(block + ": parameter '" + name + "': " + why);
    ParamValue v = value;
    v.type = spec->type;
    out.set(name, std::move(v));
  }
  return out;
}

}  // namespace teleop::admittance::detail
