// Spurious-motion correction (METHOD.md §3): the signed projection against a time-domain vector
// simulation, the paper's eq. (8)-(10) against a scalar transcription, the EXAMPLES.md case, and
// the interpolation of plane characterisations.
#include "near.hpp"
#include "time_domain_sim.hpp"

#include <triaxcal/engine/correction.hpp>

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

using namespace triaxcal;
using namespace triaxcal::engine;
namespace sim = triaxcal::test::sim;

namespace {

constexpr double pi = std::numbers::pi;

double wrapped_difference(double a, double b) {
    return std::remainder(a - b, 2.0 * pi);
}

// The 24 proper signed permutations, as the simulator's (index, sign) per sensor axis.
std::vector<std::array<sim::SignedAxis, 3>> proper_permutations() {
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    std::vector<std::array<sim::SignedAxis, 3>> out;
    for (const auto& perm : perms) {
        for (int signs = 0; signs < 8; ++signs) {
            std::array<sim::SignedAxis, 3> axes;
            Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
            for (int j = 0; j < 3; ++j) {
                const double s = ((signs >> j) & 1) ? -1.0 : 1.0;
                axes[static_cast<std::size_t>(j)] = {perm[j], s};
                p(perm[j], j) = s;
            }
            if (p.determinant() > 0.0) {
                out.push_back(axes);
            }
        }
    }
    return out;
}

std::string permutation_spec(const std::array<sim::SignedAxis, 3>& axes) {
    std::string spec;
    for (std::size_t j = 0; j < 3; ++j) {
        spec += std::string(j ? "," : "") + (axes[j].sign < 0 ? "-" : "") + "xyz"[axes[j].index];
    }
    return spec;
}

// The paper's eq. (8)-(10) typed in as printed (a_ref = 1): the two brackets under each root.
struct PrintedEq {
    double re[3];
    double im[3];
};

PrintedEq printed_eq_8_10(double alpha, double omega, double ax, double phx, double ay, double phy,
                          double az, double phz) {
    using std::abs;
    using std::cos;
    using std::sin;
    const double a = alpha, w = omega;
    PrintedEq e{};
    // (8)
    e.re[0] = abs(sin(a) * cos(w)) + abs(ax * cos(a) * cos(w)) * cos(phx) +
              abs(ay * sin(w)) * cos(phy) + abs(az * sin(a) * cos(w)) * cos(phz);
    e.im[0] = abs(ax * cos(a) * cos(w)) * sin(phx) + abs(ay * sin(w)) * sin(phy) +
              abs(az * sin(a) * cos(w)) * sin(phz);
    // (9)
    e.re[1] = abs(sin(a) * sin(w)) + abs(ax * cos(a) * sin(w)) * cos(phx) +
              abs(ay * cos(w)) * cos(phy) + abs(az * sin(a) * sin(w)) * cos(phz);
    e.im[1] = abs(ax * cos(a) * sin(w)) * sin(phx) + abs(ay * cos(w)) * sin(phy) +
              abs(az * sin(a) * sin(w)) * sin(phz);
    // (10)
    e.re[2] = abs(cos(a)) + abs(ax * sin(a)) * cos(phx) + abs(az * cos(a)) * cos(phz);
    e.im[2] = abs(ax * sin(a)) * sin(phx) + abs(az * cos(a)) * sin(phz);
    return e;
}

PlanePoint point(double f, Complex x, Complex y, Complex z, double u_amp = 0.001,
                 double u_ph = 2.0) {
    PlanePoint p;
    p.frequency_hz = f;
    p.phasors = {x, y, z};
    p.u_amplitude_ms2 = u_amp;
    p.u_phase_deg = u_ph;
    return p;
}

Complex polar_deg(double mag, double deg) {
    return std::polar(mag, deg_to_rad(deg));
}

} // namespace

