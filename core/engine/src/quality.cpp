// Quality figures of a record (METHOD.md §4): FFTW spectra, THD and SNR, clipping, amplitude
// stability, and the gate that names why a record is rejected.
#include <triaxcal/engine/quality.hpp>
#include "text.hpp"

#include <fftw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <numbers>

namespace triaxcal::engine {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

/// Half-width of the 4-term Blackman-Harris main lobe, in bins.
constexpr double lobe_half_width = 4.0;

std::string fmt(const char* format, double value) {
    return detail::format_printf(format, value);
}

/// The FFTW planner (plan creation and destruction) is not thread-safe, while fftw_execute on
/// distinct plans is; records are evaluated on worker threads, so every planner call of the
/// engine goes through this one lock. A function-local static is the narrowest way to share it.
std::mutex& fftw_planner_mutex() {
    static std::mutex m;
    return m;
}

struct FftwFree {
    void operator()(void* p) const { fftw_free(p); }
};

double window_value(SpectrumWindow window, double c) {
    // c = cos x; cos 2x and cos 3x by Chebyshev's recurrence, one cos per sample.
    switch (window) {
    case SpectrumWindow::hann:
        return 0.5 - 0.5 * c;
    case SpectrumWindow::blackman_harris:
        return 0.35875 - 0.48829 * c + 0.14128 * (2.0 * c * c - 1.0) -
               0.01168 * c * (4.0 * c * c - 3.0);
    }
    return 1.0;
}

/// Periodic (DFT-even) window of length n, so its main-lobe zeros fall exactly on whole bins;
/// symmetric, w[i] = w[n − i], so only half is computed.
void fill_window(double* w, std::size_t n, SpectrumWindow window) {
    for (std::size_t i = 0; i <= n / 2; ++i) {
        const double c = std::cos(two_pi * static_cast<double>(i) / static_cast<double>(n));
        w[i] = window_value(window, c);
        if (i > 0) {
            w[n - i] = w[i];
        }
    }
}

} // namespace

std::size_t fft_length(std::size_t n) {
    // FFTW is fast for lengths whose prime factors are small or moderate; a large prime factor
    // (e.g. a prime record length) costs 4-8×. Only then the record is shortened, to the
    // largest 13-smooth length (FFTW has codelets up to 13), which such lengths are dense in.
    std::size_t largest_factor = 1;
    std::size_t rest = n;
    for (std::size_t p = 2; p * p <= rest; ++p) {
        while (rest % p == 0) {
            rest /= p;
            largest_factor = p;
        }
    }
    largest_factor = std::max(largest_factor, rest);
    if (n < 2 || largest_factor <= 1000) {
        return n;
    }
    std::size_t best = 1;
    const auto search = [&](auto&& self, std::size_t value, std::size_t prime_index) -> void {
        constexpr std::array<std::size_t, 6> primes{2, 3, 5, 7, 11, 13};
        best = std::max(best, value);
        for (std::size_t i = prime_index; i < primes.size(); ++i) {
            if (value <= n / primes[i]) {
                self(self, value * primes[i], i);
            }
        }
    };
    search(search, 1, 0);
    return best;
}

std::vector<Complex> windowed_spectrum(std::span<const double> y, SpectrumWindow window) {
    const std::size_t n = y.size();
    if (n == 0) {
        return {};
    }
    std::unique_ptr<double, FftwFree> in(static_cast<double*>(fftw_malloc(sizeof(double) * n)));
    std::unique_ptr<fftw_complex, FftwFree> out(
        static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (n / 2 + 1))));
    fftw_plan plan = nullptr;
    {
        const std::lock_guard lock(fftw_planner_mutex());
        // FFTW_ESTIMATE: no trial transforms, so planning is quick and leaves `in` alone.
        plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in.get(), out.get(), FFTW_ESTIMATE);
    }
    fill_window(in.get(), n, window);
    double sum_w = 0.0;
    double sum_wy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        sum_w += in.get()[i];
        sum_wy += in.get()[i] * y[i];
    }
    const double mean = sum_w > 0.0 ? sum_wy / sum_w : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        in.get()[i] *= y[i] - mean;
    }
    fftw_execute(plan);
    {
        const std::lock_guard lock(fftw_planner_mutex());
        fftw_destroy_plan(plan);
    }
    std::vector<Complex> spectrum(n / 2 + 1);
    for (std::size_t k = 0; k < spectrum.size(); ++k) {
        spectrum[k] = Complex(out.get()[k][0], out.get()[k][1]);
    }
    return spectrum;
}

