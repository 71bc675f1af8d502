#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace teleop::app {

Progress::Progress(int total, Mode mode) : total_(total), mode_(mode) { timer_.start(); }

Progress::Mode Progress::auto_mode(bool quiet) {
  if (quiet) return Mode::kQuiet;
  return isatty(STDERR_FILENO) ? Mode::kBar : Mode::kPlain;
}

void Progress::trial_done(const std::string& label, std::uint64_t seed, const std::string& outcome,
                          std::optional<double> md_N, double sim_seconds) {
  const std::lock_guard lock(mutex_);
  ++done_;
  sim_seconds_ += sim_seconds;
  if (mode_ == Mode::kQuiet) return;
  const double elapsed = std::max(1e-3, static_cast<double>(timer_.elapsed()) / 1000.0);
  const int eta = static_cast<int>(elapsed / done_ * (total_ - done_) + 0.5);
  // Rate: trials per minute and simulated seconds per wall second (all workers together).
  char rate[96];
  std::snprintf(rate, sizeof rate, "%.1f trials/min, %.0fx real time, ETA %d:%02d",
                60.0 * done_ / elapsed, sim_seconds_ / elapsed, eta / 60, eta % 60);
  if (mode_ == Mode::kPlain) {
    std::fprintf(stderr, "trial %d/%d %s seed %llu: %s", done_, total_, label.c_str(),
                 static_cast<unsigned long long>(seed), outcome.c_str());
    if (md_N) std::fprintf(stderr, "  md %.2f N", *md_N);
    std::fprintf(stderr, "  (%s)\n", rate);
    return;
  }
  constexpr int kWidth = 10;
  const int filled = total_ > 0 ? done_ * kWidth / total_ : kWidth;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '-');
  std::fprintf(stderr, "\r\033[K[%s] %d/%d  %s seed %llu  %s", bar.c_str(), done_, total_,
               label.c_str(), static_cast<unsigned long long>(seed), rate);
  std::fflush(stderr);
  bar_shown_ = true;
}

void Progress::message(const std::string& text) {
  const std::lock_guard lock(mutex_);
  if (bar_shown_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s\n", text.c_str());
  bar_shown_ = false;
}

void Progress::finish() {
  const std::lock_guard lock(mutex_);
  if (bar_shown_) std::fprintf(stderr, "\n");
  bar_shown_ = false;
}

}  // namespace teleop::app