class TestCorrection : public QObject {
    Q_OBJECT

private slots:
    void rotation_matches_time_domain_simulation();
    void imeko2020_is_eq_8_10_as_printed();
    void imeko2020_applies_the_permutation();
    void examples_md_case_data();
    void examples_md_case();
    void no_spurious_motion_gives_eq_1_to_3_data();
    void no_spurious_motion_gives_eq_1_to_3();
    void model_names();
    void interpolation_is_exact_at_knots();
    void interpolation_is_linear_in_magnitude_and_phase_data();
    void interpolation_is_linear_in_magnitude_and_phase();
    void interpolation_refuses_bad_input_data();
    void interpolation_refuses_bad_input();
};

void TestCorrection::rotation_matches_time_domain_simulation() {
    // 240 seeded cases: random tilt, rotation, sensor permutation, spurious phasors (0.2-10 %,
    // any phase) and a_ref phase; the simulation samples 10 periods at a non-integer number of
    // samples per period, so its fit is exact up to rounding.
    std::mt19937_64 rng(314159);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const auto permutations = proper_permutations();
    QCOMPARE(permutations.size(), std::size_t{24});
    double worst_mag = 0.0, worst_phase = 0.0;
    for (int trial = 0; trial < 240; ++trial) {
        const double alpha = 90.0 * uni(rng), omega = 360.0 * uni(rng) - 180.0;
        const auto& axes = permutations[static_cast<std::size_t>(trial) % permutations.size()];
        auto spurious = [&] {
            return std::polar(0.002 + 0.098 * uni(rng), 2.0 * pi * uni(rng));
        };
        const Complex X = spurious(), Y = spurious(), Z = spurious();
        const Complex a_ref = std::polar(1.0 + 19.0 * uni(rng), 2.0 * pi * uni(rng));

        sim::Placement placement;
        placement.tilt_rad = deg_to_rad(alpha);
        placement.rotation_rad = deg_to_rad(omega);
        placement.axes = axes;
        const double f = 50.0 + 1000.0 * uni(rng), fs = f * 37.3;
        const auto samples =
            sim::simulate(placement, {a_ref * X, a_ref * Y, a_ref * (1.0 + Z)}, f, fs, 373);

        const Result<Eigen::Matrix3d> p = parse_axis_permutation(permutation_spec(axes));
        QVERIFY(p.ok());
        Mounting m;
        m.tilt_deg = alpha;
        m.rotation_deg = omega;
        m.axes = *p;
        const Vector3c A = corrected_axis_accelerations(m, PlanePhasors{X, Y, 1.0 + Z});

        for (int k = 0; k < 3; ++k) {
            const Complex measured =
                sim::fit_rms_phasor(samples[static_cast<std::size_t>(k)], f, fs);
            const Complex engine = a_ref * A(k);
            const double rel = std::abs(std::abs(engine) - std::abs(measured)) / std::abs(measured);
            worst_mag = std::max(worst_mag, rel);
            TC_COMPARE_REL(std::abs(engine), std::abs(measured), 1e-9);
            const double dphi = wrapped_difference(std::arg(engine), std::arg(measured));
            worst_phase = std::max(worst_phase, std::abs(dphi));
            TC_COMPARE_ABS(dphi, 0.0, 1e-9);
        }
    }
    qInfo("worst relative magnitude difference %.2e, worst phase difference %.2e rad", worst_mag,
          worst_phase);
}

void TestCorrection::imeko2020_is_eq_8_10_as_printed() {
    std::mt19937_64 rng(2020);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (int trial = 0; trial < 300; ++trial) {
        const double alpha = 180.0 * uni(rng) - 45.0, omega = 720.0 * uni(rng) - 360.0;
        const double ax = 0.2 * uni(rng), ay = 0.2 * uni(rng), az = 0.2 * uni(rng);
        const double phx = 2 * pi * uni(rng) - pi, phy = 2 * pi * uni(rng) - pi,
                     phz = 2 * pi * uni(rng) - pi;
        Mounting m;
        m.tilt_deg = alpha;
        m.rotation_deg = omega;
        // z is the measured vertical phasor: a_ref + Z with Z = a_z',syst·e^{iφz'}.
        const PlanePhasors plane{std::polar(ax, phx), std::polar(ay, phy),
                                 1.0 + std::polar(az, phz)};
        const Vector3c A = corrected_axis_accelerations(m, plane, CorrectionModel::imeko2020);
        const PrintedEq e =
            printed_eq_8_10(deg_to_rad(alpha), deg_to_rad(omega), ax, phx, ay, phy, az, phz);
        for (int k = 0; k < 3; ++k) {
            TC_COMPARE_ABS(A(k).real(), e.re[k], 1e-14);
            TC_COMPARE_ABS(A(k).imag(), e.im[k], 1e-14);
            TC_COMPARE_REL(std::abs(A(k)), std::hypot(e.re[k], e.im[k]), 1e-13);
        }
    }
}

