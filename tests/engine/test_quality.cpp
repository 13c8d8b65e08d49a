// Record quality (METHOD.md §4): THD and SNR of signals with known harmonics and noise (also
// for non-coherent record lengths), clipping, amplitude stability, and the rejection gate's
// reasons. Signals are generated here with std::sin and seeded Gaussian noise.
#include <triaxcal/engine/quality.hpp>

#include "near.hpp"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::engine;

namespace {

constexpr double pi = std::numbers::pi;

struct Signal {
    double fs = 50000.0;
    double f = 1000.0;
    double amplitude = 1.0;
    double offset = 0.0;
    double harmonic2 = 0.0; // relative amplitudes of the 2nd and 3rd harmonic
    double harmonic3 = 0.0;
    double noise_sd = 0.0;
    double ramp = 0.0; // relative amplitude change from start to end of the record
    unsigned seed = 1;
};

std::vector<double> make(std::size_t n, const Signal& s) {
    std::mt19937_64 rng(s.seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / s.fs;
        const double w = 2.0 * pi * s.f * t;
        const double a = s.amplitude * (1.0 + s.ramp * static_cast<double>(i) / static_cast<double>(n));
        y[i] = a * (std::sin(w + 0.3) + s.harmonic2 * std::sin(2.0 * w + 1.1) +
                    s.harmonic3 * std::sin(3.0 * w - 0.8)) +
               s.offset + s.noise_sd * noise(rng);
    }
    return y;
}

} // namespace

class TestQuality : public QObject {
    Q_OBJECT

private slots:
    void thd_of_known_harmonics_data();
    void thd_of_known_harmonics();
    void snr_of_known_noise_data();
    void snr_of_known_noise();
    void distortion_errors_data();
    void distortion_errors();
    void fft_length_data();
    void fft_length();
    void clipping_threshold_data();
    void clipping_threshold();
    void clipping_of_a_saturated_sine();
    void amplitude_ramp_fails_stable_passes_data();
    void amplitude_ramp_fails_stable_passes();
    void rejection_reasons_data();
    void rejection_reasons();
    void assess_record_end_to_end();
};

void TestQuality::thd_of_known_harmonics_data() {
    QTest::addColumn<double>("fs");
    QTest::addColumn<double>("f");
    QTest::addColumn<int>("samples");
    QTest::addColumn<double>("noise_sd");
    QTest::addColumn<double>("expected_h3"); // 0 when the 3rd harmonic is above Nyquist
    // 3 % 2nd + 1 % 3rd → THD √10 %.
    QTest::newRow("coherent") << 16384.0 << 1024.0 << 16384 << 0.0 << 0.01;
    QTest::newRow("non-coherent, half bin") << 50000.0 << 1234.5678 << 16000 << 0.0 << 0.01;
    QTest::newRow("non-coherent, quarter bin") << 10000.0 << 80.25 << 10000 << 0.0 << 0.01;
    QTest::newRow("with noise (SNR 63 dB)") << 50000.0 << 987.65 << 20000 << 1e-3 << 0.01;
    QTest::newRow("3rd harmonic above Nyquist") << 10000.0 << 2200.3 << 8000 << 0.0 << 0.0;
    QTest::newRow("prime record length") << 50000.0 << 1234.5678 << 16381 << 0.0 << 0.01;
}

void TestQuality::thd_of_known_harmonics() {
    QFETCH(double, fs);
    QFETCH(double, f);
    QFETCH(int, samples);
    QFETCH(double, noise_sd);
    QFETCH(double, expected_h3);
    Signal s;
    s.fs = fs;
    s.f = f;
    s.amplitude = 2.0;
    s.offset = 0.7;
    s.harmonic2 = 0.03;
    s.harmonic3 = 0.01;
    s.noise_sd = noise_sd;
    const auto y = make(static_cast<std::size_t>(samples), s);
    const auto d = analyse_distortion(y, fs, f);
    QVERIFY2(d.ok(), d.ok() ? "" : d.error().message.c_str());
    const double expected_thd = 100.0 * std::hypot(0.03, expected_h3);
    TC_COMPARE_REL(d->thd_percent, expected_thd, 0.01);
    TC_COMPARE_REL(d->harmonic_relative[0], 0.03, 0.01);
    if (expected_h3 > 0.0) {
        TC_COMPARE_REL(d->harmonic_relative[1], expected_h3, 0.01);
    } else {
        QCOMPARE(d->harmonic_relative[1], 0.0); // above Nyquist: not counted
    }
    for (std::size_t h = 2; h < d->harmonic_relative.size(); ++h) {
        TC_COMPARE_ABS(d->harmonic_relative[h], 0.0, 2e-4);
    }
}

