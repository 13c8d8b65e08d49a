// The calibration of one frequency as a measurement model (METHOD.md §6), see calibration.hpp:
// validation of a point, the named inputs with their uncertainties and distributions, the
// nominal solve, and the GUM / Monte Carlo evaluation. The per-trial evaluation itself is in
// calibration_impl.hpp, the one over blocks of trials (what the Monte Carlo runs) in
// calibration_block.hpp.
#include "calibration_block.hpp"
#include "calibration_impl.hpp"

#include <triaxcal/engine/calibration.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

namespace triaxcal::engine {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

bool finite_nonneg(double v) {
    return std::isfinite(v) && v >= 0.0;
}

ModelInput make_input(std::string name, double value, double u, double dof, Distribution d) {
    return ModelInput{std::move(name), value, u, dof, d};
}

ModelInput normal_input(std::string name, double value, double u, double dof, bool student_t) {
    Result<Distribution> d = (student_t && std::isfinite(dof))
                                 ? Distribution::student_t(value, u, dof)
                                 : Distribution::normal(value, u);
    return make_input(std::move(name), value, u, dof, d ? *d : Distribution::constant(value));
}

ModelInput rectangular_input(std::string name, double value, double halfwidth) {
    Result<Distribution> d = Distribution::rectangular(value - halfwidth, value + halfwidth);
    return make_input(std::move(name), value, halfwidth / std::sqrt(3.0), inf,
                      d ? *d : Distribution::constant(value));
}

} // namespace

double quantisation_u_rms(std::size_t samples, double lsb) {
    return samples == 0 ? inf : lsb / std::sqrt(12.0 * static_cast<double>(samples));
}

Result<PlaneAtFrequency> plane_at_frequency(const PlaneCharacterisation& plane,
                                            double frequency_hz) {
    Result<PlanePoint> point = interpolate_plane(plane, frequency_hz);
    if (!point) {
        return point.error();
    }
    PlaneAtFrequency out;
    out.id = plane.id;
    out.tilt_deg = plane.tilt_deg;
    out.phasors = point->phasors;
    out.a_ref_rms_characterisation = plane.a_ref_rms;
    out.u_amplitude_ms2 = point->u_amplitude_ms2;
    out.u_phase_deg = point->u_phase_deg;
    return out;
}

CalibrationModel::CalibrationModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CalibrationModel::CalibrationModel(CalibrationModel&&) noexcept = default;
CalibrationModel& CalibrationModel::operator=(CalibrationModel&&) noexcept = default;
CalibrationModel::~CalibrationModel() = default;

const std::vector<ModelInput>& CalibrationModel::inputs() const {
    return impl_->exposed;
}

std::vector<GumInput> CalibrationModel::gum_inputs() const {
    std::vector<GumInput> v;
    v.reserve(impl_->exposed.size());
    for (const ModelInput& in : impl_->exposed) {
        v.push_back(GumInput{in.name, in.value, in.u, in.dof});
    }
    return v;
}

std::vector<McInput> CalibrationModel::mc_inputs() const {
    return impl_->mc_exposed;
}

std::vector<double> CalibrationModel::nominal_values() const {
    std::vector<double> v;
    v.reserve(impl_->exposed.size());
    for (const ModelInput& in : impl_->exposed) {
        v.push_back(in.value);
    }
    return v;
}

std::span<const std::string> CalibrationModel::output_names() {
    return Impl::element_names;
}

void CalibrationModel::evaluate(std::span<const double> x, std::span<double> y) const {
    impl_->run(x, y, impl_->tolerance, impl_->active);
}

ModelFunction CalibrationModel::function() const {
    const Impl* impl = impl_.get();
    const double tol = impl->tolerance;
    return [impl, tol](std::span<const double> x, std::span<double> y) {
        impl->run(x, y, tol, impl->active);
    };
}

