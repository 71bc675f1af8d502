#pragma once
// Small RAII and file helpers around OpenSSL's libcrypto for the keystore.
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include <ctime>
#include <memory>
#include <string>

#include "teleop/net/keystore.h"

namespace teleop::net::keystore::detail {

struct Free {
  void operator()(X509* p) const { X509_free(p); }
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
  void operator()(BIO* p) const { BIO_free_all(p); }
  void operator()(PKCS7* p) const { PKCS7_free(p); }
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
};
using X509Ptr = std::unique_ptr<X509, Free>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Free>;
using BioPtr = std::unique_ptr<BIO, Free>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Free>;
using StorePtr = std::unique_ptr<X509_STORE, Free>;

/// OpenSSL's queued errors as one line (and clears the queue).
std::string openssl_errors();
/// Throws KeystoreError "<file>: <what>[: <openssl errors>]".
[[noreturn]] void fail(const std::string& file, const std::string& what);

/// The whole file; throws KeystoreError naming it when it is missing or unreadable.
std::string read_file(const std::string& path);
/// Writes `text` to `path` (mode 0600 when `secret`, else 0644).
void write_file(const std::string& path, const std::string& text, bool secret = false);

X509Ptr read_cert(const std::string& path);
KeyPtr read_key(const std::string& path);
std::string pem(X509* cert);
std::string pem(EVP_PKEY* key);

/// The subject as Cyclone's access control prints it (RFC 2253, e.g. "CN=master").
std::string subject_of(X509* cert);
/// "2027-01-31T12:00:00" (UTC) for the permissions document.
std::string xml_time(std::time_t t);
/// Seconds since the epoch of an ASN1 time.
std::time_t to_time_t(const ASN1_TIME* t);

/// S/MIME (multipart/signed, text, detached, signer certificate included) signature of `text`
/// by `cert`/`key`: what Cyclone's access control verifies.
std::string smime_sign(const std::string& text, X509* cert, EVP_PKEY* key);
/// Verifies an S/MIME document against `ca` and returns the signed text; throws naming `file`.
std::string smime_verify(const std::string& file, X509* ca);

}  // namespace teleop::net::keystore::detail
