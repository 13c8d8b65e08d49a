// Schema step 2: the environmental conditions of a calibration session (ambient temperature,
// relative humidity, air pressure), recorded when it starts and when it ends, or whenever the
// operator reads them. The certificate states them (ISO/IEC 17025 §7.8.4.1: "the conditions
// under which the calibrations were made that have an influence on the measurement results").
// A reading is never changed: a wrong one is followed by a corrected reading with a note.
#include "schema.hpp"

namespace triaxcal::store::detail {

namespace {

constexpr std::string_view v2[] = {
    R"sql(CREATE TABLE session_conditions (
    id INTEGER PRIMARY KEY,
    session_id INTEGER NOT NULL REFERENCES sessions(id),
    stage TEXT NOT NULL CHECK (stage IN ('start', 'during', 'end')),
    temperature_c REAL NOT NULL CHECK (temperature_c BETWEEN -40 AND 80),
    relative_humidity_percent REAL
        CHECK (relative_humidity_percent IS NULL OR relative_humidity_percent BETWEEN 0 AND 100),
    pressure_hpa REAL CHECK (pressure_hpa IS NULL OR pressure_hpa BETWEEN 500 AND 1200),
    notes TEXT NOT NULL DEFAULT '',
    recorded_by INTEGER REFERENCES users(id),
    recorded_at TEXT NOT NULL
) STRICT)sql",
    R"sql(CREATE INDEX session_conditions_by_session ON session_conditions(session_id, id))sql",
    R"sql(CREATE TRIGGER session_conditions_refuse_update BEFORE UPDATE ON session_conditions
BEGIN SELECT RAISE(ABORT, 'an environmental reading is never changed: record a corrected one'); END)sql",
    R"sql(CREATE TRIGGER session_conditions_refuse_delete BEFORE DELETE ON session_conditions
BEGIN SELECT RAISE(ABORT, 'an environmental reading is never deleted: record a corrected one'); END)sql",
};

constexpr std::string_view v2_triggers[] = {
    "session_conditions_refuse_update",
    "session_conditions_refuse_delete",
};

} // namespace

std::span<const std::string_view> schema_v2_statements() {
    return v2;
}
std::span<const std::string_view> schema_v2_triggers() {
    return v2_triggers;
}

} // namespace triaxcal::store::detail
