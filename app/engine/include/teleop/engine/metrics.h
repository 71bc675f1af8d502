#pragma once
/// \file Run metrics: the paper's MD and delta-f_max on the board-normal end-effector axis over
/// the samples in contact, plus force and saturation statistics.
#include <cstdint>
#include <string>

#include "teleop/engine/tick_record.h"

namespace teleop {

/// Settings of the metrics (from the scenario's `metrics:` section).
struct MetricsConfig {
  double human_mean_N = -7.25;
  double human_peak_N = -12.16;
  int axis = 2;  ///< end-effector axis normal to the board
};

/// Summary figures of one run.
struct MetricsSummary {
  std::int64_t samples = 0;          ///< ticks run
  std::int64_t contact_samples = 0;  ///< ticks in contact (contact_state != no_contact)
  double mean_force_N = 0.0;         ///< mean board-normal force over contact samples
  double peak_force_N = 0.0;         ///< signed board-normal force of largest magnitude
  double md_N = 0.0;                 ///< |human mean - mean|
  /// Mean board-normal force over every sample from the first to the last contact sample,
  /// pen-up intervals included (the paper's MD formula read as "all samples of the execution").
  double execution_mean_force_N = 0.0;
  double execution_md_N = 0.0;           ///< |human mean - execution mean|
  double delta_fmax_N = 0.0;             ///< |human peak - peak|
  double max_force_norm_N = 0.0;         ///< largest measured force magnitude
  double max_rendered_N = 0.0;           ///< largest rendered force magnitude
  double mean_rendered_contact_N = 0.0;  ///< mean rendered force magnitude in contact
  int saturation_activations = 0;
};

/// Accumulates MetricsSummary tick by tick without allocating.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(MetricsConfig cfg = {}) : cfg_(cfg) {}
  void add(const TickRecord& r, int activations) noexcept;
  MetricsSummary summary() const noexcept;
  const MetricsConfig& config() const noexcept { return cfg_; }

 private:
  MetricsConfig cfg_;
  std::int64_t n_ = 0, n_contact_ = 0;
  std::int64_t n_since_contact_ = 0, n_execution_ = 0;  ///< samples since / up to last contact
  double sum_since_contact_ = 0.0, sum_execution_ = 0.0;
  double sum_ = 0.0, peak_ = 0.0, max_norm_ = 0.0, max_rendered_ = 0.0, sum_rendered_ = 0.0;
  int activations_ = 0;
};

}  // namespace teleop
