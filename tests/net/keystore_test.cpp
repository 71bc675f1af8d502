// The DDS Security keystore: what `keystore create` / `add-identity` write, the checks run at
// start (missing, expired, not yet valid, mismatched, tampered, another keystore's), and that
// Cyclone DDS itself accepts a good identity and refuses an expired one.
#include "teleop/net/keystore.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "dds_common.h"
#include "error_text.h"
#include "file_text.h"

namespace teleop::net {
namespace {

namespace fs = std::filesystem;
using test::file_text;
namespace ks = keystore;

struct TempDir {
  TempDir() {
    char tmpl[] = "/tmp/teleop-ks-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& s) const { return (fs::path(path) / s).string(); }
  std::string path;
};

// The message of the KeystoreError `f` throws ("" when it does not throw).
template <class F>
std::string error_of(F f) {
  return test::error_text<ks::KeystoreError>(f);
}

TEST(Keystore, CreateAndAddIdentityWriteTheSros2LayoutAndPassTheCheck) {
  TempDir t;
  const std::string dir = t / "ks";
  ks::create(dir);
  ks::add_identity(dir, "master", ks::Role::kMaster);
  ks::add_identity(dir, "robot-1", ks::Role::kRemote);
  for (const char* f : {"public/ca.cert.pem", "private/ca.key.pem", "enclaves/governance.xml",
                        "enclaves/governance.p7s"})
    EXPECT_TRUE(fs::is_regular_file(t / ("ks/" + std::string(f)))) << f;
  const ks::IdentityFiles f = ks::identity_files(dir, "master");
  for (const std::string& p :
       {f.identity_ca, f.cert, f.key, f.permissions_ca, f.governance, f.permissions})
    EXPECT_TRUE(fs::is_regular_file(p)) << p;
  // Private keys are for the owner only.
  EXPECT_EQ(fs::status(f.key).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(fs::status(dir + "/private/ca.key.pem").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  const ks::IdentityInfo m = ks::check_identity(dir, "master", 7);
  EXPECT_EQ(m.subject, "CN=master");
  EXPECT_EQ(m.role, "master");
  EXPECT_GT(m.not_after, std::time(nullptr) + 364 * 86400);
  EXPECT_EQ(ks::check_identity(dir, "robot-1", 0).role, "remote");
  // Governance: authentication required, everything encrypted. Permissions: the role's topics.
  const std::string gov = file_text(t / "ks/enclaves/governance.xml");
  EXPECT_NE(gov.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(gov.find("<data_protection_kind>ENCRYPT"), std::string::npos);
  const std::string perm = file_text(f.dir + "/permissions.xml");
  EXPECT_NE(perm.find("<publish><topics><topic>rt/*/command</topic>"), std::string::npos);
  EXPECT_EQ(perm.find("<publish><topics><topic>rt/*/feedback"), std::string::npos);
  // A second create on the same directory refuses to overwrite the CA.
  EXPECT_NE(error_of([&] { ks::create(dir); }).find("already holds a keystore"), std::string::npos);
}

TEST(Keystore, MissingKeystoreOrIdentityIsAClearError) {
  TempDir t;
  EXPECT_NE(error_of([&] {
              ks::check_identity(t / "none", "master", 0);
            }).find("no such keystore directory"),
            std::string::npos);
  ks::create(t / "ks");
  const std::string e = error_of([&] { ks::check_identity(t / "ks", "master", 0); });
  EXPECT_NE(e.find("no identity 'master'"), std::string::npos) << e;
  EXPECT_NE(e.find("keystore add-identity master"), std::string::npos) << e;
  fs::remove(t / "ks/private/ca.key.pem");
  EXPECT_NE(error_of([&] {
              ks::add_identity(t / "ks", "master", ks::Role::kMaster);
            }).find("ca.key.pem: missing"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              ks::add_identity(t / "ks", "../x", ks::Role::kMaster);
            }).find("identity name"),
            std::string::npos);
  EXPECT_THROW(ks::parse_role("admin"), ks::KeystoreError);
}

TEST(Keystore, ExpiredAndNotYetValidCertificatesAreRefused) {
  TempDir t;
  const std::string dir = t / "ks";
  ks::create(dir);
  const std::time_t now = std::time(nullptr);
  ks::add_identity(dir, "old", ks::Role::kMaster, {now - 2 * 86400, now - 86400});
  std::string e = error_of([&] { ks::check_identity(dir, "old", 0); });
  EXPECT_NE(e.find("enclaves/old/cert.pem: the identity certificate expired on"), std::string::npos)
      << e;
  ks::add_identity(dir, "early", ks::Role::kMaster, {now + 86400, now + 2 * 86400});
  e = error_of([&] { ks::check_identity(dir, "early", 0); });
  EXPECT_NE(e.find("is not valid before"), std::string::npos) << e;
}

TEST(Keystore, MismatchedKeyOtherKeystoreAndTamperedDocumentsAreRefused) {
  TempDir t;
  ks::create(t / "a");
  ks::create(t / "b");
  for (const char* ks_dir : {"a", "b"}) {
    ks::add_identity(t / ks_dir, "master", ks::Role::kMaster);
    ks::add_identity(t / ks_dir, "remote", ks::Role::kRemote);
  }
  const ks::IdentityFiles a = ks::identity_files(t / "a", "master");
  const ks::IdentityFiles ar = ks::identity_files(t / "a", "remote");
  const ks::IdentityFiles b = ks::identity_files(t / "b", "master");
  // The remote's key next to the master's certificate.
  fs::copy_file(ar.key, a.key, fs::copy_options::overwrite_existing);
  std::string e = error_of([&] { ks::check_identity(t / "a", "master", 0); });
  EXPECT_NE(e.find("key.pem: does not match the certificate"), std::string::npos) << e;
  ks::add_identity(t / "a", "master", ks::Role::kMaster);  // repaired
  EXPECT_NO_THROW(ks::check_identity(t / "a", "master", 0));
  // A certificate of keystore b with keystore a's CA.
  fs::copy_file(b.cert, a.cert, fs::copy_options::overwrite_existing);
  fs::copy_file(b.key, a.key, fs::copy_options::overwrite_existing);
  e = error_of([&] { ks::check_identity(t / "a", "master", 0); });
  EXPECT_NE(e.find("not signed by the identity CA"), std::string::npos) << e;
  ks::add_identity(t / "a", "master", ks::Role::kMaster);
  // Permissions of another identity (the remote's, validly signed) for the master.
  fs::copy_file(ar.permissions, a.permissions, fs::copy_options::overwrite_existing);
  e = error_of([&] { ks::check_identity(t / "a", "master", 0); });
  EXPECT_NE(e.find("grants nothing to the certificate's subject 'CN=master'"), std::string::npos)
      << e;
  // A tampered permissions document: the remote may now publish commands.
  ks::add_identity(t / "a", "remote", ks::Role::kRemote);
  std::string doc = file_text(ar.permissions);
  const size_t at = doc.find("rt/*/feedback");
  ASSERT_NE(at, std::string::npos);
  doc.replace(at, 13, "rt/*/command_");
  std::ofstream(ar.permissions) << doc;
  e = error_of([&] { ks::check_identity(t / "a", "remote", 0); });
  EXPECT_NE(e.find("permissions.p7s: signature does not verify"), std::string::npos) << e;
}

// Cyclone's own checks, without ours in front: a good identity makes a secure participant, an
// expired one is refused.
TEST(Keystore, CycloneAcceptsAGoodIdentityAndRefusesAnExpiredOne) {
  TempDir t;
  const std::string dir = t / "ks";
  ks::create(dir);
  ks::add_identity(dir, "master", ks::Role::kMaster);
  const std::time_t now = std::time(nullptr);
  ks::add_identity(dir, "old", ks::Role::kMaster, {now - 2 * 86400, now - 86400});
  ParamValues tr = ParamValues::defaults(transport_param_table());
  tr.set_text("dds.security.keystore", dir);
  const int domain = 150 + static_cast<int>(getpid() % 50);
  const auto participant = [&](const std::string& identity) {
    tr.set_text("dds.security.identity", identity);
    dds_qos_t* q = dds_create_qos();
    security_qos(tr, domain, q, /*check_first=*/false);
    const dds_entity_t p = dds_create_participant(static_cast<dds_domainid_t>(domain), q, nullptr);
    dds_delete_qos(q);
    if (p > 0) dds_delete(p);
    return p;
  };
  EXPECT_GT(participant("master"), 0);
  EXPECT_LT(participant("old"), 0);
  // And through the link's participant, our check names the file first.
  tr.set_text("dds.security.identity", "old");
  ParamValue d = tr.get("dds.domain");
  d.numbers = {static_cast<double>(domain)};
  tr.set("dds.domain", d);
  try {
    DdsParticipant p(tr);
    ADD_FAILURE() << "an expired identity made a participant";
  } catch (const SecurityError& e) {
    EXPECT_NE(std::string(e.what()).find("expired on"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teleop::net
