// Quality figures of a record (METHOD.md §4): distortion and noise from an FFTW spectrum,
// clipping, amplitude stability, and the gate that rejects a record with its reason.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/engine/sinefit.hpp>

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::engine {

enum class SpectrumWindow {
    hann,            ///< peak finding (estimate_frequency)
    blackman_harris, ///< 4-term, −92 dB side lobes, main lobe ±4 bins: distortion and noise
};

/// One-sided DFT (bins 0..N/2, spacing fs/N) of the windowed record, through FFTW. The
/// window-weighted mean is removed first, so an offset (gravity) leaks into no bin. Not
/// normalised: |X_k|² of a tone summed over its main lobe is (A/2)²·N·Σw². Also usable for
/// plotting a record's spectrum.
std::vector<Complex> windowed_spectrum(std::span<const double> y, SpectrumWindow window);

/// The FFT length used for a record of n samples: n itself unless n has a prime factor above
/// 1000 (a prime length makes FFTW 4-8× slower), then the largest length ≤ n with no prime
/// factor above 13. Spectral figures use the record's first fft_length(N) samples: all, or
/// fewer by under 2 % (N ≥ 10^3), under 0.6 % (N ≥ 10^5).
std::size_t fft_length(std::size_t n);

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
