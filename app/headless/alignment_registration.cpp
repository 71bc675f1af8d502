#include "alignment_registration.h"

#include <cmath>

#include "teleop/engine/scenario.h"
#include "teleop/engine/session.h"
#include "teleop/engine/tick_record.h"

namespace teleop::app {

void print_alignment_registration(Session& session, std::FILE* out) {
  TickRecord initial;
  session.initial_record(initial);
  TickRecord first;
  session.tick(first);
  const Mat3& R_hb_to_rb = session.mapping_params().R_hb_to_rb;
  // TickRecord quaternions are stored x, y, z, w, as Eigen's array constructor reads them.
  const Quat stylus = Quat(first.stylus_q.data()).normalized();
  const Quat robot = Quat(initial.q_ee.data()).normalized();
  const Mat3 r = TeleopModes::registered_tool_rotation(R_hb_to_rb, stylus, robot);
  const double before =
      TeleopModes::alignment_angle(session.teleop_params(), R_hb_to_rb, stylus, robot);
  // Below 1e-9 an element is the float noise of the poses' trigonometry (and would print -0).
  ParamValue value{ParamType::kMat3, {}, {}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) value.numbers.push_back(std::abs(r(i, j)) < 1e-9 ? 0.0 : r(i, j));
  std::fprintf(out,
               "# The stylus's first orientation registered to the robot's initial orientation.\n"
               "# Under the scenario's tool_rotation the gate measures %.1f deg here.\n"
               "teleop:\n  tool_rotation: %s\n",
               before * 180.0 / 3.14159265358979323846, to_yaml(value).c_str());
}

}  // namespace teleop::app
