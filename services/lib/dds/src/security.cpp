#include "stt/dds/security.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

namespace stt::dds {
namespace {

// OpenSSL objects with their free functions.
struct BioFree {
  void operator()(BIO* b) const { BIO_free_all(b); }
};
struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
struct StoreCtxFree {
  void operator()(X509_STORE_CTX* c) const { X509_STORE_CTX_free(c); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
using Bio = std::unique_ptr<BIO, BioFree>;
using Cert = std::unique_ptr<X509, X509Free>;
using Key = std::unique_ptr<EVP_PKEY, KeyFree>;
using Store = std::unique_ptr<X509_STORE, StoreFree>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, StoreCtxFree>;
using Pkcs7 = std::unique_ptr<PKCS7, Pkcs7Free>;

// The oldest queued OpenSSL error as text ("" when none), and the queue cleared.
std::string OpenSslError() {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return "";
  char buffer[256];
  ERR_error_string_n(code, buffer, sizeof buffer);
  return std::string(" (") + buffer + ")";
}

[[noreturn]] void Fail(const std::string& what, const std::string& path, const std::string& why) {
  throw SecurityError("--secure: " + what + " '" + path + "' " + why);
}

void CheckFile(const std::string& what, const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) Fail(what, path, "does not exist");
  if (!S_ISREG(st.st_mode)) Fail(what, path, "is not a regular file");
  if (::access(path.c_str(), R_OK) != 0) Fail(what, path, "is not readable by this process");
}

Bio OpenFile(const std::string& what, const std::string& path) {
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) Fail(what, path, "cannot be opened" + OpenSslError());
  return bio;
}

std::string TimeText(const ASN1_TIME* t) {
  Bio mem(BIO_new(BIO_s_mem()));
  if (!mem || ASN1_TIME_print(mem.get(), t) != 1) return "?";
  char* data = nullptr;
  const long n = BIO_get_mem_data(mem.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

Cert LoadCertificate(const std::string& what, const std::string& path, std::time_t now) {
  Bio bio = OpenFile(what, path);
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) Fail(what, path, "is not a PEM X.509 certificate" + OpenSslError());
  std::time_t when = now;
  if (X509_cmp_time(X509_get0_notBefore(cert.get()), &when) > 0) {
    Fail(what, path,
         "is not valid yet (notBefore " + TimeText(X509_get0_notBefore(cert.get())) + ")");
  }
  if (X509_cmp_time(X509_get0_notAfter(cert.get()), &when) < 0) {
    Fail(what, path, "has expired (notAfter " + TimeText(X509_get0_notAfter(cert.get())) + ")");
  }
  return cert;
}

Store StoreWith(X509* ca, std::time_t now) {
  Store store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca) != 1) {
    throw SecurityError("--secure: could not build a certificate store" + OpenSslError());
  }
  X509_VERIFY_PARAM* param = X509_STORE_get0_param(store.get());
  X509_VERIFY_PARAM_set_time(param, now);
  return store;
}

// The subject as "key=value" parts, whitespace around parts and '=' removed, sorted: the
// certificate's RFC 2253 text and a permissions subject_name compare equal whatever their order.
std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<std::string> SubjectParts(const std::string& text) {
  std::vector<std::string> parts;
  std::string current;
  auto flush = [&] {
    const std::size_t eq = current.find('=');
    std::string p = eq == std::string::npos
                        ? Trim(current)
                        : Trim(current.substr(0, eq)) + "=" + Trim(current.substr(eq + 1));
    if (!p.empty()) parts.push_back(p);
    current.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) {
      current += text[i];
      current += text[++i];
    } else if (text[i] == ',') {
      flush();
    } else {
      current += text[i];
    }
  }
  flush();
  std::sort(parts.begin(), parts.end());
  return parts;
}

