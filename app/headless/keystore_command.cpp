// teleop-console keystore: the DDS Security keystore from the command line (no Qt needed).
#include "keystore_command.h"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <string_view>
#include <vector>

#include "teleop/net/keystore.h"

namespace teleop::app {

namespace {

namespace ks = teleop::net::keystore;

constexpr const char* kUsage =
    "usage: teleop-console keystore create DIR [--days N]\n"
    "       teleop-console keystore add-identity NAME --keystore DIR [--role ROLE] [--days N]\n"
    "       teleop-console keystore check NAME --keystore DIR [--domain D]\n"
    "\n"
    "A DDS Security keystore in the SROS2 layout (docs/network.md#security): 'create' makes the\n"
    "CA (DIR/private/ca.key.pem: keep it on this machine) and the signed governance; "
    "'add-identity'\n"
    "an identity NAME (subject CN=NAME) with its key and signed permissions in\n"
    "DIR/enclaves/NAME/, the only folder the machine that uses it needs. ROLE is master\n"
    "(publishes commands), remote (publishes feedback) or observer (reads the ROS-typed\n"
    "topics); NAME master, remote or observer implies it. --days: validity (CA 3650, identity\n"
    "365). 'check' runs the checks the console and teleop-remote run at start.\n"
    "Use it with transport: { plugin: dds, dds: { security: { keystore: DIR, identity: NAME } } "
    "}.\n";

int usage_error(const std::string& what) {
  std::fprintf(stderr, "teleop-console keystore: %s\n%s", what.c_str(), kUsage);
  return 2;
}

bool parse_int(const std::string& s, int lo, int hi, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < lo || v > hi) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace

bool is_keystore_command(int argc, char** argv) {
  return argc >= 2 && std::string_view(argv[1]) == "keystore";
}

int run_keystore_command(int argc, char** argv) {
  std::vector<std::string> pos;
  std::string keystore, role;
  int days = 0, domain = 0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--keystore") {
      if (!value(keystore)) return usage_error("--keystore needs DIR");
    } else if (a == "--role") {
      if (!value(role)) return usage_error("--role needs master, remote or observer");
    } else if (a == "--days") {
      if (!value(v) || !parse_int(v, 1, 36500, days))
        return usage_error("--days: expected a number of days from 1 to 36500");
    } else if (a == "--domain") {
      if (!value(v) || !parse_int(v, ks::kMinDomain, ks::kMaxDomain, domain))
        return usage_error("--domain: expected a DDS domain id from 0 to 230");
    } else if (a.starts_with("-")) {
      return usage_error("unknown option '" + a + "'");
    } else {
      pos.push_back(a);
    }
  }
  if (pos.empty()) return usage_error("missing the subcommand (create, add-identity, check)");
  const std::string cmd = pos[0];
  try {
    if (cmd == "create") {
      if (pos.size() != 2) return usage_error("create takes one DIR");
      if (!keystore.empty() || !role.empty()) return usage_error("create takes DIR [--days N]");
      ks::create(pos[1], days ? days : 3650);
      std::printf(
          "keystore %s created: CA public/ca.cert.pem (key in private/, keep it here), "
          "governance enclaves/governance.p7s\n",
          pos[1].c_str());
      return 0;
    }
    if (cmd == "add-identity" || cmd == "check") {
      if (pos.size() != 2) return usage_error(cmd + " takes one NAME");
      if (keystore.empty()) return usage_error(cmd + " needs --keystore DIR");
      const std::string& name = pos[1];
      if (cmd == "check") {
        const ks::IdentityInfo info = ks::check_identity(keystore, name, domain);
        char until[32];
        std::tm tm{};
        gmtime_r(&info.not_after, &tm);
        std::strftime(until, sizeof until, "%Y-%m-%d %H:%M:%S UTC", &tm);
        std::printf("identity %s: %s, role %s, certificate valid until %s: OK\n", name.c_str(),
                    info.subject.c_str(), info.role.empty() ? "?" : info.role.c_str(), until);
        return 0;
      }
      if (role.empty()) {
        if (name != "master" && name != "remote" && name != "observer")
          return usage_error("add-identity " + name + ": give --role master, remote or observer");
        role = name;
      }
      ks::Validity validity;
      if (days) validity.days = days;
      ks::add_identity(keystore, name, ks::parse_role(role), validity);
      std::printf("identity %s (role %s) added: %s\n", name.c_str(), role.c_str(),
                  ks::identity_files(keystore, name).dir.c_str());
      return 0;
    }
    return usage_error("unknown subcommand '" + cmd + "'");
  } catch (const ks::KeystoreError& e) {
    std::fprintf(stderr, "teleop-console keystore: error: %s\n", e.what());
    return 2;
  }
}

}  // namespace teleop::app
