// Round trip master -> remote -> master over the dds transport's own topics, types and QoS, two
// processes on loopback (docs/benchmarks.md). The echo side answers each MasterCommand at once
// with a RemoteFeedback carrying the command's send time; the ping side sends at 1 kHz (absolute
// deadlines) and waits for the answer until the next tick.
//   net_rtt_bench echo DOMAIN NS SECONDS [KEYSTORE]
//   net_rtt_bench ping DOMAIN NS SECONDS [KEYSTORE]   prints p50/p90/p99/max and losses
// With KEYSTORE (teleop-console keystore create + add-identity master, remote) both sides use
// DDS Security: echo as identity remote, ping as master (authenticated, encrypted, signed).
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dds_tool_args.h"
#include "teleop/core/clock.h"

using namespace teleop;
using namespace teleop::net;

namespace {
std::int64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: net_rtt_bench echo|ping DOMAIN NAMESPACE SECONDS [KEYSTORE]\n");
    return 2;
  }
  const std::string role = argv[1];
  const bool echo = role == "echo";
  const ParamValues t = dds_tool_transport(argv[2], argv[3], argc == 6 ? argv[5] : nullptr,
                                           echo ? "remote" : "master");
  const double seconds = std::atof(argv[4]);
  DdsParticipant dds(t);
  if (!echo) std::printf("%s\n", dds.security_summary().c_str());
  const dds_entity_t w = dds.writer(echo ? dds.feedback : dds.command);
  const dds_entity_t r = dds.reader(echo ? dds.command : dds.feedback);
  dds_set_status_mask(r, DDS_DATA_AVAILABLE_STATUS);
  const dds_entity_t ws = dds_create_waitset(dds.participant);
  dds_waitset_attach(ws, r, r);
  const std::int64_t end = mono_ns() + static_cast<std::int64_t>(seconds * 1e9);

  if (echo) {
    RemotePacket out;
    FeedbackMsg fb{};
    while (mono_ns() < end) {
      dds_waitset_wait(ws, nullptr, 0, DDS_MSECS(100));
      void* samples[16] = {};
      dds_sample_info_t info[16];
      const int n = dds_take(r, samples, info, 16, 16);
      for (int i = 0; i < n; ++i) {
        if (!info[i].valid_data) continue;
        const auto* c = static_cast<const CommandMsg*>(samples[i]);
        out.seq = c->seq;
        out.master_seq = c->seq;
        out.master_send_time_ns = c->send_time_ns;
        out.send_time_ns = realtime_ns();
        to_msg(out, fb);
        dds_write(w, &fb);
      }
      if (n > 0) dds_return_loan(r, samples, n);
    }
    return 0;
  }

  // Ping: wait for the echo to match, then 1 kHz.
  dds_publication_matched_status_t pm{};
  const std::int64_t match_deadline = mono_ns() + 10'000'000'000LL;
  while (mono_ns() < match_deadline) {
    dds_get_publication_matched_status(w, &pm);
    dds_subscription_matched_status_t sm{};
    dds_get_subscription_matched_status(r, &sm);
    if (pm.current_count > 0 && sm.current_count > 0) break;
    const timespec ts{0, 10'000'000};
    nanosleep(&ts, nullptr);
  }
  if (pm.current_count == 0) {
    std::fprintf(stderr, "net_rtt_bench: no echo matched within 10 s\n");
    return 1;
  }
  // With security the endpoints' keys are exchanged just after matching: let that settle.
  const timespec settle{0, 500'000'000};
  nanosleep(&settle, nullptr);
  RealTimePacer pacer(1000);
  RealTimePacer::reduce_timer_slack();
  const std::int64_t ticks = static_cast<std::int64_t>(seconds * 1000);
  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<size_t>(ticks));
  std::int64_t lost = 0, late_arrivals = 0;
  std::vector<double> late_us;
  MasterPacket p;
  CommandMsg cmd{};
  for (std::int64_t k = 0; k < ticks; ++k) {
    pacer.wait_for_tick(k);
    p.seq = static_cast<std::uint64_t>(k + 1);
    p.send_time_ns = mono_ns();
    to_msg(p, cmd);
    dds_write(w, &cmd);
    bool got = false;
    const std::int64_t deadline = p.send_time_ns + 950'000;  // until just before the next tick
    while (!got) {
      const std::int64_t left = deadline - mono_ns();
      if (left <= 0) break;
      dds_waitset_wait(ws, nullptr, 0, left);
      void* samples[16] = {};
      dds_sample_info_t info[16];
      const int n = dds_take(r, samples, info, 16, 16);
      const std::int64_t now = mono_ns();
      for (int i = 0; i < n; ++i) {
        if (!info[i].valid_data) continue;
        const auto* f = static_cast<const FeedbackMsg*>(samples[i]);
        if (f->master_seq == p.seq) {
          rtt_us.push_back(static_cast<double>(now - f->master_send_time_ns) * 1e-3);
          got = true;
        } else {
          ++late_arrivals;  // the answer to an earlier tick, after its period
          late_us.push_back(static_cast<double>(now - f->master_send_time_ns) * 1e-3);
        }
      }
      if (n > 0) dds_return_loan(r, samples, n);
    }
    if (!got) ++lost;
  }
  // Every round trip, on time or late: the transport's latency distribution.
  const size_t on_time = rtt_us.size();
  rtt_us.insert(rtt_us.end(), late_us.begin(), late_us.end());
  std::sort(rtt_us.begin(), rtt_us.end());
  const auto q = [&](double f) {
    return rtt_us.empty() ? 0.0 : rtt_us[static_cast<size_t>(f * (rtt_us.size() - 1))];
  };
  std::printf(
      "sent %lld, answered within the period %zu, answered later %lld, never answered "
      "%lld, loop overruns %lld\n",
      static_cast<long long>(ticks), on_time, static_cast<long long>(late_arrivals),
      static_cast<long long>(lost - late_arrivals), static_cast<long long>(pacer.overruns()));
  std::printf("rtt_us p50 %.1f p90 %.1f p99 %.1f max %.1f\n", q(0.5), q(0.9), q(0.99),
              rtt_us.empty() ? 0.0 : rtt_us.back());
  return 0;
}
