// Reference accelerometers and their dated calibrations (the certificate's sensitivity table
// per frequency, FORMATS.md §8 `triaxcal-reference/1`, with its calibration and due dates).
// A calibration is never changed: a wrong one is withdrawn with a reason and the corrected one
// entered; the current calibration of a sensor is its valid one with the latest calibrated_on.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::store {

struct ReferenceSensor {
    std::int64_t id = 0; ///< set by the store
    std::string manufacturer;
    std::string model;  ///< required
    std::string serial; ///< required; (model, serial) is unique
    bool active = true;
    std::string created_at; ///< set by the store
};

struct ReferenceCalibrationPoint {
    double frequency_hz = 0.0;          ///< > 0, unique within a calibration
    double sensitivity_v_per_ms2 = 0.0; ///< > 0
    double phase_deg = 0.0;
    double U_rel_percent = 0.0; ///< >= 0, expanded
    double k = 2.0;             ///< > 0
};

enum class RecordStatus { valid, withdrawn };

struct ReferenceCalibration {
    std::int64_t id = 0; ///< set by the store
    std::int64_t sensor_id = 0;
    std::string certificate_number;
    std::string calibrated_by;                     ///< the laboratory that calibrated the reference
    std::string calibrated_on;                     ///< YYYY-MM-DD
    std::string due_on;                            ///< YYYY-MM-DD, not before calibrated_on
    std::vector<ReferenceCalibrationPoint> points; ///< at least one; read back by frequency
    RecordStatus status = RecordStatus::valid;     ///< set by the store
    std::string withdrawn_reason;
    std::string created_at; ///< set by the store
};

Result<std::int64_t> insert_reference_sensor(Database& db, const Actor& actor,
                                             const ReferenceSensor& sensor);
Result<bool> update_reference_sensor(Database& db, const Actor& actor,
                                     const ReferenceSensor& sensor);
Result<ReferenceSensor> get_reference_sensor(Database& db, std::int64_t id);
Result<std::vector<ReferenceSensor>> list_reference_sensors(Database& db);

/// Adds a calibration with its table (one transaction, one audit row naming every point).
Result<std::int64_t> add_reference_calibration(Database& db, const Actor& actor,
                                               const ReferenceCalibration& calibration);
/// Withdraws a calibration; Actor::reason is the reason recorded with it.
Result<bool> withdraw_reference_calibration(Database& db, const Actor& actor,
                                            std::int64_t calibration_id);
Result<ReferenceCalibration> get_reference_calibration(Database& db, std::int64_t id);
/// Valid and withdrawn ones, newest calibrated_on first.
Result<std::vector<ReferenceCalibration>> list_reference_calibrations(Database& db,
                                                                      std::int64_t sensor_id);
/// The current calibration, or nothing when the sensor has no valid one.
Result<std::optional<ReferenceCalibration>> current_reference_calibration(Database& db,
                                                                          std::int64_t sensor_id);

struct ReferenceDue {
    ReferenceSensor sensor;
    std::optional<std::int64_t> calibration_id; ///< the current calibration
    std::optional<std::string> due_on;
    std::optional<int> days_left; ///< due_on − today; negative: overdue
};
/// Active sensors whose current calibration is due within `within_days` of `today`
/// (YYYY-MM-DD), overdue, or missing; soonest first, missing ones first of all.
Result<std::vector<ReferenceDue>> list_reference_sensors_due(Database& db, const std::string& today,
                                                             int within_days);

} // namespace triaxcal::store
