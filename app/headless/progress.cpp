#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace teleop::app {

Progress::Progress(int total, Mode mode) : total_(total), mode_(mode) { timer_.start(); }

Progress::Mode Progress::auto_mode(bool quiet) {
  if (quiet) return Mode::kQuiet;
  return isatty(STDERR_FILENO) ? Mode::kBar : Mode::kPlain;
}

void Progress::trial_done(const std::string& label, std::uint64_t seed, const std::string& outcome,
                          std::optional<double> md_N) {
  const std::lock_guard lock(mutex_);
  ++done_;
  if (mode_ == Mode::kQuiet) return;
  if (mode_ == Mode::kPlain) {
    std::fprintf(stderr, "trial %d/%d %s seed %llu: %s", done_, total_, label.c_str(),
                 static_cast<unsigned long long>(seed), outcome.c_str());
    if (md_N) std::fprintf(stderr, "  md %.2f N", *md_N);
    std::fprintf(stderr, "\n");
    return;
  }
  constexpr int kWidth = 10;
  const int filled = total_ > 0 ? done_ * kWidth / total_ : kWidth;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '-');
  const double elapsed = static_cast<double>(timer_.elapsed()) / 1000.0;
  const int eta = done_ > 0 ? static_cast<int>(elapsed / done_ * (total_ - done_) + 0.5) : 0;
  std::fprintf(stderr, "\r\033[K[%s] %d/%d  %s seed %llu  ETA %d:%02d", bar.c_str(), done_, total_,
               label.c_str(), static_cast<unsigned long long>(seed), eta / 60, eta % 60);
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
