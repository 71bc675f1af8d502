#pragma once
// The transport parameters of the two-process DDS test tools (net_peer_probe, net_rtt_bench),
// from their command-line arguments.
#include <cstdlib>

#include "dds_common.h"

namespace teleop::net {

/// The dds transport's defaults on domain `domain` and namespace `ns` (argv strings), with DDS
/// Security from `keystore` as `identity` when `keystore` is given.
inline ParamValues dds_tool_transport(const char* domain, const char* ns,
                                      const char* keystore = nullptr,
                                      const char* identity = nullptr) {
  ParamValues t = ParamValues::defaults(transport_param_table());
  ParamValue v = t.get("dds.domain");
  v.numbers = {std::atof(domain)};
  t.set("dds.domain", v);
  t.set_text("dds.namespace", ns);
  if (keystore != nullptr) {
    t.set_text("dds.security.keystore", keystore);
    t.set_text("dds.security.identity", identity);
  }
  return t;
}

}  // namespace teleop::net
