#pragma once
/// \file The `local` transport: the remote endpoint runs in the master's process, in the same
/// tick, behind two emulated channels (channel.h). With an ideal channel it reproduces the
/// single-process loop bit for bit.
#include "teleop/engine/channel.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/remote_endpoint.h"
#include "teleop/engine/scenario.h"

namespace teleop {

/// The per-direction channel parameters of a resolved `transport:` section at `rate_hz`.
/// `to_remote` selects the master -> remote direction.
ChannelParams channel_params(const ParamValues& transport, int rate_hz, bool to_remote);

/// The registry entry of the built-in `local` transport: its factory builds the remote's own
/// blocks from the scenario (RemoteEndpoint::create) behind the scenario's emulated channels.
BlockInfo local_transport_info();
/// Factory of the `local` transport (TransportFactoryFn).
std::unique_ptr<RemoteLink> make_local_link(const Scenario& scenario, const TransportContext& ctx);

/// In-process link through emulated channels.
class LocalLink final : public RemoteLink {
 public:
  /// `seed` derives both directions' random streams.
  LocalLink(RemoteEndpoint& endpoint, const ChannelParams& to_remote,
            const ChannelParams& to_master, std::uint64_t seed);
  /// The same, owning `endpoint` (the registry's `local` transport).
  LocalLink(std::unique_ptr<RemoteEndpoint> endpoint, const ChannelParams& to_remote,
            const ChannelParams& to_master, std::uint64_t seed);
  void initial_state(RemoteState& out) override { endpoint_.initial_state(out); }
  bool exchange(std::int64_t tick, const MasterPacket& cmd, RemotePacket& reply) noexcept override;
  LinkStats stats() const noexcept override;
  const char* name() const noexcept override { return "local"; }

 private:
  std::unique_ptr<RemoteEndpoint> owned_;  // null when the endpoint is borrowed
  RemoteEndpoint& endpoint_;
  Channel<MasterPacket> up_;
  Channel<RemotePacket> down_;
  MasterPacket in_;
  RemotePacket out_;
};

}  // namespace teleop
