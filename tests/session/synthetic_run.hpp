// A run directory (FORMATS.md §2) with analytic signals: a known sensitivity matrix S, known plane
// phasors, a reference sine and MEMS sines quantised to integers, written with
// rig::write_run_directory. The axis accelerations are computed here from METHOD.md §3's written-
// out projection formulas, not with the engine's frames or correction code, so an import and
// evaluation that finds S again checks the engine's chain against an independent reference.
// Cheap to make (no simulated rig): the CLI tests and the benchmark use it.
#pragma once

#include <triaxcal/engine/types.hpp>
#include <triaxcal/rig/run_directory.hpp>

#include <Eigen/Core>
#include <QDate>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace triaxcal::test {

struct SyntheticPosition {
    std::string plane;
    double tilt_deg = 0.0;
    double rotation_deg = 0.0;
};

struct SyntheticRunPlan {
    std::vector<double> frequencies_hz{80.0, 160.0, 315.0};
    std::vector<SyntheticPosition> positions{{"P00", 0, 0},   {"P35", 35, 0},  {"P35", 35, 90},
                                             {"P55", 55, 45}, {"P55", 55, -45}, {"P90", 90, 0},
                                             {"P90", 90, 90}, {"P90", 90, 45}};
    double record_seconds = 1.0;
    double sample_rate_hz = 50000.0;
    double odr_hz = 6660.0;
    double a_ref_rms = 10.0;
    double reference_sensitivity = 0.01; ///< V/(m/s²)
    double reference_phase_deg = -0.2;
    std::uint64_t noise_seed = 5; ///< small white noise on the reference (volts) and MEMS (LSB)
    /// Rows are MEMS axes, LSB/(m/s²): ~8192 LSB/g with 0.5-2 % transverse terms.
    Eigen::Matrix3d S = (Eigen::Matrix3d() << 835.0, 8.0, -12.5, 4.5, 829.0, 10.0, -6.8, 15.2, 842.0)
                            .finished();
};

/// The spurious motion of plane number `index` at f, relative to a_ref (z is the whole vertical).
inline engine::PlanePhasors synthetic_plane_phasors(std::size_t index, double f) {
    constexpr double d = std::numbers::pi / 180.0;
    const double i = static_cast<double>(index);
    engine::PlanePhasors p;
    p.x = std::polar(0.004 + 0.006 * i, (30.0 + 20.0 * i + f / 20.0) * d);
    p.y = std::polar(0.003 + 0.002 * i, (-60.0 + 15.0 * i) * d);
    p.z = 1.0 + std::polar(0.004 + 0.001 * i, (10.0 - 5.0 * i) * d);
    return p;
}

/// METHOD.md §3 written out: the axis accelerations per unit a_ref of a sensor at tilt α and
/// rotation ω on a plane moving with (X, Y, z).
inline Vector3c synthetic_axis_accelerations(double tilt_deg, double rotation_deg,
                                             const engine::PlanePhasors& p) {
    constexpr double d = std::numbers::pi / 180.0;
    const double ca = std::cos(tilt_deg * d), sa = std::sin(tilt_deg * d);
    const double cw = std::cos(rotation_deg * d), sw = std::sin(rotation_deg * d);
    Vector3c A;
    A(0) = p.x * ca * cw + p.y * sw - p.z * sa * cw;
    A(1) = -p.x * ca * sw + p.y * cw + p.z * sa * sw;
    A(2) = p.x * sa + p.z * ca;
    return A;
}

