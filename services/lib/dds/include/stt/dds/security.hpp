// DDS-Security of the stack (Fast DDS builtin plugins PKI-DH, Access-Permissions, AES-GCM-GMAC):
// where a process finds its files in a --secure DIR (deploy/security/make-keys.sh writes that
// layout), the checks that run before any DDS entity exists, and the participant properties.
//
// Fast DDS itself only says "could not create participant" for a bad file; CheckSecurityFiles
// names the file and what is wrong with it, so a deployment error is a configuration error
// (exit 2) with a readable message instead of a DDS fault.
#pragma once

#include <ctime>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stt/dds/participant.hpp"

namespace stt::dds {

// A missing, unreadable, expired, unsigned or mismatched security file. Nothing was created.
class SecurityError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

struct SecurityFiles {
  std::string identity_ca;           // DIR/ca.pem: CA of the identity certificates
  std::string permissions_ca;        // DIR/ca.pem: CA that signs governance and permissions
  std::string governance;            // DIR/governance.p7s (S/MIME, signed by permissions_ca)
  std::string identity_certificate;  // DIR/<node>/cert.pem (signed by identity_ca)
  std::string private_key;           // DIR/<node>/key.pem (owner-only, matches the certificate)
  std::string permissions;           // DIR/<node>/permissions.p7s (signed, grants this subject)
};

// The files of process `node` in `dir` (the make-keys.sh layout); no file is opened.
SecurityFiles SecurityFilesFor(const std::string& dir, const std::string& node);

// Checks, in this order, and throws SecurityError naming the file and the fault:
// every file exists and is a regular readable file; the private key is not readable by group or
// others; both CAs and the certificate parse and are valid at `now` (not before notBefore, not
// after notAfter); the certificate chains to the identity CA; the private key matches the
// certificate; governance and permissions are S/MIME documents signed by the permissions CA; the
// permissions document has a grant whose subject_name equals the certificate's subject and whose
// validity contains `now`.
void CheckSecurityFiles(const SecurityFiles& files, std::time_t now);

// The DDS-Security properties of the participant (dds.sec.*, values as file:// URIs of absolute
// paths).
std::vector<std::pair<std::string, std::string>> SecurityProperties(const SecurityFiles& files);

// Every Participant created after this call carries SecurityProperties(files). Process-wide like
// the loaded XML profiles (call once, before the first Participant, after CheckSecurityFiles).
void EnableSecurity(const SecurityFiles& files);

namespace detail {
// The files EnableSecurity was given (nullopt: plain DDS); read by the Participant constructor.
std::optional<SecurityFiles> EnabledSecurity();
}  // namespace detail

}  // namespace stt::dds
