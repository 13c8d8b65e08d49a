// The configuration of the simulated rig (METHOD.md §1; docs/simulator.md): every physical
// parameter of the exciter, the planes, the reference accelerometer and its certificate, the DAQ,
// the vibrometer and the MEMS device under test, the ground truth the tests compare against, and
// the faults to inject. A plain value: default_sim_config(seed) draws the random parts (ODR error,
// transverse sensitivities, certificate and tilt errors) from the seed, and the JSON form lets a
// rig configuration stored in the database hold it.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/types.hpp>
#include <triaxcal/rig/instruments.hpp>

#include <Eigen/Core>
#include <QJsonObject>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::rig::sim {

/// Shaker and amplifier: drive volts → armature acceleration, its lateral mode and distortion.
/// Horizontal quantities are in the shaker's own frame (x_s, y_s); a plane's azimuth turns them
/// into the plane's x', y'.
struct ExciterModel {
    std::string identity = "TriaxCal simulated exciter (air-bearing shaker, SIM-AB1)";
    ExciterLimits limits{5.0, 3200.0, 2.5, 50.0, 0.05}; ///< 3.2 kHz: above the plan's 3150 Hz
    double gain_ms2_per_v = 20.0; ///< mid-band armature acceleration per drive volt (RMS/RMS)
    double suspension_hz = 2.0;   ///< 2nd-order high-pass of the suspension
    double suspension_q = 0.7;
    double coil_rolloff_hz = 6000.0;  ///< 1st-order roll-off of the coil and amplifier
    double armature_mode_hz = 9000.0; ///< axial mode: the table top vs the reference inside
    double armature_participation = 0.01;
    double lateral_mode_hz = 88.0; ///< unloaded; loading by a plane lowers it
    double lateral_q = 8.0;
    double lateral_coupling = 0.002;     ///< horizontal/vertical above the lateral mode
    double lateral_direction_deg = 20.0; ///< direction of the lateral motion from x_s
    double armature_mass_kg = 1.2;
    Complex cross_axis_x{0.0008, 0.0006}; ///< guidance error, frequency independent (rel.)
    Complex cross_axis_y{0.0004, -0.0005};
    Complex distortion_h2{0.0035, 0.002}; ///< 2nd and 3rd harmonic of the armature acceleration
    Complex distortion_h3{0.001, -0.0017};
    double settle_time_constant_s = 0.02; ///< the amplitude settles with this after a change
};

/// A bending mode of a plane, as seen at the MEMS position: under base excitation the point
/// moves relative to the base by participation · f²/(f_n² − f² + i·f·f_n/Q) per unit armature
/// acceleration (zero at low frequency, where the plane is rigid; −i·Q·p at f_n).
struct PlaneMode {
    double frequency_hz = 0.0;
    double q = 20.0;
    Eigen::Vector3d participation = Eigen::Vector3d::Zero(); ///< along x', y', z'
};

struct PlaneModel {
    std::string id;              ///< "P00" (the bare table; "table" is accepted too) … "P90"
    double tilt_deg = 0.0;       ///< nominal α, what the operator declares
    double tilt_error_deg = 0.0; ///< true α − nominal α (machining), ground truth
    double mass_kg = 0.0;        ///< loads the exciter's lateral mode
    double azimuth_deg = 0.0;    ///< angle of the plane's x' from the shaker's x_s
    std::vector<PlaneMode> modes;
};

/// One line of the reference accelerometer's calibration certificate (FORMATS.md §8).
struct CertificateRow {
    double frequency_hz = 0.0;
    double sensitivity_v_per_ms2 = 0.0;
    double phase_deg = 0.0;
    double u_rel_percent = 0.3; ///< expanded
    double k = 2.0;
};

struct ReferenceCertificate {
    std::string model;
    std::string serial;
    std::string calibrated = "2026-03-01";
    std::string due = "2027-03-01";
    std::vector<CertificateRow> rows; ///< ascending frequency

    /// Sensitivity at f (linear in magnitude and phase between rows); nothing outside the table.
    std::optional<Complex> sensitivity_at(double frequency_hz) const;
    /// The certificate as a `triaxcal-reference/1` CSV file (FORMATS.md §8).
    std::string to_csv() const;
};

/// The reference accelerometer inside the armature and its conditioner.
struct ReferenceModel {
    std::string model = "SIM-REF 8305";
    std::string serial = "SR-0001";
    double sensitivity_v_per_ms2 = 0.01002; ///< at mid band, conditioner output
    double highpass_hz = 0.1;               ///< 1st-order coupling high-pass of the conditioner
    double resonance_hz = 48000.0;          ///< mounted resonance of the piezo element
    double resonance_q = 30.0;
    ReferenceCertificate certificate; ///< what the lab has; differs from the truth by its error
};

struct DaqModel {
    std::string identity = "TriaxCal simulated DAQ (24 bit, 2 channels, SIM-4431)";
    std::vector<double> sample_rates_hz{12800.0, 25600.0, 50000.0, 51200.0};
    std::vector<double> ranges_v{0.316, 1.0, 3.16, 10.0};
    int resolution_bits = 24;
    double noise_floor_v = 1e-6;                      ///< RMS input noise …
    double noise_range_fraction = 5e-7;               ///< … plus this fraction of the range
    double sample_rate_hz = 50000.0;                  ///< at power on
    std::vector<double> channel_ranges_v{10.0, 10.0}; ///< reference, vibrometer at power on
};

