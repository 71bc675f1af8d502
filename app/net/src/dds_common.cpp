// Participant, topics, QoS and message conversions of the DDS transport.
#include "dds_common.h"

#include <dds/security/dds_security_api_defs.h>
#include <time.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "teleop/net/dds.h"
#include "teleop/net/keystore.h"

#ifndef TELEOP_DDS_SECURITY_DIR
#define TELEOP_DDS_SECURITY_DIR "/usr/lib/x86_64-linux-gnu/libddsc0debian"
#endif

namespace teleop::net {

std::string security_plugin_dir() {
  const char* env = std::getenv("TELEOP_DDS_SECURITY_DIR");
  return env && *env ? env : TELEOP_DDS_SECURITY_DIR;
}

std::string topic_name(const ParamValues& t, const std::string& name) {
  return "rt/" + t.text("dds.namespace") + "/" + name;
}

std::string cyclone_config(const ParamValues& t) {
  const std::string iface = t.text("dds.interface");
  std::string xml = "<CycloneDDS><Domain Id=\"any\"><General>";
  if (!iface.empty()) xml += "<Interfaces><NetworkInterface name=\"" + iface + "\"/></Interfaces>";
  // Loopback: unicast discovery to this host only (multicast on lo is unreliable on Linux).
  if (iface == "lo") xml += "<AllowMulticast>false</AllowMulticast>";
  xml +=
      "</General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
      "<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex><Peers>";
  if (iface == "lo") xml += "<Peer address=\"127.0.0.1\"/>";
  std::string peers = t.text("dds.peers");
  for (size_t start = 0; start < peers.size();) {
    size_t comma = peers.find(',', start);
    if (comma == std::string::npos) comma = peers.size();
    const std::string p = peers.substr(start, comma - start);
    if (!p.empty()) xml += "<Peer address=\"" + p + "\"/>";
    start = comma + 1;
  }
  xml += "</Peers></Discovery></Domain></CycloneDDS>";
  return xml;
}

namespace {
dds_entity_t check(dds_entity_t e, const std::string& what, int domain) {
  if (e < 0) {
    throw std::runtime_error("DDS (domain " + std::to_string(domain) + "): " + what + ": " +
                             dds_strretcode(e));
  }
  return e;
}

// ROS 2's default profile: RELIABLE, VOLATILE, KEEP_LAST 10. With keep-last history a reliable
// writer never blocks the loop. Readers keep 200 samples (200 ms at 1 kHz), so a stalled tick
// on a loaded machine delays samples instead of overwriting them; each tick takes them all.
dds_qos_t* link_qos(int depth = 10) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(10));
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  return q;
}
}  // namespace

std::string security_qos(const ParamValues& t, int domain, dds_qos_t* q, bool check_first) {
  const std::string dir = t.text("dds.security.keystore");
  const std::string name = t.text("dds.security.identity");
  if (dir.empty()) {
    if (!name.empty()) throw SecurityError("identity is set but keystore is not");
    return {};
  }
  if (name.empty())
    throw SecurityError("keystore is set: also set identity (e.g. master or remote)");
  const std::string abs = std::filesystem::absolute(dir).lexically_normal().string();
  keystore::IdentityInfo info;
  try {
    if (check_first) info = keystore::check_identity(abs, name, domain);
  } catch (const keystore::KeystoreError& e) {
    throw SecurityError(e.what());
  }
  const std::string plugins = security_plugin_dir();
  for (const char* lib : {"auth", "ac", "crypto"}) {
    const std::string path = plugins + "/libdds_security_" + lib + ".so";
    if (!std::filesystem::exists(path))
      throw SecurityError("the DDS Security plugin " + path +
                          " is missing (Debian package libddsc0debian)");
  }
  const keystore::IdentityFiles f = keystore::identity_files(abs, name);
  const auto prop = [&](const char* key, const std::string& value) {
    dds_qset_prop(q, key, value.c_str());
  };
  prop(DDS_SEC_PROP_AUTH_LIBRARY_PATH, plugins + "/libdds_security_auth.so");
  prop(DDS_SEC_PROP_AUTH_LIBRARY_INIT, "init_authentication");
  prop(DDS_SEC_PROP_AUTH_LIBRARY_FINALIZE, "finalize_authentication");
  prop(DDS_SEC_PROP_ACCESS_LIBRARY_PATH, plugins + "/libdds_security_ac.so");
  prop(DDS_SEC_PROP_ACCESS_LIBRARY_INIT, "init_access_control");
  prop(DDS_SEC_PROP_ACCESS_LIBRARY_FINALIZE, "finalize_access_control");
  prop(DDS_SEC_PROP_CRYPTO_LIBRARY_PATH, plugins + "/libdds_security_crypto.so");
  prop(DDS_SEC_PROP_CRYPTO_LIBRARY_INIT, "init_crypto");
  prop(DDS_SEC_PROP_CRYPTO_LIBRARY_FINALIZE, "finalize_crypto");
  prop(DDS_SEC_PROP_AUTH_IDENTITY_CA, "file:" + f.identity_ca);
  prop(DDS_SEC_PROP_AUTH_IDENTITY_CERT, "file:" + f.cert);
  prop(DDS_SEC_PROP_AUTH_PRIV_KEY, "file:" + f.key);
  prop(DDS_SEC_PROP_ACCESS_PERMISSIONS_CA, "file:" + f.permissions_ca);
  prop(DDS_SEC_PROP_ACCESS_GOVERNANCE, "file:" + f.governance);
  prop(DDS_SEC_PROP_ACCESS_PERMISSIONS, "file:" + f.permissions);
  char until[32];
  std::tm tm{};
  gmtime_r(&info.not_after, &tm);
  std::strftime(until, sizeof until, "%Y-%m-%d", &tm);
  if (!check_first) return "identity '" + name + "' (unchecked)";
  return "identity '" + name + "' (" + info.subject +
         (info.role.empty() ? "" : ", role " + info.role) + ", valid until " + until + ")";
}

