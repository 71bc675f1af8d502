// libcrypto helpers of the keystore: files, PEM, names, times, S/MIME.
#include "openssl_util.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace teleop::net::keystore::detail {

std::string openssl_errors() {
  std::string out;
  for (unsigned long e = ERR_get_error(); e != 0; e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    if (!out.empty()) out += "; ";
    out += buf;
  }
  return out;
}

void fail(const std::string& file, const std::string& what) {
  const std::string ssl = openssl_errors();
  throw KeystoreError(file + ": " + what + (ssl.empty() ? "" : " (" + ssl + ")"));
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot read: ") + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text, bool secret) {
  const int fd =
      ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, secret ? 0600 : 0644);
  if (fd < 0) fail(path, std::string("cannot write: ") + std::strerror(errno));
  if (secret) ::fchmod(fd, 0600);  // an existing file keeps its mode otherwise
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) {
      ::close(fd);
      fail(path, std::string("cannot write: ") + std::strerror(errno));
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) fail(path, std::string("cannot write: ") + std::strerror(errno));
}

namespace {
// The PEM object `read` (a PEM_read_bio_* function) finds in the file, or the error `what`.
template <class Ptr, class Reader>
Ptr read_pem(const std::string& path, Reader read, const char* what) {
  const std::string text = read_file(path);
  BioPtr bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  Ptr object(read(bio.get(), nullptr, nullptr, nullptr));
  if (!object) fail(path, what);
  return object;
}
}  // namespace

X509Ptr read_cert(const std::string& path) {
  return read_pem<X509Ptr>(path, PEM_read_bio_X509, "not a PEM certificate");
}

KeyPtr read_key(const std::string& path) {
  return read_pem<KeyPtr>(path, PEM_read_bio_PrivateKey, "not an unencrypted PEM private key");
}

namespace {
std::string drain(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return std::string(data, static_cast<size_t>(n));
}
}  // namespace

std::string pem(X509* cert) {
  BioPtr bio(BIO_new(BIO_s_mem()));
  if (PEM_write_bio_X509(bio.get(), cert) != 1) fail("certificate", "cannot encode");
  return drain(bio.get());
}

std::string pem(EVP_PKEY* key) {
  BioPtr bio(BIO_new(BIO_s_mem()));
  if (PEM_write_bio_PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1)
    fail("key", "cannot encode");
  return drain(bio.get());
}

std::string subject_of(X509* cert) {
  BioPtr bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  return drain(bio.get());
}

std::string xml_time(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::time_t to_time_t(const ASN1_TIME* t) {
  std::tm tm{};
  if (ASN1_TIME_to_tm(t, &tm) != 1) return 0;
  return timegm(&tm);
}

std::string smime_sign(const std::string& text, X509* cert, EVP_PKEY* key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  BioPtr in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  Pkcs7Ptr p7(PKCS7_sign(cert, key, nullptr, in.get(), flags));
  if (!p7) fail("document", "cannot sign");
  BioPtr out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) != 1) fail("document", "cannot sign");
  return drain(out.get());
}

std::string smime_verify(const std::string& file, X509* ca) {
  const std::string text = read_file(file);
  BioPtr in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  BIO* content_raw = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(in.get(), &content_raw));
  BioPtr content(content_raw);
  if (!p7 || !content) fail(file, "not an S/MIME signed document");
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) != 1)
    fail(file,
         "signature does not verify against the permissions CA (tampered, or signed by "
         "another keystore's CA)");
  return drain(out.get());
}

}  // namespace teleop::net::keystore::detail
