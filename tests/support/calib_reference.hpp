// Independent references for the calibration-model tests: S from perturbed inputs by the
// direct route (std::polar phasors, the library's corrected_axis_accelerations and a cold-started
// solve_sensitivity), lookups of inputs and budget lines, and a GUM/Monte Carlo table for failure
// messages.
#pragma once

#include <triaxcal/engine/calibration.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace triaxcal::test {

using namespace triaxcal::engine;

constexpr double d2r = std::numbers::pi / 180.0;

inline Eigen::Matrix3d to_matrix(std::span<const double> y) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 9; ++i) {
        m(i / 3, i % 3) = y[static_cast<std::size_t>(i)];
    }
    return m;
}

inline Eigen::Matrix3d evaluate_at(const CalibrationModel& model, const std::vector<double>& x) {
    std::vector<double> y(9);
    model.evaluate(x, y);
    return to_matrix(y);
}

inline std::size_t index_of(const CalibrationModel& model, const std::string& name) {
    const auto& in = model.inputs();
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (in[i].name == name) {
            return i;
        }
    }
    return in.size();
}

inline const BudgetLine* line_of(const GumOutput& out, const std::string& input) {
    for (const BudgetLine& l : out.budget) {
        if (l.input == input) {
            return &l;
        }
    }
    return nullptr;
}

// S from the perturbed inputs by the direct route: std::polar phasors, the library's projection
// (corrected_axis_accelerations, std::sin/cos) and a cold-started solve_sensitivity.
inline Eigen::Matrix3d direct_solution(const CalibrationModel& model, const CalibrationPoint& point,
                                       const std::vector<double>& x) {
    std::map<std::string, double> v;
    for (std::size_t i = 0; i < model.inputs().size(); ++i) {
        v[model.inputs()[i].name] = x[i];
    }
    const auto get = [&](const std::string& name, double fallback) {
        const auto it = v.find(name);
        return it == v.end() ? fallback : it->second;
    };
    const double scale =
        (get("S_ref", 1.0) / point.budget.reference_sensitivity) * get("daq_gain", 1.0);
    std::vector<PositionObservation> obs;
    for (std::size_t p = 0; p < point.positions.size(); ++p) {
        const PositionMeasurement& pm = point.positions[p];
        const std::string pos = model.position_names()[p];
        const PlaneAtFrequency* plane = nullptr;
        for (const PlaneAtFrequency& pl : point.planes) {
            if (pl.id == pm.plane_id) {
                plane = &pl;
            }
        }
        const std::string id = plane->id;
        const double ac = plane->a_ref_rms_characterisation;
        const auto phasor = [&](const std::string& c, Complex nominal) {
            return std::polar(get(c + "_amp_" + id, std::abs(nominal) * ac) / ac,
                              get(c + "_phase_" + id, std::arg(nominal) / d2r) * d2r);
        };
        const PlanePhasors ph{phasor("X", plane->phasors.x), phasor("Y", plane->phasors.y),
                              1.0 + phasor("Z", plane->phasors.z - 1.0)};
        const Mounting m{get("alpha_" + id, plane->tilt_deg), get("omega_" + pos, pm.rotation_deg),
                         pm.axes};
        const double a = get("aref_fit_" + pos, pm.a_ref_rms) * (1.0 + get("thd_" + pos, 0.0)) *
                         (1.0 + get("mount_" + pos, 0.0)) / scale;
        PositionObservation o;
        o.label = pos;
        o.A = a * corrected_axis_accelerations(m, ph, point.model);
        const char* axis[3] = {"ox", "oy", "oz"};
        for (int k = 0; k < 3; ++k) {
            const std::string ax = axis[k];
            o.outputs(k) =
                std::polar(get(ax + "_fit_" + pos, std::abs(pm.outputs_rms(k))) +
                               get(ax + "_quant_" + pos, 0.0),
                           get(ax + "_phase_" + pos, std::arg(pm.outputs_rms(k)) / d2r) * d2r);
            o.u_outputs(k) = std::hypot(pm.u_outputs_fit(k), pm.u_quantisation(k));
        }
        obs.push_back(o);
    }
    Result<SensitivitySolution> s = solve_sensitivity(obs);
    return s ? s->S : Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
}

inline std::string validation_table(const std::vector<GumOutput>& gum,
                                    const std::vector<McOutput>& mc,
                                    const std::vector<GumValidation>& v) {
    std::string text;
    for (std::size_t i = 0; i < gum.size(); ++i) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "%s: u_GUM %.5g, u_MC %.5g, k %.3f, d_low %.3g, d_high %.3g, δ %.3g%s\n",
                      gum[i].name.c_str(), gum[i].u, mc[i].u, gum[i].k, v[i].d_low, v[i].d_high,
                      v[i].delta, v[i].validated ? "" : " (not validated)");
        text += buf;
    }
    return text;
}

} // namespace triaxcal::test
