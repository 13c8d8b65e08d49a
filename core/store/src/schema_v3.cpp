// Schema step 3: what an issued certificate said. A certificate row now keeps its content (the
// canonical JSON of report::CertificateContent that its PDF and DCC render), that content's
// SHA-256, which the QR code and the files carry, and the details a person stated for it (date
// of receipt, condition of the item, deviations, remarks) to edit a draft again. Its PDF and DCC are raw records (the raw folder
// keeps them, registered in raw_records), so an issued certificate can always be exported again
// byte for byte. The immutability trigger is recreated to cover the new columns.
#include "schema.hpp"

namespace triaxcal::store::detail {

namespace {

constexpr std::string_view v3[] = {
    R"sql(ALTER TABLE certificates ADD COLUMN content_json TEXT NOT NULL DEFAULT '{}'
    CHECK (json_valid(content_json)))sql",
    R"sql(ALTER TABLE certificates ADD COLUMN content_sha256 TEXT
    CHECK (content_sha256 IS NULL OR length(content_sha256) = 64))sql",
    R"sql(ALTER TABLE certificates ADD COLUMN details_json TEXT NOT NULL DEFAULT '{}'
    CHECK (json_valid(details_json)))sql",
    R"sql(DROP TRIGGER certificates_issued_immutable)sql",
    R"sql(CREATE TRIGGER certificates_issued_immutable BEFORE UPDATE ON certificates
WHEN OLD.status <> 'draft' AND NOT (
          OLD.status = 'issued' AND NEW.status = 'superseded'
          AND NEW.id IS OLD.id AND NEW.number IS OLD.number AND NEW.session_id IS OLD.session_id
          AND NEW.result_revision IS OLD.result_revision
          AND NEW.supersedes_id IS OLD.supersedes_id AND NEW.reissue_reason IS OLD.reissue_reason
          AND NEW.pdf_sha256 IS OLD.pdf_sha256 AND NEW.xml_sha256 IS OLD.xml_sha256
          AND NEW.issued_at IS OLD.issued_at AND NEW.issued_by IS OLD.issued_by
          AND NEW.created_at IS OLD.created_at
          AND NEW.content_json IS OLD.content_json AND NEW.content_sha256 IS OLD.content_sha256
          AND NEW.details_json IS OLD.details_json)
BEGIN SELECT RAISE(ABORT, 'an issued certificate is never changed: a correction is a new certificate that supersedes it'); END)sql",
    // An issued certificate states its content: it cannot be issued without it.
    R"sql(CREATE TRIGGER certificates_issued_with_content BEFORE UPDATE ON certificates
WHEN OLD.status = 'draft' AND NEW.status = 'issued'
     AND (NEW.content_sha256 IS NULL OR NEW.content_json = '{}')
BEGIN SELECT RAISE(ABORT, 'a certificate is issued with its content and its hash'); END)sql",
};

constexpr std::string_view v3_triggers[] = {
    "certificates_issued_with_content",
};

} // namespace

std::span<const std::string_view> schema_v3_statements() { return v3; }
std::span<const std::string_view> schema_v3_triggers() { return v3_triggers; }

} // namespace triaxcal::store::detail
