// Frames and signed projections (METHOD.md §2): R(α, ω), the mounting permutation and the
// nominal axis accelerations of eq. (1)-(3).
#include "near.hpp"

#include <triaxcal/engine/frames.hpp>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <QTest>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::engine;

Q_DECLARE_METATYPE(Eigen::Matrix3d)

namespace {

// The METHOD.md §2 table of MEMS axes in the table frame, typed in from the text.
Eigen::Matrix3d method_axes(double a, double w) {
    Eigen::Matrix3d m;
    m.col(0) << std::cos(a) * std::cos(w), std::sin(w), -std::sin(a) * std::cos(w);
    m.col(1) << -std::cos(a) * std::sin(w), std::cos(w), std::sin(a) * std::sin(w);
    m.col(2) << std::sin(a), 0.0, std::cos(a);
    return m;
}

// Builds P from "which nominal axis (0..2), which sign" per sensor axis.
Eigen::Matrix3d signed_permutation(int ix, int sx, int iy, int sy, int iz, int sz) {
    Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
    p(ix, 0) = sx;
    p(iy, 1) = sy;
    p(iz, 2) = sz;
    return p;
}

} // namespace

class TestFrames : public QObject {
    Q_OBJECT

private slots:
    void rotation_matches_method_axes_data();
    void rotation_matches_method_axes();
    void rotation_is_proper_orthonormal();
    void rotation_is_ry_times_rz();
    void mounting_multiplies_permutation_on_the_right();
    void parse_good_permutations_data();
    void parse_good_permutations();
    void parse_bad_permutations_data();
    void parse_bad_permutations();
    void every_signed_permutation_round_trips_or_is_refused();
    void nominal_accelerations_are_eq_1_to_3_data();
    void nominal_accelerations_are_eq_1_to_3();
};

void TestFrames::rotation_matches_method_axes_data() {
    QTest::addColumn<double>("tilt_deg");
    QTest::addColumn<double>("rotation_deg");
    QTest::newRow("bare table") << 0.0 << 0.0;
    QTest::newRow("bare table, 90°") << 0.0 << 90.0;
    QTest::newRow("15°, 0°") << 15.0 << 0.0;
    QTest::newRow("35°, 30°") << 35.0 << 30.0;
    QTest::newRow("55°, 45°") << 55.0 << 45.0;
    QTest::newRow("75°, 135°") << 75.0 << 135.0;
    QTest::newRow("90° bracket, 45°") << 90.0 << 45.0;
    QTest::newRow("negative angles") << -20.0 << -250.0;
}

void TestFrames::rotation_matches_method_axes() {
    QFETCH(double, tilt_deg);
    QFETCH(double, rotation_deg);
    const double a = deg_to_rad(tilt_deg), w = deg_to_rad(rotation_deg);
    TC_COMPARE_MATRIX(rotation_matrix(a, w), method_axes(a, w), 1e-15);
    // The z' axis seen from the MEMS (third row) is what eq. (1)-(3) project on.
    TC_COMPARE_ABS(std::abs(rotation_matrix(a, w)(2, 0)), std::abs(std::sin(a) * std::cos(w)),
                   1e-15);
}

void TestFrames::rotation_is_proper_orthonormal() {
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> angle(-2.0 * std::numbers::pi, 2.0 * std::numbers::pi);
    for (int i = 0; i < 500; ++i) {
        const Eigen::Matrix3d r = rotation_matrix(angle(rng), angle(rng));
        TC_COMPARE_MATRIX(r.transpose() * r, Eigen::Matrix3d::Identity(), 1e-15);
        TC_COMPARE_ABS(r.determinant(), 1.0, 1e-15);
    }
}

void TestFrames::rotation_is_ry_times_rz() {
    // Composition order against Eigen's own axis-angle rotations.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    for (int i = 0; i < 200; ++i) {
        const double a = angle(rng), w = angle(rng);
        const Eigen::Matrix3d expected = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(w, Eigen::Vector3d::UnitZ()))
                                             .toRotationMatrix();
        TC_COMPARE_MATRIX(rotation_matrix(a, w), expected, 1e-15);
    }
}

