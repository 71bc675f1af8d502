// A plain Cyclone DDS reader, as `ros2 topic echo` would subscribe: ROS 2 topic and type names
// (rt/<ns>/wrench geometry_msgs::msg::dds_::WrenchStamped_, rt/<ns>/commanded_pose and
// rt/<ns>/desired_pose geometry_msgs::msg::dds_::PoseStamped_), ROS default QoS, no teleop code.
//   net_ros_reader DOMAIN NAMESPACE SECONDS     exit 0 when every topic delivered > 100 samples
#include <dds/dds.h>
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "teleop_net.h"

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  const int domain = std::atoi(argv[1]);
  const std::string ns = argv[2];
  const double seconds = std::atof(argv[3]);
  const char* xml =
      "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/>"
      "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
      "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>60"
      "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
      "</Domain></CycloneDDS>";
  if (dds_create_domain(static_cast<dds_domainid_t>(domain), xml) < 0) return 3;
  const dds_entity_t pp =
      dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
  struct Sub {
    const char* name;
    const dds_topic_descriptor_t* desc;
    const char* frame;
    dds_entity_t reader = 0;
    long count = 0;
    bool frame_ok = true;
  } subs[] = {{"wrench", &geometry_msgs_msg_dds__WrenchStamped__desc, "tool"},
              {"commanded_pose", &geometry_msgs_msg_dds__PoseStamped__desc, "base"},
              {"desired_pose", &geometry_msgs_msg_dds__PoseStamped__desc, "base"}};
  for (Sub& s : subs) {
    const std::string topic = "rt/" + ns + "/" + s.name;
    const dds_entity_t t = dds_create_topic(pp, s.desc, topic.c_str(), q, nullptr);
    s.reader = dds_create_reader(pp, t, q, nullptr);
    if (t < 0 || s.reader < 0) return 4;
  }
  timespec start{}, now{};
  clock_gettime(CLOCK_MONOTONIC, &start);
  do {
    for (Sub& s : subs) {
      void* samples[16] = {};
      dds_sample_info_t info[16];
      const int n = dds_take(s.reader, samples, info, 16, 16);
      for (int i = 0; i < n; ++i) {
        if (!info[i].valid_data) continue;
        ++s.count;
        // Header is the first member of both stamped types.
        const auto* h = static_cast<const std_msgs_msg_dds__Header_*>(samples[i]);
        if (!h->frame_id || std::strcmp(h->frame_id, s.frame) != 0) s.frame_ok = false;
      }
      if (n > 0) dds_return_loan(s.reader, samples, n);
    }
    const timespec ts{0, 2000000};
    nanosleep(&ts, nullptr);
    clock_gettime(CLOCK_MONOTONIC, &now);
  } while ((now.tv_sec - start.tv_sec) + (now.tv_nsec - start.tv_nsec) * 1e-9 < seconds);
  bool ok = true;
  for (const Sub& s : subs) {
    std::printf("rt/%s/%s  %s  %ld samples  frame_id %s\n", ns.c_str(), s.name, s.desc->m_typename,
                s.count, s.frame_ok ? s.frame : "WRONG");
    ok = ok && s.count > 100 && s.frame_ok;
  }
  dds_delete(pp);
  return ok ? 0 : 1;
}
