// Signals to phasors (METHOD.md §4): LDV velocity → acceleration against the analytic
// derivative of a delayed sine, and the MEMS axis phasors of a clock that runs off nominal
// (the 4-parameter fit recovering the true ODR). Signals are generated here with std::sin.
#include <triaxcal/engine/signals.hpp>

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

double wrap(double angle) { return std::remainder(angle, 2.0 * pi); }

} // namespace

class TestSignals : public QObject {
    Q_OBJECT

private slots:
    void velocity_to_acceleration_of_a_delayed_sine_data();
    void velocity_to_acceleration_of_a_delayed_sine();
    void mems_phasors_recover_the_odr_data();
    void mems_phasors_recover_the_odr();
    void mems_phasor_errors_data();
    void mems_phasor_errors();
};

void TestSignals::velocity_to_acceleration_of_a_delayed_sine_data() {
    QTest::addColumn<double>("f");
    QTest::addColumn<double>("delay");
    QTest::addColumn<double>("velocity_peak");
    QTest::addColumn<double>("phase");
    QTest::newRow("80 Hz, 15 µs") << 80.0 << 15e-6 << 0.02 << 0.4;
    QTest::newRow("1 kHz, 60 µs") << 1000.0 << 60e-6 << 1.6e-3 << -2.0;
    QTest::newRow("2.9 kHz, 200 µs (delay 209°)") << 2900.3 << 200e-6 << 5e-4 << 3.0;
    QTest::newRow("5 Hz, no delay") << 5.0 << 0.0 << 0.3 << 1.0;
}

// The true velocity is v(t) = V·sin(2πft + φ); the decoder delivers v(t − τ). The
// acceleration must be dv/dt = 2πf·V·cos(2πft + φ), in the time domain sample by sample.
void TestSignals::velocity_to_acceleration_of_a_delayed_sine() {
    QFETCH(double, f);
    QFETCH(double, delay);
    QFETCH(double, velocity_peak);
    QFETCH(double, phase);
    const double fs = 50000.0;
    const std::size_t n = 40000;
    const double w = 2.0 * pi * f;
    std::vector<double> measured(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / fs;
        measured[i] = velocity_peak * std::sin(w * (t - delay) + phase);
    }
    const auto fit = fit_sine3(measured, fs, f);
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.error().message.c_str());
    const Complex a = velocity_to_acceleration(fit->phasor_rms(), f, delay);
    const double a_peak = w * velocity_peak;
    TC_COMPARE_REL(std::abs(a) * std::sqrt(2.0), a_peak, 1e-9);
    double worst = 0.0;
    for (std::size_t i = 0; i < n; i += 7) {
        const double t = static_cast<double>(i) / fs;
        const double from_phasor = std::sqrt(2.0) * (a * std::polar(1.0, w * t)).real();
        const double analytic = a_peak * std::cos(w * t + phase);
        worst = std::max(worst, std::abs(from_phasor - analytic));
    }
    TC_COMPARE_ABS(worst, 0.0, 1e-9 * a_peak);
    // a(t) = a_peak·cos(2πft + φ): cosine-convention phase φ, 90° ahead of the velocity's.
    TC_COMPARE_ABS(wrap(std::arg(a) - phase), 0.0, 1e-9);
}

void TestSignals::mems_phasors_recover_the_odr_data() {
    QTest::addColumn<double>("odr_ratio"); // true ODR / nominal
    QTest::addColumn<double>("odr_nominal");
    QTest::addColumn<double>("f_exc");
    QTest::addColumn<int>("samples");
    QTest::addColumn<int>("main_axis");
    QTest::newRow("+2 % at 160 Hz") << 1.02 << 6660.0 << 160.0 << 13320 << 1;
    QTest::newRow("-2 % at 80 Hz") << 0.98 << 6660.0 << 80.0 << 13320 << 2;
    QTest::newRow("+2 % at 1 kHz, slow ODR") << 1.02 << 3330.0 << 1000.0 << 6000 << 0;
    QTest::newRow("nominal at 10 Hz, coherent") << 1.0 << 1000.0 << 10.0 << 10000 << 1;
}

