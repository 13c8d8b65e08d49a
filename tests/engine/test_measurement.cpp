// From records to model inputs (measurement.hpp): a_ref, MEMS output phasors and plane phasors
// against synthetic records built here from their definitions, and every quality gate.
#include "near.hpp"

#include <triaxcal/engine/measurement.hpp>

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

using namespace triaxcal;
using namespace triaxcal::engine;

namespace {

constexpr double pi = std::numbers::pi;

// √2·Re(P·e^{i2πf(t − delay)}) sampled at fs, plus an offset and white noise.
std::vector<double> cosine(Complex p, double f, double fs, std::size_t n, double offset = 0.0,
                           double noise = 0.0, unsigned seed = 1, double delay = 0.0) {
    std::mt19937 gen(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / fs - delay;
        y[i] = std::sqrt(2.0) * std::real(p * std::polar(1.0, 2.0 * pi * f * t)) + offset +
               (noise > 0.0 ? g(gen) * noise : 0.0);
    }
    return y;
}

struct Synthetic {
    double f = 80.0;
    double fs = 50000.0;
    double s_ref = 0.01;            // V/(m/s²)
    double ref_phase_deg = -0.5;    // sensor phase
    Complex a{7.0, 7.0};            // table acceleration phasor, m/s² (|a| ≈ 9.9)
    double odr_true = 6700.0;       // the MEMS's real rate
    double odr_nominal = 6660.0;
    Eigen::Vector3cd o{Complex(1200.0, 300.0), Complex(-40.0, 15.0), Complex(8000.0, -2500.0)};
    std::vector<double> ref;
    std::vector<double> x, y, z;

    void make(double seconds = 1.0) {
        const auto n_ref = static_cast<std::size_t>(fs * seconds);
        ref = cosine(a * std::polar(s_ref, ref_phase_deg * pi / 180.0), f, fs, n_ref, 0.001, 2e-5, 3);
        const auto n_mems = static_cast<std::size_t>(odr_true * seconds);
        x = cosine(o[0], f, odr_true, n_mems, 100.0, 2.0, 4);
        y = cosine(o[1], f, odr_true, n_mems, -50.0, 2.0, 5);
        z = cosine(o[2], f, odr_true, n_mems, 8192.0, 2.0, 6);
    }
    ReferenceRecord reference() const { return {ref, fs, s_ref, ref_phase_deg, 10.0, false}; }
    MemsAxesRecord mems() const { return {x, y, z, odr_nominal, 32768.0, 0, std::nullopt}; }
};

} // namespace

class TestMeasurement : public QObject {
    Q_OBJECT
private slots:
    void reference_gives_a_ref_and_its_phase() {
        Synthetic s;
        s.make();
        const auto r = analyse_reference(s.reference(), s.f);
        QVERIFY2(r.ok(), r ? "" : r.error().message.c_str());
        TC_COMPARE_REL(r->a_ref_rms, std::abs(s.a), 1e-5);
        // The acceleration phasor has the sensor's phase removed.
        TC_COMPARE_ABS(std::arg(r->acceleration / s.a), 0.0, 1e-5);
        QVERIFY(!r->rejection);
        QVERIFY(r->u_a_ref_rel > 0.0 && r->u_a_ref_rel < 1e-4);
    }

