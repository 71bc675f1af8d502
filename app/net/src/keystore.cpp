// The SROS2-layout keystore: CA, identities, signed governance and permissions (keystore.h).
#include "teleop/net/keystore.h"

#include <openssl/bn.h>
#include <openssl/rand.h>
#include <openssl/x509v3.h>

#include <filesystem>
#include <utility>
#include <vector>

#include "openssl_util.h"

namespace teleop::net::keystore {

using namespace detail;
namespace fs = std::filesystem;

namespace {
constexpr std::pair<Role, const char*> kRoleNames[] = {
    {Role::kMaster, "master"}, {Role::kRemote, "remote"}, {Role::kObserver, "observer"}};
}  // namespace

const char* to_string(Role r) noexcept {
  for (const auto& [role, name] : kRoleNames)
    if (role == r) return name;
  return "?";
}

Role parse_role(const std::string& name) {
  for (const auto& [role, text] : kRoleNames)
    if (name == text) return role;
  throw KeystoreError("unknown role '" + name + "'; expected master, remote or observer");
}

namespace {

struct Paths {
  fs::path root;
  fs::path ca_cert() const { return root / "public" / "ca.cert.pem"; }
  fs::path ca_key() const { return root / "private" / "ca.key.pem"; }
  fs::path governance_xml() const { return root / "enclaves" / "governance.xml"; }
  fs::path governance() const { return root / "enclaves" / "governance.p7s"; }
};

KeyPtr new_key() {
  KeyPtr key(EVP_EC_gen("P-256"));  // prime256v1: what the DDS Security builtin plugins take
  if (!key) fail("key", "cannot generate an EC P-256 key");
  return key;
}

void add_ext(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext || X509_add_ext(cert, ext, -1) != 1) fail("certificate", "cannot add an extension");
  X509_EXTENSION_free(ext);
}

// A certificate for CN=`cn` with `key`, signed by `issuer`/`issuer_key` (itself when null).
X509Ptr make_cert(const std::string& cn, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key,
                  std::time_t not_before, std::time_t not_after, bool ca) {
  X509Ptr cert(X509_new());
  X509_set_version(cert.get(), 2);
  unsigned char serial[16];
  RAND_bytes(serial, sizeof serial);
  serial[0] &= 0x7f;  // positive
  BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
  BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(cert.get()));
  BN_free(bn);
  ASN1_TIME_set(X509_getm_notBefore(cert.get()), not_before);
  ASN1_TIME_set(X509_getm_notAfter(cert.get()), not_after);
  X509_NAME* name = X509_get_subject_name(cert.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8,
                             reinterpret_cast<const unsigned char*>(cn.c_str()), -1, -1, 0);
  X509* signer = issuer ? issuer : cert.get();
  X509_set_issuer_name(cert.get(), X509_get_subject_name(signer));
  X509_set_pubkey(cert.get(), key);
  add_ext(cert.get(), signer, NID_basic_constraints, ca ? "critical,CA:TRUE" : "CA:FALSE");
  // The CA signs the governance and permissions documents too (S/MIME): digitalSignature.
  add_ext(cert.get(), signer, NID_key_usage,
          ca ? "critical,digitalSignature,keyCertSign,cRLSign"
             : "critical,digitalSignature,keyAgreement");
  add_ext(cert.get(), signer, NID_subject_key_identifier, "hash");
  if (X509_sign(cert.get(), issuer_key ? issuer_key : key, EVP_sha256()) == 0)
    fail("certificate", "cannot sign");
  return cert;
}

std::string domains_xml() {
  return "<domains><id_range><min>" + std::to_string(kMinDomain) + "</min><max>" +
         std::to_string(kMaxDomain) + "</max></id_range></domains>";
}

// The domain governance: SROS2's defaults (everything authenticated, access-controlled and
// encrypted; whole RTPS messages signed).
std::string governance_xml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )" +
         domains_xml() +
         R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string topics_xml(const std::vector<const char*>& names) {
  std::string s = "<topics>";
  for (const char* n : names) s += std::string("<topic>rt/*/") + n + "</topic>";
  // Any partition, and the default one (no <partitions> would mean the default one only).
  return s + "</topics><partitions><partition></partition><partition>*</partition></partitions>";
}

