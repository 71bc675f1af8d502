// The master side of the `dds` transport: writes one MasterCommand (+ the PoseStamped mirror)
// per tick and takes the newest RemoteFeedback.
#include <time.h>

#include <memory>

#include "dds_common.h"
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
        fb_r_(dds_.reader(dds_.feedback)) {
    // A per-run salt on the engagement epoch: a long-running remote that served an earlier
    // master sees a new epoch at once and re-aligns.
    salt_ = static_cast<std::uint32_t>(realtime_ns() / 1000) | 1u;
  }

  void initial_state(RemoteState& out) override {
    const double timeout = sc_.transport.scalar("dds.connect_timeout");
    const std::int64_t deadline = realtime_ns() + static_cast<std::int64_t>(timeout * 1e9);
    RemotePacket p;
    while (realtime_ns() < deadline) {
      if (take(p)) {
        out = p.state;
        last_seq_ = 0;  // samples skipped before the first tick are not losses
        return;
      }
      const timespec ts{0, 1000000};
      nanosleep(&ts, nullptr);
    }
    throw ScenarioError(sc_.source_file, 0, 0, "transport",
                        "no remote answered on " + topic_name(sc_.transport, "feedback") +
                            " (domain " + std::to_string(dds_.domain) + ") within " +
                            format_double(timeout) + " s; is teleop-remote running?");
  }

  bool exchange(std::int64_t, const MasterPacket& cmd, RemotePacket& reply) noexcept override {
    MasterPacket c = cmd;
    c.send_time_ns = realtime_ns();
    c.engage_epoch = cmd.engage_epoch + salt_;
    CommandMsg m{};
    to_msg(c, m);
    if (dds_write(cmd_w_, &m) == DDS_RETCODE_OK) ++stats_.to_remote_sent;
    PoseStampedMsg pose{};
    desired_pose_msg(c, pose);
    dds_write(pose_w_, &pose);
    return take(reply);
  }

  LinkStats stats() const noexcept override { return stats_; }
  const char* name() const noexcept override { return "dds"; }

 private:
  // Takes everything queued, keeps the newest sample of the current remote; counts gaps.
  bool take(RemotePacket& out) noexcept {
    constexpr int kMax = kReaderDepth;
    void* samples[kMax] = {};
    dds_sample_info_t infos[kMax];
    const dds_return_t n = dds_take(fb_r_, samples, infos, kMax, kMax);
    bool got = false;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* m = static_cast<const FeedbackMsg*>(samples[i]);
      const std::int64_t stamp =
          static_cast<std::int64_t>(m->header.stamp.sec) * 1000000000LL + m->header.stamp.nanosec;
      if (stamp < last_stamp_) {
        ++stats_.to_master_stale;
        continue;
      }
      if (m->seq > last_seq_ + 1 && last_seq_ != 0)
        stats_.to_master_lost += static_cast<std::int64_t>(m->seq - last_seq_ - 1);
      ++stats_.to_master_sent;
      last_seq_ = m->seq;
      last_stamp_ = stamp;
      from_msg(*m, out);
      got = true;
    }
    if (n > 0) dds_return_loan(fb_r_, samples, n);
    return got;
  }

  const Scenario sc_;
  DdsParticipant dds_;
  dds_entity_t cmd_w_, pose_w_, fb_r_;
  std::uint32_t salt_ = 0;
  std::uint64_t last_seq_ = 0;
  std::int64_t last_stamp_ = 0;
  LinkStats stats_;
};

}  // namespace

void register_dds_transport() {
  register_link_factory("dds", [](const Scenario& sc) -> std::unique_ptr<RemoteLink> {
    return std::make_unique<DdsLink>(sc);
  });
}

}  // namespace teleop::net
