// The DCC's enveloped XML signature (XML-DSig via xmlsec with OpenSSL): ECDSA-SHA256 or
// RSA-SHA256 by the laboratory key, exclusive canonicalisation, the X.509 certificate in
// ds:KeyInfo. DCC 3.1.2 has no signature element, so ds:Signature sits inside dcc:comment, which
// admits foreign elements; the signed document stays schema-valid. The reference URI is "" with
// the enveloped-signature transform: the whole document is signed.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/report/lab_key.hpp>

#include <string>
#include <string_view>

namespace triaxcal::report {

/// `xml` (from write_dcc) signed. Errors name what failed (the key, the placeholder, xmlsec).
Result<std::string> sign_dcc(std::string_view xml, const LabKey& key);

struct XmlSignatureCheck {
    std::string signer_subject;
    std::string certificate_pem; ///< the certificate in ds:KeyInfo
};

/// Verifies the signature with the certificate in KeyInfo: any changed byte of the signed
/// content, a missing or second signature, or a bad signature value is an error saying so.
/// Trust in the certificate is the caller's business.
Result<XmlSignatureCheck> verify_dcc_signature(std::string_view xml);

} // namespace triaxcal::report