void TestCorrection::imeko2020_applies_the_permutation() {
    Mounting m;
    m.tilt_deg = 55.0;
    m.rotation_deg = 45.0;
    const PlanePhasors plane{polar_deg(0.03, 40.0), polar_deg(0.05, -70.0), polar_deg(1.02, 3.0)};
    const Vector3c nominal = corrected_axis_accelerations(m, plane, CorrectionModel::imeko2020);
    m.axes = *parse_axis_permutation("z,-x,-y");
    const Vector3c permuted = corrected_axis_accelerations(m, plane, CorrectionModel::imeko2020);
    // Sensor axis 1 lies along nominal z, axis 2 along −x, axis 3 along −y.
    TC_COMPARE_MATRIX(permuted, Vector3c(nominal(2), -nominal(0), -nominal(1)), 1e-15);
}

void TestCorrection::examples_md_case_data() {
    QTest::addColumn<QString>("model");
    QTest::addColumn<double>("ax");
    QTest::addColumn<double>("ay");
    QTest::addColumn<double>("az");
    // EXAMPLES.md "Projection and correction" (and METHOD.md §3): α = 35°, ω = 30°,
    // X = Y = 0.1∠20°, z = 1.01∠0° (Z = 0.01).
    QTest::newRow("rotation") << "rotation" << 0.390250 << 0.332915 << 0.881460;
    QTest::newRow("imeko2020") << "imeko2020" << 0.616735 << 0.411841 << 0.881460;
}

void TestCorrection::examples_md_case() {
    QFETCH(QString, model);
    QFETCH(double, ax);
    QFETCH(double, ay);
    QFETCH(double, az);
    const Result<CorrectionModel> parsed = parse_correction_model(model.toStdString());
    QVERIFY(parsed.ok());
    Mounting m;
    m.tilt_deg = 35.0;
    m.rotation_deg = 30.0;
    const PlanePhasors plane{polar_deg(0.1, 20.0), polar_deg(0.1, 20.0), polar_deg(1.01, 0.0)};
    const Vector3c A = corrected_axis_accelerations(m, plane, *parsed);
    TC_COMPARE_ABS(std::abs(A(0)), ax, 1e-6);
    TC_COMPARE_ABS(std::abs(A(1)), ay, 1e-6);
    TC_COMPARE_ABS(std::abs(A(2)), az, 1e-6);
}

void TestCorrection::no_spurious_motion_gives_eq_1_to_3_data() {
    QTest::addColumn<double>("tilt_deg");
    QTest::addColumn<double>("rotation_deg");
    for (double a : {0.0, 15.0, 35.0, 55.0, 75.0, 90.0}) {
        for (double w : {0.0, 45.0, 90.0, 135.0, 300.0}) {
            QTest::addRow("α=%g° ω=%g°", a, w) << a << w;
        }
    }
}

