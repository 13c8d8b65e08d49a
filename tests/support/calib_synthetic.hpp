// Synthetic calibration points for the calibration-model tests, generated independently of the
// engine: the rotation from Eigen::AngleAxisd (not the engine's frames or its perturbed sines),
// outputs o_p = e^{iθ_p}·S_true·A_p with std::complex, and every quantity the model is told
// perturbed from the truth with the distribution its stated uncertainty describes (std::mt19937_64,
// not the engine's generator).
#pragma once

#include <triaxcal/engine/calibration.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace triaxcal::test {

struct SyntheticPlane {
    std::string id;
    double tilt_deg = 0.0;
    Complex x, y, z_spurious; ///< relative to a_ref; the measured vertical is 1 + z_spurious
};

struct SyntheticPosition {
    std::string plane;
    double rotation_deg = 0.0;
    double a_ref = 10.0; ///< true RMS acceleration, m/s²
    double theta = 0.0;  ///< MEMS clock phase, rad
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

struct SyntheticTruth {
    Eigen::Matrix3d S;
    std::vector<SyntheticPlane> planes;
    std::vector<SyntheticPosition> positions;
};

/// Stated uncertainties of the synthetic measurement (what the model is told, and what the
/// simulated errors are drawn from).
struct SyntheticNoise {
    double u_output_lsb = 0.5;  ///< fit u of each |o_k|, LSB; phase u = this / |o_k|
    double u_quant_lsb = 0.002; ///< after the fit
    double u_aref_fit_rel = 2e-4;
    double thd_percent = 0.5;
    double fit_dof = std::numeric_limits<double>::infinity();
};

/// Four planes (0°, 35°, 55°, 90°), eight positions, 0.5-4 % spurious motion with phases, a
/// sensor near 16384 LSB/g with 0.5-1.5 % transverse sensitivities.
inline SyntheticTruth standard_truth() {
    SyntheticTruth t;
    t.S << 1670.0, 12.0, -20.0, //
        -8.0, 1685.0, 15.0,     //
        25.0, -10.0, 1650.0;
    const auto ph = [](double mag, double deg) {
        return std::polar(mag, deg * std::numbers::pi / 180.0);
    };
    t.planes = {{"P0", 0.0, ph(0.012, 40.0), ph(0.008, -70.0), ph(0.004, 20.0)},
                {"P35", 35.0, ph(0.035, 25.0), ph(0.012, 110.0), ph(0.006, -35.0)},
                {"P55", 55.0, ph(0.028, -50.0), ph(0.020, 15.0), ph(0.005, 60.0)},
                {"P90", 90.0, ph(0.040, 80.0), ph(0.015, -120.0), ph(0.009, 150.0)}};
    t.positions = {{"P0", 0.0, 10.02, 0.3},     {"P35", 0.0, 9.97, -1.1},
                   {"P35", 90.0, 10.05, 2.0},   {"P55", 45.0, 9.95, 0.7},
                   {"P55", -45.0, 10.01, -2.5}, {"P90", 0.0, 10.03, 1.4},
                   {"P90", 90.0, 9.98, -0.2},   {"P90", 45.0, 10.0, 2.9}};
    return t;
}

/// Axis accelerations per unit a_ref for a plane and position, by an independent route.
inline Vector3c reference_axis_accelerations(double tilt_deg, double rotation_deg,
                                             const Eigen::Matrix3d& axes, Complex x, Complex y,
                                             Complex z_spurious) {
    const double d = std::numbers::pi / 180.0;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(tilt_deg * d, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rotation_deg * d, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    const Vector3c table(x, y, Complex(1.0, 0.0) + z_spurious);
    return (R * axes).transpose().cast<Complex>() * table;
}

/// The point the engine is told. With noisy = false every told value is the truth (and the
/// uncertainties are still stated); otherwise each told value is the truth plus an error drawn
/// from the distribution of its stated uncertainty (METHOD.md §6 table).
inline engine::CalibrationPoint make_point(const SyntheticTruth& truth,
                                           const engine::BudgetDefaults& budget,
                                           const SyntheticNoise& noise, std::uint64_t seed,
                                           bool noisy) {
    std::mt19937_64 gen(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> flat(-1.0, 1.0);
    const double on = noisy ? 1.0 : 0.0;
    const auto N = [&](double u) {
        return on * u * gauss(gen);
    };
    const auto U = [&](double halfwidth) {
        return on * halfwidth * flat(gen);
    };
    const double to_rad = std::numbers::pi / 180.0;
    const double a_char = 10.0;
    const double u_amp = budget.spurious_amplitude_halfwidth_ms2 / std::sqrt(3.0);

    engine::CalibrationPoint point;
    point.frequency_hz = 160.0;
    point.budget = budget;
    for (const SyntheticPlane& sp : truth.planes) {
        engine::PlaneAtFrequency pl;
        pl.id = sp.id;
        pl.tilt_deg = sp.tilt_deg + U(budget.tilt_halfwidth_deg);
        pl.a_ref_rms_characterisation = a_char;
        pl.u_amplitude_ms2 = u_amp;
        pl.u_phase_deg = budget.spurious_phase_u_deg;
        const auto told = [&](Complex c) {
            return std::polar(std::abs(c) + U(std::sqrt(3.0) * u_amp) / a_char,
                              std::arg(c) + N(budget.spurious_phase_u_deg * to_rad));
        };
        pl.phasors.x = told(sp.x);
        pl.phasors.y = told(sp.y);
        pl.phasors.z = 1.0 + told(sp.z_spurious);
        point.planes.push_back(pl);
    }
    // Shared errors of the chain, drawn once per point.
    const double s_rel = 1.0 + N(budget.reference_U_rel_percent / 100.0 / budget.reference_k);
    const double gain = 1.0 + U(budget.daq_gain_halfwidth_rel);
    const double thd = noise.thd_percent / 100.0;
    const double thd_hw =
        budget.thd_model == engine::ThdModel::rms_difference ? 0.5 * thd * thd : thd;
    for (const SyntheticPosition& sp : truth.positions) {
        const SyntheticPlane* plane = nullptr;
        for (const SyntheticPlane& p : truth.planes) {
            if (p.id == sp.plane) {
                plane = &p;
            }
        }
        const Vector3c A =
            sp.a_ref * reference_axis_accelerations(plane->tilt_deg, sp.rotation_deg, sp.axes,
                                                    plane->x, plane->y, plane->z_spurious);
        const Vector3c o = std::polar(1.0, sp.theta) * (truth.S.cast<Complex>() * A);
        engine::PositionMeasurement pm;
        pm.plane_id = sp.plane;
        pm.rotation_deg = sp.rotation_deg + U(budget.rotation_halfwidth_deg);
        pm.axes = sp.axes;
        // The reading: a_true·(S_ref,true/S_ref,cert)·gain, divided by the distortion factor
        // the model multiplies back, with the fit's own error on top.
        const double thd_dev = U(thd_hw);
        pm.a_ref_rms = sp.a_ref * s_rel * gain / (1.0 + thd_dev) * (1.0 + N(noise.u_aref_fit_rel));
        pm.u_a_ref_fit_rel = noise.u_aref_fit_rel;
        pm.dof_fit = noise.fit_dof;
        pm.thd_ref_percent = noise.thd_percent;
        for (int k = 0; k < 3; ++k) {
            const double mag = std::abs(o(k));
            const double u_ph = noise.u_output_lsb / mag;
            pm.outputs_rms(k) = std::polar(mag + N(noise.u_output_lsb) + N(noise.u_quant_lsb),
                                           std::arg(o(k)) + N(u_ph));
            pm.u_outputs_fit(k) = noise.u_output_lsb;
            pm.u_phase_fit_rad(k) = u_ph;
            pm.u_quantisation(k) = noise.u_quant_lsb;
        }
        point.positions.push_back(pm);
    }
    return point;
}

} // namespace triaxcal::test
