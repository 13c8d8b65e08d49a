// Raw records as rows: the metadata of a file in the raw folder (raw_store.hpp), registered in
// the same transaction as the row that refers to it (a point, a plane characterisation).
//
// Order of a write, and why a crash cannot leave a row pointing at a missing file:
//   1. store_raw_record() writes the file durably (fsync'd, renamed into place) and returns it;
//   2. the repository write (e.g. insert_point) registers it in raw_records and refers to it,
//      in one transaction, after checking the file is there.
// A crash after 1 leaves an orphan file (harmless, `db check` lists it); a crash during 2
// leaves nothing of the transaction.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <QByteArray>
#include <QByteArrayView>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace triaxcal::store {

struct RawRecord {
    std::string sha256; ///< lowercase hex; the file's name
    std::int64_t size_bytes = 0;
    /// What the bytes are, e.g. "float64le" (a reference signal in volts), "int16le" (MEMS
    /// x, y, z interleaved, FORMATS.md §4), "wav", "pdf", "dcc-xml".
    std::string format;
    /// How to read them: e.g. {"sample_rate_hz": 50000, "channels": 1} or {"odr_hz": 6660}.
    std::string meta_json = "{}";
    std::string created_at; ///< set by the store when registered
};

/// Writes the file durably (step 1 above); the record is not registered until a write refers
/// to it. Storing bytes already stored is cheap (the file is verified, not rewritten).
Result<RawRecord> store_raw_record(Database& db, QByteArrayView bytes, std::string format,
                                   std::string meta_json = "{}");

/// The registered record with that hash, or nothing.
Result<std::optional<RawRecord>> get_raw_record(Database& db, std::string_view sha256);
/// The bytes of a registered record, verified against its hash.
Result<QByteArray> read_raw_record(Database& db, std::string_view sha256);

namespace detail {
/// Step 2 (inside the caller's transaction): checks the file is in place with the right size
/// and inserts the row unless it exists (the same bytes may back several rows).
Result<bool> register_raw_record(Database& db, const RawRecord& record, std::string_view what);
} // namespace detail

} // namespace triaxcal::store