ModelFunction CalibrationModel::mc_function() const {
    const Impl* impl = impl_.get();
    const double tol = impl->mc_tolerance;
    return [impl, tol](std::span<const double> x, std::span<double> y) {
        impl->run(x, y, tol, impl->mc_active);
    };
}

BlockModelFunction CalibrationModel::block_function() const {
    const Impl* impl = impl_.get();
    const double tol = impl->tolerance;
    return [impl, tol](std::size_t trials, std::span<const double> x, std::span<double> y) {
        impl->block_kernel(*impl, trials, x, y, tol, impl->active);
    };
}

BlockModelFunction CalibrationModel::mc_block_function() const {
    const Impl* impl = impl_.get();
    const double tol = impl->mc_tolerance;
    return [impl, tol](std::size_t trials, std::span<const double> x, std::span<double> y) {
        impl->block_kernel(*impl, trials, x, y, tol, impl->mc_active);
    };
}

int CalibrationModel::last_iterations() const {
    return impl_->last_iterations;
}
const SensitivitySolution& CalibrationModel::nominal_solution() const {
    return impl_->nominal;
}
const std::vector<PositionObservation>& CalibrationModel::nominal_observations() const {
    return impl_->observations;
}
const std::vector<std::string>& CalibrationModel::position_names() const {
    return impl_->names;
}

namespace {

Result<bool> validate_point(const CalibrationPoint& point) {
    const BudgetDefaults& b = point.budget;
    if (!(std::isfinite(b.reference_sensitivity) && b.reference_sensitivity > 0.0)) {
        return make_error("the reference sensitivity must be positive, got " +
                          number(b.reference_sensitivity));
    }
    if (!finite_nonneg(b.reference_U_rel_percent) || !(b.reference_k > 0.0)) {
        return make_error("the reference certificate's uncertainty needs U_rel ≥ 0 % and k > 0, "
                          "got U_rel = " +
                          number(b.reference_U_rel_percent) + " %, k = " + number(b.reference_k));
    }
    const double limits[] = {b.daq_gain_halfwidth_rel, b.tilt_halfwidth_deg,
                             b.rotation_halfwidth_deg, b.spurious_amplitude_halfwidth_ms2,
                             b.spurious_phase_u_deg};
    for (double v : limits) {
        if (!finite_nonneg(v)) {
            return make_error("the budget defaults need finite, non-negative uncertainties, "
                              "got " +
                              number(v));
        }
    }
    if (!(b.spurious_phase_dof > 0.0)) {
        return make_error("the spurious phases' degrees of freedom must be positive");
    }
    if (point.planes.empty()) {
        return make_error("no plane characterisations: every position needs its plane's "
                          "phasors at this frequency");
    }
    for (std::size_t i = 0; i < point.planes.size(); ++i) {
        const PlaneAtFrequency& pl = point.planes[i];
        if (pl.id.empty()) {
            return make_error("plane #" + std::to_string(i + 1) + " has no id");
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (point.planes[j].id == pl.id) {
                return make_error("plane \"" + pl.id +
                                  "\" is given twice: keep one "
                                  "characterisation per plane and frequency");
            }
        }
        const bool phasors_ok = std::isfinite(std::abs(pl.phasors.x)) &&
                                std::isfinite(std::abs(pl.phasors.y)) &&
                                std::isfinite(std::abs(pl.phasors.z));
        const bool u_ok = finite_nonneg(pl.u_amplitude_ms2.value_or(0.0)) &&
                          finite_nonneg(pl.u_phase_deg.value_or(0.0)) &&
                          pl.phase_dof.value_or(1.0) > 0.0;
        if (!std::isfinite(pl.tilt_deg) || !phasors_ok || !u_ok ||
            !(pl.a_ref_rms_characterisation > 0.0)) {
            return make_error("plane \"" + pl.id +
                              "\" has a non-finite tilt or phasor, a "
                              "negative uncertainty or a non-positive characterisation a_ref: "
                              "check its characterisation");
        }
    }
    for (const PositionMeasurement& p : point.positions) {
        const bool known =
            std::any_of(point.planes.begin(), point.planes.end(),
                        [&](const PlaneAtFrequency& pl) { return pl.id == p.plane_id; });
        if (!known) {
            std::string list;
            for (const PlaneAtFrequency& pl : point.planes) {
                list += (list.empty() ? "" : ", ") + pl.id;
            }
            return make_error("position at ω = " + number(p.rotation_deg) + "° refers to plane \"" +
                              p.plane_id +
                              "\", which has no characterisation at this frequency "
                              "(known planes: " +
                              list + ")");
        }
        const std::string where =
            "position on plane \"" + p.plane_id + "\" at ω = " + number(p.rotation_deg) + "°";
        if (!(std::isfinite(p.a_ref_rms) && p.a_ref_rms > 0.0)) {
            return make_error(where + " has a reference acceleration of " + number(p.a_ref_rms) +
                              " m/s²: it must be positive");
        }
        const bool finite =
            std::isfinite(p.rotation_deg) && p.axes.allFinite() && p.outputs_rms.allFinite();
        const bool u_ok =
            finite_nonneg(p.u_a_ref_fit_rel) && finite_nonneg(p.thd_ref_percent) &&
            (p.u_outputs_fit.array() >= 0.0).all() && p.u_outputs_fit.allFinite() &&
            (p.u_phase_fit_rad.array() >= 0.0).all() && p.u_phase_fit_rad.allFinite() &&
            (p.u_quantisation.array() >= 0.0).all() && p.u_quantisation.allFinite() &&
            (p.thd_outputs_percent.array() >= 0.0).all() && p.thd_outputs_percent.allFinite() &&
            finite_nonneg(p.u_mounting_rel.value_or(0.0)) && p.dof_fit > 0.0 &&
            p.mounting_dof > 0.0;
        if (!finite || !u_ok) {
            return make_error(where + " has a non-finite rotation, axes or output, or a negative "
                                      "uncertainty, THD or degrees of freedom: re-evaluate it");
        }
    }
    if (point.positions.size() < 3) {
        return make_error("need at least 3 positions, got " +
                          std::to_string(point.positions.size()) +
                          ": the 3×3 sensitivity matrix needs three independent excitation "
                          "directions");
    }
    return true;
}

} // namespace

