// The master side of the `dds` transport: writes one MasterCommand (+ the PoseStamped mirror)
// per tick and takes the newest RemoteFeedback.
#include <time.h>

#include <cstdio>
#include <memory>

#include "block_identity.h"
#include "dds_common.h"
#include "teleop/engine/remote_endpoint.h"
#include "teleop/engine/scenario.h"
#include "teleop/net/dds.h"

namespace teleop::net {

namespace {

class DdsLink final : public RemoteLink {
 public:
  explicit DdsLink(const Scenario& sc)
      : sc_(sc),
        dds_(sc.transport),
        cmd_w_(dds_.writer(dds_.command)),
        pose_w_(dds_.writer(dds_.desired_pose)),
        fb_r_(dds_.reader(dds_.feedback)),
        binding_({station_id(), next_session_epoch()},
                 SupervisionParams::from(sc.transport, sc.rate_hz).disconnect_ticks) {
    // A per-run salt on the engagement epoch: a long-running remote that served an earlier
    // master sees a new epoch at once and re-aligns.
    salt_ = static_cast<std::uint32_t>(realtime_ns() / 1000) | 1u;
  }

  ~DdsLink() override {
    // Free the remote for the next master now instead of after its disconnect time. Reliable:
    // deleting the writer waits for the acknowledgement (Cyclone's writer linger, 1 s at most).
    if (binding_.bound_remote() == 0) return;
    CommandMsg m{};
    MasterPacket c;
    c.seq = last_cmd_seq_;
    to_msg(c, m);
    stamp(m, MasterRequest::kRelease, binding_.bound_remote());
    dds_write(cmd_w_, &m);
  }

  void initial_state(RemoteState& out) override {
    const double timeout = sc_.transport.scalar("dds.connect_timeout");
    const std::int64_t deadline = realtime_ns() + static_cast<std::int64_t>(timeout * 1e9);
    RemotePacket p;
    while (realtime_ns() < deadline) {
      // Ask any free remote to serve this session; it answers with its state in the feedback.
      CommandMsg join{};
      MasterPacket c;
      c.seq = 0;
      to_msg(c, join);
      stamp(join, MasterRequest::kJoin, 0);
      dds_write(cmd_w_, &join);
      if (take(0, p)) {
        out = p.state;
        last_seq_ = 0;  // samples skipped before the first tick are not losses
        return;
      }
      if (busy_id_ != 0) {
        char id[24];
        std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(busy_id_));
        throw ScenarioError(sc_.source_file, 0, 0, "transport",
                            "the remote on " + topic_name(sc_.transport, "feedback") + " (domain " +
                                std::to_string(dds_.domain) +
                                ") is busy: it serves another master (" + id +
                                ") and refused this one; it accepts a new master when that one "
                                "ends its run or is declared disconnected");
      }
      const timespec ts{0, 1000000};
      nanosleep(&ts, nullptr);
    }
    throw ScenarioError(
        sc_.source_file, 0, 0, "transport",
        "no remote answered on " + topic_name(sc_.transport, "feedback") + " (domain " +
            std::to_string(dds_.domain) + ") within " + format_double(timeout) +
            " s; is teleop-remote running?" +
            (dds_.security.empty() ? std::string()
                                   : " With security on, both sides need identities of the same "
                                     "keystore (CA), the remote one with role remote"));
  }

  bool exchange(std::int64_t tick, const MasterPacket& cmd, RemotePacket& reply) noexcept override {
    MasterPacket c = cmd;
    c.send_time_ns = realtime_ns();
    c.engage_epoch = cmd.engage_epoch + salt_;
    CommandMsg m{};
    to_msg(c, m);
    stamp(m, MasterRequest::kCommand, binding_.target(tick));
    if (dds_write(cmd_w_, &m) == DDS_RETCODE_OK) ++stats_.to_remote_sent;
    last_cmd_seq_ = c.seq;
    PoseStampedMsg pose{};
    desired_pose_msg(c, pose);
    dds_write(pose_w_, &pose);
    return take(tick, reply);
  }

  LinkStats stats() const noexcept override {
    LinkStats s = stats_;
    s.foreign = binding_.foreign_count();
    s.replayed = binding_.replayed_count();
    return s;
  }
  const char* name() const noexcept override { return "dds"; }
  std::string peer() const override {
    char id[24];
    std::snprintf(id, sizeof id, "%016llx",
                  static_cast<unsigned long long>(binding_.bound_remote()));
    return "remote " + std::string(id) + " on " + topic_name(sc_.transport, "feedback") +
           ", domain " + std::to_string(dds_.domain) + ", " + dds_.security_summary();
  }

 private:
  void stamp(CommandMsg& m, MasterRequest request, std::uint64_t target) const noexcept {
    m.master_id = binding_.own().id;
    m.session_epoch = binding_.own().epoch;
    m.target = target;
    m.request = static_cast<std::uint8_t>(request);
  }

  // Takes everything queued, keeps the newest sample of the bound remote; counts gaps.
  bool take(std::int64_t tick, RemotePacket& out) noexcept {
    constexpr int kMax = kReaderDepth;
    void* samples[kMax] = {};
    dds_sample_info_t infos[kMax];
    const dds_return_t n = dds_take(fb_r_, samples, infos, kMax, kMax);
    bool got = false;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* m = static_cast<const FeedbackMsg*>(samples[i]);
      switch (binding_.offer(tick, remote_offer(*m))) {
        case RemoteBinding::Verdict::kBound:
          last_seq_ = 0;  // a new remote counts its seq from 1
          [[fallthrough]];
        case RemoteBinding::Verdict::kAccept:
          break;
        case RemoteBinding::Verdict::kBusy:
          busy_id_ = m->serving_id;
          continue;
        default:
          // The bound remote serving nobody for a while (it declared this master disconnected
          // before its first command): its samples meanwhile are not losses.
          if (m->remote_id == binding_.bound_remote() && m->seq > last_seq_) last_seq_ = m->seq;
          continue;
      }
      if (m->seq > last_seq_ + 1 && last_seq_ != 0)
        stats_.to_master_lost += static_cast<std::int64_t>(m->seq - last_seq_ - 1);
      ++stats_.to_master_sent;
      last_seq_ = m->seq;
      from_msg(*m, out);
      got = true;
    }
    if (n > 0) dds_return_loan(fb_r_, samples, n);
    return got;
  }

  const Scenario sc_;
  DdsParticipant dds_;
  dds_entity_t cmd_w_, pose_w_, fb_r_;
  RemoteBinding binding_;
  std::uint32_t salt_ = 0;
  std::uint64_t last_seq_ = 0;
  std::uint64_t last_cmd_seq_ = 0;
  std::uint64_t busy_id_ = 0;
  LinkStats stats_;
};

}  // namespace

BlockInfo dds_transport_info() { return declared_block_info(); }

std::unique_ptr<RemoteLink> make_dds_link(const Scenario& sc, const TransportContext&) {
  try {
    return std::make_unique<DdsLink>(sc);
  } catch (const SecurityError& e) {
    throw ScenarioError(sc.source_file, 0, 0, "transport.dds.security", e.what());
  }
}

}  // namespace teleop::net