DdsParticipant::DdsParticipant(const ParamValues& t)
    : ns(t.text("dds.namespace")), domain(static_cast<int>(t.integer("dds.domain"))) {
  try {
    open(t);
  } catch (...) {  // a half-made participant left to Cyclone's exit handler crashed the process
    if (participant > 0) dds_delete(participant);
    if (own_domain > 0) dds_delete(own_domain);
    throw;
  }
}

void DdsParticipant::open(const ParamValues& t) {
  using Qos = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;
  const std::string xml = cyclone_config(t);
  const dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(domain), xml.c_str());
  // A domain created earlier in this process (another link, a test) is reused as it is.
  if (d < 0 && d != DDS_RETCODE_PRECONDITION_NOT_MET) check(d, "creating the domain", domain);
  if (d > 0) own_domain = d;
  const Qos sq(dds_create_qos(), &dds_delete_qos);
  security = security_qos(t, domain, sq.get());  // throws naming the keystore file
  const dds_entity_t dp =
      dds_create_participant(static_cast<dds_domainid_t>(domain), sq.get(), nullptr);
  if (dp < 0 && !security.empty())
    throw SecurityError("DDS Security (domain " + std::to_string(domain) +
                        ") refused the identity " + security + ": " + dds_strretcode(dp));
  participant = check(dp, "creating the participant", domain);
  const Qos pq(dds_create_qos(), &dds_delete_qos);
  const std::string partition = t.text("dds.partition");
  if (!partition.empty()) dds_qset_partition1(pq.get(), partition.c_str());
  publisher = check(dds_create_publisher(participant, pq.get(), nullptr), "publisher", domain);
  subscriber = check(dds_create_subscriber(participant, pq.get(), nullptr), "subscriber", domain);
  const Qos q(link_qos(), &dds_delete_qos);
  const auto topic = [&](const dds_topic_descriptor_t* desc, const char* name) {
    return check(dds_create_topic(participant, desc, topic_name(t, name).c_str(), q.get(), nullptr),
                 std::string("topic ") + topic_name(t, name), domain);
  };
  command = topic(&teleop_msgs_msg_dds__MasterCommand__desc, "command");
  feedback = topic(&teleop_msgs_msg_dds__RemoteFeedback__desc, "feedback");
  desired_pose = topic(&geometry_msgs_msg_dds__PoseStamped__desc, "desired_pose");
  wrench = topic(&geometry_msgs_msg_dds__WrenchStamped__desc, "wrench");
  commanded_pose = topic(&geometry_msgs_msg_dds__PoseStamped__desc, "commanded_pose");
}

std::string DdsParticipant::security_summary() const {
  return security.empty() ? "security off (not authenticated, not encrypted)"
                          : "security on: " + security;
}

DdsParticipant::~DdsParticipant() {
  if (participant > 0) dds_delete(participant);
  if (own_domain > 0) dds_delete(own_domain);
}

dds_entity_t DdsParticipant::writer(dds_entity_t topic) const {
  dds_qos_t* q = link_qos();
  const dds_entity_t w = dds_create_writer(publisher, topic, q, nullptr);
  dds_delete_qos(q);
  return check(w, "creating a writer", domain);
}

dds_entity_t DdsParticipant::reader(dds_entity_t topic) const {
  dds_qos_t* q = link_qos(kReaderDepth);
  const dds_entity_t r = dds_create_reader(subscriber, topic, q, nullptr);
  dds_delete_qos(q);
  return check(r, "creating a reader", domain);
}

