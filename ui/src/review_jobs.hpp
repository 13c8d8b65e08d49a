// What the review screen (review_page.hpp) runs on worker threads: each call opens a database
// connection of its own on the calling thread (database.hpp: a Database belongs to the thread
// that opened it) and does one slow thing of session/certificate_issue.hpp, assembling or
// rendering a PDF, issuing, exporting, verifying. No widget, no GUI state: the results go back
// to the screen by value.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/session/certificate_issue.hpp>
#include <triaxcal/store/certificates.hpp>

#include <QByteArray>
#include <QString>

#include <cstdint>

namespace triaxcal::ui::review_jobs {

/// Prepares (or replaces) the session's certificate draft by `by_user_id`, then renders it.
Result<QByteArray> prepare_draft(const QString& db_path, std::int64_t by_user_id,
                                 const session::DraftRequest& request);
/// The session's draft as a PDF with its watermark.
Result<QByteArray> draft_pdf(const QString& db_path, std::int64_t session_id);
/// An issued certificate's signed PDF, as kept in the raw folder.
Result<QByteArray> issued_pdf(const QString& db_path, const store::Certificate& issued);
/// Issues the session's approved draft by `by_user_id` with the laboratory's key.
Result<session::IssuedFiles> issue(const QString& db_path, std::int64_t by_user_id,
                                   std::int64_t session_id);
/// Writes `folder`/`base`.pdf and .xml of an issued certificate.
Result<bool> save_files(const QString& db_path, const store::Certificate& issued,
                        const QString& folder, const QString& base);
/// Reads the file at `path` and checks it (verify_certificate_file).
Result<session::VerifyReport> verify_file(const QString& db_path, const QString& path);

} // namespace triaxcal::ui::review_jobs
