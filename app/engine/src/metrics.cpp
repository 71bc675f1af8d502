#include "teleop/engine/metrics.h"

#include <cmath>

namespace teleop {

namespace {
double norm(const V3& v) noexcept { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
}  // namespace

void MetricsAccumulator::add(const TickRecord& r, int activations) noexcept {
  ++n_;
  activations_ += activations;
  max_norm_ = std::fmax(max_norm_, norm(r.f_e));
  const double rendered = norm(r.f_h);
  max_rendered_ = std::fmax(max_rendered_, rendered);
  const double f = r.f_ee[static_cast<size_t>(cfg_.axis)];
  if (n_contact_ > 0) {  // the execution window runs from the first contact sample on
    ++n_since_contact_;
    sum_since_contact_ += f;
  }
  if (r.contact_state == 0) return;
  if (n_contact_ == 0) {
    n_since_contact_ = 1;
    sum_since_contact_ = f;
  }
  n_execution_ = n_since_contact_;  // ... to the last one
  sum_execution_ = sum_since_contact_;
  ++n_contact_;
  sum_ += f;
  sum_rendered_ += rendered;
  if (std::fabs(f) > std::fabs(peak_)) peak_ = f;
}

MetricsSummary MetricsAccumulator::summary() const noexcept {
  MetricsSummary s;
  s.samples = n_;
  s.contact_samples = n_contact_;
  s.mean_force_N = n_contact_ ? sum_ / static_cast<double>(n_contact_) : 0.0;
  s.peak_force_N = peak_;
  s.md_N = std::fabs(cfg_.human_mean_N - s.mean_force_N);
  s.execution_mean_force_N =
      n_execution_ ? sum_execution_ / static_cast<double>(n_execution_) : 0.0;
  s.execution_md_N = std::fabs(cfg_.human_mean_N - s.execution_mean_force_N);
  s.delta_fmax_N = std::fabs(cfg_.human_peak_N - s.peak_force_N);
  s.max_force_norm_N = max_norm_;
  s.max_rendered_N = max_rendered_;
  s.mean_rendered_contact_N = n_contact_ ? sum_rendered_ / static_cast<double>(n_contact_) : 0.0;
  s.saturation_activations = activations_;
  return s;
}

}  // namespace teleop
