// The PDF certificate's electronic signature: an incremental update that adds a signature field
// whose /Contents is a detached CMS (PKCS#7) signature, by the laboratory key, over every byte of
// the file but the /Contents value (/ByteRange), with /SubFilter /adbe.pkcs7.detached (ISO
// 32000-1 §12.8, PAdES-B-B compatible), readable by any PDF reader and by poppler's `pdfsig`.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/report/lab_key.hpp>

#include <QByteArray>

#include <string>

namespace triaxcal::report {

struct PdfSignatureOptions {
    std::string signer_name; ///< /Name
    std::string reason;      ///< /Reason, e.g. "Calibration certificate TXC-2026-0001 issued"
    std::string location;    ///< /Location, the laboratory's place
    std::string signing_time_utc; ///< /M, ISO 8601 UTC ("2026-12-18T10:00:00Z")
};

/// `pdf` (a complete PDF as QPdfWriter writes it) with the signature appended. Errors name what
/// could not be read in the PDF or the key.
Result<QByteArray> sign_pdf(const QByteArray& pdf, const LabKey& key,
                            const PdfSignatureOptions& options);

struct PdfSignatureCheck {
    std::string signer_subject;     ///< of the certificate in the CMS
    std::string certificate_pem;    ///< the signer's certificate, as embedded
    std::string signing_time_utc;   ///< /M
    bool covers_whole_file = false; ///< the /ByteRange spans the file except /Contents
};

/// Verifies the last signature of `pdf`: the CMS signature is valid over the /ByteRange and the
/// byte range covers the whole file (nothing appended after signing). Any failure is an error
/// that says what is wrong ("the PDF has no signature", "the signed bytes were changed", …).
/// Trust in the certificate is the caller's business (compare it with the laboratory's).
Result<PdfSignatureCheck> verify_pdf_signature(const QByteArray& pdf);

} // namespace triaxcal::report
