#include "teleop/core/teleop_modes.h"

#include <cmath>

#include "teleop/core/enum_names.h"

namespace teleop {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The robot orientation the gate expects for the stylus orientation `stylus_q`.
Quat aligned_orientation(const TeleopModes::Params& p, const Mat3& R_hb_to_rb,
                         const Quat& stylus_q) noexcept {
  return (Quat(R_hb_to_rb) * stylus_q * p.tool_rotation).normalized();
}
}  // namespace

constexpr EnumName<TeleopPhase> kTeleopPhases[] = {
    {TeleopPhase::kClutched, "clutched"},
    {TeleopPhase::kAligning, "aligning"},
    {TeleopPhase::kFollowing, "following"},
};

const char* to_string(TeleopPhase p) noexcept { return name_of(kTeleopPhases, p); }

bool TeleopModes::Params::neutral() const noexcept {
  return motion_scale == 1.0 && !lock_translation && !lock_rotation;
}

ParamTable TeleopModes::param_table() {
  return {
      scalar_param("motion_scale", "", 1.0, 0.01, 10.0,
                   "Robot displacement per stylus displacement (1: the paper's 1:1 mapping; "
                   "below 1 for precision)"),
      bool_param("lock_translation", false,
                 "Hold the robot's position (orientation still follows)"),
      bool_param("lock_rotation", false, "Hold the robot's orientation (position still follows)"),
      scalar_param("feedback_scale", "", 1.0, 0.0, 1.0,
                   "Scale of the force rendered on the device (0: no feedback, 1: transparent)"),
      scalar_param("max_feedback_force", "N", 0.0, 0.0, 1000.0,
                   "Cap on the magnitude of the rendered force, master side (0: no cap beyond "
                   "the safety limits)"),
      scalar_param("align_tolerance", "deg", 0.0, 0.0, 180.0,
                   "Alignment gate: after a clutch or a new session the robot follows only once "
                   "its orientation is within this angle of the stylus's (0: gate off)"),
      scalar_param("align_rate", "deg/s", 0.0, 0.0, 360.0,
                   "While aligning, slew the robot's orientation towards the stylus's at this "
                   "rate (0: wait for the operator to align the stylus)"),
      mat3_param("tool_rotation", "", Mat3::Identity(), -1.0, 1.0,
                 "R_Re^He: the tool's orientation in the stylus frame when aligned (rows of a "
                 "proper rotation matrix)"),
  };
}

TeleopModes::Params TeleopModes::configure(const ParamValues& v, int rate_hz) {
  Params p;
  p.motion_scale = v.scalar("motion_scale");
  p.lock_translation = v.flag("lock_translation");
  p.lock_rotation = v.flag("lock_rotation");
  p.feedback_scale = v.scalar("feedback_scale");
  p.max_feedback_force = v.scalar("max_feedback_force");
  p.align_tolerance = v.scalar("align_tolerance") * kDeg;
  p.align_rate = v.scalar("align_rate") * kDeg;
  const Mat3 r = v.mat3("tool_rotation");
  if ((r * r.transpose() - Mat3::Identity()).norm() > 1e-6 ||
      std::abs(r.determinant() - 1.0) > 1e-6) {
    throw ConfigError(
        "teleop.tool_rotation: expected a proper rotation matrix (orthonormal rows, "
        "determinant +1)");
  }
  p.tool_rotation = Quat(r).normalized();
  if (!(p.motion_scale > 0.0)) throw ConfigError("teleop.motion_scale: must be > 0");
  p.dt = rate_hz > 0 ? 1.0 / rate_hz : 0.001;
  return p;
}

TeleopModes::State TeleopModes::make_state() noexcept { return State{}; }

void TeleopModes::rebase(State& s) noexcept {
  s.a_p = s.raw_p;
  s.a_q = s.raw_q;
  s.o_p = s.last_p;
  s.o_q = s.last_q;
  s.anchored = s.started;
}

