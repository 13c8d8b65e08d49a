// Raw records as rows (raw_records.hpp).
#include "json_codec.hpp"
#include "sql.hpp"

#include <triaxcal/store/raw_records.hpp>

#include <QFileInfo>

namespace triaxcal::store {

using namespace detail;

Result<RawRecord> store_raw_record(Database& db, QByteArrayView bytes, std::string format,
                                   std::string meta_json) {
    if (format.empty()) {
        return make_error("storing a raw record: no format given (e.g. \"int16le\")");
    }
    auto meta = parse_json_object(meta_json, "storing a raw record: meta_json");
    if (!meta) {
        return meta.error();
    }
    auto ref = db.raw().put(bytes);
    if (!ref) {
        return ref.error();
    }
    return RawRecord{ref->sha256, ref->size_bytes, std::move(format), compact_json(*meta), {}};
}

Result<std::optional<RawRecord>> get_raw_record(Database& db, std::string_view sha256) {
    auto q = run(db, "reading raw record " + std::string(sha256),
                 QStringLiteral("SELECT sha256, size_bytes, format, meta_json, created_at "
                                "FROM raw_records WHERE sha256 = ?"),
                 {var(sha256)});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return std::optional<RawRecord>{};
    }
    return std::optional<RawRecord>{RawRecord{str(q->value(0)), q->value(1).toLongLong(),
                                              str(q->value(2)), str(q->value(3)),
                                              str(q->value(4))}};
}

Result<QByteArray> read_raw_record(Database& db, std::string_view sha256) {
    auto record = get_raw_record(db, sha256);
    if (!record) {
        return record.error();
    }
    if (!*record) {
        return make_error("raw record " + std::string(sha256) + " is not in database " +
                          db.path().toStdString());
    }
    return db.raw().get(sha256);
}

namespace detail {

Result<bool> register_raw_record(Database& db, const RawRecord& record, std::string_view what) {
    const std::string w = std::string(what) + ": raw record " + record.sha256;
    if (!RawStore::is_valid_hash(record.sha256)) {
        return make_error(std::string(what) + ": '" + record.sha256 +
                          "' is not a SHA-256 (64 lowercase hex digits)");
    }
    if (record.format.empty()) {
        return make_error(w + " has no format");
    }
    // The file must be in place before any row refers to it (raw_records.hpp). A full hash
    // would read every record twice; its size and name are checked here, its content by
    // db check.
    const QFileInfo file(db.raw().file_path(record.sha256));
    if (!file.exists()) {
        return make_error(w + " is not in the raw folder (" + file.filePath().toStdString() +
                          "): store it with store_raw_record() before referring to it");
    }
    if (file.size() != record.size_bytes) {
        return make_error(w + " has " + std::to_string(file.size()) + " bytes in the raw folder, " +
                          std::to_string(record.size_bytes) + " were declared");
    }
    auto meta = parse_json_object(record.meta_json, w + " meta_json");
    if (!meta) {
        return meta.error();
    }
    auto q =
        run(db, w,
            QStringLiteral("INSERT INTO raw_records (sha256, size_bytes, format, meta_json, "
                           "created_at) VALUES (?, ?, ?, ?, ?) ON CONFLICT (sha256) DO NOTHING"),
            {var(record.sha256), var(record.size_bytes), var(record.format),
             var(compact_json(*meta)), var(db.now())});
    return q ? Result<bool>(true) : Result<bool>(q.error());
}

} // namespace detail

} // namespace triaxcal::store
