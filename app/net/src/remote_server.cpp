// The robot side over DDS: the remote endpoint stepped in real time on the newest master
// command, publishing feedback and the ROS-typed mirrors. Logs go through an SPSC ring to a
// writer thread (the loop never touches the disk).
#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "dds_common.h"
#include "teleop/core/clock.h"
#include "teleop/core/spsc_ring.h"
#include "teleop/engine/remote_endpoint.h"
#include "teleop/engine/scenario.h"
#include "teleop/net/dds.h"
#include "teleop/net/session_binding.h"

namespace teleop::net {

namespace {

struct Row {
  std::int64_t tick = 0;
  std::int64_t wall_ns = 0;
  std::uint64_t master_seq = 0;
  std::int64_t age = 0;
  std::uint32_t status = 0;
  std::int64_t master_lost = 0;
  std::int64_t bad = 0;
  double p_c[3] = {}, p_ee[3] = {}, f_e[3] = {};
  MasterSession bound, rejected;  ///< the master session served, the newest one turned away
  std::int64_t rejected_count = 0, replayed = 0;
  bool bound_now = false, released = false, disconnected = false;
  int safety_count = 0;  ///< the remote-side safety supervisor's events of this tick
  std::array<SafetySupervisor::Event, SafetySupervisor::State::kMaxEvents> safety{};
};

void put3(double* d, const Vec3& v) { d[0] = v.x(), d[1] = v.y(), d[2] = v.z(); }

// Drains rows into remote_log.csv and status changes into remote_events.jsonl.
class RemoteLogWriter {
 public:
  RemoteLogWriter(const std::string& dir, double dt) : dt_(dt) {
    if (dir.empty()) return;
    std::filesystem::create_directories(dir);
    csv_.open(std::filesystem::path(dir) / "remote_log.csv");
    events_.open(std::filesystem::path(dir) / "remote_events.jsonl");
    if (!csv_ || !events_) throw std::runtime_error("cannot write the remote log in " + dir);
    csv_ << "tick,t,master_seq,age,status,master_lost,bad_packets,p_c_x,p_c_y,p_c_z,p_ee_x,"
            "p_ee_y,p_ee_z,f_e_x,f_e_y,f_e_z,rejected,replayed\n";
  }
  void write(const Row& r) {
    if (!csv_.is_open()) return;
    csv_ << r.tick << ',' << static_cast<double>(r.tick) * dt_ << ',' << r.master_seq << ','
         << r.age << ',' << r.status << ',' << r.master_lost << ',' << r.bad;
    for (const double* v : {r.p_c, r.p_ee, r.f_e})
      for (int i = 0; i < 3; ++i) csv_ << ',' << v[i];
    csv_ << ',' << r.rejected_count << ',' << r.replayed << '\n';
    const auto event = [&](const char* kind) {
      events_ << "{\"t\": " << static_cast<double>(r.tick) * dt_ << ", \"tick\": " << r.tick
              << ", \"kind\": \"" << kind << "\", \"master_seq\": " << r.master_seq << "}\n";
    };
    if (r.master_seq != 0 && last_seq_ == 0) event("master_connected");
    if ((r.status & kRemoteHolding) && !(last_status_ & kRemoteHolding)) event("master_stale_hold");
    if ((r.status & kRemoteStopped) && !(last_status_ & kRemoteStopped)) event("controlled_stop");
    if (!(r.status & kRemoteHolding) && (last_status_ & kRemoteHolding)) event("master_fresh");
    if (r.bad > last_bad_) event("bad_packet");
    const auto session_event = [&](const char* kind, const MasterSession& m, const char* extra) {
      char id[24];
      std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(m.id));
      events_ << "{\"t\": " << static_cast<double>(r.tick) * dt_ << ", \"tick\": " << r.tick
              << ", \"kind\": \"" << kind << "\", \"master\": \"" << id
              << "\", \"session\": " << m.epoch << extra << "}\n";
    };
    if (r.bound_now) session_event("master_bound", r.bound, "");
    if (r.released) session_event("master_released", last_bound_, "");
    if (r.disconnected) session_event("master_disconnected", last_bound_, "");
    // Once per master session turned away (each is named), not once per packet.
    if (r.rejected_count > last_rejected_count_ && !(r.rejected == last_rejected_)) {
      char extra[96];
      std::snprintf(extra, sizeof extra, ", \"serving\": \"%016llx\", \"rejected_packets\": %lld",
                    static_cast<unsigned long long>(r.bound.id),
                    static_cast<long long>(r.rejected_count));
      session_event("master_rejected", r.rejected, extra);
      last_rejected_ = r.rejected;
    }
    if (r.replayed > last_replayed_ && !replaying_) {  // at the onset of a run of replays
      events_ << "{\"t\": " << static_cast<double>(r.tick) * dt_ << ", \"tick\": " << r.tick
              << ", \"kind\": \"replayed_dropped\", \"count\": " << r.replayed << "}\n";
    }
    replaying_ = r.replayed > last_replayed_;
    last_replayed_ = r.replayed;
    last_rejected_count_ = r.rejected_count;
    last_bound_ = r.bound;
    for (int i = 0; i < r.safety_count; ++i) {  // the same fields as the master's events.jsonl
      const SafetySupervisor::Event& e = r.safety[static_cast<size_t>(i)];
      events_ << "{\"t\": " << static_cast<double>(r.tick) * dt_ << ", \"tick\": " << r.tick
              << ", \"kind\": \"" << (is_protective_stop(e.check) ? "safety_stop" : "safety")
              << "\", \"check\": \"" << to_string(e.check) << "\", \"action\": \""
              << safety_action(e.check) << "\", \"value\": " << e.value << "}\n";
    }
    last_status_ = r.status;
    last_seq_ = r.master_seq;
    last_bad_ = r.bad;
  }
  void flush() {
    if (csv_.is_open()) csv_.flush(), events_.flush();
  }

