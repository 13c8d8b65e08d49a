// The content-addressed folder of raw records beside the database (docs/database.md).
//
// Every raw record (a reference signal, a MEMS record, an LDV record, a certificate file) is kept
// as `<db>.raw/ab/cdef….bin`, named by the SHA-256 of its bytes (the first two hex digits name the
// subfolder). A file is written once and never changed: put() writes a temporary file in the
// subfolder, fsyncs it, makes it read-only, hard-links it to its final name (which fails rather
// than replace an existing file) and fsyncs the folder, so when put() returns the record is on
// disk under its name. Only then may a database row refer to the hash: a crash at any moment
// leaves at worst a file no row refers to (an orphan, harmless) or a stray temporary file.
// Reading verifies the hash. The class holds only the folder's path; it is cheap to copy and
// safe to use from any thread (each call works on its own files).
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

/// A record's identity: the lowercase hex SHA-256 of its bytes and its size.
struct RawRef {
    std::string sha256;
    std::int64_t size_bytes = 0;
};

enum class RawFileState {
    ok,      ///< present, and its content hashes to its name
    missing, ///< no file under that name
    corrupt, ///< present, but its content hashes to something else (or has another size)
    unreadable,
};

class RawStore {
public:
    /// `root` is the folder, normally Database::path() + ".raw"; created on the first put().
    explicit RawStore(QString root);

    const QString& root() const { return root_; }
    /// root/ab/cdef….bin (whether or not it exists). `sha256` must be a valid hash.
    QString file_path(std::string_view sha256) const;

    /// Stores `data` durably under its hash and returns it. Storing bytes that are already there
    /// verifies the existing file and writes nothing; an existing file whose content does not
    /// match its name is an error (it is never overwritten: `db check` reports it, a backup
    /// restores it).
    Result<RawRef> put(QByteArrayView data) const;

    /// The bytes of a record, verified against the hash (an error names the file and says
    /// whether it is missing or corrupt).
    Result<QByteArray> get(std::string_view sha256) const;

    /// Reads and hashes the file; `expected_size` < 0 skips the size comparison.
    RawFileState verify(std::string_view sha256, std::int64_t expected_size = -1) const;

    /// Hashes of every well-named file in the folder (in no particular order).
    std::vector<std::string> list() const;
    /// Files in the folder that are not well-named records: temporary files left by a write that
    /// was interrupted, or anything else put there by hand. Absolute paths.
    std::vector<QString> stray_files() const;

    /// True for 64 lowercase hex digits.
    static bool is_valid_hash(std::string_view sha256);
    static std::string sha256_hex(QByteArrayView data);

private:
    QString root_;
};

} // namespace triaxcal::store