struct VibrometerRangeModel {
    double scale_mps_per_v = 0.0;
    double max_velocity_mps = 0.0; ///< the decoder output saturates at max/scale volts
    double noise_mps_rms = 0.0;    ///< velocity noise in the DAQ's band
};

struct VibrometerModel {
    std::string identity = "TriaxCal simulated vibrometer (SIM-LDV 505, velocity decoder)";
    std::vector<VibrometerRangeModel> ranges{
        {0.002, 0.02, 0.5e-6}, {0.01, 0.1, 2e-6}, {0.05, 0.5, 1e-5}, {0.2, 2.0, 4e-5}};
    std::size_t range_index = 2; ///< at power on
    double decoder_delay_s = 12.6e-6;
};

/// The MEMS device under test: the ground truth the calibration must find.
struct MemsModel {
    MemsIdentity identity{"TriaxCal", "SIM-MEMS6 (simulated)", "SIM-00000000", "txb-sim 1.0"};
    std::vector<double> ranges_g{2.0, 4.0, 8.0, 16.0}; ///< full scale = 32768 LSB
    std::vector<double> odrs_hz{208.125, 416.25, 832.5, 1665.0, 3330.0, 6660.0};
    double range_g = 4.0;   ///< at power on
    double odr_hz = 6660.0; ///< at power on
    /// Dimensionless gain matrix Γ: S = Γ·(lsb_per_g / g) LSB/(m/s²); rows are output axes.
    Eigen::Matrix3d gain = Eigen::Matrix3d::Identity();
    Eigen::Vector3d bias_g = Eigen::Vector3d::Zero(); ///< zero-g offsets
    double odr_error = 0.0;         ///< true ODR = nominal·(1 + odr_error), |.| ≤ 0.02
    double lowpass_fraction = 0.25; ///< 2nd-order Butterworth cut-off at this × ODR; 0 = none
    int oversampling = 4;           ///< internal rate = oversampling × ODR, then decimated
    double noise_ug_per_rthz = 80.0;
    double sample_offset_s = 0.0; ///< first sample of the sensor's grid after power on
    double mcu_clock_ppm = 30.0;  ///< the board's microsecond counter runs fast by this
    std::uint32_t tick_offset_us = 0;
    int frame_samples = 32; ///< samples per frame of the simulated board
};

/// Faults on demand. Times are the rig's world time in seconds (SimulatedRig::now()).
struct SimFaults {
    double frame_drop_probability = 0.0;    ///< per frame: a gap
    double frame_corrupt_probability = 0.0; ///< per frame: a CRC error and a gap
    std::optional<double> stall_at_s;       ///< the board stops sending …
    double stall_duration_s = 3.0;          ///< … for this long
    std::optional<double> disconnect_at_s;  ///< the board's port disappears
    double reference_gain = 1.0;            ///< conditioner gain error; e.g. 100 overloads the DAQ
    double amplitude_modulation = 0.0; ///< relative depth of an armature amplitude that wanders
    double amplitude_modulation_period_s = 5.0;
};

struct SimConfig {
    std::uint64_t seed = 1;
    bool realtime = false; ///< false: as fast as the CPU allows, on a virtual clock
    ExciterModel exciter;
    std::vector<PlaneModel> planes;
    ReferenceModel reference;
    DaqModel daq;
    VibrometerModel vibrometer;
    MemsModel mems;
    SimFaults faults;
    MountingState mounting{"P00", 0.0, 0.0, "x,y,z", true}; ///< at power on
};

/// A realistic bench: the six planes P00 (the bare table), P15, P35, P55, P75 and P90 (the
/// bracket) with their bending modes, a sensor near 8192 LSB/g at ±4 g with 0.5-3 % transverse
/// terms; the seed draws the ODR error (±2 %), S, bias, tilt and certificate errors.
SimConfig default_sim_config(std::uint64_t seed);

/// The certificate a calibration lab would issue for this reference model: the true sensitivity
/// at the ISO 266 frequencies 5 Hz-3.15 kHz, off by a random error of `error_fraction` of its
/// standard uncertainty (drawn from `seed`).
ReferenceCertificate make_certificate(const ReferenceModel& model, std::uint64_t seed,
                                      double u_rel_percent = 0.3, double error_fraction = 0.5);

/// Checks every field (ranges, positive rates, a gain matrix that can be inverted, planes with
/// unique ids, a mounting on a known plane); the error names the field and what to fix.
Result<bool> validate(const SimConfig& config);

/// Looks a plane up by id ("table" finds the 0° plane); nullptr when unknown.
const PlaneModel* find_plane(const SimConfig& config, std::string_view id);

QJsonObject to_json(const SimConfig& config);
/// Reads what to_json writes. Fields left out take the values of default_sim_config(seed); a
/// field of the wrong type is an error naming its path (e.g. "mems.gain[1][2]").
Result<SimConfig> sim_config_from_json(const QJsonObject& json);

} // namespace triaxcal::rig::sim
