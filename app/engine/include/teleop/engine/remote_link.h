#pragma once
/// \file The master <-> remote link, split where the paper splits the loop: the master station
/// (device, mapping, tremor filters, force rendering) sends the desired pose; the remote
/// (admittance controller with saturation, safety force check, robot) answers with what the
/// feedback and the log need. `RemoteLink` is the transport-independent interface: `local`
/// (in-process, `local_link.h`) and `dds` (app/net) implement it. Qt-free, DDS-free.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "teleop/core/blocks.h"
#include "teleop/core/param.h"
#include "teleop/core/remote_safety.h"

namespace teleop {

struct Scenario;
class BlockRegistry;
class RemoteEndpoint;

/// Master -> remote, once per master tick.
struct MasterPacket {
  std::uint64_t seq = 0;           ///< 1, 2, ... per sent packet
  std::int64_t send_tick = 0;      ///< master tick at sending
  std::int64_t send_time_ns = 0;   ///< sender's CLOCK_REALTIME (0 on the local transport)
  Vec3 p_h = Vec3::Zero();         ///< filtered desired position, R_b
  Quat q_h = Quat::Identity();     ///< filtered desired orientation, R_b
  bool engaged = false;            ///< teleoperation engaged on the master
  std::uint32_t engage_epoch = 0;  ///< +1 at every engagement: the remote re-aligns on a change
  /// Passivity (tdpa): cumulative energy that entered the network at the master port (J, >= 0;
  /// cumulative so a lost packet costs nothing). 0 when passivity is off.
  double energy_in = 0.0;
  /// The master's latched protective stop (SafetyCheck, 0: none): the remote holds too.
  std::uint8_t safety_stop = 0;
  /// +1 per operator safety reset: the remote clears its latches on a change.
  std::uint32_t safety_reset_epoch = 0;
};

/// Remote -> master, once per remote tick.
struct RemotePacket {
  std::uint64_t seq = 0;                 ///< 1, 2, ... per sent packet
  std::uint64_t master_seq = 0;          ///< seq of the newest master packet applied (0: none yet)
  std::int64_t send_tick = 0;            ///< remote tick at sending
  std::int64_t send_time_ns = 0;         ///< sender's CLOCK_REALTIME (0 on the local transport)
  std::int64_t master_send_time_ns = 0;  ///< echo of that master packet's send time (round trip)
  ControllerOutputs ctrl;                ///< controller outputs of this tick (activations included)
  RemoteState state;                     ///< robot state after this tick's step
  double sensed_force = 0.0;             ///< |F/T force| the safety check saw this tick (N)
  bool safety_stop = false;              ///< the sensed force exceeded safety.force_limit
  std::uint32_t status = 0;              ///< RemoteLinkStatus bits
  /// Passivity (tdpa), remote port, cumulative (J, remote units; all 0 when passivity is off):
  double energy_in = 0.0;    ///< energy that entered the network at the remote port (>= 0)
  double energy_obs = 0.0;   ///< the remote observer: kappa * master input received - output
  double energy_diss = 0.0;  ///< energy the remote passivity controller withheld (>= 0)
  /// The remote safety half's events and stop (remote_safety.h), in every packet and both
  /// transports: the master logs the events and mirrors the stop.
  SafetyReport safety;
};

/// Bits of RemotePacket::status.
enum RemoteLinkStatus : std::uint32_t {
  kRemoteHolding = 1u << 0,  ///< master samples stale: holding the last reference
  kRemoteStopped = 1u << 1,  ///< controlled stop (too many misses): protective hold until re-engage
};

/// Link-level event bits of TickRecord::events and SessionEventRecord::kind (above the session
/// bits of tick_record.h).
enum LinkEvent : std::uint32_t {
  kEventLinkStale = 1u << 26,         ///< no fresh remote sample for > 3 periods: zero force
  kEventLinkStop = 1u << 27,          ///< > 20 consecutive misses: controlled stop
  kEventLinkDisconnected = 1u << 28,  ///< no fresh sample for > 200 ms
  kEventLinkRestored = 1u << 29,      ///< fresh samples again after a stale period
  kEventLinkBadPacket = 1u << 30,     ///< a non-finite or out-of-range packet was dropped
};
/// "link_stale", ... for a LinkEvent bit; nullptr for any other bit.
const char* link_event_name(std::uint32_t kind) noexcept;

/// Counters a link keeps (both directions as seen from the master process). Over dds the master
/// cannot see the remote's side: `to_master_sent` counts feedback samples received, `*_lost`
/// sequence gaps, and `to_remote_lost` stays 0 (teleop-remote reports and logs its own count).
struct LinkStats {
  std::int64_t to_remote_sent = 0, to_remote_lost = 0, to_remote_stale = 0;
  std::int64_t to_master_sent = 0, to_master_lost = 0, to_master_stale = 0;
  std::int64_t bad_packets = 0;  ///< dropped as non-finite or out of range (both sides)
  /// Over a network: feedback dropped because it came from another remote or served another
  /// master (foreign), or repeated an old sequence number of the bound remote (replayed).
  std::int64_t foreign = 0, replayed = 0;
};

/// The master's view of the link.
class RemoteLink {
 public:
  virtual ~RemoteLink() = default;
  /// The remote's state before its first step (mapping start offsets). May block (dds: waits
  /// for the remote). Called once before the first exchange.
  virtual void initial_state(RemoteState& out) = 0;
  /// One master tick `tick`: sends `cmd`; if a remote packet newer than the last one arrived,
  /// writes it to `reply` and returns true. noexcept, no allocation.
  virtual bool exchange(std::int64_t tick, const MasterPacket& cmd,
                        RemotePacket& reply) noexcept = 0;
  /// Counters so far.
  virtual LinkStats stats() const noexcept = 0;
  /// "local", "dds".
  virtual const char* name() const noexcept = 0;
  /// Who is on the other side, for the operator (e.g. "remote 3f2a9c01 'remote', domain 7,
  /// authenticated"); "" in process. Call from the thread that created the link, before or
  /// between ticks.
  virtual std::string peer() const { return {}; }
  /// The remote endpoint when it runs in this process (`local`), for a live retune of its
  /// controller between two ticks; nullptr when it runs elsewhere (dds: teleop-remote).
  virtual RemoteEndpoint* in_process_endpoint() noexcept { return nullptr; }
};

/// Parameter table of the `transport:` scenario section (plugin, channel emulation, dds).
ParamTable transport_param_table();

/// Largest plausible cumulative energy in a packet (J): a run of hours at tens of watts stays
/// far below it.
inline constexpr double kMaxPacketEnergy = 1e6;

/// Non-finite or out-of-range checks applied by the receiving side; false drops the packet
/// (energies must be finite, the cumulative ones in [0, kMaxPacketEnergy]).
bool plausible(const MasterPacket& p) noexcept;
bool plausible(const RemotePacket& p) noexcept;
/// The safety report alone (known checks, finite values): a packet whose state is dropped as
/// implausible still delivers it, since a remote stop must reach the master (fail-safe).
bool plausible(const SafetyReport& r) noexcept;

}  // namespace teleop
