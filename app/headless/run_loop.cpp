#include "run_loop.h"

#include <QElapsedTimer>
#include <atomic>
#include <csignal>

#include "teleop/core/clock.h"
#include "teleop/engine/async_writer.h"

namespace teleop::app {

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_signal(int) { g_interrupted.store(true); }

template <typename Sink>
void loop(Session& session, Sink&& sink) {
  FreeRunPacer free_run;
  RealTimePacer real_time(session.scenario().rate_hz);
  // A networked remote runs in real time, so the master must too, and so must a live device (a
  // person moves it: docs/devices.md); other local runs go flat out.
  const bool networked = std::string(session.link().name()) != "local";
  Pacer& pacer = networked || session.live_device() ? static_cast<Pacer&>(real_time) : free_run;
  TickRecord rec;
  while (!session.finished()) {
    if (g_interrupted.load(std::memory_order_relaxed)) {
      session.interrupt();
      break;
    }
    pacer.wait_for_tick(session.ticks_done());
    session.tick(rec);
    sink(rec);
  }
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() noexcept { return g_interrupted.load(std::memory_order_relaxed); }

double run_session(Session& session, RunWriter& writer, bool async) {
  QElapsedTimer timer;
  timer.start();
  if (async) {
    AsyncRunWriter queue(writer);
    loop(session, [&](const TickRecord& r) { queue.push(r); });
    queue.close();
  } else {
    loop(session, [&](const TickRecord& r) { writer.add(r); });
  }
  const double wall = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
  writer.finish(session, wall);
  return wall;
}

}  // namespace teleop::app