    void position_outputs_relative_phases_and_quantisation() {
        Synthetic s;
        s.make();
        const auto p = analyse_position(s.reference(), s.mems(), s.f, {"P35", 45.0, Eigen::Matrix3d::Identity(), ""});
        QVERIFY2(p.ok(), p ? "" : p.error().message.c_str());
        QVERIFY2(!p->rejection, p->rejection ? p->rejection->c_str() : "");
        QCOMPARE(p->main_axis, 2);
        const PositionMeasurement& m = p->measurement;
        for (int k = 0; k < 3; ++k) {
            TC_COMPARE_ABS(std::abs(m.outputs_rms[k]), std::abs(s.o[k]), 6.0 * m.u_outputs_fit[k] + 1e-9);
        }
        // Only phases between the axes are meaningful (the MEMS clock is its own): compare them.
        TC_COMPARE_ABS(std::arg(m.outputs_rms[0] / m.outputs_rms[2]), std::arg(s.o[0] / s.o[2]), 1e-3);
        TC_COMPARE_ABS(std::arg(m.outputs_rms[1] / m.outputs_rms[2]), std::arg(s.o[1] / s.o[2]), 0.1);
        TC_COMPARE_REL(p->mems.odr_measured_hz, s.odr_true, 1e-5);
        TC_COMPARE_REL(m.a_ref_rms, std::abs(s.a), 1e-5);
        QCOMPARE(QString::fromStdString(m.plane_id), QStringLiteral("P35"));
        QCOMPARE(m.rotation_deg, 45.0);
        TC_COMPARE_REL(m.u_quantisation[0], quantisation_u_rms(s.x.size()), 1e-12);
        QVERIFY(m.dof_fit > 1000.0);
    }

    void small_axes_do_not_reject_on_snr() {
        Synthetic s;
        s.o[1] = Complex(0.5, 0.0); // far below the noise of 2 LSB: SNR < 0 dB on y
        s.make();
        const auto p = analyse_position(s.reference(), s.mems(), s.f, {"P00", 0.0, Eigen::Matrix3d::Identity(), ""});
        QVERIFY(p.ok());
        QVERIFY(p->mems_quality[1].snr_db < 30.0);
        QVERIFY2(!p->rejection, p->rejection ? p->rejection->c_str() : "");
        // Its THD in the budget is the main axis's, not the noise-dominated estimate.
        QCOMPARE(p->measurement.thd_outputs_percent[1], p->mems_quality[2].thd_percent);
    }

    void gates_data() {
        QTest::addColumn<QString>("fault");
        QTest::addColumn<QString>("reason");
        QTest::newRow("overload") << "overload" << "reference channel overloaded";
        QTest::newRow("reference clipped") << "ref_clip" << "reference channel clipped";
        QTest::newRow("gaps") << "gaps" << "MEMS record has 64 samples missing in gaps";
        QTest::newRow("fault") << "fault" << "MEMS record ended early: the board stopped sending";
        QTest::newRow("mems clipped") << "mems_clip" << "MEMS z axis clipped";
        QTest::newRow("not settled") << "drift" << "MEMS z axis: ";
        QTest::newRow("reference noisy") << "ref_noise" << "reference channel: ";
    }

    void gates() {
        QFETCH(QString, fault);
        QFETCH(QString, reason);
        Synthetic s;
        s.make();
        ReferenceRecord ref = s.reference();
        MemsAxesRecord mems = s.mems();
        std::vector<double> z = s.z;
        std::vector<double> r = s.ref;
        if (fault == QLatin1String("overload")) {
            ref.overload = true;
        } else if (fault == QLatin1String("ref_clip")) {
            ref.range_v = 0.12; // the signal's peak is 0.14 V
            for (double& v : r) {
                v = std::clamp(v, -0.12, 0.12);
            }
            ref.volts = r;
        } else if (fault == QLatin1String("gaps")) {
            mems.missing_samples = 64;
        } else if (fault == QLatin1String("fault")) {
            mems.fault = "the board stopped sending for 1 s";
        } else if (fault == QLatin1String("mems_clip")) {
            mems.full_scale_lsb = 16000.0;
            for (double& v : z) {
                v = std::clamp(v, -16000.0, 16000.0);
            }
            mems.z = z;
        } else if (fault == QLatin1String("drift")) {
            for (std::size_t i = 0; i < z.size(); ++i) {
                const double ramp = 1.0 + 0.05 * static_cast<double>(i) / static_cast<double>(z.size());
                z[i] = 8192.0 + (z[i] - 8192.0) * ramp;
            }
            mems.z = z;
        } else if (fault == QLatin1String("ref_noise")) {
            r = cosine(s.a * s.s_ref, s.f, s.fs, s.ref.size(), 0.0, 0.05, 9);
            ref.volts = r;
        }
        const auto p = analyse_position(ref, mems, s.f, {"P35", 0.0, Eigen::Matrix3d::Identity(), ""});
        QVERIFY2(p.ok(), p ? "" : p.error().message.c_str());
        QVERIFY2(p->rejection.has_value(), qPrintable(fault + QStringLiteral(" snr %1 thd %2 var %3").arg(p->reference.quality.snr_db).arg(p->reference.quality.thd_percent).arg(p->reference.quality.amplitude_variation_percent)));
        QVERIFY2(QString::fromStdString(*p->rejection).startsWith(reason),
                 p->rejection->c_str());
    }

