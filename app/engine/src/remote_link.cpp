// Transport-independent parts of the master <-> remote link: the `transport:` parameter table,
// packet plausibility checks, event names and the registry of non-local link factories.
#include "teleop/engine/remote_link.h"

#include <cmath>

#include "teleop/core/safety_supervisor.h"

namespace teleop {

ParamTable transport_param_table() {
  return {
      string_param("plugin", "local", {},
                   "transport between master and remote: local (in-process) or dds (Cyclone "
                   "DDS, in programs that provide it)"),
      scalar_param("delay_ms", "ms", 0.0, 0.0, 1000.0,
                   "emulated constant one-way delay, each direction (rounded to ticks)"),
      scalar_param("jitter_ms", "ms", 0.0, 0.0, 1000.0,
                   "emulated extra one-way delay drawn uniformly from [0, jitter_ms] per packet"),
      scalar_param("loss", "", 0.0, 0.0, 1.0, "emulated i.i.d. packet loss probability"),
      scalar_param("burst.enter", "", 0.0, 0.0, 1.0,
                   "Gilbert-Elliott burst loss: P(good -> bad) per packet; 0 disables bursts"),
      scalar_param("burst.exit", "", 0.5, 1e-6, 1.0, "Gilbert-Elliott: P(bad -> good) per packet"),
      scalar_param("burst.loss", "", 1.0, 0.0, 1.0, "loss probability in the bad state"),
      scalar_param("to_remote.delay_ms", "ms", -1.0, -1.0, 1000.0,
                   "master -> remote delay; -1 uses delay_ms"),
      scalar_param("to_remote.jitter_ms", "ms", -1.0, -1.0, 1000.0,
                   "master -> remote jitter; -1 uses jitter_ms"),
      scalar_param("to_remote.loss", "", -1.0, -1.0, 1.0, "master -> remote loss; -1 uses loss"),
      scalar_param("to_master.delay_ms", "ms", -1.0, -1.0, 1000.0,
                   "remote -> master delay; -1 uses delay_ms"),
      scalar_param("to_master.jitter_ms", "ms", -1.0, -1.0, 1000.0,
                   "remote -> master jitter; -1 uses jitter_ms"),
      scalar_param("to_master.loss", "", -1.0, -1.0, 1.0, "remote -> master loss; -1 uses loss"),
      int_param("supervision.stale_periods", "", 3, 1, 1000,
                "a sample older than this many periods: master renders zero force, remote holds"),
      int_param("supervision.stop_misses", "", 20, 1, 100000,
                "more consecutive misses: controlled stop until the operator re-engages"),
      scalar_param("supervision.disconnect_ms", "ms", 200.0, 1.0, 60000.0,
                   "no fresh sample for longer: disconnected"),
      int_param("dds.domain", "", 0, 0, 232, "DDS domain id (ROS_DOMAIN_ID)"),
      string_param("dds.namespace", "teleop", {},
                   "topic namespace: topics are rt/<namespace>/<name>"),
      string_param("dds.partition", "", {}, "DDS partition (empty: the default partition)"),
      string_param("dds.interface", "lo", {},
                   "network interface Cyclone binds to; 'lo' (default) keeps it on this host, "
                   "'' lets Cyclone choose (reaches other hosts)"),
      string_param("dds.peers", "", {},
                   "comma-separated unicast peers (host or address); empty: multicast discovery "
                   "(off on loopback)"),
      scalar_param("dds.connect_timeout", "s", 10.0, 0.1, 3600.0,
                   "how long the master waits for the remote at start"),
      path_param("dds.security.keystore", "",
                 "DDS Security keystore (SROS2 layout, teleop-console keystore create): "
                 "authenticated, access-controlled, encrypted; empty: security off"),
      string_param("dds.security.identity", "", {},
                   "identity (enclave) in the keystore this process uses, e.g. master or remote"),
  };
}

namespace {
bool finite_pose(const Vec3& p, const Quat& q) {
  if (!p.allFinite() || !q.coeffs().allFinite()) return false;
  if (p.cwiseAbs().maxCoeff() > 100.0) return false;  // 100 m: no robot reaches that
  return std::abs(q.norm() - 1.0) < 1e-3;
}

// A cumulative energy: finite, >= 0 and below kMaxPacketEnergy (NaN fails both comparisons).
bool plausible_energy(double e) { return e >= 0.0 && e <= kMaxPacketEnergy; }
}  // namespace

bool plausible(const MasterPacket& p) noexcept {
  return finite_pose(p.p_h, p.q_h) && plausible_energy(p.energy_in) &&
         p.safety_stop < static_cast<std::uint8_t>(SafetyCheck::kCount);
}

bool plausible(const SafetyReport& r) noexcept {
  const auto known = [](std::uint8_t c) {
    return c < static_cast<std::uint8_t>(SafetyCheck::kCount);
  };
  if (!known(r.stop_cause)) return false;
  for (const SafetySupervisor::Event& e : r.recent)
    if (!known(static_cast<std::uint8_t>(e.check)) || !std::isfinite(e.value)) return false;
  return true;
}

bool plausible(const RemotePacket& p) noexcept {
  const ControllerOutputs& c = p.ctrl;
  const RemoteState& s = p.state;
  if (!finite_pose(c.p_c, c.q_c) || !finite_pose(s.ee.p, s.ee.q) || !c.p_d.allFinite())
    return false;
  if (!c.error_ee.allFinite() || !c.error_rate_ee.allFinite()) return false;
  const double kMaxForce = 1e5;  // N
  for (const Vec3* f : {&c.force_ee, &c.force_base, &s.sensor.force, &s.sensor.torque})
    if (!f->allFinite() || f->cwiseAbs().maxCoeff() > kMaxForce) return false;
  if (!plausible_energy(p.energy_in) || !plausible_energy(p.energy_diss) ||
      !(std::abs(p.energy_obs) <= kMaxPacketEnergy))
    return false;
  if (!plausible(p.safety)) return false;
  return std::isfinite(p.sensed_force) && p.state.joint_count >= 0 &&
         p.state.joint_count <= RemoteState::kMaxJoints;
}

const char* link_event_name(std::uint32_t kind) noexcept {
  switch (kind) {
    case kEventLinkStale:
      return "link_stale";
    case kEventLinkStop:
      return "link_controlled_stop";
    case kEventLinkDisconnected:
      return "link_disconnected";
    case kEventLinkRestored:
      return "link_restored";
    case kEventLinkBadPacket:
      return "link_bad_packet";
    default:
      return nullptr;
  }
}

}  // namespace teleop