void TestQuality::snr_of_known_noise_data() {
    QTest::addColumn<double>("snr_db");
    QTest::addColumn<int>("samples");
    QTest::addColumn<double>("f");
    QTest::newRow("20 dB") << 20.0 << 16384 << 1234.567;
    QTest::newRow("40 dB") << 40.0 << 16384 << 1234.567;
    // The estimate's sd is ~0.08 dB at 16384 samples, ~0.17 dB at 4096 (checked over 200
    // seeds, mean error < 0.01 dB). Above ~80 dB the window's leakage floor (~−86 dB) shows.
    QTest::newRow("60 dB, short record") << 60.0 << 4096 << 777.7;
    QTest::newRow("70 dB, low frequency") << 70.0 << 50000 << 10.3;
}

void TestQuality::snr_of_known_noise() {
    QFETCH(double, snr_db);
    QFETCH(int, samples);
    QFETCH(double, f);
    Signal s;
    s.f = f;
    s.amplitude = 1.5;
    s.offset = -3.0;
    s.harmonic2 = 0.01; // harmonics are not noise
    s.harmonic3 = 0.004;
    // SNR = (A²/2)/σ²
    s.noise_sd = s.amplitude / std::sqrt(2.0) * std::pow(10.0, -snr_db / 20.0);
    s.seed = static_cast<unsigned>(snr_db);
    const auto y = make(static_cast<std::size_t>(samples), s);
    const auto d = analyse_distortion(y, s.fs, f);
    QVERIFY2(d.ok(), d.ok() ? "" : d.error().message.c_str());
    TC_COMPARE_ABS(d->snr_db, snr_db, 0.5);
    TC_COMPARE_REL(d->thd_percent, 100.0 * std::hypot(0.01, 0.004), snr_db >= 40.0 ? 0.02 : 0.5);
}

void TestQuality::distortion_errors_data() {
    QTest::addColumn<double>("f");
    QTest::addColumn<bool>("nan");
    QTest::addColumn<QString>("expected");
    QTest::newRow("5 periods only") << 250.0 << false << "at least 8";
    QTest::newRow("above Nyquist") << 26000.0 << false << "Nyquist";
    QTest::newRow("NaN sample") << 1000.0 << true << "sample 5 is not a finite number";
}

void TestQuality::distortion_errors() {
    QFETCH(double, f);
    QFETCH(bool, nan);
    QFETCH(QString, expected);
    Signal s;
    s.f = f;
    auto y = make(1000, s); // 20 ms at 50 kHz
    if (nan) {
        y[5] = std::nan("");
    }
    const auto d = analyse_distortion(y, s.fs, f);
    QVERIFY(!d.ok());
    QVERIFY2(QString::fromStdString(d.error().message).contains(expected),
             d.error().message.c_str());
}

void TestQuality::fft_length_data() {
    QTest::addColumn<int>("n");
    QTest::addColumn<bool>("kept"); // the whole record is transformed
    QTest::newRow("power of two") << 16384 << true;
    QTest::newRow("10^6") << 1000000 << true;
    QTest::newRow("moderate prime factors 3³·7·11·13·37") << 999999 << true;
    QTest::newRow("factor 1321 above 1000") << 999997 << false;
    QTest::newRow("prime 16381") << 16381 << false;
    QTest::newRow("prime 1000003") << 1000003 << false;
    QTest::newRow("2 × prime 1000003") << 2000006 << false;
    QTest::newRow("small prime 997") << 997 << true;
}

void TestQuality::fft_length() {
    QFETCH(int, n);
    QFETCH(bool, kept);
    const auto un = static_cast<std::size_t>(n);
    const std::size_t m = engine::fft_length(un);
    const auto smooth = [](std::size_t v) {
        for (std::size_t p : {2, 3, 5, 7, 11, 13}) {
            while (v % p == 0) {
                v /= p;
            }
        }
        return v == 1;
    };
    if (kept) {
        QCOMPARE(m, un);
        return;
    }
    QVERIFY(m < un);
    QVERIFY(smooth(m));
    for (std::size_t v = m + 1; v <= un; ++v) {
        QVERIFY2(!smooth(v), qPrintable(QStringLiteral("%1 is 13-smooth and larger").arg(v)));
    }
    QVERIFY(static_cast<double>(m) > 0.98 * n);
}

void TestQuality::clipping_threshold_data() {
    QTest::addColumn<double>("value");
    QTest::addColumn<bool>("clipped");
    // int16 full scale 32768: 0.995·32768 = 32604.16
    QTest::newRow("full scale") << 32767.0 << true;
    QTest::newRow("negative full scale") << -32768.0 << true;
    QTest::newRow("just inside 0.5 %") << 32605.0 << true;
    QTest::newRow("just outside 0.5 %") << 32604.0 << false;
    QTest::newRow("negative, just outside") << -32604.0 << false;
    QTest::newRow("half scale") << 16384.0 << false;
}

