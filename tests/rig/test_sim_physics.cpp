// Physics of the simulated rig (docs/simulator.md): what the simulated instruments measure,
// evaluated with the engine's fits, against the configured ground truth.
//  - The vibrometer along x', y', z' reproduces each plane's configured table response
//    (exciter cross-axis and lateral mode, the plane's bending modes), and the spurious motion
//    spans the paper's 0.1 %-10 % of a_ref with phases that move with frequency.
//  - The MEMS outputs equal H(f)·S·(R(α, ω)·P)ᵀ·A'·a_arm, with R built here by Eigen's
//    AngleAxis, P by the engine's parser and H evaluated here from the filter's coefficients, up
//    to one common clock phase; the offsets equal S·(R·P)ᵀ·(0, 0, g) + bias; full scale clips.
//  - The reference channel follows the reference's sensitivity, its certificate lies within its
//    stated uncertainty, and the exciter's distortion shows in the reference's THD.
#include "near.hpp"
#include "sim_bench.hpp"

#include <triaxcal/engine/frames.hpp>
#include <triaxcal/engine/quality.hpp>
#include <triaxcal/engine/signals.hpp>
#include <triaxcal/rig/reference_table.hpp>

#include <Eigen/Geometry>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace triaxcal;
using namespace triaxcal::test;
namespace sim = triaxcal::rig::sim;

Q_DECLARE_METATYPE(std::string)

namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

const sim::PlaneModel& plane_of(const sim::SimConfig& c, const std::string& id) {
    return *sim::find_plane(c, id);
}

/// Relative standard uncertainty of the certificate's complex value: its sensitivity and phase.
double certificate_u(const sim::ReferenceCertificate& c) {
    return std::hypot(c.rows.front().u_rel_percent / 100.0 / c.rows.front().k, 0.2 * deg);
}

/// The test's own evaluation of the low-pass H(z) at f from its coefficients.
Complex lowpass_at(const sim::MemsModel& m, double f, double odr_true) {
    const sim::Biquad b = sim::mems_lowpass(m);
    const Complex z1 = std::exp(Complex(0.0, -2.0 * pi * f / (m.oversampling * odr_true)));
    return (b.b0 + b.b1 * z1 + b.b2 * z1 * z1) / (1.0 + b.a1 * z1 + b.a2 * z1 * z1);
}

/// The sensor's axes in the table frame, built from the physical description (tilt about y',
/// turn about the plane's normal), independently of the simulator and the engine.
Eigen::Matrix3d sensor_axes(double tilt_deg, double rotation_deg, const std::string& axes) {
    const auto p = engine::parse_axis_permutation(axes);
    return (Eigen::AngleAxisd(tilt_deg * deg, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rotation_deg * deg, Eigen::Vector3d::UnitZ()))
               .toRotationMatrix() *
           p.value();
}

} // namespace

class TestSimPhysics : public QObject {
    Q_OBJECT

private slots:
    void vibrometer_reproduces_the_plane_modes_data();
    void vibrometer_reproduces_the_plane_modes();
    void spurious_motion_spans_the_papers_range();
    void mems_outputs_are_the_rotated_table_motion_data();
    void mems_outputs_are_the_rotated_table_motion();
    void gravity_offsets_follow_the_mounting_data();
    void gravity_offsets_follow_the_mounting();
    void full_scale_clips();
    void reference_channel_and_certificate();
    void exciter_distortion_shows_in_the_reference();
};

void TestSimPhysics::vibrometer_reproduces_the_plane_modes_data() {
    QTest::addColumn<std::string>("plane");
    QTest::addColumn<double>("tilt");
    QTest::addColumn<double>("f");
    QTest::newRow("P00 table, 5 Hz") << std::string("P00") << 0.0 << 5.0;
    QTest::newRow("P00 table, 3 kHz") << std::string("P00") << 0.0 << 3000.0;
    QTest::newRow("P15 near the lateral mode") << std::string("P15") << 15.0 << 80.0;
    QTest::newRow("P15 first bending mode") << std::string("P15") << 15.0 << 1850.0;
    QTest::newRow("P35 between modes") << std::string("P35") << 35.0 << 315.0;
    QTest::newRow("P35 second bending mode") << std::string("P35") << 35.0 << 2380.0;
    QTest::newRow("P55 20 Hz") << std::string("P55") << 55.0 << 20.0;
    QTest::newRow("P75 1.25 kHz") << std::string("P75") << 75.0 << 1250.0;
    QTest::newRow("P90 bracket mode") << std::string("P90") << 90.0 << 620.0;
    QTest::newRow("P90 bracket 3 kHz") << std::string("P90") << 90.0 << 3000.0;
}