Result<CalibrationModel> CalibrationModel::create(const CalibrationPoint& point,
                                                  const CalibrationModelOptions& options) {
    const std::string at = "at " + number(point.frequency_hz) + " Hz: ";
    if (!(std::isfinite(point.frequency_hz) && point.frequency_hz > 0.0)) {
        return make_error("the calibration frequency must be positive, got " +
                          number(point.frequency_hz) + " Hz");
    }
    if (Result<bool> ok = validate_point(point); !ok) {
        return make_error(at + ok.error().message);
    }
    const BudgetDefaults& b = point.budget;
    const bool st = options.type_a_student_t;
    auto impl = std::make_unique<Impl>();
    Impl& m = *impl;
    m.correction = point.model;
    m.tolerance = options.tolerance;
    m.mc_tolerance = options.mc_tolerance;
    m.max_iterations = std::max(1, options.max_iterations);
    m.block_kernel = detail::block_kernel_for_cpu(options.wide_vectors);
    m.s_ref_cert = b.reference_sensitivity;

    m.all.push_back(normal_input(
        "S_ref", b.reference_sensitivity,
        b.reference_sensitivity * b.reference_U_rel_percent / 100.0 / b.reference_k, inf, false));
    m.all.push_back(rectangular_input("daq_gain", 1.0, b.daq_gain_halfwidth_rel));

    // (input index, nominal degrees) of the angles, gathered into the Angles groups below.
    std::vector<std::pair<std::size_t, double>> alphas, omegas, spurious_phases, output_phases;
    std::map<std::string, std::size_t> plane_index;
    for (const PlaneAtFrequency& pa : point.planes) {
        Impl::Plane pl;
        pl.base = m.all.size();
        alphas.emplace_back(pl.base, pa.tilt_deg);
        pl.inv_a_char = 1.0 / pa.a_ref_rms_characterisation;
        m.all.push_back(rectangular_input("alpha_" + pa.id, pa.tilt_deg, b.tilt_halfwidth_deg));
        const double u_amp =
            pa.u_amplitude_ms2.value_or(b.spurious_amplitude_halfwidth_ms2 / std::sqrt(3.0));
        const double u_ph = pa.u_phase_deg.value_or(b.spurious_phase_u_deg);
        const double dof = pa.phase_dof.value_or(b.spurious_phase_dof);
        const Complex spurious[3] = {pa.phasors.x, pa.phasors.y, pa.phasors.z - 1.0};
        for (std::size_t j = 0; j < 3; ++j) {
            const std::string c = Impl::component_letter[j];
            const double phase_deg = rad_to_deg(std::arg(spurious[j]));
            m.all.push_back(rectangular_input(c + "_amp_" + pa.id,
                                              std::abs(spurious[j]) * pa.a_ref_rms_characterisation,
                                              std::sqrt(3.0) * u_amp));
            spurious_phases.emplace_back(m.all.size(), phase_deg);
            m.all.push_back(normal_input(c + "_phase_" + pa.id, phase_deg, u_ph, dof, st));
        }
        plane_index[pa.id] = m.planes.size();
        m.planes.push_back(pl);
    }

    std::map<std::string, int> name_count;
    for (const PositionMeasurement& pm : point.positions) {
        std::string name = pm.id.empty() ? pm.plane_id + "_r" + number(pm.rotation_deg) : pm.id;
        const int seen = ++name_count[name];
        if (seen > 1) {
            name += "_" + std::to_string(seen);
        }
        Impl::Position po;
        po.base = m.all.size();
        po.plane = plane_index.at(pm.plane_id);
        omegas.emplace_back(po.base + Impl::pos_omega, pm.rotation_deg);
        po.axes = pm.axes;
        po.axes_t = pm.axes.transpose();
        po.identity_axes = pm.axes == Eigen::Matrix3d::Identity();
        m.all.push_back(
            rectangular_input("omega_" + name, pm.rotation_deg, b.rotation_halfwidth_deg));
        m.all.push_back(normal_input("aref_fit_" + name, pm.a_ref_rms,
                                     pm.u_a_ref_fit_rel * pm.a_ref_rms, pm.dof_fit, st));
        const double thd = std::max(pm.thd_ref_percent, pm.thd_outputs_percent.maxCoeff()) / 100.0;
        m.all.push_back(rectangular_input(
            "thd_" + name, 0.0, b.thd_model == ThdModel::rms_difference ? 0.5 * thd * thd : thd));
        m.all.push_back(normal_input("mount_" + name, 0.0, pm.u_mounting_rel.value_or(0.0),
                                     pm.mounting_dof, st));
        for (std::size_t k = 0; k < 3; ++k) {
            const auto ki = static_cast<Eigen::Index>(k);
            const std::string o = std::string("o") + Impl::axis_letter[k];
            const Complex out = pm.outputs_rms(ki);
            const double phase_deg = rad_to_deg(std::arg(out));
            m.all.push_back(normal_input(o + "_fit_" + name, std::abs(out), pm.u_outputs_fit(ki),
                                         pm.dof_fit, st));
            output_phases.emplace_back(m.all.size(), phase_deg);
            m.all.push_back(normal_input(o + "_phase_" + name, phase_deg,
                                         rad_to_deg(pm.u_phase_fit_rad(ki)), pm.dof_fit, st));
            m.all.push_back(
                normal_input(o + "_quant_" + name, 0.0, pm.u_quantisation(ki), inf, false));
            // Weights of the least squares: the outputs' standard uncertainties (1 LSB if none).
            const double u = std::hypot(pm.u_outputs_fit(ki), pm.u_quantisation(ki));
            po.w2(ki) = u > 0.0 ? 1.0 / (u * u) : 1.0;
        }
        m.names.push_back(name);
        m.positions.push_back(po);
    }
    for (const auto* group : {&alphas, &omegas, &spurious_phases, &output_phases}) {
        if (group == &spurious_phases) {
            m.angles.phases = m.angles.input.size();
        } else if (group == &output_phases) {
            m.angles.outputs = m.angles.input.size();
        }
        for (const auto& [index, deg] : *group) {
            m.angles.add(index, deg);
        }
    }

    for (std::size_t i = 0; i < m.all.size(); ++i) {
        if (m.all[i].u > 0.0) {
            m.active.push_back(i);
            m.exposed.push_back(m.all[i]);
        }
    }
    // The Monte Carlo draws an output's fit and quantisation errors, two independent normals
    // added to the same amplitude, as one normal of u = √(u_fit² + u_quant²): the same
    // distribution of the sum, with a quarter fewer draws per trial.
    std::vector<bool> merged(m.all.size(), false);
    for (const Impl::Position& po : m.positions) {
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t fit = po.base + Impl::pos_axis + 3 * k, quant = fit + 2;
            ModelInput& f = m.all[fit];
            const ModelInput& q = m.all[quant];
            if (f.u > 0.0 && q.u > 0.0 && f.distribution.kind == DistributionKind::normal) {
                Result<Distribution> d = Distribution::normal(f.value, std::hypot(f.u, q.u));
                if (d) {
                    merged[quant] = true;
                    m.mc_active.push_back(fit);
                    m.mc_exposed.push_back(McInput{f.name + "+quant", *d});
                    merged[fit] = true;
                }
            }
        }
    }
    for (std::size_t i = 0; i < m.all.size(); ++i) {
        if (m.all[i].u > 0.0 && !merged[i]) {
            m.mc_active.push_back(i);
            m.mc_exposed.push_back(McInput{m.all[i].name, m.all[i].distribution});
        }
    }
    m.dev.resize(m.angles.input.size());
    m.sn.resize(m.angles.input.size());
    m.cs.resize(m.angles.input.size());
    m.full.resize(m.all.size());
    for (std::size_t i = 0; i < m.all.size(); ++i) {
        m.full[i] = m.all[i].value;
    }
    constexpr std::size_t lanes = Impl::lanes;
    for (std::size_t i = 0; i < m.all.size(); ++i) {
        m.lane_nominal.insert(m.lane_nominal.end(), lanes, m.all[i].value);
    }
    for (std::size_t a = 0; a < m.angles.input.size(); ++a) {
        m.lane_s0.insert(m.lane_s0.end(), lanes, m.angles.s0[a]);
        m.lane_c0.insert(m.lane_c0.end(), lanes, m.angles.c0[a]);
    }
    const std::size_t n = m.positions.size();
    m.plane_b.resize(m.planes.size());
    m.re_a.resize(n);
    m.im_a.resize(n);
    m.out.resize(n);
    m.rot.resize(n);
    m.g_all.assign(n, std::array<double, 20>{}); // the pads stay zero

    // The nominal solve at the measured values: it checks the plan and gives the warm start.
    m.build_accelerations(m.full.data());
    for (std::size_t p = 0; p < n; ++p) {
        PositionObservation obs;
        obs.label = m.names[p];
        obs.A = m.re_a[p].cast<Complex>() + Complex(0.0, 1.0) * m.im_a[p].cast<Complex>();
        obs.outputs = m.out[p];
        obs.u_outputs = m.positions[p].w2.cwiseSqrt().cwiseInverse();
        m.observations.push_back(obs);
    }
    Result<SensitivitySolution> nominal = solve_sensitivity(m.observations, options.solve);
    if (!nominal) {
        return make_error(at + nominal.error().message);
    }
    m.nominal = *nominal;
    for (std::size_t p = 0; p < n; ++p) {
        m.positions[p].rot0 = std::polar(1.0, m.nominal.theta_rad[p]);
    }
    return CalibrationModel(std::move(impl));
}

