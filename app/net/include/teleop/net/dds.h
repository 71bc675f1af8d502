#pragma once
/// \file The `dds` transport: the master <-> remote link over Eclipse Cyclone DDS with ROS 2
/// topic and type names (docs/network.md). plugins/transport_dds registers `make_dds_link()` as
/// the `dds` transport; `run_remote_server()` is the robot side (teleop-remote).
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "teleop/engine/registry.h"
#include "teleop/engine/remote_link.h"
#include "teleop/engine/scenario.h"

namespace teleop::net {

/// Metadata of the `dds` transport (kind transport; no parameters of its own: its keys are the
/// `transport.dds.*` rows of transport_param_table()).
BlockInfo dds_transport_info();

/// Opens the master's side of the link for a scenario with `transport: { plugin: dds }`: waits
/// for the remote (dds.connect_timeout). Throws ScenarioError naming the transport key.
std::unique_ptr<RemoteLink> make_dds_link(const Scenario& scenario, const TransportContext& ctx);

/// The Cyclone XML configuration for a resolved `transport:` section: bound to
/// `dds.interface` (default `lo`), multicast off on loopback, unicast `dds.peers`.
std::string cyclone_config(const ParamValues& transport);

/// DDS topic name of link topic `name`: "rt/<dds.namespace>/<name>".
std::string topic_name(const ParamValues& transport, const std::string& name);

/// Options of the robot-side server.
struct RemoteServerOptions {
  std::string out_dir;       ///< remote_log.csv and remote_events.jsonl go here ("" = none)
  double max_seconds = 0.0;  ///< stop after this long (0: until `stop` is set)
  const std::atomic<bool>* stop = nullptr;  ///< set asynchronously to end the server
  bool quiet = false;
};

/// Runs the remote side of `scenario` (controller, safety, robot) at the scenario rate in real
/// time, serving master commands over DDS, until `opt.stop` or `opt.max_seconds`. Returns the
/// number of remote ticks run. Throws ScenarioError / std::runtime_error on setup errors.
std::int64_t run_remote_server(const Scenario& scenario, const BlockRegistry& registry,
                               const std::string& resource_dir, const RemoteServerOptions& opt);

}  // namespace teleop::net