    void unusable_records_are_errors_that_say_which() {
        Synthetic s;
        s.make();
        MemsAxesRecord mems = s.mems();
        const std::vector<double> few(3, 0.0);
        mems.x = few;
        mems.y = few;
        mems.z = few;
        const auto p = analyse_position(s.reference(), mems, s.f, {"P35", 0.0, Eigen::Matrix3d::Identity(), ""});
        QVERIFY(!p.ok());
        QVERIFY2(QString::fromStdString(p.error().message).startsWith(QStringLiteral("MEMS record: ")),
                 p.error().message.c_str());
        ReferenceRecord ref = s.reference();
        ref.sensitivity_v_per_ms2 = 0.0;
        QVERIFY(!analyse_reference(ref, s.f).ok());
    }

    void plane_axis_phasor_with_decoder_delay() {
        Synthetic s;
        s.make();
        const Complex spurious = std::polar(0.031, 0.7) * s.a; // 3.1 % of a_ref at 40°
        const double omega = 2.0 * pi * s.f;
        const double scale = 0.005; // m/s per V
        const double delay = 7.3e-6;
        const Complex velocity = spurious / Complex(0.0, omega);
        const std::vector<double> ldv =
            cosine(velocity / scale, s.f, s.fs, s.ref.size(), 0.0, 1e-5, 11, delay);
        const VibrometerRecord v{ldv, s.fs, scale, delay, 10.0, false};
        const auto a = analyse_plane_axis(s.reference(), v, s.f);
        QVERIFY2(a.ok(), a ? "" : a.error().message.c_str());
        TC_COMPARE_ABS(std::abs(a->relative), 0.031, 1e-5);
        TC_COMPARE_ABS(std::arg(a->relative), 0.7, 1e-3);
        // The floors dominate the tiny fit uncertainty.
        TC_COMPARE_REL(a->u_amplitude_ms2, 0.0025 / std::sqrt(3.0), 1e-3);
        TC_COMPARE_REL(a->u_phase_deg, 2.0, 1e-3);
        QVERIFY(!a->rejection);

        // A tiny spurious component (0.1 %) with a poor SNR is kept, not rejected.
        const std::vector<double> faint = cosine(velocity * 0.03 / scale, s.f, s.fs, s.ref.size(),
                                                 0.0, 2e-3, 12, delay);
        const auto b = analyse_plane_axis(s.reference(), {faint, s.fs, scale, delay, 10.0, false}, s.f);
        QVERIFY(b.ok());
        QVERIFY(!b->rejection);
        QVERIFY(b->u_amplitude_ms2 > a->u_amplitude_ms2);

        const auto over = analyse_plane_axis(s.reference(), {ldv, s.fs, scale, delay, 10.0, true}, s.f);
        QVERIFY(over.ok());
        QVERIFY(over->rejection && over->rejection->starts_with("vibrometer channel overloaded"));
    }
};

QTEST_GUILESS_MAIN(TestMeasurement)
#include "test_measurement.moc"