// The plane characterisation of METHOD.md §7 step 1 with the simulated instruments: fits at the
// known frequency, velocity → acceleration with the decoder delay, divided by a_ref from the
// reference channel through the certificate. Tolerance: 5 standard uncertainties of the two
// fits, plus 4 standard uncertainties of the certificate on the value (the certificate's real
// error is a draw of half its u, so the bound is 8 of those).
void TestSimPhysics::vibrometer_reproduces_the_plane_modes() {
    QFETCH(std::string, plane);
    QFETCH(double, tilt);
    QFETCH(double, f);
    Bench b = Bench::make(sim::default_sim_config(11));
    const auto reading = characterise_plane(b, plane, tilt, f);
    QVERIFY(reading);
    QVERIFY(!reading->overload);
    const Vector3c truth =
        sim::table_response(b.rig.config().exciter, plane_of(b.rig.config(), plane), f);
    const double u_cert = certificate_u(b.certificate());
    for (int k = 0; k < 3; ++k) {
        const double tol = 5.0 * reading->u(k) + 4.0 * u_cert * std::abs(truth(k));
        const double err = std::abs(reading->relative(k) - truth(k));
        QVERIFY2(err <= tol, qPrintable(QString("axis %1: measured %2∠%3°, truth %4∠%5°, |diff| "
                                                "%6 > tolerance %7")
                                            .arg("xyz"[k])
                                            .arg(std::abs(reading->relative(k)))
                                            .arg(std::arg(reading->relative(k)) / deg)
                                            .arg(std::abs(truth(k)))
                                            .arg(std::arg(truth(k)) / deg)
                                            .arg(err)
                                            .arg(tol)));
    }
    // The vertical motion is a_ref plus a small spurious part.
    QVERIFY(std::abs(reading->relative(2) - 1.0) < 0.1);
}

// METHOD.md §3 / the paper §5: "the amplitude of spurious components vary as a function of
// frequency between 0.1 % and 10 % of the reference acceleration". Measured with the LDV on the
// inclined planes and the bracket, at low frequency, around the lateral mode, between and on the
// bending modes.
void TestSimPhysics::spurious_motion_spans_the_papers_range() {
    Bench b = Bench::make(sim::default_sim_config(3));
    double smallest = 1.0;
    double largest = 0.0;
    for (const sim::PlaneModel& p : b.rig.config().planes) {
        if (p.tilt_deg == 0.0) {
            continue;
        }
        std::vector<double> freqs{5.0, 25.0, 80.0, 400.0, 3000.0};
        for (const sim::PlaneMode& m : p.modes) {
            freqs.push_back(m.frequency_hz);
        }
        std::vector<double> phases_x;
        for (double f : freqs) {
            const auto r = characterise_plane(b, p.id, p.tilt_deg, f);
            QVERIFY(r);
            for (int k = 0; k < 2; ++k) {
                smallest = std::min(smallest, std::abs(r->relative(k)));
                largest = std::max(largest, std::abs(r->relative(k)));
            }
            QVERIFY2(std::abs(r->relative(2) - 1.0) < 0.12,
                     qPrintable(QString("%1 at %2 Hz: z' %3")
                                    .arg(p.id.c_str())
                                    .arg(f)
                                    .arg(std::abs(r->relative(2)))));
            phases_x.push_back(std::arg(r->relative(0)));
        }
        // Phases that depend on frequency: the x' phase of each plane moves by more than 90°.
        double spread = 0.0;
        for (double a : phases_x) {
            for (double c : phases_x) {
                spread = std::max(spread, std::abs(std::remainder(a - c, 2.0 * pi)));
            }
        }
        QVERIFY2(
            spread > 90.0 * deg,
            qPrintable(QString("%1: x' phases span only %2°").arg(p.id.c_str()).arg(spread / deg)));
    }
    QVERIFY2(smallest < 0.002, qPrintable(QString("smallest horizontal motion %1").arg(smallest)));
    QVERIFY2(largest > 0.06 && largest < 0.15,
             qPrintable(QString("largest horizontal motion %1").arg(largest)));
}

