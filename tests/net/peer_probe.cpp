// A third participant on the link's domain, for the security tests (tests/net/dds_security.sh):
//
//   net_peer_probe rogue  DOMAIN NS SECONDS [KEYSTORE IDENTITY]
//       another master: publishes engaged commands 5 cm beside the remote's measured pose at
//       1 kHz with its own identity, and reads the feedback;
//   net_peer_probe replay DOMAIN NS SECONDS [KEYSTORE IDENTITY]
//       records the real master's commands and publishes each again 100 ms later, unchanged
//       (a replay: same session, old seq) and, every 10th, with the seq moved back by one and
//       the pose moved 5 cm (a tampered, out-of-order copy).
//
// Prints "probe: written W, feedback R, commands seen C, matched readers M" (the counts the
// test checks) and exits 0; 2 on a setup error (a refused identity: the message says why).
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <string>

#include "dds_tool_args.h"
#include "teleop/core/clock.h"

using namespace teleop;
using namespace teleop::net;

int main(int argc, char** argv) {
  if (argc != 5 && argc != 7) {
    std::fprintf(stderr, "usage: net_peer_probe rogue|replay DOMAIN NS SECONDS [KEYSTORE ID]\n");
    return 2;
  }
  const std::string mode = argv[1];
  const bool secure = argc == 7;
  const ParamValues t =
      dds_tool_transport(argv[2], argv[3], secure ? argv[5] : nullptr, secure ? argv[6] : nullptr);
  const double seconds = std::atof(argv[4]);
  try {
    DdsParticipant dds(t);
    std::printf("probe: %s\n", dds.security_summary().c_str());
    std::fflush(stdout);
    const dds_entity_t cmd_w = dds.writer(dds.command);
    const dds_entity_t fb_r = dds.reader(dds.feedback);
    // Replay mode reads the master's commands; a rogue master reads only the feedback.
    const dds_entity_t cmd_r = mode == "replay" ? dds.reader(dds.command) : 0;
    dds_instance_handle_t own_writer = 0;  // the replay must not read its own copies back
    dds_get_instance_handle(cmd_w, &own_writer);
    if (mode == "rogue") {
      // Publish only once the remote's command reader is matched (discovery takes longer on a
      // loaded machine; commands written before it are lost, and the test counts rejections).
      for (int i = 0; i < 5000; ++i) {
        dds_publication_matched_status_t st{};
        dds_get_publication_matched_status(cmd_w, &st);
        if (st.current_count > 0) break;
        dds_sleepfor(DDS_MSECS(1));
      }
    }
    RealTimePacer pacer(1000);
    const std::uint64_t id = random_id();
    long long written = 0, feedback = 0, seen = 0;
    std::deque<CommandMsg> delayed;  // the replay's 100 ms delay line
    Vec3 target = Vec3::Zero();
    bool have_target = false;
    const auto ticks = static_cast<std::int64_t>(seconds * 1000);
    for (std::int64_t k = 0; k < ticks; ++k) {
      pacer.wait_for_tick(k);
      void* samples[kReaderDepth] = {};
      dds_sample_info_t infos[kReaderDepth];
      int n = dds_take(fb_r, samples, infos, kReaderDepth, kReaderDepth);
      for (int i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        ++feedback;
        const auto* f = static_cast<const FeedbackMsg*>(samples[i]);
        if (!have_target)
          target = {f->measured.position.x, f->measured.position.y + 0.05, f->measured.position.z},
          have_target = true;
      }
      if (n > 0) dds_return_loan(fb_r, samples, n);
      if (mode == "rogue") {
        MasterPacket p;
        p.seq = static_cast<std::uint64_t>(k + 1);
        p.p_h = have_target ? target : Vec3(0.4, 0.0, 0.3);
        p.engaged = true;
        p.engage_epoch = 1;
        p.send_time_ns = realtime_ns();
        CommandMsg m{};
        to_msg(p, m);
        m.master_id = id;
        m.session_epoch = 1;
        m.request = 0;
        if (dds_write(cmd_w, &m) == DDS_RETCODE_OK) ++written;
        continue;
      }
      n = dds_take(cmd_r, samples, infos, kReaderDepth, kReaderDepth);
      for (int i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        const auto* c = static_cast<const CommandMsg*>(samples[i]);
        if (infos[i].publication_handle == own_writer || c->request != 0) continue;
        ++seen;
        delayed.push_back(*c);
        delayed.back().desired.header.frame_id = nullptr;  // the loan's string is not ours
      }
      if (n > 0) dds_return_loan(cmd_r, samples, n);
      while (delayed.size() > 100) {
        CommandMsg m = delayed.front();
        delayed.pop_front();
        char base[] = "base";
        m.desired.header.frame_id = base;
        if (m.seq % 10 == 0) {
          m.seq -= 1;
          m.desired.pose.position.y += 0.05;
        }
        if (dds_write(cmd_w, &m) == DDS_RETCODE_OK) ++written;
      }
    }
    dds_publication_matched_status_t pm{};
    dds_get_publication_matched_status(cmd_w, &pm);
    std::printf("probe: written %lld, feedback %lld, commands seen %lld, matched readers %u\n",
                written, feedback, seen, pm.current_count);
    return 0;
  } catch (const std::exception& e) {
    std::printf("probe: refused: %s\n", e.what());
    return 2;
  }
}
