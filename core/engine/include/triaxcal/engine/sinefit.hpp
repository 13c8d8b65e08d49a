// Sine approximation after IEEE Std 1057 (as in ISO 16063-11 method 3), METHOD.md §4.
//
// fit_sine3: y ≈ A·cos(2πft) + B·sin(2πft) + C at a known frequency, linear least squares.
// fit_sine4: the frequency is a fourth unknown, Gauss-Newton iteration from a start value
//            (e.g. the FFT peak), for signals in a clock that differs from nominal (MEMS ODR).
// t = n / fs, t = 0 at the first sample.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/types.hpp>

#include <cstddef>
#include <span>

namespace triaxcal::engine {

struct SineFit {
    double amplitude_peak = 0.0; ///< √(A² + B²)
    double phase_rad = 0.0;      ///< φ of amplitude·sin(2πft + φ) + offset, in (−π, π]
    double offset = 0.0;         ///< C (gravity on inclined planes shows up here)
    double frequency_hz = 0.0;   ///< the known one (3-parameter) or the fitted one
    double residual_rms = 0.0;   ///< RMS of y − fit
    // Standard uncertainties from the least-squares covariance σ²(JᵀJ)⁻¹, σ² = SSR/(N − p).
    double u_amplitude_peak = 0.0;
    double u_phase_rad = 0.0;
    double u_offset = 0.0;
    double u_frequency_hz = 0.0; ///< 4-parameter fit only
    std::size_t samples = 0;
    int parameters = 3;  ///< 3 or 4
    int iterations = 0;  ///< 4-parameter fit: Gauss-Newton steps taken
    bool converged = true;

    double amplitude_rms() const;
    /// RMS phasor in the engine's cosine convention (types.hpp): amplitude_rms·e^{i(φ − π/2)}.
    Complex phasor_rms() const;
};

struct FitOptions {
    int max_iterations = 50;
    /// Converged when the relative frequency step falls below this.
    double frequency_tolerance = 1e-12;
    /// true: a second pass over the data gives the residual (and so the u) accurately. false:
    /// one pass, residual from Σy² − pᵀ·(Jᵀy), which cancels badly when the residual is below
    /// ~1e-6 of the signal; about twice as fast, for when only the parameters matter.
    bool compute_residual = true;
};

/// 3-parameter fit at known frequency. Errors: fewer than 4 samples, non-finite samples,
/// f not in (0, fs/2), a singular system (record shorter than a fraction of a period).
Result<SineFit> fit_sine3(std::span<const double> y, double sample_rate_hz, double frequency_hz,
                          const FitOptions& options = {});

/// 4-parameter fit started at start_frequency_hz. Fails with a message when it does not
/// converge within the iteration limit or the frequency leaves (0, fs/2).
Result<SineFit> fit_sine4(std::span<const double> y, double sample_rate_hz,
                          double start_frequency_hz, const FitOptions& options = {});

/// Frequency of the largest spectral peak (Hann window, FFTW, interpolated between bins):
/// the start value of a 4-parameter fit when the frequency is not known.
Result<double> estimate_frequency(std::span<const double> y, double sample_rate_hz);

/// The same, searching only the band [low_hz, high_hz] (at least the nearest bin): for a
/// signal whose frequency is roughly known (a MEMS axis at the excitation frequency ± its ODR
/// error) where another component, e.g. a strong harmonic or hum, could be the larger peak.
Result<double> estimate_frequency(std::span<const double> y, double sample_rate_hz,
                                  double low_hz, double high_hz);

} // namespace triaxcal::engine
