#pragma once
/// \file The real-time check of an interaction controller: a press-and-release closed loop on a
/// point robot, counting the heap allocations of reset() and step().
#include <cmath>
#include <cstddef>

#include "alloc_guard.h"
#include "teleop/core/blocks.h"

namespace teleop::test {

/// Heap allocations made by `ctrl.reset()` and `ticks` steps of a closed loop in which the
/// operator's stylus starts at `start` and dips 0.04 sin(i ms) m along -z (press, saturate,
/// release), the point robot (tool orientation `q`) reaches p_c one tick later, and
/// `surface.sensor(p, q)` is its F/T reading.
template <class Surface>
std::size_t press_loop_allocations(Controller& ctrl, const Surface& surface, const Vec3& start,
                                   const Quat& q, int ticks) {
  ControllerInputs in;
  in.q_h = in.q_e = q;
  ControllerOutputs out;
  Vec3 p = start;
  AllocGuard guard;
  ctrl.reset({p, q});
  for (int i = 0; i < ticks; ++i) {
    in.p_h = Vec3(start.x(), start.y(), start.z() - 0.04 * std::sin(i * 1e-3));
    in.sensor = surface.sensor(p, q);
    ctrl.step(in, out);
    p = out.p_c;
  }
  return guard.count();
}

}  // namespace teleop::test
