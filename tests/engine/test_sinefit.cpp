// Sine approximation (METHOD.md §4, IEEE 1057): the EXAMPLES.md case, non-coherent records,
// offsets, noise statistics against the reported u, and failures reported as errors. Test
// signals are generated here with std::sin, independently of the fit's table scheme.
#include <triaxcal/engine/sinefit.hpp>

#include "near.hpp"

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::engine;

namespace {

constexpr double pi = std::numbers::pi;

struct Tone {
    double amplitude = 1.0;
    double phase = 0.0; // of sin(2πft + φ)
    double offset = 0.0;
};

/// y = A·sin(2πft + φ) + C (+ harmonics A_h·sin(h·2πft + φ_h)), t = n/fs.
std::vector<double> make_signal(std::size_t n, double fs, double f, const Tone& tone,
                                const std::vector<std::pair<int, double>>& harmonics = {}) {
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / fs;
        double v = tone.amplitude * std::sin(2.0 * pi * f * t + tone.phase) + tone.offset;
        for (const auto& [h, a] : harmonics) {
            v += a * tone.amplitude * std::sin(2.0 * pi * h * f * t + 0.7 * h);
        }
        y[i] = v;
    }
    return y;
}

double wrap(double angle) { return std::remainder(angle, 2.0 * pi); }

struct Scatter {
    double mean = 0.0;
    double sd = 0.0;
};

Scatter scatter(const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) {
        m += x;
    }
    m /= static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v) {
        ss += (x - m) * (x - m);
    }
    return {m, std::sqrt(ss / static_cast<double>(v.size() - 1))};
}

} // namespace

class TestSineFit : public QObject {
    Q_OBJECT

private slots:
    void examples_md_case();
    void noise_free_records_data();
    void noise_free_records();
    void without_residual_pass();
    void noise_statistics_data();
    void noise_statistics();
    void four_parameter_recovers_offset_frequency_data();
    void four_parameter_recovers_offset_frequency();
    void failures_are_errors_data();
    void failures_are_errors();
    void estimate_frequency_finds_the_peak_data();
    void estimate_frequency_finds_the_peak();
    void estimate_frequency_in_band();
};

// EXAMPLES.md "Sine approximation": y = 2·sin(2π·100·t + 1) + 0.2, fs = 10 kHz, N = 10 000.
void TestSineFit::examples_md_case() {
    const auto y = make_signal(10000, 10000.0, 100.0, {2.0, 1.0, 0.2});
    const auto fit = fit_sine3(y, 10000.0, 100.0);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.error().message.c_str());
    TC_COMPARE_REL(fit->amplitude_peak, 2.0, 1e-9);
    TC_COMPARE_REL(fit->amplitude_rms(), std::sqrt(2.0), 1e-9);
    TC_COMPARE_REL(fit->amplitude_rms(), 1.414214, 5e-7); // the rounded value EXAMPLES.md prints
    TC_COMPARE_REL(rad_to_deg(fit->phase_rad), 57.295780, 1e-8);
    TC_COMPARE_REL(rad_to_deg(fit->phase_rad), 180.0 / pi, 1e-9);
    TC_COMPARE_REL(fit->offset, 0.2, 1e-9);
    TC_COMPARE_ABS(fit->residual_rms, 0.0, 1e-12);
    QCOMPARE(fit->samples, std::size_t{10000});
    QCOMPARE(fit->parameters, 3);
    // Cosine-convention phasor (types.hpp): √2·Re(P·e^{iωt}) = 2·sin(ωt + 1) → arg P = 1 − π/2.
    TC_COMPARE_REL(std::abs(fit->phasor_rms()), std::sqrt(2.0), 1e-9);
    TC_COMPARE_ABS(std::arg(fit->phasor_rms()), 1.0 - pi / 2.0, 1e-9);

    // "A 4-parameter fit started at 100.2 Hz returns 100 Hz."
    const auto four = fit_sine4(y, 10000.0, 100.2);
    QVERIFY2(four.ok(), four.ok() ? "" : four.error().message.c_str());
    TC_COMPARE_REL(four->frequency_hz, 100.0, 1e-9);
    TC_COMPARE_REL(four->amplitude_peak, 2.0, 1e-9);
    TC_COMPARE_ABS(four->phase_rad, 1.0, 1e-9);
    TC_COMPARE_REL(four->offset, 0.2, 1e-9);
    QCOMPARE(four->parameters, 4);
    QVERIFY(four->converged);
    QVERIFY(four->iterations >= 2 && four->iterations <= 10);
}

