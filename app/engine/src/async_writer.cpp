#include "teleop/engine/async_writer.h"

#include <chrono>

namespace teleop {

AsyncRunWriter::AsyncRunWriter(RunWriter& writer)
    : writer_(writer), thread_([this] { drain_loop(); }) {}

AsyncRunWriter::~AsyncRunWriter() { close(); }

void AsyncRunWriter::push(const TickRecord& r) noexcept {
  while (!ring_.push(r)) {
    ++waits_;
    std::this_thread::yield();
  }
}

void AsyncRunWriter::close() {
  if (!thread_.joinable()) return;
  closing_.store(true, std::memory_order_release);
  thread_.join();
}

void AsyncRunWriter::drain_loop() {
  TickRecord r;
  for (;;) {
    bool any = false;
    while (ring_.pop(r)) {
      writer_.add(r);
      any = true;
    }
    if (!any) {
      if (closing_.load(std::memory_order_acquire)) {
        while (ring_.pop(r)) writer_.add(r);  // records pushed just before close()
        return;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
}

}  // namespace teleop
