// Inclined planes (the 0° table, 15°, 35°, 55°, 75°, the 90° bracket) and their dated
// characterisations: the vibrometer's phasors and uncertainties per frequency
// (engine::PlaneCharacterisation, METHOD.md §3, §7.1), optionally with the raw LDV records.
// A characterisation is never changed: a bad one is withdrawn with a reason and the plane
// measured again; the current one is the valid one with the latest measured_at.
#pragma once

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/raw_records.hpp>
#include <triaxcal/store/reference_sensors.hpp> // RecordStatus

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

struct Plane {
    std::int64_t id = 0;   ///< set by the store
    std::string code;      ///< unique, e.g. "P35"; engine::PlaneCharacterisation::id
    double tilt_deg = 0.0; ///< 0 to 90
    std::string description;
    bool active = true;
    std::string created_at; ///< set by the store
};

/// The LDV records behind one characterised frequency, along x', y', z' (each optional).
struct CharacterisationRaw {
    std::optional<RawRecord> x;
    std::optional<RawRecord> y;
    std::optional<RawRecord> z;
};

struct PlaneCharacterisationRecord {
    std::int64_t id = 0; ///< set by the store
    std::int64_t plane_id = 0;
    std::string measured_at; ///< when the plane was measured: ISO date or UTC date-time
    std::optional<std::int64_t> operator_id;
    /// The phasors. On write: id must be empty or the plane's code, tilt_deg is ignored (the
    /// plane's is used), a_ref_rms > 0, at least one point, frequencies > 0 and distinct. On
    /// read: id and tilt_deg are the plane's and the points come by increasing frequency.
    engine::PlaneCharacterisation characterisation;
    /// Empty, or one entry per characterisation point (same order).
    std::vector<CharacterisationRaw> raw;
    std::string notes;
    RecordStatus status = RecordStatus::valid; ///< set by the store
    std::string withdrawn_reason;
    std::string created_at; ///< set by the store
};

Result<std::int64_t> insert_plane(Database& db, const Actor& actor, const Plane& plane);
Result<bool> update_plane(Database& db, const Actor& actor, const Plane& plane);
Result<Plane> get_plane(Database& db, std::int64_t id);
Result<std::optional<Plane>> find_plane(Database& db, std::string_view code);
Result<std::vector<Plane>> list_planes(Database& db);

/// Adds a characterisation (one transaction: its points, their raw records, one audit row).
Result<std::int64_t> add_plane_characterisation(Database& db, const Actor& actor,
                                                const PlaneCharacterisationRecord& record);
/// Withdraws a characterisation; Actor::reason is the reason recorded with it.
Result<bool> withdraw_plane_characterisation(Database& db, const Actor& actor,
                                             std::int64_t characterisation_id);
Result<PlaneCharacterisationRecord> get_plane_characterisation(Database& db, std::int64_t id);
/// Newest measured_at first, valid and withdrawn.
Result<std::vector<PlaneCharacterisationRecord>>
list_plane_characterisations(Database& db, std::int64_t plane_id);
Result<std::optional<PlaneCharacterisationRecord>>
current_plane_characterisation(Database& db, std::int64_t plane_id);

struct PlaneStatus {
    Plane plane;
    std::optional<std::int64_t> characterisation_id; ///< the current one
    std::optional<std::string> measured_at;
};
/// Every active plane with the date of its current characterisation (for "old
/// characterisations" lists), planes never characterised first, then oldest first.
Result<std::vector<PlaneStatus>> list_plane_status(Database& db);

} // namespace triaxcal::store
