// What a calibration or a plane characterisation will measure (METHOD.md §7): the positions
// (plane, rotation ω, axis permutation), the frequencies, the target level and the record and
// retry rules. Stored as JSON with each session, so a resumed session measures exactly what was
// planned.
#pragma once

#include <triaxcal/engine/quality.hpp>
#include <triaxcal/engine/result.hpp>

#include <QJsonObject>
#include <QString>

#include <string>
#include <vector>

namespace triaxcal::session {

struct PlannedPosition {
    std::string plane_id;       ///< "P35"
    double tilt_deg = 0.0;      ///< nominal α of the plane
    double rotation_deg = 0.0;  ///< ω
    std::string axes = "x,y,z"; ///< signed permutation of the sensor axes

    /// "P35_r45", the name the budget and the result use.
    std::string id() const;
};

struct MeasurementRules {
    double target_a_ref_rms = 10.0; ///< m/s² (lowered where the exciter's stroke forbids it)
    double level_tolerance = 0.02;  ///< the amplitude loop's ±2 %
    int max_level_tries = 8;        ///< drive adjustments before giving up
    double settle_s = 0.2;          ///< wait after a drive change before a level check
    double level_check_s = 0.2;     ///< length of a level-check record
    double record_s = 1.0;          ///< at least this long …
    double min_periods = 10.0;      ///< … and at least this many periods of the frequency
    int max_attempts = 3;           ///< records per point before it is given up as rejected
    engine::QualityLimits limits;

    double record_seconds(double frequency_hz) const;
};

struct CalibrationPlan {
    std::vector<PlannedPosition> positions;
    std::vector<double> frequencies_hz;
    MeasurementRules rules;

    std::size_t point_count() const { return positions.size() * frequencies_hz.size(); }
};

/// The 1/3-octave (ISO 266 R10) frequencies from 5 Hz to 3150 Hz.
std::vector<double> third_octave_frequencies(double from_hz = 5.0, double to_hz = 3150.0);

/// The default plan: P00, P15, P35, P55, P75 and P90; ω = 0° and 45° on the inclined
/// planes, 0° on the table and the bracket; the 1/3-octave frequencies 5 Hz-3150 Hz.
CalibrationPlan default_calibration_plan();

/// A plane characterisation: aim along x', y', z' and sweep.
struct CharacterisationPlan {
    std::string plane_id;
    double tilt_deg = 0.0;
    std::vector<double> frequencies_hz;
    MeasurementRules rules;
};

QJsonObject to_json(const CalibrationPlan& plan);
/// Errors name the field (e.g. "plan.positions[2].rotation_deg") and what was expected.
Result<CalibrationPlan> calibration_plan_from_json(const QJsonObject& json,
                                                   const QString& source = QStringLiteral("plan"));

/// A plan that cannot determine the matrix (METHOD.md §5) is refused before anything is
/// measured, with the engine's message naming the missing orientation.
Result<bool> check_plan(const CalibrationPlan& plan);

} // namespace triaxcal::session