void TestCorrection::no_spurious_motion_gives_eq_1_to_3() {
    QFETCH(double, tilt_deg);
    QFETCH(double, rotation_deg);
    const double a = deg_to_rad(tilt_deg), w = deg_to_rad(rotation_deg);
    Mounting m;
    m.tilt_deg = tilt_deg;
    m.rotation_deg = rotation_deg;
    const PlanePhasors still{}; // x = y = 0, z = 1
    const Eigen::Vector3d expected(std::abs(std::sin(a) * std::cos(w)),
                                   std::abs(std::sin(a) * std::sin(w)), std::abs(std::cos(a)));
    for (CorrectionModel model : {CorrectionModel::rotation, CorrectionModel::imeko2020}) {
        const Vector3c A = corrected_axis_accelerations(m, still, model);
        TC_COMPARE_MATRIX(Eigen::Vector3d(A.cwiseAbs()), expected, 1e-15);
        TC_COMPARE_ABS(A.imag().cwiseAbs().maxCoeff(), 0.0, 0.0);
    }
    // The signed projection keeps the signs of x_M, y_M, z_M's vertical components.
    const Vector3c signed_A = corrected_axis_accelerations(m, still);
    TC_COMPARE_MATRIX(
        Eigen::Vector3d(signed_A.real()),
        Eigen::Vector3d(-std::sin(a) * std::cos(w), std::sin(a) * std::sin(w), std::cos(a)), 1e-15);
}

void TestCorrection::model_names() {
    for (CorrectionModel model : {CorrectionModel::rotation, CorrectionModel::imeko2020}) {
        const Result<CorrectionModel> back = parse_correction_model(to_string(model));
        QVERIFY(back.ok());
        QCOMPARE(*back, model);
    }
    QCOMPARE(QString::fromUtf8(to_string(CorrectionModel::imeko2020).data()), QString("imeko2020"));
    for (const char* bad : {"", "Rotation", "imeko", "eq8"}) {
        const Result<CorrectionModel> r = parse_correction_model(bad);
        QVERIFY(!r.ok());
        const QString msg = QString::fromStdString(r.error().message);
        QVERIFY2(msg.contains("\"rotation\"") && msg.contains("\"imeko2020\"") &&
                     msg.contains(QString("\"%1\"").arg(bad)),
                 qPrintable(msg));
    }
}

void TestCorrection::interpolation_is_exact_at_knots() {
    PlaneCharacterisation plane;
    plane.id = "P35";
    plane.tilt_deg = 35.0;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (double f : {1000.0, 5.0, 80.0, 3000.0, 250.0}) { // deliberately unsorted
        plane.points.push_back(point(f, polar_deg(0.1 * uni(rng), 360 * uni(rng)),
                                     polar_deg(0.1 * uni(rng), 360 * uni(rng)),
                                     polar_deg(1.0 + 0.1 * uni(rng), 10 * uni(rng)),
                                     0.001 + 0.01 * uni(rng), 1.0 + uni(rng)));
    }
    for (const PlanePoint& knot : plane.points) {
        for (double f : {knot.frequency_hz, knot.frequency_hz * (1.0 + 5e-10),
                         knot.frequency_hz * (1.0 - 5e-10)}) {
            const Result<PlanePoint> r = interpolate_plane(plane, f);
            QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
            QCOMPARE(r->phasors.x, knot.phasors.x);
            QCOMPARE(r->phasors.y, knot.phasors.y);
            QCOMPARE(r->phasors.z, knot.phasors.z);
            QCOMPARE(r->u_amplitude_ms2, knot.u_amplitude_ms2);
            QCOMPARE(r->u_phase_deg, knot.u_phase_deg);
        }
    }
}

void TestCorrection::interpolation_is_linear_in_magnitude_and_phase_data() {
    QTest::addColumn<double>("frequency");
    QTest::addColumn<double>("x_mag");
    QTest::addColumn<double>("x_deg");
    QTest::addColumn<double>("y_deg");
    QTest::addColumn<double>("z_mag");
    QTest::addColumn<double>("u_amp");
    // Knots: 100 Hz x = 0.01∠10°, y = 0.02∠170°, z = 1.00∠0°, u_amp 0.001, u_phase 1°;
    //        200 Hz x = 0.03∠50°, y = 0.02∠−170°, z = 1.04∠−4°, u_amp 0.003, u_phase 3°.
    // y wraps across ±180°: the short way is +20° over the interval.
    QTest::newRow("midpoint") << 150.0 << 0.02 << 30.0 << 180.0 << 1.02 << 0.002;
    QTest::newRow("quarter") << 125.0 << 0.015 << 20.0 << 175.0 << 1.01 << 0.0015;
    QTest::newRow("three quarters") << 175.0 << 0.025 << 40.0 << -175.0 << 1.03 << 0.0025;
}

