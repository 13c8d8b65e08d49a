// The environmental conditions of a calibration session: ambient temperature, relative
// humidity and air pressure as the operator reads them off the laboratory's instruments when
// the session starts, when it ends, and in between if they change. The certificate states
// their range. Readings are append-only (schema v2): a wrong one is followed by a corrected
// reading whose notes say so.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

enum class ConditionsStage { start, during, end };
std::string_view to_string(ConditionsStage stage);
Result<ConditionsStage> parse_conditions_stage(std::string_view text);

struct ConditionsReading {
    std::int64_t id = 0; ///< set by the store
    std::int64_t session_id = 0;
    ConditionsStage stage = ConditionsStage::start;
    double temperature_c = 23.0;                     ///< −40 to 80 °C
    std::optional<double> relative_humidity_percent; ///< 0 to 100 %
    std::optional<double> pressure_hpa;              ///< 500 to 1200 hPa
    std::string notes;
    std::optional<std::int64_t> recorded_by; ///< set by the store: the actor's user
    std::string recorded_at;                 ///< set by the store (UTC)
};

/// Records a reading for a session (audited). Values out of range are refused with the field
/// and its range named.
Result<std::int64_t> record_conditions(Database& db, const Actor& actor,
                                       const ConditionsReading& reading);
/// A session's readings in the order they were recorded.
Result<std::vector<ConditionsReading>> list_conditions(Database& db, std::int64_t session_id);

/// The range a session's readings span, for the certificate ("(23.1 ± 0.4) °C").
struct ConditionsRange {
    int readings = 0;
    double temperature_min_c = 0.0, temperature_max_c = 0.0;
    std::optional<double> humidity_min_percent, humidity_max_percent;
    std::optional<double> pressure_min_hpa, pressure_max_hpa;
};
/// Nothing when the session has no reading.
std::optional<ConditionsRange> conditions_range(const std::vector<ConditionsReading>& readings);

} // namespace triaxcal::store