void TestSineFit::noise_free_records_data() {
    QTest::addColumn<int>("samples");
    QTest::addColumn<double>("fs");
    QTest::addColumn<double>("f");
    QTest::addColumn<double>("amplitude");
    QTest::addColumn<double>("phase");
    QTest::addColumn<double>("offset");
    // Non-integer numbers of periods throughout; phases in all quadrants.
    QTest::newRow("37.3 periods") << 5000 << 50000.0 << 373.0 << 1.5 << -2.9 << 0.0;
    QTest::newRow("1.37 periods") << 2000 << 10000.0 << 6.85 << 0.8 << 2.2 << 0.1;
    QTest::newRow("odd length, tail block") << 12347 << 48000.0 << 1001.7 << 3.0 << 0.3 << -1.0;
    QTest::newRow("near Nyquist") << 4096 << 6660.0 << 3000.3 << 200.0 << -0.4 << 5.0;
    QTest::newRow("gravity offset (LSB)") << 6660 << 6660.0 << 79.37 << 50.0 << 1.9 << 16384.0;
    QTest::newRow("negative offset") << 3000 << 1000.0 << 5.123 << 1e-3 << -1.2 << -2.5;
    QTest::newRow("10^6 samples, many blocks") << 1000000 << 50000.0 << 159.1549 << 1.3 << 0.4
                                               << 0.25;
    QTest::newRow("minimum 4 samples") << 4 << 1000.0 << 250.5 << 1.0 << 0.6 << 0.2;
}

void TestSineFit::noise_free_records() {
    QFETCH(int, samples);
    QFETCH(double, fs);
    QFETCH(double, f);
    QFETCH(double, amplitude);
    QFETCH(double, phase);
    QFETCH(double, offset);
    const auto y = make_signal(static_cast<std::size_t>(samples), fs, f, {amplitude, phase, offset});
    const auto fit = fit_sine3(y, fs, f);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.error().message.c_str());
    // Relative to the signal's size; the offset row shows the large-C case stays accurate.
    const double scale = std::max(amplitude, std::abs(offset));
    TC_COMPARE_REL(fit->amplitude_peak, amplitude, 1e-9 * scale / amplitude);
    TC_COMPARE_ABS(wrap(fit->phase_rad - phase), 0.0, 1e-9 * scale / amplitude);
    TC_COMPARE_ABS(fit->offset, offset, 1e-9 * scale);
    TC_COMPARE_ABS(fit->residual_rms, 0.0, 1e-11 * scale);
    QVERIFY(fit->phase_rad > -pi && fit->phase_rad <= pi);

    if (samples >= 100) {
        // 4-parameter fit from a start half a bin off must find the same.
        const double start = f + 0.4 * fs / samples;
        const auto four = fit_sine4(y, fs, start);
        QVERIFY2(four.ok(), four.ok() ? "" : four.error().message.c_str());
        TC_COMPARE_REL(four->frequency_hz, f, 1e-10);
        TC_COMPARE_REL(four->amplitude_peak, amplitude, 1e-8 * scale / amplitude);
        TC_COMPARE_ABS(wrap(four->phase_rad - phase), 0.0, 1e-8 * scale / amplitude);
        TC_COMPARE_ABS(four->offset, offset, 1e-8 * scale);
    }
}