void TestFrames::mounting_multiplies_permutation_on_the_right() {
    Mounting m;
    m.tilt_deg = 35.0;
    m.rotation_deg = 30.0;
    m.axes = signed_permutation(1, 1, 2, -1, 0, -1); // "y,-z,-x"
    const Eigen::Matrix3d r = method_axes(deg_to_rad(35.0), deg_to_rad(30.0));
    const Eigen::Matrix3d rp = mounting_matrix(m);
    // Sensor axis 1 is nominal y, sensor axis 2 is −z, sensor axis 3 is −x.
    TC_COMPARE_MATRIX(rp.col(0), r.col(1), 1e-15);
    TC_COMPARE_MATRIX(rp.col(1), Eigen::Vector3d(-r.col(2)), 1e-15);
    TC_COMPARE_MATRIX(rp.col(2), Eigen::Vector3d(-r.col(0)), 1e-15);
    TC_COMPARE_ABS(rp.determinant(), 1.0, 1e-15);
}

void TestFrames::parse_good_permutations_data() {
    QTest::addColumn<QString>("spec");
    QTest::addColumn<QString>("canonical");
    QTest::addColumn<Eigen::Matrix3d>("expected");
    QTest::newRow("identity") << "x,y,z"
                              << "x,y,z" << signed_permutation(0, 1, 1, 1, 2, 1);
    QTest::newRow("upside down") << "x,-y,-z"
                                 << "x,-y,-z" << signed_permutation(0, 1, 1, -1, 2, -1);
    QTest::newRow("spaces and plus") << " +x , -y ,  -z "
                                     << "x,-y,-z" << signed_permutation(0, 1, 1, -1, 2, -1);
    QTest::newRow("upper case") << "-X,Y,-Z"
                                << "-x,y,-z" << signed_permutation(0, -1, 1, 1, 2, -1);
    QTest::newRow("cyclic") << "z,x,y"
                            << "z,x,y" << signed_permutation(2, 1, 0, 1, 1, 1);
    QTest::newRow("quarter turn") << "y,-x,z"
                                  << "y,-x,z" << signed_permutation(1, 1, 0, -1, 2, 1);
}

void TestFrames::parse_good_permutations() {
    QFETCH(QString, spec);
    QFETCH(QString, canonical);
    QFETCH(Eigen::Matrix3d, expected);
    const Result<Eigen::Matrix3d> p = parse_axis_permutation(spec.toStdString());
    QVERIFY2(p.ok(), p.ok() ? "" : p.error().message.c_str());
    TC_COMPARE_MATRIX(*p, expected, 0.0);
    QCOMPARE(QString::fromStdString(format_axis_permutation(*p)), canonical);
}

void TestFrames::parse_bad_permutations_data() {
    QTest::addColumn<QString>("spec");
    QTest::addColumn<QStringList>("message_parts");
    QTest::newRow("empty") << "" << QStringList{"1 entry:", "expected three"};
    QTest::newRow("two entries") << "x,y" << QStringList{"\"x,y\"", "2 entries", "expected three"};
    QTest::newRow("four entries") << "x,y,z,x" << QStringList{"4 entries", "expected three"};
    QTest::newRow("unknown axis") << "x,w,z"
                                  << QStringList{"entry 2", "\"w\"", "expected x, y or z"};
    QTest::newRow("empty entry") << "x,,z" << QStringList{"entry 2", "\"\"", "expected x, y or z"};
    QTest::newRow("two letters") << "xy,z,-x"
                                 << QStringList{"entry 1", "\"xy\"", "expected x, y or z"};
    QTest::newRow("double sign") << "x,--y,z" << QStringList{"entry 2", "\"--y\""};
    QTest::newRow("number") << "1,2,3" << QStringList{"entry 1", "\"1\""};
    QTest::newRow("repeated axis") << "x,-x,z" << QStringList{"axis x twice", "entries 1 and 2"};
    QTest::newRow("repeated z") << "z,y,z" << QStringList{"axis z twice", "entries 1 and 3"};
    QTest::newRow("mirror image") << "y,x,z" << QStringList{"mirror image", "\"y,x,-z\""};
    QTest::newRow("one sign flipped") << "x,y,-z" << QStringList{"mirror image", "\"x,y,z\""};
}

