// The in-process link through two emulated channels.
#include "teleop/engine/local_link.h"

#include <cmath>

#include "block_identity.h"
#include "teleop/engine/scenario.h"

namespace teleop {

ChannelParams channel_params(const ParamValues& t, int rate_hz, bool to_remote) {
  const std::string dir = to_remote ? "to_remote." : "to_master.";
  const auto pick = [&](const char* key) {
    const double v = t.scalar(dir + key);
    return v >= 0.0 ? v : t.scalar(key);
  };
  const auto ticks = [&](double ms) {
    return static_cast<int>(std::lround(ms * rate_hz / 1000.0));
  };
  ChannelParams p;
  p.delay_ticks = ticks(pick("delay_ms"));
  p.jitter_ticks = ticks(pick("jitter_ms"));
  p.loss = pick("loss");
  p.burst_enter = t.scalar("burst.enter");
  p.burst_exit = t.scalar("burst.exit");
  p.burst_loss = t.scalar("burst.loss");
  return p;
}

namespace {
// splitmix64: decorrelates the two directions' streams derived from one seed.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
}  // namespace

BlockInfo local_transport_info() { return declared_block_info(); }

std::unique_ptr<RemoteLink> make_local_link(const Scenario& sc, const TransportContext& ctx) {
  return LocalLink::create(sc, *ctx.registry, ctx.resource_dir);
}

LocalLink::LocalLink(std::unique_ptr<RemoteEndpoint> endpoint, const ChannelParams& to_remote,
                     const ChannelParams& to_master, std::uint64_t seed)
    : endpoint_(std::move(endpoint)),
      up_(to_remote, mix(seed ^ 0x6c696e6b2d7570ull)),
      down_(to_master, mix(seed ^ 0x6c696e6b2d646eull)) {}

std::unique_ptr<LocalLink> LocalLink::create(const Scenario& sc, const BlockRegistry& registry,
                                             const std::string& resource_dir) {
  return std::make_unique<LocalLink>(RemoteEndpoint::create(sc, registry, resource_dir),
                                     channel_params(sc.transport, sc.rate_hz, true),
                                     channel_params(sc.transport, sc.rate_hz, false), sc.seed);
}

bool LocalLink::exchange(std::int64_t tick, const MasterPacket& cmd, RemotePacket& reply) noexcept {
  up_.push(tick, cmd.seq, cmd);
  const bool got = up_.pop(tick, in_);
  endpoint_->step(tick, got ? &in_ : nullptr, out_);
  down_.push(tick, out_.seq, out_);
  return down_.pop(tick, reply);
}

LinkStats LocalLink::stats() const noexcept {
  LinkStats s;
  s.to_remote_sent = up_.stats().sent;
  s.to_remote_lost = up_.stats().lost;
  s.to_remote_stale = up_.stats().stale;
  s.to_master_sent = down_.stats().sent;
  s.to_master_lost = down_.stats().lost;
  s.to_master_stale = down_.stats().stale;
  s.bad_packets = endpoint_->bad_packets();
  return s;
}

}  // namespace teleop