void TestSimPhysics::mems_outputs_are_the_rotated_table_motion_data() {
    QTest::addColumn<std::string>("plane");
    QTest::addColumn<double>("tilt");
    QTest::addColumn<double>("rotation");
    QTest::addColumn<std::string>("axes");
    QTest::addColumn<double>("f");
    QTest::addColumn<double>("range_g");
    const auto row = [](const char* name, const char* plane, double tilt, double rot,
                        const char* axes, double f, double range) {
        QTest::newRow(name) << std::string(plane) << tilt << rot << std::string(axes) << f << range;
    };
    row("P00 level, 160 Hz", "P00", 0, 0, "x,y,z", 160, 4);
    row("P15 ω=120 swapped axes, 2.5 kHz", "P15", 15, 120, "y,x,-z", 2500, 4);
    row("P35 ω=30, 80 Hz", "P35", 35, 30, "x,y,z", 80, 4);
    row("P55 ω=-45 upside down, 1 kHz", "P55", 55, -45, "x,-y,-z", 1000, 4);
    row("P55 ω=60 at ±8 g, 315 Hz", "P55", 55, 60, "x,y,z", 315, 8);
    row("P75 ω=10, 40 Hz", "P75", 75, 10, "x,y,z", 40, 4);
    row("P90 ω=90 on its mode, 620 Hz", "P90", 90, 90, "x,y,z", 620, 4);
    row("P90 ω=0, 5 Hz", "P90", 90, 0, "z,x,y", 5, 4);
    row("P35 ω=200 turned, 3 kHz", "P35", 35, 200, "-x,-y,z", 3000, 4);
}

// The sensor's outputs, fitted by the engine in the sensor's own clock, against the configured
// truth: o = H(f)·S·(R·P)ᵀ·A'(f)·a_arm with one unknown common phase (the clock). Tolerance:
// 5 standard uncertainties of each output's fit (noise and quantisation are in its residual).
void TestSimPhysics::mems_outputs_are_the_rotated_table_motion() {
    QFETCH(std::string, plane);
    QFETCH(double, tilt);
    QFETCH(double, rotation);
    QFETCH(std::string, axes);
    QFETCH(double, f);
    QFETCH(double, range_g);
    Bench b = Bench::make(sim::default_sim_config(29));
    const sim::SimConfig& c = b.rig.config();
    QVERIFY(b.fixture->set_mounting({plane, tilt, rotation, axes, true}));
    QCOMPARE(*b.board->set_range(range_g), range_g);
    QVERIFY(set_level(b, f, 10.0));
    const auto rec = b.board->record(2.0, {});
    QVERIFY(rec);
    QVERIFY(rec->complete());
    const MemsAxes ax = split_axes(*rec);
    const auto ph = engine::mems_axis_phasors(ax.x, ax.y, ax.z, rec->settings.odr_hz, f);
    QVERIFY2(ph, ph ? "" : ph.error().message.c_str());

    // The truth, computed here.
    const sim::PlaneModel& p = plane_of(c, plane);
    const double odr_true = c.mems.odr_hz * (1.0 + c.mems.odr_error);
    const Eigen::Matrix3d M = sensor_axes(p.tilt_deg + p.tilt_error_deg, rotation, axes);
    const double lsb_per_g = 32768.0 / range_g;
    const Eigen::Matrix3d S = c.mems.gain * lsb_per_g / standard_gravity;
    const Vector3c table = sim::table_response(c.exciter, p, f) * b.rig.armature_acceleration();
    const Vector3c expected = lowpass_at(c.mems, f, odr_true) *
                              (S.cast<Complex>() * (M.transpose().cast<Complex>() * table));

    const Complex common = expected.dot(ph->outputs_rms); // Σ conj(e_k)·o_k
    const Complex clock = common / std::abs(common);
    for (int k = 0; k < 3; ++k) {
        const Complex o = ph->outputs_rms(k);
        const double u = std::hypot(ph->u_outputs_rms(k), std::abs(o) * ph->u_phase_rad(k));
        const double err = std::abs(o - clock * expected(k));
        QVERIFY2(err <= 5.0 * u + 1e-9 * std::abs(expected(k)),
                 qPrintable(QString("axis %1: fitted %2 LSB, truth %3 LSB, |diff| %4 > 5·u = %5")
                                .arg("xyz"[k])
                                .arg(std::abs(o))
                                .arg(std::abs(expected(k)))
                                .arg(err)
                                .arg(5.0 * u)));
    }
    // The 4-parameter fit finds the sensor's true ODR, off nominal.
    TC_COMPARE_ABS(ph->odr_measured_hz, odr_true, 5.0 * ph->u_odr_measured_hz + 1e-9 * odr_true);
    QVERIFY(std::abs(odr_true - c.mems.odr_hz) > 1e-3 * c.mems.odr_hz);
    // Gravity (and the zero-g bias) in the offsets: the sensor reads +g along z' at rest.
    const Eigen::Vector3d gravity =
        S * (M.transpose() * Eigen::Vector3d(0.0, 0.0, standard_gravity)) +
        c.mems.bias_g * lsb_per_g;
    for (int k = 0; k < 3; ++k) {
        TC_COMPARE_ABS(ph->offsets(k), gravity(k),
                       5.0 * ph->fits[static_cast<std::size_t>(k)].u_offset + 0.5);
    }
}