inline rig::RunDirectoryContents make_synthetic_run(const SyntheticRunPlan& plan) {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    rig::RunDirectoryContents c;
    rig::RunManifest& m = c.manifest;
    m.dut = {"Synthetic", "SYN-3", "SYN-0001", 8192.0, 4.0, plan.odr_hz};
    m.reference = {"SYN-REF", "R-1", "reference.csv"};
    m.daq.sample_rate_hz = plan.sample_rate_hz;
    c.reference.model = "SYN-REF";
    c.reference.serial = "R-1";
    c.reference.calibrated = QDate(2026, 3, 1);
    c.reference.due = QDate(2027, 3, 1);
    for (double f : {20.0, 40.0, 80.0, 160.0, 315.0, 630.0, 1250.0}) {
        c.reference.points.push_back(
            {f, plan.reference_sensitivity, plan.reference_phase_deg, 0.3, 2.0});
    }
    std::vector<std::string> planes;
    for (const SyntheticPosition& p : plan.positions) {
        if (std::find(planes.begin(), planes.end(), p.plane) != planes.end()) {
            continue;
        }
        planes.push_back(p.plane);
        rig::PlaneTable t;
        t.plane.id = p.plane;
        t.plane.tilt_deg = p.tilt_deg;
        t.plane.a_ref_rms = 10.0;
        t.measured = QDate(2026, 11, 2);
        for (double f : plan.frequencies_hz) {
            engine::PlanePoint point;
            point.frequency_hz = f;
            point.phasors = synthetic_plane_phasors(planes.size() - 1, f);
            t.plane.points.push_back(point);
        }
        c.planes.push_back(t);
        m.planes.push_back({p.plane, p.tilt_deg, "planes/" + p.plane + ".csv"});
    }

    std::mt19937_64 rng(plan.noise_seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    const auto n_ref = static_cast<std::size_t>(plan.record_seconds * plan.sample_rate_hz);
    const auto n_mems = static_cast<std::size_t>(plan.record_seconds * plan.odr_hz);
    for (std::size_t pi = 0; pi < plan.positions.size(); ++pi) {
        const SyntheticPosition& pos = plan.positions[pi];
        const std::size_t plane_index = static_cast<std::size_t>(
            std::find(planes.begin(), planes.end(), pos.plane) - planes.begin());
        for (double f : plan.frequencies_hz) {
            rig::RunPointContents data;
            std::vector<double> volts(n_ref);
            const double v_peak = std::sqrt(2.0) * plan.a_ref_rms * plan.reference_sensitivity;
            const double phase = plan.reference_phase_deg * std::numbers::pi / 180.0;
            for (std::size_t k = 0; k < n_ref; ++k) {
                const double t = static_cast<double>(k) / plan.sample_rate_hz;
                volts[k] = v_peak * std::cos(two_pi * f * t + phase) + 2e-6 * noise(rng);
            }
            data.reference_channels.push_back(std::move(volts));
            // The MEMS clock's phase against the reference is unknown (METHOD.md §5): any θ.
            const Complex theta = std::polar(1.0, 0.3 + 0.7 * static_cast<double>(pi) + f / 1000.0);
            const Vector3c A = synthetic_axis_accelerations(pos.tilt_deg, pos.rotation_deg,
                                                            synthetic_plane_phasors(plane_index, f));
            const Vector3c o = theta * (plan.S.cast<Complex>() * (plan.a_ref_rms * A));
            data.mems_samples.resize(3 * n_mems);
            for (std::size_t k = 0; k < n_mems; ++k) {
                const double t = static_cast<double>(k) / plan.odr_hz;
                const Complex rot = std::polar(std::sqrt(2.0), two_pi * f * t);
                for (int axis = 0; axis < 3; ++axis) {
                    const double v = (o(axis) * rot).real() + 0.3 * noise(rng);
                    data.mems_samples[3 * k + static_cast<std::size_t>(axis)] =
                        static_cast<std::int32_t>(std::lround(v));
                }
            }
            rig::RunPoint point;
            point.plane = pos.plane;
            point.rotation_deg = pos.rotation_deg;
            point.frequency_hz = f;
            const std::string base = "data/p" + std::to_string(pi) + "_" +
                                     std::to_string(static_cast<int>(f));
            point.reference = {base + ".wav", 0, std::nullopt};
            point.mems = {base + ".bin", rig::MemsSampleFormat::int16le};
            m.points.push_back(point);
            c.points.push_back(std::move(data));
        }
    }
    return c;
}

} // namespace triaxcal::test