std::string SubjectText(X509* cert) {
  Bio mem(BIO_new(BIO_s_mem()));
  if (!mem || X509_NAME_print_ex(mem.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253) < 0) {
    throw SecurityError("--secure: could not print a certificate subject" + OpenSslError());
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(mem.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// The signed content of an S/MIME document, verified against `store`.
std::string VerifiedContent(const std::string& what, const std::string& path, X509_STORE* store,
                            const std::string& ca_path) {
  Bio in = OpenFile(what, path);
  BIO* content_raw = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content_raw));
  Bio content(content_raw);
  if (!p7) Fail(what, path, "is not an S/MIME signed document" + OpenSslError());
  Bio out(BIO_new(BIO_s_mem()));
  if (!out) throw SecurityError("--secure: out of memory");
  if (PKCS7_verify(p7.get(), nullptr, store, content.get(), out.get(), PKCS7_TEXT) != 1) {
    Fail(what, path, "is not signed by the permissions CA '" + ca_path + "'" + OpenSslError());
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// Every text between <tag> and </tag> in `xml`, in order (the documents are flat enough that
// the permissions' grants need no full XML parser; Fast DDS parses them again with its own).
std::vector<std::string> Elements(const std::string& xml, const std::string& tag) {
  std::vector<std::string> out;
  const std::string open = "<" + tag, close = "</" + tag + ">";
  std::size_t pos = 0;
  while ((pos = xml.find(open, pos)) != std::string::npos) {
    const std::size_t after = pos + open.size();
    if (after >= xml.size() ||
        (xml[after] != '>' && !std::isspace(static_cast<unsigned char>(xml[after])))) {
      pos = after;  // a longer tag name with the same prefix
      continue;
    }
    const std::size_t start = xml.find('>', after);
    if (start == std::string::npos) break;
    const std::size_t end = xml.find(close, start);
    if (end == std::string::npos) break;
    out.push_back(xml.substr(start + 1, end - start - 1));
    pos = end + close.size();
  }
  return out;
}

// "YYYY-MM-DDTHH:MM:SS" (UTC, DDS-Security's dateTime without zone) as time_t.
std::optional<std::time_t> ParseUtc(const std::string& text) {
  std::tm tm{};
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0;
  char tail = 0;
  const int n =
      std::sscanf(Trim(text).c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &y, &mo, &d, &h, &mi, &s, &tail);
  if (n != 6 && !(n == 7 && tail == 'Z')) return std::nullopt;
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = s;
  return ::timegm(&tm);
}

void CheckPermissionsGrant(const std::string& path, const std::string& xml,
                           const std::string& subject, std::time_t now) {
  const std::vector<std::string> wanted = SubjectParts(subject);
  std::vector<std::string> named;
  for (const std::string& grant : Elements(xml, "grant")) {
    for (const std::string& name : Elements(grant, "subject_name")) {
      named.push_back(Trim(name));
      if (SubjectParts(name) != wanted) continue;
      const auto before = Elements(grant, "not_before");
      const auto after = Elements(grant, "not_after");
      if (before.size() != 1 || after.size() != 1) {
        Fail("permissions", path, "grant for '" + subject + "' has no validity");
      }
      const auto t0 = ParseUtc(before[0]), t1 = ParseUtc(after[0]);
      if (!t0 || !t1) {
        Fail("permissions", path,
             "grant for '" + subject + "' has a malformed validity ('" + Trim(before[0]) +
                 "' .. '" + Trim(after[0]) + "')");
      }
      if (now < *t0) {
        Fail("permissions", path,
             "grant for '" + subject + "' is not valid yet (not_before " + Trim(before[0]) + ")");
      }
      if (now > *t1) {
        Fail("permissions", path,
             "grant for '" + subject + "' has expired (not_after " + Trim(after[0]) + ")");
      }
      return;
    }
  }
  std::string list;
  for (const std::string& n : named) list += (list.empty() ? "'" : ", '") + n + "'";
  Fail("permissions", path,
       "grants no permission to the certificate's subject '" + subject +
           "' (it names: " + (list.empty() ? std::string("nobody") : list) + ")");
}

std::mutex g_security_mutex;
std::optional<SecurityFiles> g_security;

}  // namespace

SecurityFiles SecurityFilesFor(const std::string& dir, const std::string& node) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path base = fs::absolute(dir, ec);
  if (ec) base = dir;
  SecurityFiles f;
  f.identity_ca = (base / "ca.pem").string();
  f.permissions_ca = f.identity_ca;
  f.governance = (base / "governance.p7s").string();
  f.identity_certificate = (base / node / "cert.pem").string();
  f.private_key = (base / node / "key.pem").string();
  f.permissions = (base / node / "permissions.p7s").string();
  return f;
}

void CheckSecurityFiles(const SecurityFiles& files, std::time_t now) {
  CheckFile("identity CA", files.identity_ca);
  CheckFile("permissions CA", files.permissions_ca);
  CheckFile("governance", files.governance);
  CheckFile("identity certificate", files.identity_certificate);
  CheckFile("private key", files.private_key);
  CheckFile("permissions", files.permissions);
  struct stat st {};
  if (::stat(files.private_key.c_str(), &st) == 0 && (st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    Fail("private key", files.private_key,
         std::string("is readable or writable by group or others (mode ") + mode +
             "; chmod 600 it)");
  }

  Cert identity_ca = LoadCertificate("identity CA", files.identity_ca, now);
  Cert permissions_ca = LoadCertificate("permissions CA", files.permissions_ca, now);
  Cert cert = LoadCertificate("identity certificate", files.identity_certificate, now);

  Store identity_store = StoreWith(identity_ca.get(), now);
  StoreCtx ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), identity_store.get(), cert.get(), nullptr) != 1) {
    throw SecurityError("--secure: could not set up certificate verification" + OpenSslError());
  }
  if (X509_verify_cert(ctx.get()) != 1) {
    Fail("identity certificate", files.identity_certificate,
         std::string("does not chain to the identity CA '") + files.identity_ca +
             "': " + X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())));
  }

  {
    Bio bio = OpenFile("private key", files.private_key);
    Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key) {
      Fail("private key", files.private_key,
           "is not an unencrypted PEM private key" + OpenSslError());
    }
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      Fail("private key", files.private_key,
           "does not match the identity certificate '" + files.identity_certificate + "'");
    }
  }

  Store permissions_store = StoreWith(permissions_ca.get(), now);
  const std::string governance = VerifiedContent("governance", files.governance,
                                                 permissions_store.get(), files.permissions_ca);
  if (governance.find("<domain_access_rules>") == std::string::npos) {
    Fail("governance", files.governance, "has no <domain_access_rules> (not a governance file)");
  }
  const std::string permissions = VerifiedContent("permissions", files.permissions,
                                                  permissions_store.get(), files.permissions_ca);
  if (permissions.find("<permissions>") == std::string::npos) {
    Fail("permissions", files.permissions, "has no <permissions> (not a permissions file)");
  }
  CheckPermissionsGrant(files.permissions, permissions, SubjectText(cert.get()), now);
}

std::vector<std::pair<std::string, std::string>> SecurityProperties(const SecurityFiles& f) {
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {auth + "identity_ca", "file://" + f.identity_ca},
      {auth + "identity_certificate", "file://" + f.identity_certificate},
      {auth + "private_key", "file://" + f.private_key},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {access + "permissions_ca", "file://" + f.permissions_ca},
      {access + "governance", "file://" + f.governance},
      {access + "permissions", "file://" + f.permissions},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

void EnableSecurity(const SecurityFiles& files) {
  std::lock_guard<std::mutex> lock(g_security_mutex);
  g_security = files;
}

namespace detail {
std::optional<SecurityFiles> EnabledSecurity() {
  std::lock_guard<std::mutex> lock(g_security_mutex);
  return g_security;
}
}  // namespace detail

}  // namespace stt::dds
