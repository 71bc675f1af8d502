#pragma once
/// \file The simulated human: handwriting intent (phase machine over Hershey strokes), felt-force
/// regulation with a reaction delay, tremor and a mass-spring-damper hand-arm impedance that the
/// external force pushes. Shared by the device plugin and the freehand reference.
///
/// Frame (device base frame H_b, the lead's default mapping): x, y span the board plane (x to the
/// right, y up, as the Hershey glyphs), z is the board normal pointing from the board towards the
/// operator. Pressing on the board therefore means pushing the stylus towards -z, and the felt
/// reaction of a surface is a force along +z.
#include <cmath>
#include <cstdint>
#include <vector>

#include "teleop/core/types.h"
#include "teleop/operator/glyphs.h"
#include "teleop/operator/params.h"

namespace teleop::op {

/// Where the operator is in the writing task.
enum class Phase : std::uint8_t {
  kSettle,   ///< holding still before engaging
  kTravel,   ///< pen up, moving to the start of the next stroke
  kDescend,  ///< moving towards the surface until contact is felt
  kDwell,    ///< touching, short pause before the stroke
  kStroke,   ///< writing the stroke while regulating the felt force
  kLift,     ///< lifting the pen off the surface
  kDone,     ///< text finished, holding the pen lifted
};

/// Simulated operator. Construction allocates; step() and the getters are noexcept and
/// allocation-free.
class HandOperator {
 public:
  /// `layout` is relative to the text's baseline-left corner, which is placed at
  /// p.writing.start. `extra_mass`: mass added to the hand (device apparent mass); `target_force`:
  /// felt force the operator aims for (N); `dt`: integration step (s).
  HandOperator(const OperatorParams& p, const TrialDraw& d, TextLayout layout, double extra_mass,
               double target_force, double dt);

  /// Advances by dt with `f_ext` the force the environment applies to the stylus (H_b, N); it
  /// pushes the hand and its +z component is what the operator feels (after the delay).
  void step(const Vec3& f_ext) noexcept;
  /// What the operator sees now: whether the tool (chalk, pen) touches the surface and how high
  /// above it the tip is (m). It reaches their decisions after the drawn vision delay; ignored
  /// unless perception.vision is on.
  void see(bool tool_touching, double tip_height) noexcept;
  /// Late-force correction of the last step(): re-applies that step's integration with `f_ext`
  /// in place of the force it was given (only the external-force term changes: dv = df/M dt,
  /// dx = dv dt; the felt-force sample of that step is replaced too). Used by the freehand mode
  /// of the device, whose board force arrives one control tick late (docs/operator.md).
  void amend_last_force(const Vec3& f_ext) noexcept;

  const Vec3& position() const noexcept { return x_; }         ///< stylus tip in H_b (m)
  const Vec3& velocity() const noexcept { return v_; }         ///< m/s
  const Vec3& hand_force() const noexcept { return f_hand_; }  ///< force of the hand on the stylus
  double time() const noexcept { return t_; }
  Phase phase() const noexcept { return phase_; }
  int stroke_index() const noexcept { return stroke_; }
  bool engaged() const noexcept { return phase_ != Phase::kSettle; }
  bool done() const noexcept { return phase_ == Phase::kDone; }
  /// True while the operator intends the pen to be on the surface.
  bool pen_down_intent() const noexcept {
    return phase_ == Phase::kDescend || phase_ == Phase::kDwell || phase_ == Phase::kStroke;
  }
  /// The text placed in H_b (baseline-left corner at the start point).
  const TextLayout& layout() const noexcept { return layout_; }
  const TrialDraw& draw() const noexcept { return draw_; }
  /// Current grip stiffening factor (1 = relaxed, up to draw().grip_stiffening).
  double grip_factor() const noexcept { return grip_; }
  /// Felt vibration: smoothed rate of felt-force reversals (1/s).
  double felt_vibration() const noexcept { return reversal_rate_; }
  const OperatorParams& params() const noexcept { return p_; }
  /// Rough duration of the whole text (s), for sizing runs.
  double planned_duration() const noexcept;

 private:
  void enter(Phase ph) noexcept;
  void regulate_force(double felt_delayed, double approach_limit) noexcept;
  /// Largest approach speed while descending: visually guided deceleration near the surface.
  double approach_limit() const noexcept;
  void move_eq_towards(double z_goal) noexcept;
  void update_grip(double felt_now) noexcept;

  const OperatorParams p_;
  const TrialDraw draw_;
  TextLayout layout_;
  double dt_, mass_, target_;
  double tremor_force_ = 0.0;  ///< tremor force amplitude giving draw_.tremor_amp in free space
  double plan_omega_;          ///< bandwidth of the motor-plan smoothing (rad/s)

  std::vector<double> felt_ring_;  ///< felt +z force history (reaction delay line)
  std::vector<double> z_ring_;     ///< stylus normal position history, aligned with felt_ring_
  std::size_t ring_pos_ = 0;
  std::vector<unsigned char> seen_ring_;  ///< "tool touching" as seen, vision delay line
  std::vector<double> seen_z_ring_;       ///< stylus normal position when each frame was seen
  std::vector<double> seen_h_ring_;       ///< tip height above the surface in each frame
  std::size_t seen_pos_ = 0;
  bool seen_touching_ = false;  ///< the delayed view: tool on the surface
  double seen_z_ = 0.0;         ///< where the hand was when that frame was taken
  double seen_height_ = 1.0;    ///< tip height above the surface in that frame (m)
  bool ever_seen_ = false;      ///< a frame has arrived (a scene to watch exists)

  double extremum_ = 0.0;       ///< felt-vibration detector: last extremum of the felt force
  int swing_ = 1;               ///< +1 while the felt force rises, -1 while it falls
  double reversal_rate_ = 0.0;  ///< smoothed reversals per second
  double grip_ = 1.0;           ///< grip stiffening factor

  Vec3 x_, v_, f_hand_ = Vec3::Zero();
  Vec3 last_f_ext_ = Vec3::Zero();  ///< external force applied by the last step()
  Vec2 r_, rd_;                     ///< smoothed intended board-plane point and its rate
  Vec2 travel_from_, travel_to_;
  double z_eq_;       ///< intended (equilibrium) normal position
  double z_surface_;  ///< where the operator felt the surface last
  bool surface_known_ = false;
  bool lift_free_ = false;  ///< lifting: the board is no longer felt
  /// Felt force (fraction of press.contact_threshold) below which the pen is felt free.
  static constexpr double kFreeFraction = 0.1;
  double t_ = 0.0, phase_t_ = 0.0, phase_T_ = 0.0;
  Phase phase_ = Phase::kSettle;
  int stroke_ = 0;
};

/// Minimum-jerk time law s(u) = 10u^3 - 15u^4 + 6u^5 on u in [0, 1] (Flash & Hogan 1985).
double minimum_jerk(double u) noexcept;

}  // namespace teleop::op
