// The key independent check of the project: a whole calibration on the simulated rig, measured
// with the simulated instruments and evaluated with the engine, against the sensor the simulator
// was configured with (METHOD.md §7 steps 1-3). Four planes are characterised with the
// vibrometer along x', y', z'; eight positions on them are recorded (DAQ and MEMS on their
// instrument threads after the amplitude loop, session::settle_level and record_point); the
// engine's record analyses (analyse_plane_axis, analyse_position) and its calibration model turn
// the records into S with its GUM uncertainty — the code the sequencer runs. The simulator made
// the MEMS samples by rotating the table-frame acceleration sample by sample; the engine works
// with phasors and its correction formulas: the two share no code.
//  - With the lab's usual budget (certificate 0.3 %, tilt ±0.1°, ω ±0.5°, the paper's spurious
//    uncertainties) and a rig with certificate and tilt errors, S lies within U of the truth.
//  - With an error-free rig and a budget of only what the records say (fits, quantisation, the
//    vibrometer's fits), S lies within a few standard uncertainties of the truth: agreement to
//    the noise level.
//  - Leaving out the plane correction misses the truth by more than U where the planes move.
#include "near.hpp"
#include "sim_bench.hpp"

#include <triaxcal/engine/calibration.hpp>
#include <triaxcal/engine/measurement.hpp>
#include <triaxcal/session/acquisition.hpp>

#include <QTest>

#include <cmath>
#include <numbers>
#include <sstream>

using namespace triaxcal;
using namespace triaxcal::test;
namespace sim = triaxcal::rig::sim;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

struct PositionPlan {
    const char* plane;
    double tilt;
    double rotation;
};

const PositionPlan plan[] = {{"P00", 0, 0},    {"P35", 35, 0}, {"P35", 35, 90}, {"P55", 55, 45},
                             {"P55", 55, -45}, {"P90", 90, 0}, {"P90", 90, 90}, {"P90", 90, 45}};

struct Run {
    engine::CalibrationPoint point;
    Eigen::Matrix3d truth;
};

/// Steps 1 and 2 of the procedure on the simulated bench. `ldv_uncertainty`: give the planes
/// the uncertainties of their vibrometer fits (else the budget's defaults, the paper's).
std::optional<Run> measure(const sim::SimConfig& config, double f, bool ldv_uncertainty) {
    Bench b = Bench::make(config);
    Run run;
    run.point.frequency_hz = f;
    for (const char* id : {"P00", "P35", "P55", "P90"}) {
        const sim::PlaneModel& p = *sim::find_plane(config, id);
        const auto r = characterise_plane(b, id, p.tilt_deg, f);
        if (!r || r->overload || r->rejection) {
            qWarning("plane %s at %g Hz: %s", id, f,
                     !r             ? "not measured"
                     : r->rejection ? r->rejection->c_str()
                                    : "overload");
            return std::nullopt;
        }
        engine::PlaneAtFrequency plane;
        plane.id = id;
        plane.tilt_deg = p.tilt_deg; // what the operator declares
        plane.phasors = {r->relative(0), r->relative(1), r->relative(2)};
        plane.a_ref_rms_characterisation = 10.0;
        if (ldv_uncertainty) {
            double u_phase = 0.0;
            for (int k = 0; k < 3; ++k) {
                u_phase = std::max(u_phase, r->u(k) / std::abs(r->relative(k)));
            }
            plane.u_amplitude_ms2 = r->u.maxCoeff() * 10.0;
            plane.u_phase_deg = u_phase / deg;
        }
        run.point.planes.push_back(plane);
    }
    for (const PositionPlan& pos : plan) {
        if (!b.fixture->set_mounting({pos.plane, pos.tilt, pos.rotation, "x,y,z", true}) ||
            !set_level(b, f, 10.0)) {
            return std::nullopt;
        }
        b.rig.wait(0.2);
        const auto rec = session::record_point(*b.hosts, 2.0, true, {});
        if (!rec || !rec->mems || !rec->mems->complete()) {
            qWarning("%s ω=%g at %g Hz: %s", pos.plane, pos.rotation, f,
                     !rec ? rec.error().message.c_str() : "MEMS record not whole");
            return std::nullopt;
        }
        const auto ref = reference_record(b, rec->daq, f);
        if (!ref) {
            return std::nullopt;
        }
        const MemsAxes ax = split_axes(*rec->mems);
        engine::MemsAxesRecord mems;
        mems.x = ax.x;
        mems.y = ax.y;
        mems.z = ax.z;
        mems.odr_nominal_hz = rec->mems->settings.odr_hz;
        mems.full_scale_lsb = 32768.0;
        mems.missing_samples = rec->mems->missing_samples();
        engine::PositionSpec spec;
        spec.plane_id = pos.plane;
        spec.rotation_deg = pos.rotation;
        const auto a = engine::analyse_position(*ref, mems, f, spec);
        if (!a || a->rejection) {
            qWarning("%s ω=%g at %g Hz: %s", pos.plane, pos.rotation, f,
                     !a ? a.error().message.c_str() : a->rejection->c_str());
            return std::nullopt;
        }
        run.point.positions.push_back(a->measurement);
    }
    run.truth = b.rig.mems_sensitivity_at(f);
    return run;
}

