// The physical model of the simulated rig in the frequency domain (docs/simulator.md): the ground
// truth that plane characterisations and calibrations made with the simulated instruments must
// reproduce. The simulator's signals are generated in the time domain from these transfer
// functions (a sum of harmonics, rotated sample by sample); the tests compare what the engine
// measures from those signals with these values.
//
// Conventions: RMS phasors with a cosine phase (engine/types.hpp); "relative" phasors are per
// unit armature acceleration, the acceleration the reference accelerometer sees, with its phase.
#pragma once

#include <triaxcal/engine/types.hpp>
#include <triaxcal/rig/sim/sim_config.hpp>

#include <Eigen/Core>

namespace triaxcal::rig::sim {

/// Armature (vertical) acceleration per drive volt, (m/s²)/V, at frequency f.
Complex exciter_response(const ExciterModel& exciter, double frequency_hz);

/// The exciter's lateral mode frequency with a plane of `plane_mass_kg` on the table.
double lateral_mode_hz(const ExciterModel& exciter, double plane_mass_kg);

/// GROUND TRUTH A'(f)/a_ref: the table-frame acceleration at the MEMS position on `plane`
/// (x', y', z') per unit armature acceleration: (X, Y, 1 + Z) of METHOD.md §3, the exciter's
/// cross-axis and lateral motion plus the plane's bending modes.
Vector3c table_response(const ExciterModel& exciter, const PlaneModel& plane, double frequency_hz);

/// The true complex sensitivity of the reference accelerometer and its conditioner, V/(m/s²).
Complex reference_sensitivity(const ReferenceModel& reference, double frequency_hz);

/// A 2nd-order IIR section y = (b0 + b1 z⁻¹ + b2 z⁻²)/(1 + a1 z⁻¹ + a2 z⁻²) x.
struct Biquad {
    double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
};

/// The MEMS's digital low-pass at its internal rate (oversampling × ODR): a Butterworth section
/// by the bilinear transform, cut-off lowpass_fraction × ODR. It only depends on the ratio, so
/// it moves with the sensor's true ODR. lowpass_fraction 0: the identity.
Biquad mems_lowpass(const MemsModel& mems);

/// Its frequency response at f for a sensor whose true ODR is odr_true_hz: H(e^{i2πf/(L·ODR)}).
Complex mems_lowpass_response(const MemsModel& mems, double frequency_hz, double odr_true_hz);

/// The true ODR for a nominal one: nominal·(1 + odr_error).
double mems_true_odr(const MemsModel& mems, double odr_nominal_hz);

/// LSB per g at a full scale: 32768 / range_g (int16 full scale).
double mems_lsb_per_g(double range_g);

/// The flat sensitivity matrix S = Γ·lsb_per_g/g, LSB/(m/s²).
Eigen::Matrix3d mems_sensitivity(const MemsModel& mems, double lsb_per_g);

/// What the engine's real S at frequency f must come out as: S·|H(f)|. The low-pass's phase is
/// common to the three axes and so part of the unknown MEMS clock phase θ (METHOD.md §5).
Eigen::Matrix3d mems_sensitivity_at(const MemsModel& mems, double lsb_per_g, double frequency_hz,
                                    double odr_true_hz);

/// R_y(α)·R_z(ω)·P, the simulator's own construction (not the engine's), angles in degrees:
/// columns are the sensor's axes in the table frame.
Eigen::Matrix3d sensor_frame(double tilt_deg, double rotation_deg, const Eigen::Matrix3d& axes);

/// Parses a signed permutation "x,-y,-z" (entry j: the nominal axis, with sign, sensor axis j
/// lies along); the simulator's own parser. Nothing when malformed.
std::optional<Eigen::Matrix3d> parse_axes(std::string_view spec);

} // namespace triaxcal::rig::sim
