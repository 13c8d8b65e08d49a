// The calibration certificate of a session, from draft to issued files (ISO/IEC 17025 §7.8).
//
//   1. prepare_certificate_draft: after the evaluation, the body of the certificate is assembled
//      from the database (laboratory, customer, item, planes and their characterisations,
//      reference and its certificate, conditions, results of the latest revision) plus what only
//      a person can state (date of receipt, condition of the item, deviations, remarks). It is
//      refused while a mandatory item is missing, naming it. The draft keeps the body and its
//      hash, which the signatures bind (review.hpp).
//   2. review.hpp: performed, reviewed, approved.
//   3. issue_certificate: adds the signature manifestations, the authoriser and the date of
//      issue, renders the PDF and the DCC, signs both with the laboratory key, validates the DCC
//      against the official schemas, and issues: the files are kept in the raw folder, the
//      content and every hash in the certificate row, all in one transaction.
//   4. export_certificate writes the files again, byte for byte, whenever asked.
//   5. verify_certificate_file checks a file against its signature and the database.
//
// A correction is a reissue: a new draft that supersedes the issued certificate, with the
// reason; the new certificate says which one it replaces, the old one's record says it was
// superseded (and `verify` of its files says so).
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/report/certificate_content.hpp>
#include <triaxcal/report/lab_key.hpp>
#include <triaxcal/store/certificates.hpp>
#include <triaxcal/store/database.hpp>

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::session {

/// What a person states on the certificate (the rest comes from the records).
struct CertificateDetails {
    std::string received_on;    ///< YYYY-MM-DD: when the item arrived
    std::string item_condition; ///< its condition on receipt
    /// Deviations from the method, additions or exclusions, beyond those found in the records
    /// (frequencies of the plan that were not evaluated are added automatically).
    std::vector<std::string> deviations;
    std::string remarks;
    std::string place; ///< empty: "At the laboratory, <its address>"
};

/// The details a draft states (to edit them again), or defaults for a session without draft.
Result<CertificateDetails> certificate_details(store::Database& db, std::int64_t session_id);

/// The body of the session's certificate from the records and `details` (number and reissue
/// fields as given); not checked for completeness.
Result<report::CertificateContent> certificate_body(store::Database& db, std::int64_t session_id,
                                                    const CertificateDetails& details);

struct DraftRequest {
    std::int64_t session_id = 0;
    CertificateDetails details;
    /// A reissue: the issued certificate this one corrects, and why. Required when the session
    /// already has an issued certificate.
    std::optional<std::int64_t> supersedes_id;
    std::string reissue_reason;
};

/// Creates the session's certificate draft, or replaces it (keeping its number): the session
/// must be completed and evaluated and the body complete. Only an active operator (the
/// session's), metrologist or administrator `by_user_id` may. Returns the draft.
Result<store::Certificate> prepare_certificate_draft(store::Database& db, std::int64_t by_user_id,
                                                     const DraftRequest& request);

/// The content of a certificate row (a draft's body, an issued certificate's whole content).
Result<report::CertificateContent> stored_content(const store::Certificate& certificate);

/// The draft as a PDF for review (with a "draft" watermark, unsigned).
Result<QByteArray> draft_pdf(store::Database& db, std::int64_t session_id);

struct IssuedFiles {
    store::Certificate certificate; ///< as issued
    QByteArray pdf;
    QByteArray xml;
};

/// Issues the session's approved draft (see the top of this file). Only an active metrologist
/// `by_user_id` may. The error names what is missing or failed (an item of the certificate, a
/// signature, the schema validation, the key).
Result<IssuedFiles> issue_certificate(store::Database& db, std::int64_t by_user_id,
                                      std::int64_t session_id, const report::LabKey& key);

/// Writes `dir`/`base`.pdf and `dir`/`base`.xml of an issued certificate from the raw folder.
Result<bool> export_certificate(store::Database& db, const store::Certificate& certificate,
                                const QString& dir,
                                const QString& base = QStringLiteral("certificate"));

enum class FileKind { pdf, dcc };

struct VerifyReport {
    FileKind kind = FileKind::pdf;
    std::string number;
    store::CertificateStatus status = store::CertificateStatus::issued;
    std::string issued_at;
    std::string content_sha256;
    std::string signer_subject;
    std::string superseded_by;         ///< the certificate that replaced it, when superseded
    bool intact = false;               ///< signature valid, file and content as recorded, lab's key
    bool earlier_key = false;          ///< signed with a key the laboratory has since replaced
    std::vector<std::string> problems; ///< what is wrong, each naming what to do
};

/// Checks a certificate file: its signature (PDF: CMS over the whole file; DCC: XML-DSig and the
/// schemas), that the signer is the laboratory's certificate, that the database issued exactly
/// this file, and that the stored content still hashes to what the file states. A superseded
/// certificate is intact but reported with its successor.
Result<VerifyReport> verify_certificate_file(store::Database& db, const QByteArray& bytes);

} // namespace triaxcal::session