Result<CalibrationResult> evaluate_calibration(const CalibrationPoint& point,
                                               const CalibrationOptions& options) {
    Result<CalibrationModel> made = CalibrationModel::create(point, options.model);
    if (!made) {
        return made.error();
    }
    const CalibrationModel& model = *made;
    const std::string at = "at " + number(point.frequency_hz) + " Hz: ";
    const std::vector<std::string> names(CalibrationModel::output_names().begin(),
                                         CalibrationModel::output_names().end());
    const ModelFunction f = model.function();

    GumOptions gum_options = options.gum;
    gum_options.coverage_probability = options.coverage_probability;
    const std::vector<GumInput> gum_inputs = model.gum_inputs();
    Result<GumResult> gum = evaluate_gum(gum_inputs, Eigen::MatrixXd(), names, f, gum_options);
    if (!gum) {
        return make_error(at + "GUM framework: " + gum.error().message);
    }

    CalibrationResult r;
    r.frequency_hz = point.frequency_hz;
    r.model = point.model;
    r.coverage_probability = options.coverage_probability;
    r.inputs = model.inputs();
    r.gum = gum->outputs;
    r.correlation = gum->correlation;
    for (int i = 0; i < 9; ++i) {
        const GumOutput& g = r.gum[static_cast<std::size_t>(i)];
        r.S(i / 3, i % 3) = g.estimate;
        r.u_S(i / 3, i % 3) = g.u;
        r.U_S(i / 3, i % 3) = g.U;
        r.k_S(i / 3, i % 3) = g.k;
        r.nu_eff(i / 3, i % 3) = g.nu_eff;
    }

    if (options.run_mc) {
        McOptions mo;
        mo.trials = options.trials;
        mo.adaptive = options.adaptive;
        mo.significant_digits = options.significant_digits;
        mo.seed = options.seed;
        mo.coverage_probability = options.coverage_probability;
        mo.cancel = options.cancel;
        mo.threads = 1; // one core (the block function itself would allow more)
        const std::vector<McInput> mc_inputs = model.mc_inputs();
        Result<McResult> mc =
            run_monte_carlo(mc_inputs, Eigen::MatrixXd(), names, model.mc_block_function(), mo);
        if (!mc) {
            return make_error(at + "Monte Carlo: " + mc.error().message);
        }
        r.mc_run = true;
        r.mc = mc->outputs;
        r.mc_trials = mc->trials;
        r.mc_converged = mc->converged;
        r.gum_validated = true;
        for (std::size_t i = 0; i < 9; ++i) {
            r.mc_u_S(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) =
                r.mc[i].u;
            r.validation[i] = validate_gum(r.gum[i], r.mc[i], options.significant_digits);
            r.gum_validated = r.gum_validated && r.validation[i].validated;
        }
    }

    r.transverse = transverse_figures(r.S);
    r.condition_number = model.nominal_solution().condition_number;
    r.residual_rms = model.nominal_solution().residual_rms;
    for (std::size_t p = 0; p < point.positions.size(); ++p) {
        const PositionMeasurement& pm = point.positions[p];
        const PositionObservation& obs = model.nominal_observations()[p];
        PositionResult pr;
        pr.name = model.position_names()[p];
        pr.plane_id = pm.plane_id;
        const auto plane =
            std::find_if(point.planes.begin(), point.planes.end(),
                         [&](const PlaneAtFrequency& pl) { return pl.id == pm.plane_id; });
        pr.tilt_deg = plane->tilt_deg;
        pr.rotation_deg = pm.rotation_deg;
        pr.a_ref_rms = pm.a_ref_rms;
        pr.A_relative = obs.A / pm.a_ref_rms;
        pr.apparent_sensitivity = apparent_sensitivity(obs);
        pr.theta_rad = model.nominal_solution().theta_rad[p];
        r.positions.push_back(pr);
    }
    return r;
}

} // namespace triaxcal::engine
