// The calibration certificate as a PDF (A4, vector graphics): the items of ISO/IEC 17025:2017
// §7.8.2.1 and §7.8.4.1 (certificate_content.hpp), the results table per frequency (main
// sensitivities with U and k, transverse sensitivities in %), plots of the main and transverse
// sensitivities against frequency drawn as vectors, the signature manifestations, and a QR code
// with the certificate number and the SHA-256 of its content. Every page carries the number and
// "Page x of y"; the last page says the certificate ends there.
//
// Needs a QGuiApplication (fonts); works on the offscreen platform.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/report/certificate_content.hpp>

#include <QByteArray>

#include <string>

namespace triaxcal::report {

struct PdfOptions {
    /// Printed across every page when the content is a draft for review (not issued).
    std::string watermark; ///< e.g. "DRAFT - not valid as a certificate"
    /// The creation date written in the PDF's information dictionary (ISO 8601 UTC); empty: the
    /// content's issued_on. Fixed so that the same content gives the same bytes.
    std::string creation_time_utc;
};

/// The text the QR code carries: "TriaxCal certificate <number> sha256:<content_sha256>".
std::string qr_payload(const CertificateContent& content);

/// Renders `content` to an unsigned PDF (sign it with sign_pdf). An error names what could not
/// be drawn.
Result<QByteArray> render_certificate_pdf(const CertificateContent& content,
                                          const PdfOptions& options = {});

} // namespace triaxcal::report