 private:
  double dt_;
  std::ofstream csv_, events_;
  std::uint32_t last_status_ = 0;
  std::uint64_t last_seq_ = 0;
  std::int64_t last_bad_ = 0;
  MasterSession last_bound_, last_rejected_;
  std::int64_t last_rejected_count_ = 0, last_replayed_ = 0;
  bool replaying_ = false;
};

}  // namespace

std::int64_t run_remote_server(const Scenario& sc, const BlockRegistry& registry,
                               const std::string& resource_dir, const RemoteServerOptions& opt) {
  auto ep = RemoteEndpoint::create(sc, registry, resource_dir);
  std::unique_ptr<DdsParticipant> participant;
  try {
    participant = std::make_unique<DdsParticipant>(sc.transport);
  } catch (const SecurityError& e) {
    throw ScenarioError(sc.source_file, 0, 0, "transport.dds.security", e.what());
  }
  const DdsParticipant& dds = *participant;
  const dds_entity_t cmd_r = dds.reader(dds.command);
  const dds_entity_t fb_w = dds.writer(dds.feedback);
  const dds_entity_t wrench_w = dds.writer(dds.wrench);
  const dds_entity_t pose_w = dds.writer(dds.commanded_pose);
  if (!opt.quiet) {
    std::printf("teleop-remote: serving %s on domain %d (interface '%s'), topics rt/%s/*, %s\n",
                sc.name.c_str(), dds.domain, sc.transport.text("dds.interface").c_str(),
                dds.ns.c_str(), dds.security_summary().c_str());
    std::fflush(stdout);
  }

  TickClock clock{sc.rate_hz};
  RemoteLogWriter log(opt.out_dir, clock.dt());
  auto ring = std::make_unique<SpscRing<Row, 4096>>();
  std::atomic<bool> done{false};
  std::thread writer([&] {
    Row r;
    int since_flush = 0;
    while (true) {
      const bool finished = done.load(std::memory_order_acquire);
      bool any = false;
      while (ring->pop(r)) {
        log.write(r);
        any = true;
      }
      if (++since_flush >= 100) log.flush(), since_flush = 0;  // ~every 0.2 s: a kill loses little
      if (finished && !any) break;
      if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    log.flush();
  });

  RealTimePacer pacer(sc.rate_hz);
  RealTimePacer::reduce_timer_slack();
  const std::int64_t max_ticks =
      opt.max_seconds > 0 ? clock.ticks(opt.max_seconds) : std::numeric_limits<std::int64_t>::max();
  MasterPacket m;
  RemotePacket out;
  MasterBinding binding(random_id(),
                        SupervisionParams::from(sc.transport, sc.rate_hz).disconnect_ticks);
  std::uint64_t last_master_seq = 0;
  std::int64_t master_lost = 0;
  std::int64_t k = 0;
  for (; k < max_ticks && !(opt.stop && opt.stop->load(std::memory_order_relaxed)); ++k) {
    pacer.wait_for_tick(k);
    constexpr int kMax = kReaderDepth;
    void* samples[kMax] = {};
    dds_sample_info_t infos[kMax];
    const dds_return_t n = dds_take(cmd_r, samples, infos, kMax, kMax);
    bool got = false;
    Row r;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* c = static_cast<const CommandMsg*>(samples[i]);
      // Only the bound master session's commands reach the endpoint (session_binding.h).
      const MasterBinding::Verdict v = binding.offer(k, master_offer(*c));
      if (v == MasterBinding::Verdict::kReleased) r.released = true;
      if (v == MasterBinding::Verdict::kBound) {
        r.bound_now = true;
        last_master_seq = 0;  // a new session counts its seq from 1
      }
      const bool apply = v == MasterBinding::Verdict::kAccept ||
                         (v == MasterBinding::Verdict::kBound && c->request == 0);
      if (!apply) continue;
      if (c->seq > last_master_seq + 1 && last_master_seq != 0)
        master_lost += static_cast<std::int64_t>(c->seq - last_master_seq - 1);
      last_master_seq = c->seq;
      from_msg(*c, m);
      got = true;
    }
    if (n > 0) dds_return_loan(cmd_r, samples, n);
    r.disconnected = binding.expire(k);
    ep->step(k, got ? &m : nullptr, out);
    out.send_time_ns = realtime_ns();
    FeedbackMsg fb{};
    to_msg(out, fb);
    set_binding(binding, fb);
    dds_write(fb_w, &fb);
    WrenchStampedMsg w{};
    wrench_msg(out, w);
    dds_write(wrench_w, &w);
    PoseStampedMsg p{};
    commanded_pose_msg(out, p);
    dds_write(pose_w, &p);

    r.tick = k;
    r.wall_ns = out.send_time_ns;
    r.master_seq = out.master_seq;
    r.age = ep->age();
    r.status = out.status;
    r.master_lost = master_lost;
    r.bad = ep->bad_packets();
    put3(r.p_c, out.ctrl.p_c);
    put3(r.p_ee, out.state.ee.p);
    put3(r.f_e, out.ctrl.force_base);
    r.bound = binding.bound();
    r.rejected = binding.last_rejected();
    r.rejected_count = binding.rejected_count();
    r.replayed = binding.replayed_count();
    r.safety_count = ep->safety_state().event_count;
    r.safety = ep->safety_state().events;
    while (!ring->push(r)) std::this_thread::yield();  // only when the disk stalls
  }
  done.store(true, std::memory_order_release);
  writer.join();
  if (!opt.quiet) {
    std::printf(
        "teleop-remote: %lld ticks, %lld master commands lost, %lld bad packets, "
        "%lld rejected (other masters), %lld replayed, %lld overruns\n",
        static_cast<long long>(k), static_cast<long long>(master_lost),
        static_cast<long long>(ep->bad_packets()), static_cast<long long>(binding.rejected_count()),
        static_cast<long long>(binding.replayed_count()), static_cast<long long>(pacer.overruns()));
  }
  return k;
}

}  // namespace teleop::net