void TestSineFit::without_residual_pass() {
    // The single-pass variant (Σy² cancellation) gives the same parameters and, with noise, a
    // residual that agrees with the two-pass one.
    const double fs = 25000.0;
    const double f = 412.77;
    auto y = make_signal(20000, fs, f, {2.0, 0.5, 0.3});
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 0.01);
    for (double& v : y) {
        v += noise(rng);
    }
    FitOptions quick;
    quick.compute_residual = false;
    const auto full = fit_sine3(y, fs, f);
    const auto fast = fit_sine3(y, fs, f, quick);
    QVERIFY(full.ok() && fast.ok());
    TC_COMPARE_REL(fast->amplitude_peak, full->amplitude_peak, 1e-13);
    TC_COMPARE_ABS(fast->phase_rad, full->phase_rad, 1e-13);
    TC_COMPARE_REL(fast->residual_rms, full->residual_rms, 1e-6);
    TC_COMPARE_REL(full->residual_rms, 0.01, 0.03); // the noise that was added
}

void TestSineFit::noise_statistics_data() {
    QTest::addColumn<bool>("four_parameter");
    QTest::newRow("3-parameter") << false;
    QTest::newRow("4-parameter") << true;
}

// 200 seeded records with white noise and small harmonics: the estimates are unbiased and their
// scatter matches the u the fit reports from its covariance. 200 records make the sample sd
// good to ~5 %, so ±20 % is a 4σ check; the harmonics' leakage into the fit at 123.4 periods
// (~1e-5 of A) is well below the mean's standard error (~8e-5 of A).
void TestSineFit::noise_statistics() {
    QFETCH(bool, four_parameter);
    const std::size_t n = 4000;
    const double fs = 10000.0;
    const double f = 308.5; // 123.4 periods
    const Tone tone{1.0, 0.8, 0.05};
    const double sigma = 0.05;
    const int records = 200;
    std::mt19937_64 rng(20240611);
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<double> amp, phase, offset, freq;
    double u_amp = 0.0, u_phase = 0.0, u_offset = 0.0, u_freq = 0.0;
    const auto clean = make_signal(n, fs, f, tone, {{2, 0.01}, {3, 0.005}});
    for (int r = 0; r < records; ++r) {
        auto y = clean;
        for (double& v : y) {
            v += noise(rng);
        }
        const auto fit = four_parameter ? fit_sine4(y, fs, f * 1.0003) : fit_sine3(y, fs, f);
        QVERIFY2(fit.ok(), fit.ok() ? "" : fit.error().message.c_str());
        amp.push_back(fit->amplitude_peak);
        phase.push_back(fit->phase_rad);
        offset.push_back(fit->offset);
        freq.push_back(fit->frequency_hz);
        u_amp += fit->u_amplitude_peak / records;
        u_phase += fit->u_phase_rad / records;
        u_offset += fit->u_offset / records;
        u_freq += fit->u_frequency_hz / records;
    }
    // The reported u also matches the textbook value for white noise: σ·√(2/N) for the
    // amplitude, σ/√N for the offset (independent of the fit code).
    const double nd = static_cast<double>(n);
    TC_COMPARE_REL(u_offset, sigma / std::sqrt(nd), 0.05);
    if (!four_parameter) {
        TC_COMPARE_REL(u_amp, sigma * std::sqrt(2.0 / nd), 0.05);
        TC_COMPARE_REL(u_phase, sigma * std::sqrt(2.0 / nd) / tone.amplitude, 0.05);
    } else {
        // Cramér-Rao bound for ω with the phase at t = 0: σ_ω² = 24σ²/(A²N³)·(1+O(1/N)) in
        // centred time; in Hz ×fs/2π.
        TC_COMPARE_REL(u_freq, std::sqrt(24.0 / (nd * nd * nd)) * sigma / tone.amplitude * fs /
                                   (2.0 * pi), 0.05);
    }
    const auto check = [&](const std::vector<double>& v, double truth, double u, const char* what) {
        const Scatter s = scatter(v);
        const double se = s.sd / std::sqrt(static_cast<double>(v.size()));
        QVERIFY2(std::abs(s.mean - truth) < 4.0 * se,
                 qPrintable(QStringLiteral("%1: mean %2, truth %3, standard error %4")
                                .arg(what).arg(s.mean, 0, 'g', 12).arg(truth, 0, 'g', 12)
                                .arg(se)));
        QVERIFY2(s.sd > 0.8 * u && s.sd < 1.2 * u,
                 qPrintable(QStringLiteral("%1: scatter %2, mean reported u %3")
                                .arg(what).arg(s.sd).arg(u)));
    };
    check(amp, tone.amplitude, u_amp, "amplitude");
    check(phase, tone.phase, u_phase, "phase");
    check(offset, tone.offset, u_offset, "offset");
    if (four_parameter) {
        check(freq, f, u_freq, "frequency");
    }
}

