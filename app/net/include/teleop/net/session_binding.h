#pragma once
/// \file One master per remote, one remote per master (docs/network.md#one-master-at-a-time).
/// Every command carries the master's identity (a random 64-bit id per master process) and a
/// session epoch (+1 for each link the process opens: a GUI Reset is the same station with a
/// newer session); every feedback sample carries the remote's id and the master session it
/// serves. `MasterBinding` is the remote's rule, `RemoteBinding` the master's. DDS-free, Qt-free,
/// no allocation: unit-tested without a network (tests/net/session_binding_test.cpp).
#include <cstdint>

namespace teleop::net {

/// What a master sample asks for.
enum class MasterRequest : std::uint8_t {
  kCommand = 0,  ///< a command of the loop (seq >= 1)
  kJoin = 1,     ///< "serve me": sent while the master waits for a remote (seq 0, no pose to use)
  kRelease = 2,  ///< the master's run ended: the remote is free again
};

/// A master session: who sent a command and which of its sessions.
struct MasterSession {
  std::uint64_t id = 0;     ///< the master station (0: none)
  std::uint32_t epoch = 0;  ///< the session of that station (newer is larger)
  friend bool operator==(const MasterSession&, const MasterSession&) = default;
};

/// The fields of a master sample the binding looks at.
struct MasterOffer {
  MasterSession session;
  std::uint64_t target = 0;  ///< the remote it is meant for (0: any free remote)
  MasterRequest request = MasterRequest::kCommand;
  std::uint64_t seq = 0;           ///< 1, 2, ... within the session (0 for joins)
  std::uint32_t engage_epoch = 0;  ///< the engagement epoch (never goes back within a session)
};

/// The remote's side: binds to the first master session that asks and serves only it, until it
/// releases or is silent for longer than the disconnect time. A session that released the
/// remote never binds it again; one declared disconnected may, with newer commands.
class MasterBinding {
 public:
  /// What happened to one offer.
  enum class Verdict : std::uint8_t {
    kAccept,    ///< a command of the bound session: apply it
    kBound,     ///< the remote was free and is now bound to this session (a join or a command)
    kKeep,      ///< a join of the bound session (nothing to apply)
    kReleased,  ///< the bound session released the remote
    kRejected,  ///< another master, or meant for another remote: dropped, counted
    kReplayed,  ///< the bound station but an older session, an old seq or an old engagement
                ///< epoch: dropped, counted
  };
  /// `own_id`: this remote's id; `disconnect_ticks`: silence after which the master is declared
  /// disconnected (transport.supervision.disconnect_ms).
  MasterBinding(std::uint64_t own_id, std::int64_t disconnect_ticks) noexcept
      : own_(own_id), disconnect_ticks_(disconnect_ticks) {}

  /// Judges one master sample received at `tick`. A command that binds returns kBound and is
  /// to be applied like kAccept.
  Verdict offer(std::int64_t tick, const MasterOffer& m) noexcept;
  /// Once per tick after the offers: unbinds a master silent for more than the disconnect time.
  /// True when it did (the master was declared disconnected).
  bool expire(std::int64_t tick) noexcept;

  /// The session served (id 0: free).
  MasterSession bound() const noexcept { return bound_; }
  /// The newest session turned away (tells a second master it was seen and refused).
  MasterSession last_rejected() const noexcept { return rejected_; }
  std::int64_t rejected_count() const noexcept { return rejected_count_; }
  std::int64_t replayed_count() const noexcept { return replayed_count_; }
  std::uint64_t own_id() const noexcept { return own_; }

 private:
  Verdict reject(const MasterOffer& m) noexcept;
  std::uint64_t own_;
  std::int64_t disconnect_ticks_;
  MasterSession bound_;
  MasterSession last_;     ///< the session served before (after a release or disconnect)
  bool released_ = false;  ///< last_ released the remote: none of its packets are new
  MasterSession rejected_;
  std::uint64_t last_seq_ = 0;
  std::uint32_t last_engage_ = 0;
  bool have_engage_ = false;
  std::int64_t last_tick_ = 0;
  std::int64_t rejected_count_ = 0, replayed_count_ = 0;
};

/// The fields of a feedback sample the binding looks at.
struct RemoteOffer {
  std::uint64_t remote_id = 0;  ///< the remote that sent it
  MasterSession serving;        ///< the master session it serves (id 0: free)
  MasterSession rejected;       ///< the newest master session it turned away
  std::uint64_t seq = 0;        ///< 1, 2, ... per remote
};

/// The master's side: accepts feedback only from one remote that serves this session; after a
/// disconnect it accepts the next remote that binds to it (a restarted remote).
class RemoteBinding {
 public:
  /// What happened to one feedback sample.
  enum class Verdict : std::uint8_t {
    kAccept,    ///< from the bound remote: use it
    kBound,     ///< the first sample of a remote that serves this session: bound, use it
    kBusy,      ///< that remote serves another master and turned this session away
    kForeign,   ///< another remote, or one that does not serve this session: dropped, counted
    kReplayed,  ///< the bound remote's old seq: dropped, counted
  };
  RemoteBinding(MasterSession own, std::int64_t disconnect_ticks) noexcept
      : own_(own), disconnect_ticks_(disconnect_ticks) {}

  /// Judges one feedback sample received at master tick `tick`.
  Verdict offer(std::int64_t tick, const RemoteOffer& r) noexcept;
  /// The remote the commands are meant for: the bound one, or 0 (any free remote) before the
  /// first one and once the bound one has been silent for more than the disconnect time.
  std::uint64_t target(std::int64_t tick) const noexcept;

  MasterSession own() const noexcept { return own_; }
  std::uint64_t bound_remote() const noexcept { return remote_; }
  std::int64_t foreign_count() const noexcept { return foreign_count_; }
  std::int64_t replayed_count() const noexcept { return replayed_count_; }

 private:
  MasterSession own_;
  std::int64_t disconnect_ticks_;
  std::uint64_t remote_ = 0;
  std::uint64_t last_seq_ = 0;
  std::int64_t last_tick_ = 0;
  std::int64_t foreign_count_ = 0, replayed_count_ = 0;
};

/// This process's master station id: random, non-zero, the same for every link it opens.
std::uint64_t station_id() noexcept;
/// A fresh random non-zero id (a remote server's id).
std::uint64_t random_id() noexcept;
/// The next session epoch of this process (1, 2, ...; thread-safe).
std::uint32_t next_session_epoch() noexcept;

}  // namespace teleop::net
