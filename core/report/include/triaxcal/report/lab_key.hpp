// The laboratory's signing identity: a private key and its X.509 certificate, both PEM. The PDF
// certificate (pdf_signature.hpp) and the DCC (xml_signature.hpp) are signed with it. A real
// laboratory installs its own key and certificate; on the simulated default an ECDSA P-256 key
// and a self-signed certificate naming the laboratory are created on first start.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QByteArray>
#include <QByteArrayView>

#include <string>

namespace triaxcal::report {

struct LabKey {
    std::string private_key_pem; ///< PKCS#8 PEM ("-----BEGIN PRIVATE KEY-----")
    std::string certificate_pem; ///< X.509 PEM ("-----BEGIN CERTIFICATE-----")
};

struct LabKeyRequest {
    std::string common_name;  ///< e.g. "TriaxCal demonstration laboratory certificate signing"
    std::string organisation; ///< the laboratory's name
    int valid_days = 3650;
};

/// A new ECDSA P-256 key and a self-signed X.509 v3 certificate for it (SHA-256, digitalSignature
/// and nonRepudiation key usage, random 128-bit serial).
Result<LabKey> create_self_signed_lab_key(const LabKeyRequest& request);

/// Checks that the key and the certificate are readable PEM and belong together; the error
/// says which is wrong.
Result<bool> check_lab_key(const LabKey& key);

/// The certificate's subject in one line ("CN=…, O=…") and its SHA-256 fingerprint (hex), for
/// messages and the certificate's text.
struct CertificateSummary {
    std::string subject;
    std::string issuer;
    std::string fingerprint_sha256;
    std::string not_after; ///< ISO 8601
};
Result<CertificateSummary> summarize_certificate(const std::string& certificate_pem);

/// SHA-256 of `data` as lower-case hex.
std::string sha256_hex(QByteArrayView data);

} // namespace triaxcal::report