void TestSineFit::four_parameter_recovers_offset_frequency_data() {
    QTest::addColumn<double>("ratio");
    QTest::addColumn<double>("start_bins");
    // A MEMS clock off by ±2 %: the signal's frequency in the nominal time base is f/ratio.
    QTest::newRow("clock +2 %, start +0.45 bin") << 1.02 << 0.45;
    QTest::newRow("clock -2 %, start -0.45 bin") << 0.98 << -0.45;
    QTest::newRow("clock exact, start exact") << 1.0 << 0.0;
}

void TestSineFit::four_parameter_recovers_offset_frequency() {
    QFETCH(double, ratio);
    QFETCH(double, start_bins);
    const double odr = 6660.0;
    const std::size_t n = 13320;
    const double f_true = 160.0 / ratio;
    const auto y = make_signal(n, odr, f_true, {900.0, -2.5, 8000.0});
    const auto fit = fit_sine4(y, odr, f_true + start_bins * odr / static_cast<double>(n));
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.error().message.c_str());
    TC_COMPARE_REL(fit->frequency_hz, f_true, 1e-11);
    TC_COMPARE_REL(fit->amplitude_peak, 900.0, 1e-9);
    TC_COMPARE_ABS(wrap(fit->phase_rad + 2.5), 0.0, 1e-8);
    TC_COMPARE_REL(fit->offset, 8000.0, 1e-11);
    QVERIFY(fit->iterations <= 10);
}

void TestSineFit::failures_are_errors_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("expected"); // a part of the message that tells what to fix
    QTest::newRow("4-param, 1 iteration from far") << "iteration limit" << "did not converge in 1";
    QTest::newRow("3-param above Nyquist") << "above nyquist" << "Nyquist";
    QTest::newRow("4-param start above Nyquist") << "start above nyquist" << "Nyquist";
    QTest::newRow("3 samples") << "too few" << "at least 4";
    QTest::newRow("4-param 4 samples") << "too few 4" << "at least 5";
    QTest::newRow("NaN sample") << "nan" << "sample 17 is not a finite number";
    QTest::newRow("infinite sample, 4-param") << "inf 4" << "sample 999 is not a finite number";
    QTest::newRow("zero sample rate") << "fs" << "sample rate";
    QTest::newRow("0.002 periods") << "short" << "cannot separate";
    QTest::newRow("constant record, frequency") << "constant" << "no spectral peak";
    QTest::newRow("NaN, frequency estimate") << "nan estimate" << "sample 17";
}

