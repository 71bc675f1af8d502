#pragma once
// The quantile the freehand calibration figures use (freehand_test.cpp, freehand_report.cpp).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace teleop::test {

/// The q-quantile of `v`, linear between the order statistics (numpy's default).
inline double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace teleop::test
