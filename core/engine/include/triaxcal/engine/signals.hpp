// From fitted signals to phasors (METHOD.md §4): vibrometer velocity to acceleration with the
// decoder delay removed, and the three MEMS axis phasors in the MEMS's own clock.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/sinefit.hpp>
#include <triaxcal/engine/types.hpp>

#include <array>
#include <span>

namespace triaxcal::engine {

/// Acceleration phasor from a measured LDV velocity phasor: ×i·2πf (amplitude ×2πf, phase
/// +90°), then the decoder's time delay τ (which shows as −360°·f·τ) is removed.
Complex velocity_to_acceleration(Complex velocity, double frequency_hz, double decoder_delay_s);

struct MemsPhasors {
    Vector3c outputs_rms;          ///< o_k, RMS LSB, phases in the MEMS clock (cosine convention)
    Eigen::Vector3d u_outputs_rms; ///< standard u of |o_k| from the fits, LSB
    Eigen::Vector3d u_phase_rad;   ///< standard u of arg o_k from the fits
    Eigen::Vector3d offsets;       ///< C of each axis (gravity), LSB
    double frequency_in_mems_clock_hz = 0.0; ///< f_fit, in the nominal-ODR time base
    double odr_measured_hz = 0.0;            ///< nominal ODR · f_exc / f_fit
    double u_odr_measured_hz = 0.0;          ///< from the 4-parameter fit's u(f_fit)
    std::array<SineFit, 3> fits;             ///< 3-parameter fits at f_fit, axes x, y, z
    int frequency_axis = 0;                  ///< 0, 1, 2: the axis that got the 4-parameter fit
    SineFit frequency_fit;                   ///< that 4-parameter fit
};

/// Fits the three MEMS axes at one excitation frequency. The axis with the largest output gets a
/// 4-parameter fit (its clock's frequency), then all three a 3-parameter fit at that frequency,
/// so their relative phases share one time base. Samples are in LSB; t = n / odr_nominal_hz.
Result<MemsPhasors> mems_axis_phasors(std::span<const double> x, std::span<const double> y,
                                      std::span<const double> z, double odr_nominal_hz,
                                      double excitation_hz, const FitOptions& options = {});

} // namespace triaxcal::engine