void TestSimPhysics::gravity_offsets_follow_the_mounting_data() {
    QTest::addColumn<std::string>("plane");
    QTest::addColumn<double>("tilt");
    QTest::addColumn<double>("rotation");
    QTest::addColumn<std::string>("axes");
    QTest::addColumn<bool>("mounted");
    QTest::newRow("level: z reads +1 g")
        << std::string("P00") << 0.0 << 0.0 << std::string("x,y,z") << true;
    QTest::newRow("level upside down: z reads −1 g")
        << std::string("P00") << 0.0 << 0.0 << std::string("x,-y,-z") << true;
    QTest::newRow("P35 ω=30") << std::string("P35") << 35.0 << 30.0 << std::string("x,y,z") << true;
    QTest::newRow("P55 ω=-120 swapped")
        << std::string("P55") << 55.0 << -120.0 << std::string("y,z,x") << true;
    QTest::newRow("P90 ω=0: x reads −1 g")
        << std::string("P90") << 90.0 << 0.0 << std::string("x,y,z") << true;
    QTest::newRow("not mounted: level on the bench")
        << std::string("P75") << 75.0 << 40.0 << std::string("x,y,z") << false;
}

// With the exciter off, the record's means are the static outputs S·(R·P)ᵀ·(0, 0, g) + bias.
void TestSimPhysics::gravity_offsets_follow_the_mounting() {
    QFETCH(std::string, plane);
    QFETCH(double, tilt);
    QFETCH(double, rotation);
    QFETCH(std::string, axes);
    QFETCH(bool, mounted);
    Bench b = Bench::make(sim::default_sim_config(5));
    const sim::SimConfig& c = b.rig.config();
    QVERIFY(b.fixture->set_mounting({plane, tilt, rotation, axes, mounted}));
    const auto rec = b.board->record(1.0, {});
    QVERIFY(rec);
    const MemsAxes ax = split_axes(*rec);
    const sim::PlaneModel& p = plane_of(c, plane);
    const Eigen::Matrix3d M = mounted ? sensor_axes(p.tilt_deg + p.tilt_error_deg, rotation, axes)
                                      : Eigen::Matrix3d::Identity();
    const double lsb_per_g = rec->settings.lsb_per_g;
    const Eigen::Vector3d expected =
        c.mems.gain * (M.transpose() * Eigen::Vector3d(0.0, 0.0, 1.0)) * lsb_per_g +
        c.mems.bias_g * lsb_per_g;
    const std::vector<double>* v[3] = {&ax.x, &ax.y, &ax.z};
    const double sigma =
        c.mems.noise_ug_per_rthz * 1e-6 * std::sqrt(b.rig.mems_odr_true_hz() / 2.0) * lsb_per_g;
    for (int k = 0; k < 3; ++k) {
        double mean = 0.0;
        for (double s : *v[k]) {
            mean += s;
        }
        mean /= static_cast<double>(v[k]->size());
        TC_COMPARE_ABS(mean, expected(k),
                       5.0 * sigma / std::sqrt(static_cast<double>(v[k]->size())) + 0.5);
    }
    if (plane == "P00") {
        QVERIFY(std::abs(std::abs(expected(2)) - lsb_per_g) < 0.1 * lsb_per_g);
        QCOMPARE(expected(2) > 0.0, axes == "x,y,z");
    }
}

// ±2 g holds 1 g of gravity plus 1.7 g of vibration on z only by clipping at the int16 limit;
// ±4 g does not clip.
void TestSimPhysics::full_scale_clips() {
    for (double range : {2.0, 4.0}) {
        Bench b = Bench::make(sim::default_sim_config(8));
        QCOMPARE(*b.board->set_range(range), range);
        QVERIFY(set_level(b, 160.0, 12.0));
        const auto rec = b.board->record(1.0, {});
        QVERIFY(rec);
        const MemsAxes ax = split_axes(*rec);
        const std::size_t clipped = engine::count_clipped(ax.z, 32768.0, 0.995);
        const double top = *std::max_element(ax.z.begin(), ax.z.end());
        if (range == 2.0) {
            QVERIFY2(clipped > 100, qPrintable(QString("%1 clipped samples").arg(clipped)));
            QCOMPARE(top, 32767.0);
        } else {
            QCOMPARE(clipped, std::size_t{0});
            QVERIFY(top < 32000.0);
        }
        QCOMPARE(engine::count_clipped(ax.x, 32768.0, 0.995), std::size_t{0});
    }
}

