#include "teleop/operator/freehand.h"

#include <algorithm>

#include "teleop/operator/hand_operator.h"

namespace teleop::op {

FreehandResult run_freehand(const ParamValues& values, std::uint64_t seed,
                            const FreehandBoard& board, int rate_hz, double max_duration) {
  const OperatorParams p = parse_operator_params(values);
  const TrialDraw d = draw_trial(p, seed);
  const double dt = 1.0 / rate_hz;
  HandOperator op(p, d, layout_hershey_text(p.writing.text, p.writing.font, d.letter_height), 0.0,
                  d.target_force, dt);
  const double z_board = p.writing.start.z() - board.gap;
  FreehandResult r;
  r.dt = dt;
  const auto n_max = static_cast<std::size_t>(max_duration * rate_hz);
  r.force_normal.reserve(n_max);
  r.pen.reserve(n_max);
  r.contact.reserve(n_max);
  Vec3 f_board = Vec3::Zero();
  double sum = 0.0;
  std::size_t after_done = 0;
  for (std::size_t i = 0; i < n_max && after_done < static_cast<std::size_t>(rate_hz / 2); ++i) {
    op.step(f_board);
    const Vec3& x = op.position();
    const double depth = z_board - x.z();
    const double f =
        depth > 0.0 ? std::max(0.0, board.stiffness * depth - board.damping * op.velocity().z())
                    : 0.0;
    f_board = Vec3(0.0, 0.0, f);  // the board pushes the pen towards the operator (+z of H_b)
    const double fn = -f;         // along the into-board normal
    const bool in_contact = f > board.contact_force;
    r.force_normal.push_back(fn);
    r.pen.push_back(x);
    r.contact.push_back(in_contact);
    op.see(f > 0.0, -depth);  // the operator sees the pen on (or above) the board
    if (in_contact) {
      sum += fn;
      ++r.contact_samples;
    }
    r.peak = std::min(r.peak, fn);
    if (op.done()) ++after_done;
  }
  r.finished = op.done();
  r.mean_contact = r.contact_samples > 0 ? sum / static_cast<double>(r.contact_samples) : 0.0;
  return r;
}

}  // namespace teleop::op
