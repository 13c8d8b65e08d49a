// Quality figures of a record (METHOD.md §4): distortion and noise from an FFTW spectrum,
// clipping, amplitude stability, and the gate that rejects a record with its reason.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/sinefit.hpp>

#include <array>
#include <optional>
#include <span>
#include <string>

namespace triaxcal::engine {

struct DistortionFigures {
    double thd_percent = 0.0; ///< √(Σ_{h=2..10} A_h²) / A_1, harmonics below Nyquist only
    double snr_db = 0.0;      ///< fundamental power over noise power (harmonics excluded)
    std::array<double, 9> harmonic_relative{}; ///< A_h / A_1 for h = 2..10 (0 above Nyquist)
};

/// THD and SNR of a record of a sine at frequency_hz, from a Blackman-Harris-windowed FFTW
/// spectrum (valid for non-coherent record lengths).
Result<DistortionFigures> analyse_distortion(std::span<const double> y, double sample_rate_hz,
                                             double frequency_hz);

struct QualityFigures {
    double residual_rms = 0.0;
    double thd_percent = 0.0;
    double snr_db = 0.0;
    bool clipped = false;
    std::size_t clipped_samples = 0;
    /// Largest deviation of a segment's fitted amplitude from the whole record's, in %.
    double amplitude_variation_percent = 0.0;
    std::size_t gaps = 0; ///< missing samples reported by the acquisition
};

struct QualityLimits {
    double max_thd_percent = 5.0;
    double min_snr_db = 30.0;
    double max_amplitude_variation_percent = 1.0;
    double clip_fraction = 0.995; ///< a sample within 0.5 % of full scale counts as clipped
    int stability_segments = 8;
};

/// Clipped samples: |y| ≥ clip_fraction·full_scale (full scale in the record's units).
std::size_t count_clipped(std::span<const double> y, double full_scale, double clip_fraction);

/// Largest relative deviation (%) of the amplitude fitted on each of `segments` equal parts
/// from the whole-record amplitude: an amplitude that had not settled shows here.
Result<double> amplitude_variation_percent(std::span<const double> y, double sample_rate_hz,
                                           double frequency_hz, int segments);

/// All figures of a record whose fit is already known. full_scale: omit when unknown.
Result<QualityFigures> assess_record(std::span<const double> y, double sample_rate_hz,
                                     const SineFit& fit, std::optional<double> full_scale,
                                     const QualityLimits& limits = {});

/// The reason a record fails its limits (first failing figure named with value and limit),
/// or nothing when it passes.
std::optional<std::string> rejection_reason(const QualityFigures& figures,
                                            const QualityLimits& limits);

} // namespace triaxcal::engine
