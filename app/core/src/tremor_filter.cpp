#include "teleop/core/tremor_filter.h"

#include <algorithm>
#include <cmath>

namespace teleop {

ParamTable TremorFilter::param_table() {
  return {int_param("window", "samples", 50, 1, 10000,
                    "moving-average window n of the tremor filter (position and orientation)")};
}

TremorFilter::Params TremorFilter::configure(const ParamValues& values) {
  Params p;
  p.window = static_cast<int>(values.integer("window"));
  if (p.window < 1 || p.window > 10000) throw ConfigError("filter.window: expected 1..10000");
  return p;
}

TremorFilter::State TremorFilter::make_state(const Params& p) {
  State s;
  s.ring.assign(static_cast<size_t>(p.window), {0, 0, 0});
  return s;
}

void TremorFilter::reset(State& s) noexcept {
  s.sum = {0, 0, 0};
  s.head = 0;
  s.count = 0;
}

namespace {
std::int64_t to_fixed(double x) noexcept {
  if (!(x == x)) x = 0.0;  // NaN: the supervisor rejects such samples before they get here
  x = std::clamp(x, -100.0, 100.0);
  return std::llround(x * TremorFilter::kScale);
}
}  // namespace

Vec3 TremorFilter::step(const Params& p, State& s, const Vec3& sample) noexcept {
  auto& slot = s.ring[static_cast<size_t>(s.head)];
  for (int k = 0; k < 3; ++k) {
    const std::int64_t v = to_fixed(sample[k]);
    if (s.count == p.window) s.sum[static_cast<size_t>(k)] -= slot[static_cast<size_t>(k)];
    s.sum[static_cast<size_t>(k)] += v;
    slot[static_cast<size_t>(k)] = v;
  }
  s.head = (s.head + 1) % p.window;
  if (s.count < p.window) ++s.count;
  const double inv = 1.0 / (kScale * s.count);
  return {static_cast<double>(s.sum[0]) * inv, static_cast<double>(s.sum[1]) * inv,
          static_cast<double>(s.sum[2]) * inv};
}

}  // namespace teleop
