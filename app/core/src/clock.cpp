#include "teleop/core/clock.h"

#include <sys/prctl.h>
#include <time.h>

namespace teleop {

namespace {
std::int64_t now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}
}  // namespace

RealTimePacer::RealTimePacer(int rate_hz) noexcept : period_ns_(1000000000LL / rate_hz) {}

bool RealTimePacer::wait_for_tick(std::int64_t tick) noexcept {
  if (start_ns_ < 0) start_ns_ = now_ns() - tick * period_ns_;
  const std::int64_t due = start_ns_ + tick * period_ns_;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(due / 1000000000LL);
  ts.tv_nsec = static_cast<long>(due % 1000000000LL);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
  const std::int64_t late = now_ns() - due;
  if (late > max_late_ns_) max_late_ns_ = late;
  if (late > period_ns_) ++overruns_;
  return true;
}

bool RealTimePacer::reduce_timer_slack() noexcept { return prctl(PR_SET_TIMERSLACK, 1UL) == 0; }

}  // namespace teleop
