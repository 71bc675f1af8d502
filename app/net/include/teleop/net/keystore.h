#pragma once
/// \file A DDS Security keystore in the SROS2 layout (docs/network.md#security), made and
/// checked with OpenSSL's libcrypto:
///
///     DIR/public/ca.cert.pem                 the CA certificate (identity and permissions CA)
///     DIR/private/ca.key.pem                 its private key (stays on the machine that signs)
///     DIR/enclaves/governance.xml, .p7s      the domain governance, signed by the CA
///     DIR/enclaves/NAME/cert.pem, key.pem    an identity (subject CN=NAME) and its key
///     DIR/enclaves/NAME/identity_ca.cert.pem, permissions_ca.cert.pem, governance.p7s
///     DIR/enclaves/NAME/permissions.xml, .p7s   what NAME may publish and subscribe, signed
///
/// Each enclave is self-contained (copies, not symlinks), so a machine needs only its own
/// `enclaves/NAME/`. Qt-free; errors are KeystoreError naming the file and what is wrong.
#include <ctime>
#include <stdexcept>
#include <string>

namespace teleop::net::keystore {

/// A missing, unreadable, expired or inconsistent keystore file (the message names it).
class KeystoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What an identity may do on the link's topics (rt/<namespace>/<name>, any namespace).
enum class Role {
  kMaster,    ///< publish command, desired_pose; subscribe feedback, wrench, commanded_pose
  kRemote,    ///< publish feedback, wrench, commanded_pose; subscribe command, desired_pose
  kObserver,  ///< subscribe desired_pose, wrench, commanded_pose (ROS tools); publish nothing
};
/// "master", "remote", "observer".
const char* to_string(Role r) noexcept;
/// Parses a role name; throws KeystoreError listing the valid ones.
Role parse_role(const std::string& name);

/// DDS domain ids the governance and permissions cover (DDS Security allows 0..230).
inline constexpr int kMinDomain = 0, kMaxDomain = 230;

/// Creates DIR with a new CA (EC P-256, `days` valid) and the signed governance document:
/// authentication required, join access control, discovery, liveliness and data encrypted,
/// RTPS messages signed. Throws KeystoreError if DIR already holds a keystore.
void create(const std::string& dir, int days = 3650);

/// Validity window of a new identity (seconds since the epoch); a default window starts now.
struct Validity {
  std::time_t not_before = 0;  ///< 0: now
  std::time_t not_after = 0;   ///< 0: not_before + days
  int days = 365;
};

/// Adds identity NAME (letters, digits, '-', '_', '.') with `role` to the keystore in DIR: a
/// certificate for CN=NAME signed by the CA, its key, and signed permissions for the role.
/// Replaces an existing identity of that name.
void add_identity(const std::string& dir, const std::string& name, Role role,
                  const Validity& validity = {});

/// The files of identity NAME (DIR/enclaves/NAME/...).
struct IdentityFiles {
  std::string dir;  ///< the enclave directory
  std::string identity_ca, cert, key, permissions_ca, governance, permissions;
};
IdentityFiles identity_files(const std::string& dir, const std::string& name);

/// What check_identity() found.
struct IdentityInfo {
  std::string subject;        ///< the certificate's subject, RFC 2253 (e.g. "CN=master")
  std::time_t not_after = 0;  ///< the certificate's end of validity
  std::string role;           ///< "master", "remote", "observer" or "" (not made here)
};

/// Checks identity NAME before DDS uses it: every file present and readable, the certificate
/// and the CA within their validity, the certificate signed by the identity CA, the key
/// matching the certificate, governance and permissions signed by the permissions CA, and a
/// grant for the certificate's subject that covers `domain` and is within its validity.
/// Throws KeystoreError naming the file.
IdentityInfo check_identity(const std::string& dir, const std::string& name, int domain);

}  // namespace teleop::net::keystore
