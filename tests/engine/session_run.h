#pragma once
/// \file Running a Session to its end in a test (tests/engine, tests/net, tests/system).
#include <vector>

#include "teleop/engine/session.h"

namespace teleop::test {

/// Ticks `s` until it has finished, passing each tick's record to `each`.
template <class F>
void tick_to_end(Session& s, F&& each) {
  TickRecord rec;
  while (!s.finished()) {
    s.tick(rec);
    each(static_cast<const TickRecord&>(rec));
  }
}

/// Ticks `s` until it has finished; every tick's record, in order.
inline std::vector<TickRecord> tick_to_end(Session& s) {
  std::vector<TickRecord> records;
  tick_to_end(s, [&](const TickRecord& rec) { records.push_back(rec); });
  return records;
}

}  // namespace teleop::test
