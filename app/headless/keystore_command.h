#pragma once
/// \file `teleop-console keystore ...`: creates a DDS Security keystore (SROS2 layout) and its
/// identities (docs/network.md#security).
///
///     teleop-console keystore create DIR [--days N]
///     teleop-console keystore add-identity NAME --keystore DIR [--role ROLE] [--days N]
///     teleop-console keystore check NAME --keystore DIR [--domain D]

namespace teleop::app {

/// True when the command line is a keystore command (argv[1] == "keystore").
bool is_keystore_command(int argc, char** argv);

/// Runs it. Exit codes: 0 done, 2 bad arguments or a keystore error (the message names the
/// file).
int run_keystore_command(int argc, char** argv);

}  // namespace teleop::app
