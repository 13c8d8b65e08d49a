// From one point's records to the inputs of the calibration model (METHOD.md §4, §7): the
// reference channel to a_ref, the MEMS axes to output phasors, the vibrometer channel to a
// plane phasor, each with its quality figures and, when a record fails a limit, the reason it
// is rejected. Used alike by the sequencer on live records and by `analyze` on a recorded run,
// so both evaluate a record the same way.
//
// Which limits apply to which record:
//  - reference: overload and clipping, THD, SNR, amplitude stability (the amplitude loop must
//    have settled before the record);
//  - MEMS: gaps (a record with missing samples is never used as if whole), clipping on any
//    axis, and SNR, THD and stability of the largest axis only. The other axes carry the small
//    transverse and cross-axis outputs that §5 solves for: their SNR is low by nature and their
//    noise is in the fit's uncertainty, not a reason to reject;
//  - vibrometer: overload and clipping only; along x' and y' the spurious motion may be 0.1 %
//    of a_ref, so its SNR is low by nature and goes into the phasor's uncertainty.
#pragma once

#include <triaxcal/engine/calibration.hpp>
#include <triaxcal/engine/quality.hpp>
#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/signals.hpp>
#include <triaxcal/engine/sinefit.hpp>

#include <array>
#include <optional>
#include <span>
#include <string>

namespace triaxcal::engine {

/// The reference accelerometer's channel of one record.
struct ReferenceRecord {
    std::span<const double> volts;
    double sample_rate_hz = 0.0;
    double sensitivity_v_per_ms2 = 0.0; ///< S_ref at the frequency (its certificate table)
    double phase_deg = 0.0;             ///< the sensor's phase at the frequency (certificate)
    std::optional<double> range_v;      ///< DAQ range ±V, for clipping
    bool overload = false;              ///< the DAQ flagged the channel
};

struct ReferenceAnalysis {
    SineFit fit;
    QualityFigures quality;
    double a_ref_rms = 0.0;      ///< m/s²
    double u_a_ref_rel = 0.0;    ///< relative standard u of a_ref from the fit
    Complex acceleration;        ///< RMS phasor of the table's vertical acceleration, m/s²,
                                 ///< phase at the record's first sample, sensor phase removed
    std::optional<std::string> rejection;
};

Result<ReferenceAnalysis> analyse_reference(const ReferenceRecord& record, double frequency_hz,
                                            const QualityLimits& limits = {});

/// The three MEMS axes of one record, in LSB.
struct MemsAxesRecord {
    std::span<const double> x;
    std::span<const double> y;
    std::span<const double> z;
    double odr_nominal_hz = 0.0;
    std::optional<double> full_scale_lsb; ///< for clipping
    std::size_t missing_samples = 0;      ///< in gaps; > 0 rejects the record
    std::optional<std::string> fault;     ///< the record ended early (e.g. the board went silent)
};

/// Where the MEMS was for a position record.
struct PositionSpec {
    std::string plane_id;
    double rotation_deg = 0.0;
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    std::string id; ///< optional budget name
};

struct PositionAnalysis {
    PositionMeasurement measurement; ///< the calibration model's input
    ReferenceAnalysis reference;
    MemsPhasors mems;
    std::array<QualityFigures, 3> mems_quality;
    int main_axis = 0; ///< the axis with the largest output
    std::optional<std::string> rejection; ///< the first reason, reference first
};

/// An error means the records cannot be evaluated at all (too short, not finite, a fit that
/// does not converge); a record that evaluates but fails a limit has `rejection` set.
Result<PositionAnalysis> analyse_position(const ReferenceRecord& reference,
                                          const MemsAxesRecord& mems, double frequency_hz,
                                          const PositionSpec& position,
                                          const QualityLimits& limits = {});

/// The vibrometer's channel of one plane-characterisation record.
struct VibrometerRecord {
    std::span<const double> volts;
    double sample_rate_hz = 0.0;
    double scale_mps_per_v = 0.0;
    double decoder_delay_s = 0.0;
    std::optional<double> range_v;
    bool overload = false;
};

struct PlaneAxisAnalysis {
    ReferenceAnalysis reference;
    SineFit fit;
    QualityFigures quality;
    Complex relative;         ///< acceleration along the aimed axis / a_ref phasor
    double u_amplitude_ms2 = 0.0; ///< standard u of |relative|·a_ref, m/s²
    double u_phase_deg = 0.0;
    std::optional<std::string> rejection;
};

/// Uncertainty floors of a plane phasor: what the fit does not see (beam alignment, vibrometer
/// calibration). METHOD.md §6 defaults: 0.0025/√3 m/s² and 2°; combined in quadrature with the
/// fit's own u.
struct PlaneUncertaintyFloor {
    double amplitude_ms2 = 0.0025 / 1.7320508075688772;
    double phase_deg = 2.0;
};

Result<PlaneAxisAnalysis> analyse_plane_axis(const ReferenceRecord& reference,
                                             const VibrometerRecord& vibrometer,
                                             double frequency_hz, const QualityLimits& limits = {},
                                             const PlaneUncertaintyFloor& floor = {});

} // namespace triaxcal::engine
