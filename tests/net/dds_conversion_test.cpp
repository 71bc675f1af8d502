// The DDS message conversions (dds_common.cpp): one field list per message serves both
// directions, so a packet converted to its message and back is the same packet.
#include <gtest/gtest.h>

#include "dds_common.h"

namespace teleop::net {
namespace {

TEST(DdsConversion, FeedbackRoundTripKeepsEveryField) {
  RemotePacket p;
  p.seq = 11;
  p.master_seq = 12;
  p.send_tick = 13;
  p.send_time_ns = 1'700'000'000'123'456'789LL;
  p.master_send_time_ns = 15;
  p.state.ee.p = {0.1, 0.2, 0.3};
  p.state.ee.q = Quat(0.5, 0.5, -0.5, 0.5);
  p.ctrl.p_c = {1, 2, 3};
  p.ctrl.q_c = Quat(0.0, 1.0, 0.0, 0.0);
  p.ctrl.p_d = {4, 5, 6};
  p.state.sensor.force = {7, 8, 9};
  p.state.sensor.torque = {10, 11, 12};
  p.ctrl.force_ee = {13, 14, 15};
  p.ctrl.force_base = {16, 17, 18};
  p.ctrl.error_ee = {19, 20, 21};
  p.ctrl.error_rate_ee = {22, 23, 24};
  p.state.tip_surface = {25, 26, 27};
  p.state.contact_force_base = {28, 29, 30};
  p.state.tip_position = {31, 32, 33};
  p.state.normal_force = 34;
  p.sensed_force = 35;
  p.ctrl.saturated = {true, false, true};
  p.ctrl.activations = 36;
  p.state.events = 37;
  p.status = 38;
  p.safety_stop = true;
  p.state.in_contact = true;
  for (int i = 0; i < RemoteState::kMaxJoints; ++i)
    p.state.joint_positions[static_cast<size_t>(i)] = 40 + i;
  p.state.joint_count = 6;
  p.energy_in = 50;
  p.energy_obs = 51;
  p.energy_diss = 52;
  p.safety.count = 53;
  for (int i = 0; i < SafetyReport::kSlots; ++i)
    p.safety.recent[static_cast<size_t>(i)] = {static_cast<SafetyCheck>(1 + i), 54.0 + i};
  p.safety.stop_cause = 3;
  p.safety.reset_epoch = 56;

  FeedbackMsg m{};
  to_msg(p, m);
  EXPECT_EQ(m.header.stamp.sec, 1'700'000'000);
  EXPECT_EQ(m.header.stamp.nanosec, 123'456'789u);
  EXPECT_STREQ(m.header.frame_id, "base");
  EXPECT_EQ(m.measured.orientation.w, 0.5);
  EXPECT_EQ(m.measured.orientation.y, -0.5);
  EXPECT_EQ(m.commanded.orientation.x, 1.0);
  EXPECT_EQ(m.motion_error_rate.z, 24);
  EXPECT_EQ(m.joints[6], 46);
  EXPECT_TRUE(m.saturated[2]);

  RemotePacket q;
  from_msg(m, q);
  EXPECT_EQ(q.seq, p.seq);
  EXPECT_EQ(q.master_seq, p.master_seq);
  EXPECT_EQ(q.send_tick, p.send_tick);
  EXPECT_EQ(q.send_time_ns, p.send_time_ns);
  EXPECT_EQ(q.master_send_time_ns, p.master_send_time_ns);
  EXPECT_EQ(q.state.ee.p, p.state.ee.p);
  EXPECT_EQ(q.state.ee.q.coeffs(), p.state.ee.q.coeffs());
  EXPECT_EQ(q.ctrl.p_c, p.ctrl.p_c);
  EXPECT_EQ(q.ctrl.q_c.coeffs(), p.ctrl.q_c.coeffs());
  EXPECT_EQ(q.ctrl.p_d, p.ctrl.p_d);
  EXPECT_EQ(q.state.sensor.force, p.state.sensor.force);
  EXPECT_EQ(q.state.sensor.torque, p.state.sensor.torque);
  EXPECT_EQ(q.ctrl.force_ee, p.ctrl.force_ee);
  EXPECT_EQ(q.ctrl.force_base, p.ctrl.force_base);
  EXPECT_EQ(q.ctrl.error_ee, p.ctrl.error_ee);
  EXPECT_EQ(q.ctrl.error_rate_ee, p.ctrl.error_rate_ee);
  EXPECT_EQ(q.state.tip_surface, p.state.tip_surface);
  EXPECT_EQ(q.state.contact_force_base, p.state.contact_force_base);
  EXPECT_EQ(q.state.tip_position, p.state.tip_position);
  EXPECT_EQ(q.state.normal_force, p.state.normal_force);
  EXPECT_EQ(q.sensed_force, p.sensed_force);
  EXPECT_EQ(q.ctrl.saturated, p.ctrl.saturated);
  EXPECT_EQ(q.ctrl.activations, p.ctrl.activations);
  EXPECT_EQ(q.state.events, p.state.events);
  EXPECT_EQ(q.status, p.status);
  EXPECT_EQ(q.safety_stop, p.safety_stop);
  EXPECT_EQ(q.state.in_contact, p.state.in_contact);
  EXPECT_EQ(q.state.joint_positions, p.state.joint_positions);
  EXPECT_EQ(q.state.joint_count, p.state.joint_count);
  EXPECT_EQ(q.energy_in, p.energy_in);
  EXPECT_EQ(q.energy_obs, p.energy_obs);
  EXPECT_EQ(q.energy_diss, p.energy_diss);
  EXPECT_EQ(q.safety.count, p.safety.count);
  for (int i = 0; i < SafetyReport::kSlots; ++i) {
    EXPECT_EQ(q.safety.recent[static_cast<size_t>(i)].check,
              p.safety.recent[static_cast<size_t>(i)].check);
    EXPECT_EQ(q.safety.recent[static_cast<size_t>(i)].value,
              p.safety.recent[static_cast<size_t>(i)].value);
  }
  EXPECT_EQ(q.safety.stop_cause, p.safety.stop_cause);
  EXPECT_EQ(q.safety.reset_epoch, p.safety.reset_epoch);
}

TEST(DdsConversion, CommandRoundTripKeepsEveryField) {
  MasterPacket p;
  p.seq = 3;
  p.send_tick = 4;
  p.send_time_ns = 2'000'000'005LL;
  p.p_h = {0.01, -0.02, 0.03};
  p.q_h = Quat(0.0, 0.0, 0.0, 1.0);
  p.engaged = true;
  p.engage_epoch = 6;
  p.energy_in = 7.5;
  p.safety_stop = true;
  p.safety_reset_epoch = 8;
  CommandMsg m{};
  to_msg(p, m);
  EXPECT_EQ(m.desired.header.stamp.sec, 2);
  EXPECT_EQ(m.desired.header.stamp.nanosec, 5u);
  EXPECT_EQ(m.desired.pose.orientation.z, 1.0);
  EXPECT_EQ(m.send_time_ns, p.send_time_ns);
  MasterPacket q;
  from_msg(m, q);
  EXPECT_EQ(q.seq, p.seq);
  EXPECT_EQ(q.send_tick, p.send_tick);
  EXPECT_EQ(q.send_time_ns, p.send_time_ns);
  EXPECT_EQ(q.p_h, p.p_h);
  EXPECT_EQ(q.q_h.coeffs(), p.q_h.coeffs());
  EXPECT_EQ(q.engaged, p.engaged);
  EXPECT_EQ(q.engage_epoch, p.engage_epoch);
  EXPECT_EQ(q.energy_in, p.energy_in);
  EXPECT_EQ(q.safety_stop, p.safety_stop);
  EXPECT_EQ(q.safety_reset_epoch, p.safety_reset_epoch);
}

}  // namespace
}  // namespace teleop::net
