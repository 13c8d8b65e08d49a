// The review screen's worker jobs (review_jobs.hpp).
#include "review_jobs.hpp"

#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/raw_records.hpp>

#include <QFile>

namespace triaxcal::ui::review_jobs {

namespace {

/// Runs `f` over a connection of this thread's own.
template <class T, class F> Result<T> on_own_connection(const QString& path, F f) {
    store::DatabaseOptions options;
    options.create = false;
    auto db = store::Database::open(path, options);
    if (!db) {
        return db.error();
    }
    return f(*db);
}

} // namespace

Result<QByteArray> prepare_draft(const QString& db_path, std::int64_t by_user_id,
                                 const session::DraftRequest& request) {
    return on_own_connection<QByteArray>(db_path, [&](store::Database& db) -> Result<QByteArray> {
        auto draft = session::prepare_certificate_draft(db, by_user_id, request);
        if (!draft) {
            return draft.error();
        }
        return session::draft_pdf(db, request.session_id);
    });
}

Result<QByteArray> draft_pdf(const QString& db_path, std::int64_t session_id) {
    return on_own_connection<QByteArray>(
        db_path, [&](store::Database& db) { return session::draft_pdf(db, session_id); });
}

Result<QByteArray> issued_pdf(const QString& db_path, const store::Certificate& issued) {
    if (!issued.pdf_sha256) {
        return make_error("certificate " + issued.number + " has no PDF");
    }
    return on_own_connection<QByteArray>(db_path, [&](store::Database& db) {
        return store::read_raw_record(db, *issued.pdf_sha256);
    });
}

Result<session::IssuedFiles> issue(const QString& db_path, std::int64_t by_user_id,
                                   std::int64_t session_id) {
    return on_own_connection<session::IssuedFiles>(
        db_path, [&](store::Database& db) -> Result<session::IssuedFiles> {
            auto key = session::laboratory_key(db);
            if (!key) {
                return make_error("the certificate cannot be signed: " + key.error().message);
            }
            return session::issue_certificate(db, by_user_id, session_id, *key);
        });
}

Result<bool> save_files(const QString& db_path, const store::Certificate& issued,
                        const QString& folder, const QString& base) {
    return on_own_connection<bool>(db_path, [&](store::Database& db) {
        return session::export_certificate(db, issued, folder, base);
    });
}

Result<session::VerifyReport> verify_file(const QString& db_path, const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return make_error("cannot read " + path.toStdString() + ": " +
                          file.errorString().toStdString());
    }
    const QByteArray bytes = file.readAll();
    return on_own_connection<session::VerifyReport>(
        db_path, [&](store::Database& db) { return session::verify_certificate_file(db, bytes); });
}

} // namespace triaxcal::ui::review_jobs
