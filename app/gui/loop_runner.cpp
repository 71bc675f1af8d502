#include "loop_runner.h"

#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <cstring>

namespace teleop::gui {

std::string make_realtime(int priority) {
  std::string note;
  sched_param sp{};
  sp.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  if (rc == 0) {
    note = "SCHED_FIFO " + std::to_string(priority);
  } else {
    note = std::string("SCHED_OTHER (SCHED_FIFO refused: ") + std::strerror(rc) + ")";
  }
  if (!RealTimePacer::reduce_timer_slack()) note += ", timer slack not reduced";
  return note;
}

LoopRunner::LoopRunner() {
  thread_ = std::thread([this] { thread_main(); });
}

LoopRunner::~LoopRunner() {
  push({Cmd::kQuit, nullptr});
  if (thread_.joinable()) thread_.join();
}

std::string LoopRunner::scheduling_note() const {
  std::lock_guard<std::mutex> lock(note_mutex_);
  return sched_note_;
}

void LoopRunner::push(Command c) {
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.push_back(std::move(c));
  has_cmd_.store(true, std::memory_order_release);
}

void LoopRunner::load(std::unique_ptr<Session> s) { push({Cmd::kLoad, std::move(s)}); }
void LoopRunner::reconfigure(std::unique_ptr<Session> s) {
  push({Cmd::kReconfigure, std::move(s)});
}
void LoopRunner::set_running(bool r) { push({r ? Cmd::kRun : Cmd::kPause, nullptr}); }
void LoopRunner::step() { push({Cmd::kStep, nullptr}); }
void LoopRunner::set_teleop(const TeleopModes::Params& p) { push({Cmd::kTeleop, nullptr, p}); }
void LoopRunner::retune(std::unique_ptr<Retune> r) {
  push({Cmd::kRetune, nullptr, {}, std::move(r)});
}

void LoopRunner::publish(const TickRecord& r) {
  if (!ring_->push(r)) dropped_.fetch_add(1, std::memory_order_relaxed);
  sim_time_.store(r.t, std::memory_order_relaxed);
  ticks_.store(r.tick + 1, std::memory_order_relaxed);
}

bool LoopRunner::handle(Command& c) {
  switch (c.cmd) {
    case Cmd::kQuit:
      return false;
    case Cmd::kLoad:
      session_ = std::move(c.session);
      running_.store(false);
      pacer_.reset();
      pending_steps_ = 0;
      sim_time_.store(0.0);
      ticks_.store(0);
      outcome_.store(static_cast<int>(Outcome::kRunning));
      generation_.fetch_add(1);
      break;
    case Cmd::kReconfigure: {
      // Fast-forward the new session to the tick the old one reached. This happens between two
      // ticks; the real-time pacer restarts afterwards so the catch-up is not counted as overruns.
      const std::int64_t target = session_ ? session_->ticks_done() : 0;
      TickRecord scratch;
      while (c.session->ticks_done() < target && !c.session->finished()) c.session->tick(scratch);
      session_ = std::move(c.session);
      if (pacer_) overruns_base_ += pacer_->overruns();
      pacer_.reset();
      outcome_.store(static_cast<int>(session_->outcome()));
      generation_.fetch_add(1);
      break;
    }
    case Cmd::kRun:
      if (session_ && !session_->finished()) running_.store(true);
      break;
    case Cmd::kPause:
      running_.store(false);
      break;
    case Cmd::kStep:
      if (!running_.load()) ++pending_steps_;
      break;
    case Cmd::kTeleop:
      if (session_) session_->set_teleop(c.teleop);
      break;
    case Cmd::kRetune:
      if (!session_ || !session_->apply_retune(*c.retune)) retunes_refused_.fetch_add(1);
      break;
  }
  if (!running_.load() && pacer_) {
    overruns_base_ += pacer_->overruns();
    pacer_.reset();
  }
  return true;
}

void LoopRunner::thread_main() {
  {
    const std::string note = make_realtime(80);
    std::lock_guard<std::mutex> lock(note_mutex_);
    sched_note_ = note;
  }
  using clock = std::chrono::steady_clock;
  auto window_start = clock::now();
  std::int64_t window_ticks = 0;
  TickRecord rec;
  auto last_tick_time = clock::now();
  std::int64_t last_overruns = 0;
  for (;;) {
    if (has_cmd_.load(std::memory_order_acquire)) {
      std::deque<Command> cmds;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        cmds.swap(queue_);
        has_cmd_.store(false, std::memory_order_relaxed);
      }
      for (Command& c : cmds) {
        if (!handle(c)) return;
      }
    }
    if (!session_ || session_->finished()) {
      if (running_.load()) running_.store(false);
      pending_steps_ = 0;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    if (!running_.load()) {
      if (pending_steps_ > 0) {
        --pending_steps_;
        session_->tick(rec);
        publish(rec);
        outcome_.store(static_cast<int>(session_->outcome()));
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      rate_hz_.store(0.0, std::memory_order_relaxed);
      continue;
    }
    if (!pacer_) {
      pacer_ = std::make_unique<RealTimePacer>(session_->scenario().rate_hz);
      pace_tick_ = 0;
      window_start = clock::now();
      window_ticks = 0;
      last_tick_time = clock::now();
      last_overruns = pacer_->overruns();
    }
    pacer_->wait_for_tick(pace_tick_++);
    const auto now = clock::now();
    session_->tick(rec);
    publish(rec);
    if (pace_tick_ > 1) {  // the first tick after a (re)start has no previous one
      LoopSample ls;
      ls.t = rec.t;
      ls.period_us = static_cast<float>(
          std::chrono::duration<double, std::micro>(now - last_tick_time).count());
      ls.overrun = pacer_->overruns() > last_overruns ? 1 : 0;
      periods_->push(ls);  // dropped when the GUI is behind: statistics only
    }
    last_tick_time = now;
    last_overruns = pacer_->overruns();
    outcome_.store(static_cast<int>(session_->outcome()), std::memory_order_relaxed);
    overruns_.store(overruns_base_ + pacer_->overruns(), std::memory_order_relaxed);
    const std::int64_t late_us = pacer_->max_lateness_ns() / 1000;
    if (late_us > max_late_us_.load(std::memory_order_relaxed)) max_late_us_.store(late_us);
    if (++window_ticks >= 500) {
      const double dt = std::chrono::duration<double>(clock::now() - window_start).count();
      rate_hz_.store(dt > 0 ? window_ticks / dt : 0.0, std::memory_order_relaxed);
      window_start = clock::now();
      window_ticks = 0;
    }
  }
}

}  // namespace teleop::gui
