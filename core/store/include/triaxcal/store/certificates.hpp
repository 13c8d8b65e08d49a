// Certificates and electronic signatures.
//
// A certificate is created as a draft for a session's result revision, gets its files' hashes
// (the PDF and the DCC XML, which may themselves be kept in the raw folder), and is issued. An
// issued certificate never changes (a trigger refuses it) except to become superseded, which
// happens only when a certificate that supersedes it is issued: a correction is a reissue.
//
// A signature records who signed (id, printed name and role at the time), when, and what it
// means (performed, reviewed, approved), bound by content_sha256 to what was signed (e.g. the
// hash of the result revision); signatures are append-only. Who may sign what is decided by the
// workflow layer, not here.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/users.hpp>

#include <QByteArray>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

enum class CertificateStatus { draft, issued, superseded };
std::string_view to_string(CertificateStatus status);

struct Certificate {
    std::int64_t id = 0; ///< set by the store
    std::string number;  ///< unique, as printed
    std::int64_t session_id = 0;
    int result_revision = 1;
    CertificateStatus status = CertificateStatus::draft; ///< set by the store
    std::optional<std::int64_t> supersedes_id; ///< the issued certificate this one corrects
    std::string reissue_reason;                ///< required with supersedes_id
    std::optional<std::string> pdf_sha256;
    std::optional<std::string> xml_sha256;
    std::optional<std::string> issued_at;  ///< set by the store
    std::optional<std::int64_t> issued_by; ///< set by issue_certificate
    std::string created_at;                ///< set by the store
    /// The canonical JSON of what the certificate says (report::content_json; for a draft, the
    /// body under review) and its SHA-256; required to issue (schema v3).
    std::string content_json = "{}";
    std::optional<std::string> content_sha256;
    /// What a person stated for it (session::CertificateDetails as JSON).
    std::string details_json = "{}";
};

/// Creates a draft (status, issued_* are ignored). The result revision must exist.
Result<std::int64_t> create_certificate(Database& db, const Actor& actor, const Certificate& draft);
/// Sets the files' hashes of a draft.
Result<bool> set_certificate_files(Database& db, const Actor& actor, std::int64_t certificate_id,
                                   const std::optional<std::string>& pdf_sha256,
                                   const std::optional<std::string>& xml_sha256);
/// Sets the content of a draft (what reviewers see and sign) and the details it was made from,
/// audited.
Result<bool> set_certificate_content(Database& db, const Actor& actor, std::int64_t certificate_id,
                                     std::string_view content_json, std::string_view content_sha256,
                                     std::string_view details_json = "{}");

/// What an issued certificate is: its final content and its two files, kept as raw records.
struct IssuedCertificate {
    std::string content_json;   ///< report::content_json of the issued content
    std::string content_sha256; ///< its hash, as the files state it
    QByteArray pdf;             ///< the signed PDF
    QByteArray xml;             ///< the signed DCC
    std::string issued_at;      ///< as the files state it (UTC ISO 8601); empty: now
};
/// Issues a draft in one transaction: stores both files durably in the raw folder (raw records
/// "pdf" and "dcc-xml"), sets the content, the files' hashes, issued_at and issued_by, and marks
/// the certificate it supersedes as superseded. A crash leaves either the draft or the issued
/// certificate with both its files.
Result<bool> issue_certificate(Database& db, const Actor& actor, std::int64_t certificate_id,
                               std::int64_t issued_by, const IssuedCertificate& issued);

/// Deletes a draft (an issued certificate is never deleted).
Result<bool> delete_draft_certificate(Database& db, const Actor& actor,
                                      std::int64_t certificate_id);

Result<Certificate> get_certificate(Database& db, std::int64_t id);
Result<std::optional<Certificate>> find_certificate(Database& db, std::string_view number);
/// The certificate whose PDF or XML has this hash (for `verify FILE`).
Result<std::optional<Certificate>> find_certificate_by_file(Database& db, std::string_view sha256);
Result<std::vector<Certificate>> list_certificates(Database& db, std::int64_t session_id);

enum class SignatureMeaning { performed, reviewed, approved };
std::string_view to_string(SignatureMeaning meaning);
Result<SignatureMeaning> parse_signature_meaning(std::string_view text);

struct Signature {
    std::int64_t id = 0; ///< set by the store
    std::int64_t session_id = 0;
    std::int64_t signer_id = 0;
    std::string signer_name; ///< set by the store: the signer's full name (or username) now
    Role signer_role = Role::operator_; ///< set by the store: the signer's role now
    SignatureMeaning meaning = SignatureMeaning::performed;
    std::string signed_at;      ///< set by the store
    std::string content_sha256; ///< what was signed
    std::string comment;
};

/// Records a signature by an active user. Returns the id.
Result<std::int64_t> add_signature(Database& db, const Actor& actor, const Signature& signature);
/// In signing order.
Result<std::vector<Signature>> list_signatures(Database& db, std::int64_t session_id);

} // namespace triaxcal::store