// Three axes sampled at the true ODR (e.g. 1.02·nominal), with 1.5 LSB of sensor noise (which
// also dithers the quantisation), quantised to whole LSB, with gravity offsets. The phasors are evaluated in the nominal time base t = n/ODR_nominal, where the
// excitation appears at f_exc·nominal/true.
void TestSignals::mems_phasors_recover_the_odr() {
    QFETCH(double, odr_ratio);
    QFETCH(double, odr_nominal);
    QFETCH(double, f_exc);
    QFETCH(int, samples);
    QFETCH(int, main_axis);
    const double odr_true = odr_ratio * odr_nominal;
    std::array<double, 3> amp{300.0, 300.0, 300.0};
    amp[static_cast<std::size_t>(main_axis)] = 1200.0;
    amp[static_cast<std::size_t>((main_axis + 1) % 3)] = 45.0;
    const std::array<double, 3> phase{0.3, -2.4, 1.7};
    const std::array<double, 3> offset{-9000.0, 12.0, 13400.0};
    const double noise_sd = 1.5;
    std::mt19937_64 rng(static_cast<unsigned>(samples));
    std::normal_distribution<double> noise(0.0, noise_sd);
    std::array<std::vector<double>, 3> axis;
    for (std::size_t k = 0; k < 3; ++k) {
        axis[k].resize(static_cast<std::size_t>(samples));
        for (std::size_t i = 0; i < axis[k].size(); ++i) {
            const double t_true = static_cast<double>(i) / odr_true;
            axis[k][i] = std::round(amp[k] * std::sin(2.0 * pi * f_exc * t_true + phase[k]) +
                                    offset[k] + 0.37 * static_cast<double>(k) + noise(rng));
        }
    }
    const auto m = mems_axis_phasors(axis[0], axis[1], axis[2], odr_nominal, f_exc);
    QVERIFY2(m.ok(), m.ok() ? "" : m.error().message.c_str());
    QCOMPARE(m->frequency_axis, main_axis);
    TC_COMPARE_REL(m->odr_measured_hz, odr_true, 1e-6);
    TC_COMPARE_REL(m->frequency_in_mems_clock_hz, f_exc / odr_ratio, 1e-6);
    QVERIFY(m->u_odr_measured_hz > 0.0);
    QVERIFY2(std::abs(m->odr_measured_hz - odr_true) < 5.0 * m->u_odr_measured_hz,
             qPrintable(QStringLiteral("ODR %1, true %2, u %3")
                            .arg(m->odr_measured_hz, 0, 'g', 12).arg(odr_true, 0, 'g', 12)
                            .arg(m->u_odr_measured_hz)));
    QCOMPARE(m->frequency_fit.parameters, 4);
    for (std::size_t k = 0; k < 3; ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        const Complex o = m->outputs_rms(i);
        // White noise σ (sensor and quantisation): u of an RMS amplitude is σ/√N, of the phase
        // σ/(√N·A_rms).
        const double sigma = std::sqrt(noise_sd * noise_sd + 1.0 / 12.0);
        const double u_mag = m->u_outputs_rms(i);
        const double u_ph = m->u_phase_rad(i);
        TC_COMPARE_REL(u_mag, sigma / std::sqrt(static_cast<double>(samples)), 0.1);
        TC_COMPARE_REL(u_ph, u_mag / (amp[k] / std::sqrt(2.0)), 0.1);
        TC_COMPARE_ABS(std::abs(o), amp[k] / std::sqrt(2.0), 5.0 * u_mag);
        // Cosine-convention phasor: arg = sine phase − 90°.
        TC_COMPARE_ABS(wrap(std::arg(o) - (phase[k] - pi / 2.0)), 0.0, 5.0 * u_ph);
        TC_COMPARE_ABS(m->offsets(i), offset[k] + 0.37 * static_cast<double>(k),
                       5.0 * m->fits[k].u_offset);
        QCOMPARE(m->fits[k].parameters, 3);
        TC_COMPARE_REL(m->fits[k].frequency_hz, m->frequency_in_mems_clock_hz, 1e-15);
    }
    // Relative phases between axes: what §5 uses when the MEMS has no common time base.
    TC_COMPARE_ABS(wrap(std::arg(m->outputs_rms(1) / m->outputs_rms(0)) - (phase[1] - phase[0])),
                   0.0, 5.0 * (m->u_phase_rad(0) + m->u_phase_rad(1)));
}

void TestSignals::mems_phasor_errors_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("expected");
    QTest::newRow("unequal lengths") << "lengths" << "different sample counts";
    QTest::newRow("excitation above ODR/2") << "nyquist" << "not below half the ODR";
    QTest::newRow("NaN on z") << "nan" << "axis z";
    QTest::newRow("no ODR") << "odr" << "nominal ODR";
}

void TestSignals::mems_phasor_errors() {
    QFETCH(QString, kind);
    QFETCH(QString, expected);
    const double odr = 1000.0;
    std::vector<double> x(2000), y(2000), z(2000);
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double t = static_cast<double>(i) / odr;
        x[i] = 100.0 * std::sin(2.0 * pi * 50.0 * t);
        y[i] = 0.5 * x[i];
        z[i] = 16384.0 + 0.1 * x[i];
    }
    double f_exc = 50.0;
    double nominal = odr;
    std::span<const double> xs = x;
    if (kind == "lengths") {
        xs = xs.first(1999);
    } else if (kind == "nyquist") {
        f_exc = 600.0;
    } else if (kind == "nan") {
        z[300] = std::nan("");
    } else if (kind == "odr") {
        nominal = 0.0;
    }
    const auto m = mems_axis_phasors(xs, y, z, nominal, f_exc);
    QVERIFY(!m.ok());
    QVERIFY2(QString::fromStdString(m.error().message).contains(expected),
             m.error().message.c_str());
}

QTEST_APPLESS_MAIN(TestSignals)
#include "test_signals.moc"