std::string table(const Eigen::Matrix3d& S, const Eigen::Matrix3d& truth,
                  const Eigen::Matrix3d& U) {
    std::ostringstream os;
    os.precision(6);
    os << "\nengine S:\n"
       << S << "\ntruth:\n"
       << truth << "\n|difference|:\n"
       << (S - truth).cwiseAbs() << "\nU (or bound):\n"
       << U;
    return os.str();
}

} // namespace

class TestSimCalibration : public QObject {
    Q_OBJECT

private slots:
    void engine_finds_the_configured_sensor_data();
    void engine_finds_the_configured_sensor();
    void agreement_to_the_noise_level_data();
    void agreement_to_the_noise_level();
    void the_plane_correction_matters();
};

void TestSimCalibration::engine_finds_the_configured_sensor_data() {
    QTest::addColumn<double>("f");
    QTest::addColumn<quint64>("seed");
    QTest::newRow("160 Hz") << 160.0 << quint64{31};
    QTest::newRow("80 Hz, the lateral mode") << 80.0 << quint64{32};
    QTest::newRow("1.25 kHz, near the P55 mode") << 1250.0 << quint64{33};
}

void TestSimCalibration::engine_finds_the_configured_sensor() {
    QFETCH(double, f);
    QFETCH(quint64, seed);
    const auto run = measure(sim::default_sim_config(seed), f, false);
    QVERIFY(run);
    engine::CalibrationOptions options;
    options.run_mc = false;
    const auto result = engine::evaluate_calibration(run->point, options);
    QVERIFY2(result, result ? "" : result.error().message.c_str());
    const Eigen::Matrix3d diff = (result->S - run->truth).cwiseAbs();
    QVERIFY2((diff.array() <= result->U_S.array()).all(),
             table(result->S, run->truth, result->U_S).c_str());
    // The expanded uncertainty is a calibration's, not a blanket: below 1 % of the main
    // sensitivities everywhere.
    QVERIFY2(result->U_S.maxCoeff() < 0.01 * run->truth.diagonal().minCoeff(),
             table(result->S, run->truth, result->U_S).c_str());
}

void TestSimCalibration::agreement_to_the_noise_level_data() {
    QTest::addColumn<double>("f");
    QTest::newRow("40 Hz") << 40.0;
    QTest::newRow("160 Hz") << 160.0;
    QTest::newRow("2.5 kHz, the low-pass at −4 dB") << 2500.0;
}

// An error-free rig (certificate exact at its frequencies, planes at their nominal tilt): what
// is left is noise, and the budget holds only what the records say. Bound: 4 standard
// uncertainties per element (a 4σ event in any of 9 elements is a failure worth looking at).
void TestSimCalibration::agreement_to_the_noise_level() {
    QFETCH(double, f);
    sim::SimConfig c = sim::default_sim_config(41);
    for (sim::PlaneModel& p : c.planes) {
        p.tilt_error_deg = 0.0;
    }
    c.reference.certificate = sim::make_certificate(c.reference, c.seed, 0.3, 0.0);
    const auto run = measure(c, f, true);
    QVERIFY(run);
    engine::CalibrationPoint point = run->point;
    point.budget.reference_U_rel_percent = 0.0;
    point.budget.daq_gain_halfwidth_rel = 0.0;
    point.budget.tilt_halfwidth_deg = 0.0;
    point.budget.rotation_halfwidth_deg = 0.0;
    engine::CalibrationOptions options;
    options.run_mc = false;
    const auto result = engine::evaluate_calibration(point, options);
    QVERIFY2(result, result ? "" : result.error().message.c_str());
    const Eigen::Matrix3d bound = 4.0 * result->u_S;
    QVERIFY2(((result->S - run->truth).cwiseAbs().array() <= bound.array()).all(),
             table(result->S, run->truth, bound).c_str());
    // Noise-level agreement is tight: 5·10⁻⁴ of the main sensitivity or better (at 2.5 kHz the
    // low-pass leaves 40 % of the signal over the same noise).
    QVERIFY2(bound.maxCoeff() < 5e-4 * run->truth.diagonal().minCoeff(),
             table(result->S, run->truth, bound).c_str());
}

// The same measurement with the plane phasors replaced by no spurious motion (X = Y = Z = 0):
// where the planes move (near the P55 mode) the engine then misses the truth by more than U.
void TestSimCalibration::the_plane_correction_matters() {
    const auto run = measure(sim::default_sim_config(33), 1250.0, false);
    QVERIFY(run);
    engine::CalibrationPoint bare = run->point;
    for (engine::PlaneAtFrequency& p : bare.planes) {
        p.phasors = engine::PlanePhasors{};
    }
    engine::CalibrationOptions options;
    options.run_mc = false;
    const auto result = engine::evaluate_calibration(bare, options);
    QVERIFY(result);
    const Eigen::Matrix3d diff = (result->S - run->truth).cwiseAbs();
    QVERIFY2((diff.array() > result->U_S.array()).any(),
             table(result->S, run->truth, result->U_S).c_str());
}

QTEST_GUILESS_MAIN(TestSimCalibration)
#include "test_sim_calibration.moc"