std::string permissions_xml(const std::string& name, const std::string& subject, Role role,
                            std::time_t not_before, std::time_t not_after) {
  std::vector<const char*> pub, sub;
  switch (role) {
    case Role::kMaster:
      pub = {"command", "desired_pose"};
      sub = {"feedback", "wrench", "commanded_pose"};
      break;
    case Role::kRemote:
      pub = {"feedback", "wrench", "commanded_pose"};
      sub = {"command", "desired_pose"};
      break;
    case Role::kObserver:
      sub = {"desired_pose", "wrench", "commanded_pose"};
      break;
  }
  std::string rule = "<allow_rule>" + domains_xml();
  if (!pub.empty()) rule += "<publish>" + topics_xml(pub) + "</publish>";
  rule += "<subscribe>" + topics_xml(sub) + "</subscribe></allow_rule>";
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <!-- teleop role: )" +
         std::string(to_string(role)) + R"( -->
    <grant name=")" +
         name + R"(">
      <subject_name>)" +
         subject + R"(</subject_name>
      <validity><not_before>)" +
         xml_time(not_before) + "</not_before><not_after>" + xml_time(not_after) +
         R"(</not_after></validity>
      )" +
         rule + R"(
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

void make_dirs(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) fail(p.string(), "cannot create the directory: " + ec.message());
}

bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > 64 || n == "." || n == "..") return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      return false;
  return true;
}

}  // namespace

void create(const std::string& dir, int days) {
  const Paths p{fs::path(dir)};
  if (fs::exists(p.ca_cert()) || fs::exists(p.ca_key()))
    fail(dir, "already holds a keystore (public/ca.cert.pem); remove it or choose another DIR");
  if (days < 1) fail(dir, "the CA's validity must be at least one day");
  make_dirs(p.root / "public");
  make_dirs(p.root / "private");
  fs::permissions(p.root / "private", fs::perms::owner_all, fs::perm_options::replace);
  make_dirs(p.root / "enclaves");
  const KeyPtr key = new_key();
  const std::time_t now = std::time(nullptr);
  const X509Ptr ca = make_cert("Teleop Console keystore CA", key.get(), nullptr, nullptr, now - 60,
                               now + static_cast<std::time_t>(days) * 86400, true);
  write_file(p.ca_key().string(), pem(key.get()), true);
  write_file(p.ca_cert().string(), pem(ca.get()));
  const std::string gov = governance_xml();
  write_file(p.governance_xml().string(), gov);
  write_file(p.governance().string(), smime_sign(gov, ca.get(), key.get()));
}

IdentityFiles identity_files(const std::string& dir, const std::string& name) {
  const fs::path e = fs::path(dir) / "enclaves" / name;
  IdentityFiles f;
  f.dir = e.string();
  f.identity_ca = (e / "identity_ca.cert.pem").string();
  f.cert = (e / "cert.pem").string();
  f.key = (e / "key.pem").string();
  f.permissions_ca = (e / "permissions_ca.cert.pem").string();
  f.governance = (e / "governance.p7s").string();
  f.permissions = (e / "permissions.p7s").string();
  return f;
}

void add_identity(const std::string& dir, const std::string& name, Role role,
                  const Validity& validity) {
  if (!valid_name(name))
    throw KeystoreError("identity name '" + name +
                        "': use letters, digits, '-', '_' and '.' (at most 64)");
  const Paths p{fs::path(dir)};
  if (!fs::exists(p.ca_key()))
    fail(p.ca_key().string(),
         "missing: identities are added where the CA's private key is "
         "(run 'teleop-console keystore create " +
             dir + "' first)");
  const X509Ptr ca = read_cert(p.ca_cert().string());
  const KeyPtr ca_key = read_key(p.ca_key().string());
  const std::time_t from = validity.not_before ? validity.not_before : std::time(nullptr) - 60;
  const std::time_t to = validity.not_after
                             ? validity.not_after
                             : from + static_cast<std::time_t>(validity.days) * 86400;
  if (to <= from) fail(name, "the validity must end after it starts");
  const KeyPtr key = new_key();
  const X509Ptr cert = make_cert(name, key.get(), ca.get(), ca_key.get(), from, to, false);
  const IdentityFiles f = identity_files(dir, name);
  make_dirs(f.dir);
  write_file(f.key, pem(key.get()), true);
  write_file(f.cert, pem(cert.get()));
  const std::string ca_pem = pem(ca.get());
  write_file(f.identity_ca, ca_pem);
  write_file(f.permissions_ca, ca_pem);
  write_file(f.governance, read_file(p.governance().string()));
  const std::string perm = permissions_xml(name, subject_of(cert.get()), role, from, to);
  write_file((fs::path(f.dir) / "permissions.xml").string(), perm);
  write_file(f.permissions, smime_sign(perm, ca.get(), ca_key.get()));
}

}  // namespace teleop::net::keystore