std::int64_t realtime_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

builtin_interfaces_msg_dds__Time_ to_time(std::int64_t ns) noexcept {
  builtin_interfaces_msg_dds__Time_ t;
  t.sec = static_cast<std::int32_t>(ns / 1000000000LL);
  t.nanosec = static_cast<std::uint32_t>(ns % 1000000000LL);
  return t;
}

namespace {
char kBase[] = "base";  // robot base frame R_b
char kTool[] = "tool";  // end-effector / sensor frame R_e

using PoseRef = std::tuple<const Vec3&, const Quat&>;  // a position and orientation pair
using PoseOut = std::tuple<Vec3&, Quat&>;

// Packet -> message copies, one per pair of a field list's entries.
struct ToMsg {
  template <typename A, typename B>
  void operator()(const A& a, B& b) const noexcept {
    b = static_cast<B>(a);
  }
  template <typename A, typename T, size_t N>
  void operator()(const A& a, T (&b)[N]) const noexcept {
    static_assert(std::tuple_size_v<A> == N, "array sizes differ");
    for (size_t i = 0; i < N; ++i) b[i] = a[i];
  }
  void operator()(const Vec3& v, geometry_msgs_msg_dds__Vector3_& m) const noexcept {
    m.x = v.x(), m.y = v.y(), m.z = v.z();
  }
  void operator()(const Vec3& v, geometry_msgs_msg_dds__Point_& m) const noexcept {
    m.x = v.x(), m.y = v.y(), m.z = v.z();
  }
  void operator()(PoseRef pq, geometry_msgs_msg_dds__Pose_& m) const noexcept {
    (*this)(std::get<0>(pq), m.position);
    const Quat& q = std::get<1>(pq);
    m.orientation.x = q.x(), m.orientation.y = q.y(), m.orientation.z = q.z(),
    m.orientation.w = q.w();
  }
  void operator()(std::int64_t ns, builtin_interfaces_msg_dds__Time_& m) const noexcept {
    m = to_time(ns);
  }
};

// Message -> packet copies, the inverse of ToMsg.
struct FromMsg {
  template <typename A, typename B>
  void operator()(A& a, const B& b) const noexcept {
    a = static_cast<A>(b);
  }
  template <typename A, typename T, size_t N>
  void operator()(A& a, const T (&b)[N]) const noexcept {
    static_assert(std::tuple_size_v<A> == N, "array sizes differ");
    for (size_t i = 0; i < N; ++i) a[i] = b[i];
  }
  void operator()(Vec3& v, const geometry_msgs_msg_dds__Vector3_& m) const noexcept {
    v = {m.x, m.y, m.z};
  }
  void operator()(Vec3& v, const geometry_msgs_msg_dds__Point_& m) const noexcept {
    v = {m.x, m.y, m.z};
  }
  void operator()(PoseOut pq, const geometry_msgs_msg_dds__Pose_& m) const noexcept {
    (*this)(std::get<0>(pq), m.position);
    std::get<1>(pq) = Quat(m.orientation.w, m.orientation.x, m.orientation.y, m.orientation.z);
  }
  void operator()(std::int64_t& ns, const builtin_interfaces_msg_dds__Time_& m) const noexcept {
    ns = static_cast<std::int64_t>(m.sec) * 1000000000LL + m.nanosec;
  }
};

// The MasterPacket <-> MasterCommand_ field list, for both directions (`copy` is ToMsg or
// FromMsg; P and M are the packet and the message, one of them const). Not in it: the header
// (a stamp and frame id derived from the packet, written by to_msg() only) and the binding
// fields master_id, session_epoch, target, request (session_binding.h).
template <typename P, typename M, typename Copy>
void command_fields(P& p, M& m, Copy copy) noexcept {
  copy(std::tie(p.p_h, p.q_h), m.desired.pose);
  copy(p.seq, m.seq);
  copy(p.send_tick, m.send_tick);
  copy(p.send_time_ns, m.send_time_ns);
  copy(p.engage_epoch, m.engage_epoch);
  copy(p.engaged, m.engaged);
  copy(p.energy_in, m.energy_in);
  copy(p.safety_stop, m.safety_stop);
  copy(p.safety_reset_epoch, m.safety_reset_epoch);
}

// The RemotePacket <-> RemoteFeedback_ field list, as command_fields(). Not in it: the header's
// frame id (a constant) and the binding fields remote_id, serving_*, rejected_* (set_binding).
template <typename P, typename M, typename Copy>
void feedback_fields(P& p, M& m, Copy copy) noexcept {
  auto& c = p.ctrl;
  auto& s = p.state;
  copy(p.send_time_ns, m.header.stamp);
  copy(p.seq, m.seq);
  copy(p.master_seq, m.master_seq);
  copy(p.send_tick, m.send_tick);
  copy(p.master_send_time_ns, m.master_send_time_ns);
  copy(std::tie(s.ee.p, s.ee.q), m.measured);
  copy(std::tie(c.p_c, c.q_c), m.commanded);
  copy(c.p_d, m.reference);
  copy(s.sensor.force, m.sensor.force);
  copy(s.sensor.torque, m.sensor.torque);
  copy(c.force_ee, m.force_ee);
  copy(c.force_base, m.force_base);
  copy(c.error_ee, m.motion_error);
  copy(c.error_rate_ee, m.motion_error_rate);
  copy(s.tip_surface, m.tip_surface);
  copy(s.contact_force_base, m.contact_force_base);
  copy(s.tip_position, m.tip_position);
  copy(s.normal_force, m.normal_force);
  copy(p.sensed_force, m.sensed_force);
  copy(c.saturated, m.saturated);
  copy(c.activations, m.activations);
  copy(s.events, m.events);
  copy(p.status, m.status);
  copy(p.safety_stop, m.safety_stop);
  copy(s.in_contact, m.in_contact);
  copy(s.joint_positions, m.joints);
  copy(s.joint_count, m.joint_count);
  copy(p.energy_in, m.energy_in);
  copy(p.energy_obs, m.energy_obs);
  copy(p.energy_diss, m.energy_diss);
  copy(p.safety.count, m.safety_event_count);
  for (int i = 0; i < SafetyReport::kSlots; ++i) {
    // An unknown check code stays out of range, so plausible() drops the packet.
    copy(p.safety.recent[static_cast<size_t>(i)].check, m.safety_checks[i]);
    copy(p.safety.recent[static_cast<size_t>(i)].value, m.safety_values[i]);
  }
  copy(p.safety.stop_cause, m.safety_stop_cause);
  copy(p.safety.reset_epoch, m.safety_reset_epoch);
}
}  // namespace

