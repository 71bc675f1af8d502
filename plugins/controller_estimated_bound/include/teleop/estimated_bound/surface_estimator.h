#pragma once
/// \file SurfaceEstimator: online estimate of the environment a tool presses on, from the
/// contact-force and commanded-position streams (scenario D, issue #20; docs/experiment.md).
///
/// Model, along the tool axis a (s = a . p, positive into the surface) with the in-plane
/// coordinates u, w of the same frame, all relative to the first contact point:
///   f_n = k (s - s0(u, w)),   s0(u, w) = c + g_u u + g_w w       (a possibly tilted plane)
/// which is linear in theta = [k, k g_u, k g_w, k c] with regressor phi = [s, -u, -w, -1].
/// theta is the exponentially weighted least-squares fit with forgetting factor lambda,
/// regularised by a Gaussian prior (theta_0, Lambda_0) that is never forgotten:
///   A <- lambda A + phi phi^T,  b <- lambda b + phi f_n       (each contact sample)
///   theta = (Lambda_0 + A / sigma^2)^-1 (Lambda_0 theta_0 + b / sigma^2)
/// so old data fade (a moving or tilted surface is tracked) and, when they have faded, the
/// estimate returns to the prior instead of winding up. P = (Lambda_0 + A / sigma^2)^-1 is the
/// posterior covariance: the rest position's standard deviation at the current point (delta
/// method) is the confidence measure.
#include "teleop/core/param.h"
#include "teleop/core/types.h"

namespace teleop::estimated_bound {

/// Recursive (forgetting) least-squares estimate of a planar elastic surface's stiffness and
/// rest position.
class SurfaceEstimator {
 public:
  using Vec4 = Eigen::Matrix<double, 4, 1>;
  using Mat4 = Eigen::Matrix<double, 4, 4>;

  /// Immutable parameters.
  struct Params {
    double forgetting = 0.998;         ///< lambda per contact sample, (0, 1]
    double stiffness_prior = 2e4;      ///< k prior mean (N/m)
    double stiffness_prior_std = 2e4;  ///< k prior standard deviation (N/m)
    double slope_prior_std = 0.3;      ///< prior std of g_u, g_w (tan of the tilt)
    double offset_prior_std = 2e-3;    ///< prior std of c around the first contact's guess (m)
    double noise_std = 0.5;            ///< force model error per sample (N)
    double contact_force = 1.0;        ///< samples with f_n above this update the fit (N)
    double confidence_std = 0.5e-3;    ///< rest-position std at which confidence is 0.5 (m)
    double stiffness_min = 2e3;        ///< plausible range of k (N/m)
    double stiffness_max = 2e5;
  };
  /// One sample, in the tool-axis frame (m, N).
  struct Sample {
    double s = 0.0;  ///< position along the tool axis (into the surface)
    double u = 0.0;  ///< in-plane coordinates
    double w = 0.0;
    double f_n = 0.0;  ///< normal force pressing the tool into the surface (>= 0 in contact)
  };
  /// The estimate at a point (u, w).
  struct Estimate {
    bool has_surface = false;  ///< at least one contact sample seen
    double stiffness = 0.0;    ///< k, clamped to [stiffness_min, stiffness_max] (N/m)
    double rest = 0.0;         ///< s0(u, w) (m)
    double rest_std = 1.0;     ///< its standard deviation (m)
    double stiffness_std = 0.0;
    double confidence = 0.0;  ///< 1 / (1 + (rest_std / confidence_std)^2), in [0, 1]
  };

  /// Parameters owned by this block: estimator.* .
  static ParamTable param_table();
  /// Reads this block's keys from already range-checked `values`.
  static Params params_from(const ParamValues& values);

  /// Validates `p` (throws ConfigError naming the key).
  explicit SurfaceEstimator(const Params& p);

  /// Forgets every sample and the surface (the prior is kept).
  void reset() noexcept;
  /// Adds one sample: updates the fit when f_n > contact_force. Allocation-free.
  void update(const Sample& x) noexcept;
  /// Adds a free-space sample (f_n = 0) where the fit predicts contact: the surface is not
  /// there, so the fit moves its rest position beyond x. Ignored before the first contact.
  void contradict(double s, double u, double w) noexcept;
  /// The estimate at the in-plane point (u, w) (absolute coordinates, as in Sample).
  Estimate at(double u, double w) const noexcept;

  /// Samples the fit has used since reset().
  long samples() const noexcept { return samples_; }
  /// The parameters in use.
  const Params& params() const noexcept { return params_; }

 private:
  void solve() noexcept;
  Params params_;
  Vec4 prior_info_diag_ = Vec4::Zero();  // Lambda_0 (diagonal)
  Vec4 theta0_ = Vec4::Zero();
  Mat4 a_ = Mat4::Zero();
  Vec4 b_ = Vec4::Zero();
  Vec4 theta_ = Vec4::Zero();
  Mat4 cov_ = Mat4::Zero();
  bool has_surface_ = false;
  double s_ref_ = 0.0, u_ref_ = 0.0, w_ref_ = 0.0;  // first contact point (origin of the fit)
  long samples_ = 0;
};

}  // namespace teleop::estimated_bound