void TeleopModes::step(const Params& p, State& s, const Inputs& in, Outputs& out) noexcept {
  s.raw_p = in.stylus.p;
  s.raw_q = in.stylus.q;
  if (!s.started) {  // the first sample: the output starts where the stylus is
    s.started = true;
    s.last_p = in.stylus.p;
    s.last_q = in.stylus.q;
  }
  if (!s.anchored && p.neutral()) {
    out.stylus = in.stylus;  // exact pass-through: logs are unchanged with neutral settings
  } else {
    if (!s.anchored) {
      s.anchored = true;
      s.a_p = s.o_p = in.stylus.p;
      s.a_q = s.o_q = in.stylus.q;
    }
    out.stylus.p =
        p.lock_translation ? s.last_p : Vec3(s.o_p + p.motion_scale * (in.stylus.p - s.a_p));
    out.stylus.q =
        p.lock_rotation ? s.last_q : (in.stylus.q * s.a_q.conjugate() * s.o_q).normalized();
    if (p.lock_translation || p.lock_rotation) {
      // While locked the anchor follows the stylus, so unlocking continues from the held pose.
      if (p.lock_translation) {
        s.a_p = in.stylus.p;
        s.o_p = s.last_p;
      }
      if (p.lock_rotation) {
        s.a_q = in.stylus.q;
        s.o_q = s.last_q;
      }
    }
  }
  s.last_p = out.stylus.p;
  s.last_q = out.stylus.q;

  out.just_aligned = false;
  out.hold_orientation = false;
  if (p.align_tolerance <= 0.0) {
    out.engaged = in.engaged;
    s.phase = in.engaged ? TeleopPhase::kFollowing : TeleopPhase::kClutched;
    return;
  }
  if (!in.engaged) {
    s.phase = TeleopPhase::kClutched;
    out.engaged = false;
    return;
  }
  if (s.phase == TeleopPhase::kClutched) {
    s.phase = TeleopPhase::kAligning;
    s.hold_q = in.robot_now.q;
  }
  if (s.phase == TeleopPhase::kAligning) {
    const Quat target = aligned_orientation(p, in.R_hb_to_rb, out.stylus.q);
    if (p.align_rate > 0.0) {
      const double angle = s.hold_q.angularDistance(target);
      const double max_step = p.align_rate * p.dt;
      s.hold_q = angle <= max_step ? target : s.hold_q.slerp(max_step / angle, target).normalized();
      s.align_error = s.hold_q.angularDistance(target);
    } else {
      s.align_error = in.robot_now.q.angularDistance(target);
    }
    if (s.align_error <= p.align_tolerance) {
      s.phase = TeleopPhase::kFollowing;
      out.just_aligned = true;
    }
  }
  out.engaged = s.phase == TeleopPhase::kFollowing;
  out.hold_orientation = s.phase == TeleopPhase::kAligning && p.align_rate > 0.0;
  out.hold_q = s.hold_q;
}

Vec3 TeleopModes::scale_force(const Params& p, const Vec3& f) noexcept {
  Vec3 out = p.feedback_scale == 1.0 ? f : Vec3(f * p.feedback_scale);
  if (p.max_feedback_force > 0.0) {
    const double n = out.norm();
    if (n > p.max_feedback_force) out *= p.max_feedback_force / n;
  }
  return out;
}

Mat3 TeleopModes::registered_tool_rotation(const Mat3& R_hb_to_rb, const Quat& stylus_q,
                                           const Quat& robot_q) noexcept {
  return ((Quat(R_hb_to_rb) * stylus_q).conjugate() * robot_q).normalized().toRotationMatrix();
}

double TeleopModes::alignment_angle(const Params& p, const Mat3& R_hb_to_rb, const Quat& stylus_q,
                                    const Quat& robot_q) noexcept {
  return robot_q.normalized().angularDistance(aligned_orientation(p, R_hb_to_rb, stylus_q));
}

}  // namespace teleop