void TestFrames::parse_bad_permutations() {
    QFETCH(QString, spec);
    QFETCH(QStringList, message_parts);
    const Result<Eigen::Matrix3d> p = parse_axis_permutation(spec.toStdString());
    QVERIFY(!p.ok());
    const QString message = QString::fromStdString(p.error().message);
    for (const QString& part : message_parts) {
        QVERIFY2(message.contains(part), qPrintable("missing \"" + part + "\" in: " + message));
    }
}

void TestFrames::every_signed_permutation_round_trips_or_is_refused() {
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    const char* names = "xyz";
    int accepted = 0;
    for (const auto& perm : perms) {
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
            std::string spec;
            for (int j = 0; j < 3; ++j) {
                const bool negative = (signs >> j) & 1;
                p(perm[j], j) = negative ? -1.0 : 1.0;
                spec += std::string(j ? "," : "") + (negative ? "-" : "") + names[perm[j]];
            }
            QCOMPARE(QString::fromStdString(format_axis_permutation(p)),
                     QString::fromStdString(spec));
            const Result<Eigen::Matrix3d> parsed = parse_axis_permutation(spec);
            QCOMPARE(parsed.ok(), p.determinant() > 0.0);
            if (parsed.ok()) {
                ++accepted;
                TC_COMPARE_MATRIX(*parsed, p, 0.0);
            }
        }
    }
    QCOMPARE(accepted, 24); // the proper rotations among the 48 signed permutations
}

void TestFrames::nominal_accelerations_are_eq_1_to_3_data() {
    QTest::addColumn<double>("tilt_deg");
    QTest::addColumn<double>("rotation_deg");
    for (double a : {0.0, 15.0, 35.0, 55.0, 75.0, 90.0}) {
        for (double w : {0.0, 30.0, 45.0, 90.0, 200.0}) {
            QTest::addRow("α=%g° ω=%g°", a, w) << a << w;
        }
    }
}

void TestFrames::nominal_accelerations_are_eq_1_to_3() {
    QFETCH(double, tilt_deg);
    QFETCH(double, rotation_deg);
    const double a = deg_to_rad(tilt_deg), w = deg_to_rad(rotation_deg);
    Mounting m;
    m.tilt_deg = tilt_deg;
    m.rotation_deg = rotation_deg;
    const Eigen::Vector3d n = nominal_axis_accelerations(m);
    // The paper's eq. (1)-(3), a_ref = 1.
    TC_COMPARE_ABS(std::abs(n(0)), std::abs(std::sin(a) * std::cos(w)), 1e-15);
    TC_COMPARE_ABS(std::abs(n(1)), std::abs(std::sin(a) * std::sin(w)), 1e-15);
    TC_COMPARE_ABS(std::abs(n(2)), std::abs(std::cos(a)), 1e-15);
    // Signed: the z' components of x_M, y_M, z_M.
    TC_COMPARE_MATRIX(
        n, Eigen::Vector3d(-std::sin(a) * std::cos(w), std::sin(a) * std::sin(w), std::cos(a)),
        1e-15);
    // Upside down ("x,-y,-z") flips the signs of y and z only.
    m.axes = signed_permutation(0, 1, 1, -1, 2, -1);
    const Eigen::Vector3d flipped = nominal_axis_accelerations(m);
    TC_COMPARE_MATRIX(flipped, Eigen::Vector3d(n(0), -n(1), -n(2)), 1e-15);
}

QTEST_APPLESS_MAIN(TestFrames)
#include "test_frames.moc"
