// Checks an identity of the keystore before DDS Security uses it, with errors that name the
// file (Cyclone only logs "failed to validate the local identity").
#include <openssl/x509v3.h>

#include <filesystem>

#include "openssl_util.h"
#include "teleop/net/keystore.h"

namespace teleop::net::keystore {

using namespace detail;
namespace fs = std::filesystem;

namespace {

std::string date(std::time_t t) { return xml_time(t).replace(10, 1, " ") + " UTC"; }

// The text between <tag> and </tag> in [from, to) of `s`, or "" (npos-safe).
std::string element(const std::string& s, const std::string& tag, size_t from = 0,
                    size_t to = std::string::npos) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const size_t a = s.find(open, from);
  if (a == std::string::npos || a >= to) return {};
  const size_t b = s.find(close, a);
  if (b == std::string::npos || b > to) return {};
  return s.substr(a + open.size(), b - a - open.size());
}

bool parse_xml_time(const std::string& text, std::time_t& out) {
  std::tm tm{};
  const char* end = strptime(text.c_str(), "%Y-%m-%dT%H:%M:%S", &tm);
  if (!end) return false;
  out = timegm(&tm);
  return true;
}

void check_window(const std::string& file, const char* what, std::time_t from, std::time_t to,
                  std::time_t now) {
  if (now > to) fail(file, std::string(what) + " expired on " + date(to));
  if (now < from) fail(file, std::string(what) + " is not valid before " + date(from));
}

}  // namespace

IdentityInfo check_identity(const std::string& dir, const std::string& name, int domain) {
  if (!fs::is_directory(dir))
    throw KeystoreError(dir +
                        ": no such keystore directory (make one with 'teleop-console "
                        "keystore create " +
                        dir + "')");
  const IdentityFiles f = identity_files(dir, name);
  if (!fs::is_directory(f.dir))
    throw KeystoreError(f.dir + ": no identity '" + name + "' in keystore " + dir +
                        " (add it with 'teleop-console keystore add-identity " + name +
                        " --keystore " + dir + " --role ...')");
  const X509Ptr ca = read_cert(f.identity_ca);
  const X509Ptr cert = read_cert(f.cert);
  const KeyPtr key = read_key(f.key);
  const X509Ptr perm_ca = read_cert(f.permissions_ca);
  const std::time_t now = std::time(nullptr);
  for (const auto& [c, file, what] :
       {std::tuple{ca.get(), f.identity_ca, "the identity CA certificate"},
        std::tuple{perm_ca.get(), f.permissions_ca, "the permissions CA certificate"},
        std::tuple{cert.get(), f.cert, "the identity certificate"}}) {
    check_window(file, what, to_time_t(X509_get0_notBefore(c)), to_time_t(X509_get0_notAfter(c)),
                 now);
  }
  if (X509_verify(cert.get(), X509_get0_pubkey(ca.get())) != 1) {
    ERR_clear_error();
    fail(f.cert, "not signed by the identity CA " + f.identity_ca +
                     " (the certificate comes from another keystore)");
  }
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    ERR_clear_error();
    fail(f.key, "does not match the certificate " + f.cert);
  }
  smime_verify(f.governance, perm_ca.get());
  const std::string perm = smime_verify(f.permissions, perm_ca.get());

  IdentityInfo info;
  info.subject = subject_of(cert.get());
  info.not_after = to_time_t(X509_get0_notAfter(cert.get()));
  const size_t at = perm.find("<subject_name>" + info.subject + "</subject_name>");
  if (at == std::string::npos)
    fail(f.permissions, "grants nothing to the certificate's subject '" + info.subject +
                            "' (the permissions belong to another identity)");
  const size_t grant_end = perm.find("</grant>", at);
  std::time_t from = 0, to = 0;
  if (!parse_xml_time(element(perm, "not_before", at, grant_end), from) ||
      !parse_xml_time(element(perm, "not_after", at, grant_end), to))
    fail(f.permissions, "the grant for '" + info.subject + "' has no readable validity");
  check_window(f.permissions, "the permissions grant", from, to, now);
  const std::string lo = element(perm, "min", at, grant_end),
                    hi = element(perm, "max", at, grant_end);
  if (!lo.empty() && !hi.empty() && (domain < std::stoi(lo) || domain > std::stoi(hi)))
    fail(f.permissions,
         "does not cover domain " + std::to_string(domain) + " (only " + lo + ".." + hi + ")");
  const size_t role_at = perm.find("teleop role: ");
  if (role_at != std::string::npos) {
    const size_t b = role_at + 13, e = perm.find(' ', b);
    info.role = perm.substr(b, e - b);
  }
  return info;
}

}  // namespace teleop::net::keystore