Result<DistortionFigures> analyse_distortion(std::span<const double> y, double sample_rate_hz,
                                             double frequency_hz) {
    constexpr const char* what = "distortion analysis";
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (!std::isfinite(y[i])) {
            return make_error(std::string(what) + ": sample " + std::to_string(i) +
                              " is not a finite number (NaN or infinity); remove or repair it");
        }
    }
    // A smooth length keeps FFTW fast (a prime length is ~10× slower); the dropped tail is at
    // most a fraction of a percent of the record.
    y = y.first(fft_length(y.size()));
    const std::size_t n = y.size();
    if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) {
        return make_error(std::string(what) + ": the sample rate " + fmt("%g", sample_rate_hz) +
                          " Hz is not a positive number");
    }
    if (!(frequency_hz > 0.0 && frequency_hz < sample_rate_hz / 2.0)) {
        return make_error(std::string(what) + ": the frequency " + fmt("%g", frequency_hz) +
                          " Hz is not between 0 and the Nyquist frequency " +
                          fmt("%g", sample_rate_hz / 2.0) + " Hz");
    }
    // The fundamental's lobe must clear the DC lobe: at least 2·4 periods in the record.
    const double x1 = frequency_hz * static_cast<double>(n) / sample_rate_hz;
    if (x1 < 2.0 * lobe_half_width) {
        return make_error(std::string(what) + ": the record holds " + fmt("%.3g", x1) +
                          " periods of " + fmt("%g", frequency_hz) +
                          " Hz; at least 8 are needed to separate it from the offset");
    }
    const std::vector<Complex> x = windowed_spectrum(y, SpectrumWindow::blackman_harris);
    // Bins 1..N/2−1 each stand for a positive and a negative frequency; the Nyquist bin is left
    // out so every bin used has the same noise expectation σ²·Σw².
    const std::size_t top = x.size() - 1;
    std::vector<char> excluded(x.size(), 0);
    const auto lobe = [&](double centre, auto&& visit) {
        const double lo = std::max(1.0, std::floor(centre - lobe_half_width) + 1.0);
        const double hi = std::min(static_cast<double>(top) - 1.0,
                                   std::ceil(centre + lobe_half_width) - 1.0);
        for (double k = lo; k <= hi; k += 1.0) {
            visit(static_cast<std::size_t>(k));
        }
    };
    for (std::size_t k = 0; k < std::min<std::size_t>(4, x.size()); ++k) {
        excluded[k] = 1; // DC lobe (the mean is removed, slow drift is not)
    }
    const auto nd = static_cast<double>(n);
    std::array<double, 11> power{}; // lobe power of h = 1..10
    std::array<double, 11> lobe_bins{};
    for (int h = 1; h <= 10; ++h) {
        double centre = x1 * h;
        const bool below_nyquist = centre < nd / 2.0;
        // A harmonic above Nyquist still appears, aliased; keep it out of the noise.
        centre = std::fmod(centre, nd);
        if (centre > nd / 2.0) {
            centre = nd - centre;
        }
        lobe(centre, [&](std::size_t k) {
            excluded[k] = 1;
            if (below_nyquist) {
                power[h] += std::norm(x[k]);
                lobe_bins[h] += 1.0;
            }
        });
    }
    double noise_sum = 0.0;
    double noise_bins = 0.0;
    for (std::size_t k = 1; k < top; ++k) {
        if (excluded[k] == 0) {
            noise_sum += std::norm(x[k]);
            noise_bins += 1.0;
        }
    }
    if (noise_bins < 8.0) {
        return make_error(std::string(what) + ": the record (" + std::to_string(n) +
                          " samples) leaves too few spectral bins to estimate the noise; "
                          "record longer");
    }
    const double noise_per_bin = noise_sum / noise_bins;
    // Each lobe also holds noise; removing it keeps THD unbiased when harmonics are near the
    // noise floor.
    const auto tone = [&](int h) { return std::max(0.0, power[h] - lobe_bins[h] * noise_per_bin); };
    const double p1 = tone(1);
    if (!(p1 > 0.0)) {
        return make_error(std::string(what) + ": no component at " + fmt("%g", frequency_hz) +
                          " Hz above the noise; check the frequency");
    }
    DistortionFigures out;
    double harmonic_sum = 0.0;
    for (int h = 2; h <= 10; ++h) {
        const double ph = tone(h);
        harmonic_sum += ph;
        out.harmonic_relative[h - 2] = std::sqrt(ph / p1);
    }
    out.thd_percent = 100.0 * std::sqrt(harmonic_sum / p1);
    // Tone power (A/2)²·N·Σw² over noise σ²·Σw² per bin: SNR = (A²/2)/σ² = 2·P1/(N·noise).
    // The noise of the excluded bins is accounted for by using the per-bin mean for all of them.
    const double noise_floor = std::max(noise_per_bin, p1 * 1e-30);
    out.snr_db = 10.0 * std::log10(2.0 * p1 / (nd * noise_floor));
    return out;
}

