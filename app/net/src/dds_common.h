#pragma once
// Shared pieces of the DDS master link and remote server: the participant on a configured
// domain, the topics with their QoS, and the conversions between link packets and DDS samples.
#include <dds/dds.h>

#include <stdexcept>
#include <string>

#include "teleop/engine/remote_link.h"
#include "teleop/net/session_binding.h"
#include "teleop_net.h"

namespace teleop::net {

using CommandMsg = teleop_msgs_msg_dds__MasterCommand_;
using FeedbackMsg = teleop_msgs_msg_dds__RemoteFeedback_;
using PoseStampedMsg = geometry_msgs_msg_dds__PoseStamped_;
using WrenchStampedMsg = geometry_msgs_msg_dds__WrenchStamped_;

/// A DDS Security setup error (keystore, plugins, identity refused); the message names the file.
/// The links turn it into a ScenarioError on key transport.dds.security.
class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// History depth of the link's readers (writers keep 10, ROS 2's default).
constexpr int kReaderDepth = 200;

/// A participant with the link's four topics (command, feedback and the ROS-typed mirrors).
struct DdsParticipant {
  /// Creates the domain (Cyclone config from cyclone_config()) and the participant, with DDS
  /// Security when `dds.security.keystore` is set (the identity checked first); throws
  /// std::runtime_error naming the domain and Cyclone's reason, or the keystore file.
  explicit DdsParticipant(const ParamValues& transport);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  /// A writer / reader on `topic` with the link QoS (RELIABLE, VOLATILE, KEEP_LAST depth).
  dds_entity_t writer(dds_entity_t topic) const;
  dds_entity_t reader(dds_entity_t topic) const;

  dds_entity_t participant = 0;
  dds_entity_t publisher = 0, subscriber = 0;
  dds_entity_t command = 0, feedback = 0;                         // teleop_msgs, control path
  dds_entity_t desired_pose = 0, wrench = 0, commanded_pose = 0;  // geometry_msgs mirrors
  dds_entity_t own_domain = 0;  // the domain, when this participant created it
  std::string ns;
  int domain = 0;
  std::string security;  // the identity in use ("" when security is off)
  /// "security off (...)" or "security on: identity 'master' (CN=master, role master, ...)".
  std::string security_summary() const;

 private:
  void open(const ParamValues& transport);
};

/// Where the DDS Security builtin plugins are: $TELEOP_DDS_SECURITY_DIR, else the directory
/// CMake found (Debian: /usr/lib/<triplet>/libddsc0debian).
std::string security_plugin_dir();

/// Sets DDS Security on participant QoS `q` from `transport.dds.security.*` through QoS
/// properties (per participant, so one process can hold a secure and a plain participant).
/// Checks the identity first (keystore::check_identity) unless `check_first` is false (tests:
/// does DDS itself refuse it?). Returns a description of the identity, "" when security is off.
/// Throws SecurityError.
std::string security_qos(const ParamValues& transport, int domain, dds_qos_t* q,
                         bool check_first = true);

/// CLOCK_REALTIME in ns (the ROS stamp clock).
std::int64_t realtime_ns() noexcept;
/// builtin_interfaces/Time from ns.
builtin_interfaces_msg_dds__Time_ to_time(std::int64_t ns) noexcept;

void to_msg(const MasterPacket& p, CommandMsg& m) noexcept;
void from_msg(const CommandMsg& m, MasterPacket& p) noexcept;
void to_msg(const RemotePacket& p, FeedbackMsg& m) noexcept;
void from_msg(const FeedbackMsg& m, RemotePacket& p) noexcept;
/// The session fields of a command (session_binding.h).
MasterOffer master_offer(const CommandMsg& m) noexcept;
/// Writes the remote's binding (own id, session served, newest session rejected) into `m`.
void set_binding(const MasterBinding& b, FeedbackMsg& m) noexcept;
/// The session fields of a feedback sample.
RemoteOffer remote_offer(const FeedbackMsg& m) noexcept;
/// The ROS-typed mirrors of a packet.
void desired_pose_msg(const MasterPacket& p, PoseStampedMsg& m) noexcept;
void wrench_msg(const RemotePacket& p, WrenchStampedMsg& m) noexcept;
void commanded_pose_msg(const RemotePacket& p, PoseStampedMsg& m) noexcept;

}  // namespace teleop::net
