// The laboratory that owns the database (one per database); its details go on every
// certificate.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <optional>
#include <string>

namespace triaxcal::store {

struct Laboratory {
    std::string name; ///< required
    std::string address;
    std::string accreditation; ///< e.g. "ACCREDIA LAT N° 123"
    std::string contact;
    std::string updated_at; ///< set by the store
};

/// The laboratory, or nothing before it has been entered.
Result<std::optional<Laboratory>> get_laboratory(Database& db);
/// Creates or updates the laboratory (audited with the old and new values).
Result<bool> save_laboratory(Database& db, const Actor& actor, const Laboratory& laboratory);

} // namespace triaxcal::store
