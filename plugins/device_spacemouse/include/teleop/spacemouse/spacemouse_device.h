#pragma once
/// \file The `spacemouse` Device: a 3Dconnexion SpaceMouse (or any puck spacenavd drives) read
/// through libspnav as a 6-DoF rate-controlled input. No force feedback: write() discards the
/// force and force_limit() is 0, so every feedback strategy renders nothing.
///
/// libspnav holds one connection per process, so at most one spacemouse device exists at a time.
/// The daemon socket is /var/run/spnav.sock, or $SPNAV_SOCKET, or `socket = ...` in
/// /etc/spnavrc (libspnav's own rules).
#include <cstdint>
#include <memory>

#include "teleop/core/blocks.h"
#include "teleop/core/plugin_info.h"
#include "teleop/spacemouse/rate_input.h"

namespace teleop::spacemouse {

/// Identity (plugin.json) and the parameter table (rate_fields()).
BlockInfo block_info();

/// Validates `values` and connects to spacenavd. Throws ConfigError naming the key for bad values,
/// "device.spacemouse: cannot connect to spacenavd (is it running? ...)" without a daemon, and
/// "device.spacemouse: already open ..." for a second instance in the process.
std::unique_ptr<Device> create_device(const ParamValues& values, const BlockContext& ctx);

}  // namespace teleop::spacemouse