void TestCorrection::interpolation_is_linear_in_magnitude_and_phase() {
    QFETCH(double, frequency);
    QFETCH(double, x_mag);
    QFETCH(double, x_deg);
    QFETCH(double, y_deg);
    QFETCH(double, z_mag);
    QFETCH(double, u_amp);
    PlaneCharacterisation plane;
    plane.id = "P55";
    plane.points = {point(200.0, polar_deg(0.03, 50.0), polar_deg(0.02, -170.0),
                          polar_deg(1.04, -4.0), 0.003, 3.0),
                    point(100.0, polar_deg(0.01, 10.0), polar_deg(0.02, 170.0),
                          polar_deg(1.00, 0.0), 0.001, 1.0)};
    const Result<PlanePoint> r = interpolate_plane(plane, frequency);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
    const double t = (frequency - 100.0) / 100.0;
    TC_COMPARE_ABS(r->frequency_hz, frequency, 0.0);
    TC_COMPARE_REL(std::abs(r->phasors.x), x_mag, 1e-14);
    TC_COMPARE_ABS(wrapped_difference(std::arg(r->phasors.x), deg_to_rad(x_deg)), 0.0, 1e-14);
    TC_COMPARE_REL(std::abs(r->phasors.y), 0.02, 1e-14);
    TC_COMPARE_ABS(wrapped_difference(std::arg(r->phasors.y), deg_to_rad(y_deg)), 0.0, 1e-14);
    TC_COMPARE_REL(std::abs(r->phasors.z), z_mag, 1e-14);
    TC_COMPARE_ABS(wrapped_difference(std::arg(r->phasors.z), deg_to_rad(-4.0 * t)), 0.0, 1e-14);
    TC_COMPARE_REL(r->u_amplitude_ms2, u_amp, 1e-14);
    TC_COMPARE_REL(r->u_phase_deg, 1.0 + 2.0 * t, 1e-14);
}

void TestCorrection::interpolation_refuses_bad_input_data() {
    QTest::addColumn<QString>("case_name");
    QTest::addColumn<double>("frequency");
    QTest::addColumn<QStringList>("message_parts");
    QTest::newRow("above range") << "normal" << 4000.0
                                 << QStringList{"plane P35", "4000 Hz", "5 Hz", "3000 Hz",
                                                "extrapolated"};
    QTest::newRow("below range") << "normal" << 2.5
                                 << QStringList{"plane P35", "2.5 Hz", "5 Hz", "3000 Hz"};
    QTest::newRow("just above") << "normal" << 3000.001
                                << QStringList{"plane P35", "3000.001 Hz is outside"};
    QTest::newRow("zero frequency") << "normal" << 0.0 << QStringList{"plane P35", "positive"};
    QTest::newRow("empty plane") << "empty" << 80.0 << QStringList{"plane P35", "no characterised"};
    QTest::newRow("duplicate") << "duplicate" << 80.0 << QStringList{"plane P35", "twice", "80 Hz"};
}

void TestCorrection::interpolation_refuses_bad_input() {
    QFETCH(QString, case_name);
    QFETCH(double, frequency);
    QFETCH(QStringList, message_parts);
    PlaneCharacterisation plane;
    plane.id = "P35";
    if (case_name != "empty") {
        plane.points = {point(5.0, 0.01, 0.01, 1.0), point(80.0, 0.02, 0.01, 1.0),
                        point(3000.0, 0.05, 0.03, 1.1)};
    }
    if (case_name == "duplicate") {
        plane.points.push_back(point(80.0, 0.03, 0.01, 1.0));
    }
    const Result<PlanePoint> r = interpolate_plane(plane, frequency);
    QVERIFY(!r.ok());
    const QString msg = QString::fromStdString(r.error().message);
    for (const QString& part : message_parts) {
        QVERIFY2(msg.contains(part), qPrintable("missing \"" + part + "\" in: " + msg));
    }
}

QTEST_APPLESS_MAIN(TestCorrection)
#include "test_correction.moc"