void to_msg(const MasterPacket& p, CommandMsg& m) noexcept {
  m.desired.header.stamp = to_time(p.send_time_ns);
  m.desired.header.frame_id = kBase;
  command_fields(p, m, ToMsg{});
}

void from_msg(const CommandMsg& m, MasterPacket& p) noexcept { command_fields(p, m, FromMsg{}); }

void to_msg(const RemotePacket& p, FeedbackMsg& m) noexcept {
  m.header.frame_id = kBase;
  feedback_fields(p, m, ToMsg{});
}

void from_msg(const FeedbackMsg& m, RemotePacket& p) noexcept { feedback_fields(p, m, FromMsg{}); }

MasterOffer master_offer(const CommandMsg& m) noexcept {
  MasterOffer o;
  o.session = {m.master_id, m.session_epoch};
  o.target = m.target;
  o.request = static_cast<MasterRequest>(m.request);
  o.seq = m.seq;
  o.engage_epoch = m.engage_epoch;
  return o;
}

void set_binding(const MasterBinding& b, FeedbackMsg& m) noexcept {
  m.remote_id = b.own_id();
  m.serving_id = b.bound().id;
  m.serving_epoch = b.bound().epoch;
  m.rejected_id = b.last_rejected().id;
  m.rejected_epoch = b.last_rejected().epoch;
}

RemoteOffer remote_offer(const FeedbackMsg& m) noexcept {
  RemoteOffer o;
  o.remote_id = m.remote_id;
  o.serving = {m.serving_id, m.serving_epoch};
  o.rejected = {m.rejected_id, m.rejected_epoch};
  o.seq = m.seq;
  return o;
}

namespace {
// A standard stamped message's header: the packet's send time and `frame`.
template <typename Msg>
void stamp(std::int64_t send_time_ns, char* frame, Msg& m) noexcept {
  m.header.stamp = to_time(send_time_ns);
  m.header.frame_id = frame;
}
}  // namespace

void desired_pose_msg(const MasterPacket& p, PoseStampedMsg& m) noexcept {
  stamp(p.send_time_ns, kBase, m);
  ToMsg{}(std::tie(p.p_h, p.q_h), m.pose);
}

void wrench_msg(const RemotePacket& p, WrenchStampedMsg& m) noexcept {
  stamp(p.send_time_ns, kTool, m);
  ToMsg{}(p.ctrl.force_ee, m.wrench.force);
  ToMsg{}(p.state.sensor.torque, m.wrench.torque);
}

void commanded_pose_msg(const RemotePacket& p, PoseStampedMsg& m) noexcept {
  stamp(p.send_time_ns, kBase, m);
  ToMsg{}(std::tie(p.ctrl.p_c, p.ctrl.q_c), m.pose);
}

}  // namespace teleop::net
