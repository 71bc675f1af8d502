#pragma once
/// \file Batch progress on stderr: a bar updated in place on a terminal, one plain line per
/// finished trial otherwise, nothing with --quiet. Thread-safe (workers report directly).
#include <QElapsedTimer>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

namespace teleop::app {

/// Progress reporter of one batch.
class Progress {
 public:
  /// How progress is shown.
  enum class Mode { kQuiet, kPlain, kBar };
  /// `total` trials; `mode` kBar only makes sense when stderr is a terminal (see auto_mode()).
  Progress(int total, Mode mode);
  /// kQuiet when `quiet`, else kBar when stderr is a terminal, else kPlain.
  static Mode auto_mode(bool quiet);
  /// A trial finished: `label` (scenario token), its seed and outcome, its MD (if any) and
  /// its simulated seconds (for the rate: trials per second and simulated time per wall time).
  void trial_done(const std::string& label, std::uint64_t seed, const std::string& outcome,
                  std::optional<double> md_N, double sim_seconds = 0.0);
  /// Prints a message (warning, error) without garbling the bar.
  void message(const std::string& text);
  /// Ends the bar line (call once at the end).
  void finish();

 private:
  std::mutex mutex_;
  int total_;
  int done_ = 0;
  double sim_seconds_ = 0.0;  ///< simulated time of the finished trials
  Mode mode_;
  bool bar_shown_ = false;
  QElapsedTimer timer_;
};

}  // namespace teleop::app