void TestQuality::clipping_threshold() {
    QFETCH(double, value);
    QFETCH(bool, clipped);
    Signal s;
    s.amplitude = 20000.0;
    auto y = make(5000, s);
    y[100] = value;
    y[2345] = value;
    y[4999] = value;
    QCOMPARE(count_clipped(y, 32768.0, 0.995), clipped ? std::size_t{3} : std::size_t{0});
}

void TestQuality::clipping_of_a_saturated_sine() {
    // A sine 10 % beyond full scale, saturated by the converter: the share of samples within
    // 0.5 % of full scale is where |sin| ≥ 0.995/1.1, i.e. 1 − (2/π)·asin(0.995/1.1) of the time.
    Signal s;
    s.f = 1000.0 * std::numbers::sqrt2; // incommensurate with fs: the phases sample uniformly
    s.amplitude = 1.1;
    auto y = make(50000, s);
    for (double& v : y) {
        v = std::clamp(v, -1.0, 1.0);
    }
    const double expected = 50000.0 * (1.0 - 2.0 / pi * std::asin(0.995 / 1.1));
    TC_COMPARE_REL(static_cast<double>(count_clipped(y, 1.0, 0.995)), expected, 0.01);
    const auto fit = fit_sine3(y, s.fs, s.f);
    QVERIFY(fit.ok());
    const auto q = assess_record(y, s.fs, *fit, 1.0);
    QVERIFY2(q.ok(), q.ok() ? "" : q.error().message.c_str());
    QVERIFY(q->clipped);
    QCOMPARE(q->clipped_samples, count_clipped(y, 1.0, 0.995));
    const auto reason = rejection_reason(*q, QualityLimits{});
    QVERIFY(reason.has_value());
    QVERIFY2(QString::fromStdString(*reason).contains("clipped"), reason->c_str());
    // Without a full scale there is nothing to clip against.
    const auto unknown = assess_record(y, s.fs, *fit, std::nullopt);
    QVERIFY(unknown.ok() && !unknown->clipped);
}

void TestQuality::amplitude_ramp_fails_stable_passes_data() {
    QTest::addColumn<double>("ramp");
    QTest::addColumn<double>("expected_percent");
    QTest::addColumn<bool>("passes");
    // A(t) = A0(1 + r·t/T): a segment's LS amplitude is its mean amplitude, the record's is
    // A0(1 + r/2); with 8 segments the first and last deviate by r·(7.5/8 − 1/2)/(1 + r/2).
    QTest::newRow("3 % ramp") << 0.03 << 100.0 * 0.03 * (7.5 / 8.0 - 0.5) / 1.015 << false;
    QTest::newRow("1.5 % ramp") << 0.015 << 100.0 * 0.015 * (7.5 / 8.0 - 0.5) / 1.0075 << true;
    QTest::newRow("-3 % ramp") << -0.03 << 100.0 * 0.03 * (7.5 / 8.0 - 0.5) / 0.985 << false;
    QTest::newRow("stable") << 0.0 << 0.0 << true;
}

void TestQuality::amplitude_ramp_fails_stable_passes() {
    QFETCH(double, ramp);
    QFETCH(double, expected_percent);
    QFETCH(bool, passes);
    Signal s;
    s.f = 313.13; // non-coherent, ~125 periods in the record, ~16 per segment
    s.ramp = ramp;
    s.offset = 1.0;
    s.noise_sd = 1e-4;
    const auto y = make(20000, s);
    const auto v = amplitude_variation_percent(y, s.fs, s.f, 8);
    QVERIFY2(v.ok(), v.ok() ? "" : v.error().message.c_str());
    // Noise (u ≈ 1e-4·√(2/2500) ≈ 3e-6 per segment) and the ramp's curvature inside a
    // segment are far below this tolerance.
    TC_COMPARE_ABS(*v, expected_percent, 0.02 * std::abs(expected_percent) + 0.005);
    const auto fit = fit_sine3(y, s.fs, s.f);
    QVERIFY(fit.ok());
    const auto q = assess_record(y, s.fs, *fit, std::nullopt);
    QVERIFY(q.ok());
    TC_COMPARE_ABS(q->amplitude_variation_percent, *v, 1e-12);
    const auto reason = rejection_reason(*q, QualityLimits{});
    QCOMPARE(!reason.has_value(), passes);
    if (reason) {
        QVERIFY2(QString::fromStdString(*reason).contains("amplitude variation"), reason->c_str());
        QVERIFY2(QString::fromStdString(*reason).contains("1 % limit"), reason->c_str());
    }
}

