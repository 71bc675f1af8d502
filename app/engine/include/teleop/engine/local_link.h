#pragma once
/// \file The `local` transport: the link owns a remote endpoint (the same one the DDS remote
/// server runs) and steps it in the master's process, in the same tick, behind two emulated
/// channels (channel.h). With an ideal channel it reproduces the single-process loop bit for bit.
#include <memory>
#include <string>

#include "teleop/engine/channel.h"
#include "teleop/engine/registry.h"
#include "teleop/engine/remote_endpoint.h"
#include "teleop/engine/scenario.h"

namespace teleop {

/// The per-direction channel parameters of a resolved `transport:` section at `rate_hz`.
/// `to_remote` selects the master -> remote direction.
ChannelParams channel_params(const ParamValues& transport, int rate_hz, bool to_remote);

/// The registry entry of the built-in `local` transport (BlockRegistry adds it).
BlockInfo local_transport_info();
/// Factory of the `local` transport (TransportFactoryFn): LocalLink::create.
std::unique_ptr<RemoteLink> make_local_link(const Scenario& scenario, const TransportContext& ctx);

/// In-process link through emulated channels.
class LocalLink final : public RemoteLink {
 public:
  /// Steps `endpoint`; `seed` derives both directions' random streams.
  LocalLink(std::unique_ptr<RemoteEndpoint> endpoint, const ChannelParams& to_remote,
            const ChannelParams& to_master, std::uint64_t seed);
  /// The link of `scenario`: its remote endpoint (RemoteEndpoint::create) behind the channels
  /// of its `transport:` section. Throws ScenarioError like RemoteEndpoint::create.
  static std::unique_ptr<LocalLink> create(const Scenario& scenario, const BlockRegistry& registry,
                                           const std::string& resource_dir);
  void initial_state(RemoteState& out) override { endpoint_->initial_state(out); }
  bool exchange(std::int64_t tick, const MasterPacket& cmd, RemotePacket& reply) noexcept override;
  LinkStats stats() const noexcept override;
  const char* name() const noexcept override { return "local"; }
  /// The remote side this link steps.
  const RemoteEndpoint& endpoint() const noexcept { return *endpoint_; }
  RemoteEndpoint* in_process_endpoint() noexcept override { return endpoint_.get(); }

 private:
  std::unique_ptr<RemoteEndpoint> endpoint_;
  Channel<MasterPacket> up_;
  Channel<RemotePacket> down_;
  MasterPacket in_;
  RemotePacket out_;
};

}  // namespace teleop