std::size_t count_clipped(std::span<const double> y, double full_scale, double clip_fraction) {
    const double limit = clip_fraction * std::abs(full_scale);
    return static_cast<std::size_t>(
        std::count_if(y.begin(), y.end(), [limit](double v) { return std::abs(v) >= limit; }));
}

Result<double> amplitude_variation_percent(std::span<const double> y, double sample_rate_hz,
                                           double frequency_hz, int segments) {
    if (segments < 1) {
        return make_error("amplitude stability: the number of segments must be at least 1, got " +
                          std::to_string(segments));
    }
    FitOptions quick;
    quick.compute_residual = false; // amplitudes only
    const auto whole = fit_sine3(y, sample_rate_hz, frequency_hz, quick);
    if (!whole) {
        return make_error("amplitude stability: " + whole.error().message);
    }
    if (!(whole->amplitude_peak > 0.0)) {
        return make_error("amplitude stability: the record has no sine at " +
                          fmt("%g", frequency_hz) + " Hz");
    }
    const std::size_t n = y.size();
    const auto parts = static_cast<std::size_t>(segments);
    double worst = 0.0;
    for (std::size_t i = 0; i < parts; ++i) {
        const std::size_t begin = i * n / parts;
        const std::size_t end = (i + 1) * n / parts;
        const auto part = fit_sine3(y.subspan(begin, end - begin), sample_rate_hz, frequency_hz,
                                    quick);
        if (!part) {
            return make_error("amplitude stability: segment " + std::to_string(i + 1) + " of " +
                              std::to_string(parts) + ": " + part.error().message +
                              " (use fewer segments or a longer record)");
        }
        worst = std::max(worst, std::abs(part->amplitude_peak / whole->amplitude_peak - 1.0));
    }
    return 100.0 * worst;
}

Result<QualityFigures> assess_record(std::span<const double> y, double sample_rate_hz,
                                     const SineFit& fit, std::optional<double> full_scale,
                                     const QualityLimits& limits) {
    QualityFigures q;
    q.residual_rms = fit.residual_rms;
    const auto distortion = analyse_distortion(y, sample_rate_hz, fit.frequency_hz);
    if (!distortion) {
        return distortion.error();
    }
    q.thd_percent = distortion->thd_percent;
    q.snr_db = distortion->snr_db;
    if (full_scale) {
        if (!(*full_scale > 0.0)) {
            return make_error("record quality: the full scale " + fmt("%g", *full_scale) +
                              " is not a positive number");
        }
        q.clipped_samples = count_clipped(y, *full_scale, limits.clip_fraction);
        q.clipped = q.clipped_samples > 0;
    }
    const auto variation = amplitude_variation_percent(y, sample_rate_hz, fit.frequency_hz,
                                                       limits.stability_segments);
    if (!variation) {
        return variation.error();
    }
    q.amplitude_variation_percent = *variation;
    return q;
}

std::optional<std::string> rejection_reason(const QualityFigures& figures,
                                            const QualityLimits& limits) {
    if (figures.gaps > 0) {
        return std::to_string(figures.gaps) +
               " samples are missing from the record (acquisition gaps break its time base)";
    }
    if (figures.clipped) {
        return std::to_string(figures.clipped_samples) + " samples are clipped (within " +
               fmt("%.3g", 100.0 * (1.0 - limits.clip_fraction)) +
               " % of full scale); reduce the amplitude or raise the range";
    }
    if (!std::isfinite(figures.thd_percent) || figures.thd_percent > limits.max_thd_percent) {
        return "THD " + fmt("%.3g", figures.thd_percent) + " % exceeds the " +
               fmt("%g", limits.max_thd_percent) + " % limit";
    }
    if (!std::isfinite(figures.snr_db) || figures.snr_db < limits.min_snr_db) {
        return "SNR " + fmt("%.3g", figures.snr_db) + " dB is below the " +
               fmt("%g", limits.min_snr_db) + " dB limit";
    }
    if (!std::isfinite(figures.amplitude_variation_percent) ||
        figures.amplitude_variation_percent > limits.max_amplitude_variation_percent) {
        return "amplitude variation " + fmt("%.3g", figures.amplitude_variation_percent) +
               " % over the record exceeds the " +
               fmt("%g", limits.max_amplitude_variation_percent) +
               " % limit (the amplitude had not settled)";
    }
    return std::nullopt;
}

} // namespace triaxcal::engine