// The reference channel is the armature acceleration times the reference's true sensitivity;
// the certificate, what the lab has, lies within its stated expanded uncertainty of the truth.
void TestSimPhysics::reference_channel_and_certificate() {
    Bench b = Bench::make(sim::default_sim_config(13));
    const sim::SimConfig& c = b.rig.config();
    // Up to 3150 Hz, the default plan's last frequency and the certificate's last row.
    for (double f : {5.0, 80.0, 1000.0, 3000.0, 3150.0}) {
        QVERIFY(set_level(b, f, 10.0));
        b.rig.wait(0.2);
        const auto rec = b.daq->acquire(1.0, {});
        QVERIFY(rec);
        const auto fit = engine::fit_sine3(rec->channels[0], rec->sample_rate_hz, f);
        QVERIFY(fit);
        const Complex volts =
            sim::reference_sensitivity(c.reference, f) * b.rig.armature_acceleration();
        TC_COMPARE_REL(fit->amplitude_rms(), std::abs(volts), 1e-4);
        // Through the certificate, within 10 m/s² ± the certificate's uncertainty.
        TC_COMPARE_REL(fit->amplitude_rms() / std::abs(*b.certificate().sensitivity_at(f)), 10.0,
                       0.004);
    }
    for (const sim::CertificateRow& row : c.reference.certificate.rows) {
        const Complex s = sim::reference_sensitivity(c.reference, row.frequency_hz);
        TC_COMPARE_REL(row.sensitivity_v_per_ms2, std::abs(s), row.u_rel_percent / 100.0);
        TC_COMPARE_ABS(row.phase_deg, std::arg(s) / deg, 0.4);
    }
    // The CSV form of FORMATS.md §8.
    const std::string csv = c.reference.certificate.to_csv();
    QVERIFY(csv.rfind("# triaxcal-reference/1 model=\"SIM-REF 8305\" serial=", 0) == 0);
    QVERIFY(csv.find("\nfrequency_hz,sensitivity_v_per_ms2,phase_deg,U_rel_percent,k\n5,") !=
            std::string::npos);
    // … which the lab's reference-table reader takes back, value for value.
    const auto table = rig::parse_reference_table(csv, "simulated certificate");
    QVERIFY2(table, table ? "" : table.error().message.c_str());
    QCOMPARE(table->model, std::string("SIM-REF 8305"));
    QCOMPARE(table->points.size(), c.reference.certificate.rows.size());
    for (std::size_t i = 0; i < table->points.size(); ++i) {
        QCOMPARE(table->points[i].sensitivity_v_per_ms2,
                 c.reference.certificate.rows[i].sensitivity_v_per_ms2);
        QCOMPARE(table->points[i].phase_deg, c.reference.certificate.rows[i].phase_deg);
    }
    // Both interpolate alike between the certificate's frequencies.
    const auto mine = b.certificate().sensitivity_at(700.0);
    const auto theirs = rig::interpolate_reference(*table, 700.0);
    QVERIFY(mine && theirs);
    TC_COMPARE_REL(std::abs(*mine), theirs->sensitivity_v_per_ms2, 1e-12);
}

// The armature's 2nd and 3rd harmonics as configured, seen through the flat reference.
void TestSimPhysics::exciter_distortion_shows_in_the_reference() {
    Bench b = Bench::make(sim::default_sim_config(2));
    const double f = 160.0;
    QVERIFY(set_level(b, f, 10.0));
    const auto rec = b.daq->acquire(2.0, {});
    QVERIFY(rec);
    const auto d = engine::analyse_distortion(rec->channels[0], rec->sample_rate_hz, f);
    QVERIFY(d);
    const sim::ExciterModel& e = b.rig.config().exciter;
    TC_COMPARE_REL(d->harmonic_relative[0], std::abs(e.distortion_h2), 0.01);
    TC_COMPARE_REL(d->harmonic_relative[1], std::abs(e.distortion_h3), 0.01);
    QVERIFY(d->thd_percent > 0.1 && d->thd_percent < 1.0);
}

QTEST_GUILESS_MAIN(TestSimPhysics)
#include "test_sim_physics.moc"
