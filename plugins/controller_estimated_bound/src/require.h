#pragma once
/// \file The configuration cross-checks of the estimated_bound blocks (beyond the ranges of
/// their parameter tables).
#include <string>

#include "teleop/core/param.h"

namespace teleop::estimated_bound {

/// Throws ConfigError "estimated_bound: parameter '<key>' <what>" unless `ok`.
inline void require(bool ok, const char* key, const char* what) {
  if (!ok) throw ConfigError(std::string("estimated_bound: parameter '") + key + "' " + what);
}

}  // namespace teleop::estimated_bound