void TestQuality::rejection_reasons_data() {
    QTest::addColumn<double>("thd");
    QTest::addColumn<double>("snr");
    QTest::addColumn<double>("variation");
    QTest::addColumn<int>("clipped");
    QTest::addColumn<int>("gaps");
    QTest::addColumn<double>("max_thd");
    QTest::addColumn<QString>("expected"); // empty: passes
    QTest::newRow("passes") << 1.0 << 60.0 << 0.2 << 0 << 0 << 5.0 << "";
    QTest::newRow("THD") << 7.2 << 60.0 << 0.2 << 0 << 0 << 5.0
                         << "THD 7.2 % exceeds the 5 % limit";
    QTest::newRow("THD, own limit") << 4.0 << 60.0 << 0.2 << 0 << 0 << 3.0
                                    << "THD 4 % exceeds the 3 % limit";
    QTest::newRow("THD at the limit passes") << 5.0 << 60.0 << 0.2 << 0 << 0 << 5.0 << "";
    QTest::newRow("SNR") << 1.0 << 24.3 << 0.2 << 0 << 0 << 5.0
                         << "SNR 24.3 dB is below the 30 dB limit";
    QTest::newRow("amplitude") << 1.0 << 60.0 << 1.5 << 0 << 0 << 5.0
                               << "amplitude variation 1.5 % over the record exceeds the 1 % limit";
    QTest::newRow("clipping first") << 7.2 << 24.3 << 1.5 << 12 << 0 << 5.0
                                    << "12 samples are clipped";
    QTest::newRow("THD before SNR") << 7.2 << 24.3 << 0.2 << 0 << 0 << 5.0 << "THD 7.2 %";
    QTest::newRow("gaps") << 1.0 << 60.0 << 0.2 << 0 << 3 << 5.0 << "3 samples are missing";
    QTest::newRow("THD not a number") << std::nan("") << 60.0 << 0.2 << 0 << 0 << 5.0 << "THD";
}

void TestQuality::rejection_reasons() {
    QFETCH(double, thd);
    QFETCH(double, snr);
    QFETCH(double, variation);
    QFETCH(int, clipped);
    QFETCH(int, gaps);
    QFETCH(double, max_thd);
    QFETCH(QString, expected);
    QualityFigures q;
    q.thd_percent = thd;
    q.snr_db = snr;
    q.amplitude_variation_percent = variation;
    q.clipped = clipped > 0;
    q.clipped_samples = static_cast<std::size_t>(clipped);
    q.gaps = static_cast<std::size_t>(gaps);
    QualityLimits limits;
    limits.max_thd_percent = max_thd;
    const auto reason = rejection_reason(q, limits);
    if (expected.isEmpty()) {
        QVERIFY2(!reason.has_value(), reason ? reason->c_str() : "");
    } else {
        QVERIFY(reason.has_value());
        QVERIFY2(QString::fromStdString(*reason).startsWith(expected), reason->c_str());
    }
}

void TestQuality::assess_record_end_to_end() {
    // A 7 % 2nd harmonic is rejected naming THD; the same record without it passes with the
    // figures it was made with.
    Signal s;
    s.f = 159.2;
    s.amplitude = 3.0;
    s.offset = 0.5;
    s.noise_sd = 3.0 / std::sqrt(2.0) * 1e-3; // 60 dB
    for (double h2 : {0.07, 0.0}) {
        s.harmonic2 = h2;
        const auto y = make(25000, s);
        const auto fit = fit_sine3(y, s.fs, s.f);
        QVERIFY(fit.ok());
        const auto q = assess_record(y, s.fs, *fit, 10.0);
        QVERIFY2(q.ok(), q.ok() ? "" : q.error().message.c_str());
        TC_COMPARE_REL(q->residual_rms, fit->residual_rms, 1e-15);
        QVERIFY(!q->clipped);
        const auto reason = rejection_reason(*q, QualityLimits{});
        if (h2 > 0.0) {
            TC_COMPARE_REL(q->thd_percent, 7.0, 0.01);
            QVERIFY(reason.has_value());
            QVERIFY2(QString::fromStdString(*reason).startsWith("THD 7"), reason->c_str());
            QVERIFY2(QString::fromStdString(*reason).contains("exceeds the 5 % limit"),
                     reason->c_str());
        } else {
            TC_COMPARE_ABS(q->snr_db, 60.0, 0.5);
            TC_COMPARE_REL(q->residual_rms, s.noise_sd, 0.03);
            QVERIFY(q->thd_percent < 0.05);
            QVERIFY2(!reason.has_value(), reason ? reason->c_str() : "");
        }
    }
}

QTEST_APPLESS_MAIN(TestQuality)
#include "test_quality.moc"