void TestSineFit::failures_are_errors() {
    QFETCH(QString, kind);
    QFETCH(QString, expected);
    const double fs = 10000.0;
    auto y = make_signal(10000, fs, 100.0, {1.0, 0.3, 0.0});
    Result<SineFit> fit = make_error("not run");
    Result<double> peak = 0.0;
    bool uses_peak = false;
    if (kind == "iteration limit") {
        FitOptions one;
        one.max_iterations = 1;
        fit = fit_sine4(y, fs, 130.0, one);
    } else if (kind == "above nyquist") {
        fit = fit_sine3(y, fs, 6000.0);
    } else if (kind == "start above nyquist") {
        fit = fit_sine4(y, fs, 5000.0);
    } else if (kind == "too few") {
        fit = fit_sine3(std::span(y).first(3), fs, 100.0);
    } else if (kind == "too few 4") {
        fit = fit_sine4(std::span(y).first(4), fs, 100.0);
    } else if (kind == "nan") {
        y[17] = std::nan("");
        fit = fit_sine3(y, fs, 100.0);
    } else if (kind == "inf 4") {
        y[999] = -std::numeric_limits<double>::infinity();
        fit = fit_sine4(y, fs, 100.0);
    } else if (kind == "fs") {
        fit = fit_sine3(y, 0.0, 100.0);
    } else if (kind == "short") {
        fit = fit_sine3(std::span(y).first(20), fs, 1.0);
    } else if (kind == "constant") {
        uses_peak = true;
        peak = estimate_frequency(std::vector<double>(1000, 3.0), fs);
    } else if (kind == "nan estimate") {
        uses_peak = true;
        y[17] = std::nan("");
        peak = estimate_frequency(y, fs);
    }
    const Error* error = nullptr;
    if (uses_peak) {
        QVERIFY2(!peak.ok(), "expected an error");
        error = &peak.error();
    } else {
        QVERIFY2(!fit.ok(), "expected an error");
        error = &fit.error();
    }
    QVERIFY2(QString::fromStdString(error->message).contains(expected),
             error->message.c_str());
}

void TestSineFit::estimate_frequency_finds_the_peak_data() {
    QTest::addColumn<double>("bins"); // periods in the record
    QTest::addColumn<double>("offset");
    QTest::newRow("coherent") << 100.0 << 0.0;
    QTest::newRow("quarter bin") << 100.25 << 0.0;
    QTest::newRow("half bin, offset") << 57.5 << 300.0;
    QTest::newRow("low, near DC") << 3.3 << 10.0;
}

void TestSineFit::estimate_frequency_finds_the_peak() {
    QFETCH(double, bins);
    QFETCH(double, offset);
    const double fs = 8192.0;
    const std::size_t n = 8192; // 1 Hz bins
    const auto y = make_signal(n, fs, bins, {1.0, 0.9, offset});
    const auto f = estimate_frequency(y, fs);
    QVERIFY2(f.ok(), f.ok() ? "" : f.error().message.c_str());
    // Close enough for the 4-parameter fit to converge (well inside ±0.5 bin).
    TC_COMPARE_ABS(*f, bins, bins > 10.0 ? 0.01 : 0.1);
    const auto four = fit_sine4(y, fs, *f);
    QVERIFY2(four.ok(), four.ok() ? "" : four.error().message.c_str());
    TC_COMPARE_REL(four->frequency_hz, bins, 1e-10);
}

void TestSineFit::estimate_frequency_in_band() {
    // A strong component at 50 Hz (hum) and the wanted one at 80.3 Hz.
    const double fs = 4000.0;
    auto y = make_signal(8000, fs, 80.3, {0.2, 0.1, 0.0});
    const auto hum = make_signal(8000, fs, 50.0, {1.0, 0.0, 0.0});
    for (std::size_t i = 0; i < y.size(); ++i) {
        y[i] += hum[i];
    }
    const auto any = estimate_frequency(y, fs);
    const auto band = estimate_frequency(y, fs, 72.0, 88.0);
    QVERIFY(any.ok() && band.ok());
    TC_COMPARE_ABS(*any, 50.0, 0.05);
    TC_COMPARE_ABS(*band, 80.3, 0.05);
}

QTEST_APPLESS_MAIN(TestSineFit)
#include "test_sinefit.moc"
