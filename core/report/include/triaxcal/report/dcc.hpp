// The Digital Calibration Certificate (PTB DCC 3.1.2 with D-SI 2.1.0): the same content as the
// PDF (certificate_content.hpp) as XML, validated against the official XSDs, which are compiled
// into the library (no file or network access is needed to validate). dcc:comment carries
// TriaxCal's triaxcal:certificate (number, content SHA-256) and triaxcal:signature, the empty
// placeholder sign_dcc puts ds:Signature in. DCC 3.1.2's comment wildcard is strict, so these
// foreign elements need a declaration: dcc_extension_schema(), which imports the DCC schema.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/report/certificate_content.hpp>

#include <string>
#include <string_view>

namespace triaxcal::report {

inline constexpr std::string_view dcc_namespace = "https://ptb.de/dcc";
inline constexpr std::string_view si_namespace = "https://ptb.de/si";
inline constexpr std::string_view triaxcal_namespace = "https://triaxcal.example/certificate";

/// The XSD of the TriaxCal elements in dcc:comment. It imports DCC 3.1.2 from its official
/// location https://ptb.de/dcc/v3.1.2/dcc.xsd (which imports D-SI 2.1.0), so a validator given
/// it and a catalog for those two locations validates the whole DCC, signed or not.
std::string_view dcc_extension_schema();

/// The DCC of `content` (UTF-8 XML, unsigned: sign_dcc adds the signature). The element
/// dcc:comment carries an empty placeholder for the signature.
Result<std::string> write_dcc(const CertificateContent& content);

/// Validates `xml` against DCC 3.1.2 / D-SI 2.1.0 and dcc_extension_schema(). The error lists
/// libxml2's messages with their line numbers.
Result<bool> validate_dcc(std::string_view xml);

/// The certificate number and content SHA-256 a DCC states (for verify).
struct DccIdentity {
    std::string number;
    std::string content_sha256;
};
Result<DccIdentity> read_dcc_identity(std::string_view xml);

} // namespace triaxcal::report
