// The calibration of one frequency as a measurement model (METHOD.md §6): the model function
// against independent routes (a time-domain simulation, the library's own projection and solve),
// coverage of the GUM interval on noisy synthetic calibrations, the budget against analytic
// sensitivity coefficients, the GUM framework against Monte Carlo (JCGM 101 §8), and the errors.
#include "calib_reference.hpp"
#include "calib_synthetic.hpp"
#include "near.hpp"
#include "time_domain_sim.hpp"

#include <triaxcal/engine/calibration.hpp>

#include <QTest>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::engine;
using namespace triaxcal::test;

namespace {

CalibrationPoint nominal_point(const BudgetDefaults& budget = {},
                               const SyntheticNoise& noise = {}) {
    return test::make_point(test::standard_truth(), budget, noise, 1, false);
}

} // namespace

class TestCalibration : public QObject {
    Q_OBJECT

private slots:
    void recovers_true_matrix_from_time_domain_simulation();
    void model_matches_direct_route_data();
    void model_matches_direct_route();
    void model_function_survives_move();
    void inputs_are_named_and_shared_per_plane();
    void position_results();
    void true_matrix_within_expanded_uncertainty();
    void budget_reference_dominates_main_sensitivities();
    void budget_obeys_homogeneity_of_the_model();
    void distortion_and_mounting_inputs_data();
    void distortion_and_mounting_inputs();
    void quantisation_reduced_by_the_fit();
    void gum_validated_by_monte_carlo_with_normal_inputs();
    void gum_conservative_with_method_defaults();
    void monte_carlo_layout_matches_gum_layout();
    void block_evaluation_matches_per_trial_data();
    void block_evaluation_matches_per_trial();
    void monte_carlo_over_blocks_matches_per_trial();
    void monte_carlo_layout_forgets_earlier_calls();
    void errors_name_the_problem_data();
    void errors_name_the_problem();
};

// The outputs come from a sampled time-domain simulation (its own rotation by Rodrigues'
// formula and its own sine fit), with a MEMS clock phase per position: at the measured values the
// model returns the true matrix.
void TestCalibration::recovers_true_matrix_from_time_domain_simulation() {
    const SyntheticTruth truth = test::standard_truth();
    CalibrationPoint point = nominal_point();
    const double f = 160.0, fs = 6400.0;
    const std::size_t count = 6400; // whole periods
    for (std::size_t p = 0; p < truth.positions.size(); ++p) {
        const test::SyntheticPosition& sp = truth.positions[p];
        const test::SyntheticPlane* plane = nullptr;
        for (const test::SyntheticPlane& pl : truth.planes) {
            if (pl.id == sp.plane) {
                plane = &pl;
            }
        }
        test::sim::Placement place;
        place.tilt_rad = plane->tilt_deg * d2r;
        place.rotation_rad = sp.rotation_deg * d2r;
        // The MEMS clock phase as a time shift of the whole motion.
        const Complex clock = std::polar(sp.a_ref, sp.theta);
        const std::array<Complex, 3> table{clock * plane->x, clock * plane->y,
                                           clock * (1.0 + plane->z_spurious)};
        const auto axes = test::sim::simulate(place, table, f, fs, count);
        for (int k = 0; k < 3; ++k) {
            std::vector<double> y(count, 0.0);
            for (std::size_t n = 0; n < count; ++n) {
                for (int j = 0; j < 3; ++j) {
                    y[n] += truth.S(k, j) * axes[static_cast<std::size_t>(j)][n];
                }
            }
            point.positions[p].outputs_rms(k) = test::sim::fit_rms_phasor(y, f, fs);
        }
    }
    Result<CalibrationModel> model = CalibrationModel::create(point);
    QVERIFY2(model.ok(), model ? "" : model.error().message.c_str());
    const Eigen::Matrix3d S = evaluate_at(*model, model->nominal_values());
    TC_COMPARE_MATRIX(S, truth.S, 1e-9 * truth.S.norm());
    for (std::size_t p = 0; p < truth.positions.size(); ++p) {
        const double d =
            std::remainder(model->nominal_solution().theta_rad[p] - truth.positions[p].theta,
                           2.0 * std::numbers::pi);
        TC_COMPARE_ABS(d, 0.0, 1e-9);
    }
}

void TestCalibration::model_matches_direct_route_data() {
    QTest::addColumn<double>("scale");
    QTest::addColumn<int>("correction");
    // Deviations in units of each input's u. 3 u runs every series of the perturbed sines: the
    // short one (output phases, ~3·10⁻⁴ rad), the medium one (α, ω, ~10⁻² rad) and the full one
    // (spurious phases, ~0.1 rad); 40 u takes the spurious phases (2° u) to ~80°, through the
    // std::sin fallback.
    QTest::newRow("typical deviations") << 3.0 << 0;
    QTest::newRow("large deviations") << 40.0 << 0;
    QTest::newRow("imeko2020 equations") << 3.0 << 1;
}

// At random inputs around the measured values, the lean model (perturbed precomputed sines,
// warm-started solve) agrees with the direct route to rounding.
void TestCalibration::model_matches_direct_route() {
    QFETCH(double, scale);
    QFETCH(int, correction);
    CalibrationPoint point = nominal_point();
    point.model = correction == 0 ? CorrectionModel::rotation : CorrectionModel::imeko2020;
    Result<CalibrationModel> model = CalibrationModel::create(point);
    QVERIFY2(model.ok(), model ? "" : model.error().message.c_str());
    std::mt19937_64 gen(7);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const auto& in = model->inputs();
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> x = model->nominal_values();
        for (std::size_t i = 0; i < x.size(); ++i) {
            // Amplitudes of outputs and a_ref stay positive at 40 u (u ≪ value).
            x[i] += scale * in[i].u * gauss(gen);
        }
        const Eigen::Matrix3d lean = evaluate_at(*model, x);
        const Eigen::Matrix3d direct = direct_solution(*model, point, x);
        TC_COMPARE_MATRIX(lean, direct, 1e-10 * direct.norm());
    }
}

void TestCalibration::model_function_survives_move() {
    Result<CalibrationModel> made = CalibrationModel::create(nominal_point());
    QVERIFY(made.ok());
    const ModelFunction f = made->function();
    CalibrationModel moved = std::move(*made);
    std::vector<double> x = moved.nominal_values();
    x[0] *= 1.01; // S_ref: S scales with it
    std::vector<double> y(9);
    f(x, y);
    const Eigen::Matrix3d expected = 1.01 * evaluate_at(moved, moved.nominal_values());
    TC_COMPARE_MATRIX(to_matrix(y), expected, 1e-9 * expected.norm());
}

void TestCalibration::inputs_are_named_and_shared_per_plane() {
    const CalibrationPoint point = nominal_point();
    Result<CalibrationModel> model = CalibrationModel::create(point);
    QVERIFY(model.ok());
    // 2 shared, 7 per plane, per position ω, a_ref fit, THD and 3 × (fit, phase, quantisation);
    // no mounting inputs (not given).
    QCOMPARE(model->inputs().size(), std::size_t{2 + 7 * 4 + 12 * 8});
    for (const char* name : {"S_ref", "daq_gain", "alpha_P35", "X_amp_P35", "X_phase_P35",
                             "Z_phase_P90", "omega_P35_r90", "aref_fit_P55_r-45", "ox_fit_P0_r0",
                             "oy_phase_P90_r45", "oz_quant_P35_r0", "thd_P90_r90"}) {
        QVERIFY2(index_of(*model, name) < model->inputs().size(), name);
    }
    QCOMPARE(index_of(*model, "mount_P0_r0"), model->inputs().size());
    const ModelInput& alpha = model->inputs()[index_of(*model, "alpha_P35")];
    QCOMPARE(alpha.distribution.kind, DistributionKind::rectangular);
    TC_COMPARE_REL(alpha.u, 0.1 / std::sqrt(3.0), 1e-12);
    const ModelInput& xamp = model->inputs()[index_of(*model, "X_amp_P35")];
    TC_COMPARE_REL(xamp.value, 0.035 * 10.0, 1e-12);
    TC_COMPARE_REL(xamp.u, 0.0025 / std::sqrt(3.0), 1e-12);
    const ModelInput& xph = model->inputs()[index_of(*model, "X_phase_P35")];
    TC_COMPARE_ABS(xph.value, 25.0, 1e-9);
    QCOMPARE(xph.dof, 4.0);
    QCOMPARE(xph.distribution.kind, DistributionKind::normal);

    // A plane's inputs act on every position on it: raising alpha_P35 gives the S of a point
    // whose plane P35 is tilted by that much for both of its positions.
    std::vector<double> x = model->nominal_values();
    x[index_of(*model, "alpha_P35")] += 0.05;
    const Eigen::Matrix3d tilted = evaluate_at(*model, x);
    CalibrationPoint moved = point;
    for (PlaneAtFrequency& pl : moved.planes) {
        if (pl.id == "P35") {
            pl.tilt_deg += 0.05;
        }
    }
    Result<CalibrationModel> other = CalibrationModel::create(moved);
    QVERIFY(other.ok());
    const Eigen::Matrix3d expected = evaluate_at(*other, other->nominal_values());
    TC_COMPARE_MATRIX(tilted, expected, 1e-10 * expected.norm());
}

// Per position: accelerations against the independent projection, apparent sensitivities
// |o_k|/|A_k|, the MEMS clock phases of the truth; the names de-duplicate repeats.
void TestCalibration::position_results() {
    const SyntheticTruth truth = test::standard_truth();
    CalibrationPoint point = nominal_point();
    CalibrationOptions options;
    options.run_mc = false;
    Result<CalibrationResult> r = evaluate_calibration(point, options);
    QVERIFY2(r.ok(), r ? "" : r.error().message.c_str());
    QCOMPARE(r->positions.size(), truth.positions.size());
    TC_COMPARE_MATRIX(r->S, truth.S, 1e-9 * truth.S.norm());
    for (std::size_t p = 0; p < truth.positions.size(); ++p) {
        const test::SyntheticPosition& sp = truth.positions[p];
        const test::SyntheticPlane* plane = nullptr;
        for (const test::SyntheticPlane& pl : truth.planes) {
            if (pl.id == sp.plane) {
                plane = &pl;
            }
        }
        const Vector3c A = test::reference_axis_accelerations(
            plane->tilt_deg, sp.rotation_deg, sp.axes, plane->x, plane->y, plane->z_spurious);
        const PositionResult& pr = r->positions[p];
        TC_COMPARE_ABS((pr.A_relative - A).cwiseAbs().maxCoeff(), 0.0, 1e-12);
        for (int k = 0; k < 3; ++k) {
            TC_COMPARE_REL(
                pr.apparent_sensitivity(k),
                std::abs(point.positions[p].outputs_rms(k)) / (sp.a_ref * std::abs(A(k))), 1e-12);
        }
        TC_COMPARE_ABS(std::remainder(pr.theta_rad - sp.theta, 2.0 * std::numbers::pi), 0.0, 1e-9);
    }
    QCOMPARE(r->positions[2].name, std::string("P35_r90"));
    QVERIFY(r->condition_number > 1.0 && r->condition_number < 10.0);
    TC_COMPARE_REL(r->transverse.ratio_percent[0][0], 12.0 / 1670.0 * 100.0, 1e-8);

    point.positions.push_back(point.positions[2]);
    Result<CalibrationModel> repeated = CalibrationModel::create(point);
    QVERIFY(repeated.ok());
    QCOMPARE(repeated->position_names().back(), std::string("P35_r90_2"));
}

// Noisy synthetic calibrations: every told value is the truth plus an error drawn from its
// stated distribution. S ± U must cover the true matrix. With a correct u an element whose
// budget is dominated by normal inputs covers 95.45 % in expectation, so 200 trials would show
// 95 % or more only about two times in three per element; 1000 trials (σ of a coverage 0.66 %)
// allow per element ≥ 93.5 % (3 σ below 95.45 %) and, pooled over the nine elements, ≥ 95 %.
// The spread of S − S_true must also match u (σ of an estimated sd over 1000 trials: 2.2 %).
void TestCalibration::true_matrix_within_expanded_uncertainty() {
    const SyntheticTruth truth = test::standard_truth();
    const BudgetDefaults budget;
    SyntheticNoise noise;
    noise.fit_dof = 50.0;
    constexpr int trials = 1000;
    Eigen::Matrix3i inside = Eigen::Matrix3i::Zero();
    Eigen::Matrix3d err2 = Eigen::Matrix3d::Zero(), u2 = Eigen::Matrix3d::Zero();
    CalibrationOptions options;
    options.run_mc = false;
    for (int t = 0; t < trials; ++t) {
        const CalibrationPoint point =
            test::make_point(truth, budget, noise, 1000 + static_cast<std::uint64_t>(t), true);
        Result<CalibrationResult> r = evaluate_calibration(point, options);
        QVERIFY2(r.ok(), r ? "" : r.error().message.c_str());
        const Eigen::Matrix3d err = r->S - truth.S;
        err2 += err.cwiseProduct(err);
        u2 += r->u_S.cwiseProduct(r->u_S);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                inside(i, j) += std::abs(err(i, j)) <= r->U_S(i, j) ? 1 : 0;
            }
        }
    }
    const Eigen::Matrix3d coverage = inside.cast<double>() / trials * 100.0;
    const Eigen::Matrix3d spread_ratio = (err2.array() / u2.array()).sqrt().matrix();
    std::string text =
        "coverage (%) of S ± U over " + std::to_string(trials) + " trials (Sxx … Szz):";
    for (int i = 0; i < 9; ++i) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " %.1f", coverage(i / 3, i % 3));
        text += buf;
    }
    text += "; rms(S − S_true)/u:";
    for (int i = 0; i < 9; ++i) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " %.3f", spread_ratio(i / 3, i % 3));
        text += buf;
    }
    qInfo("%s", text.c_str());
    QVERIFY2(coverage.minCoeff() >= 93.5, text.c_str());
    QVERIFY2(coverage.mean() >= 95.0, text.c_str());
    QVERIFY2(spread_ratio.minCoeff() > 0.93 && spread_ratio.maxCoeff() < 1.07, text.c_str());
}

// With a large reference uncertainty (U_rel = 5 %, k = 2), S_ref dominates the main
// sensitivities: S ∝ S_ref, so c·u = S_kk·u_rel; and S ∝ daq_gain gives c = S_ij.
void TestCalibration::budget_reference_dominates_main_sensitivities() {
    BudgetDefaults budget;
    budget.reference_U_rel_percent = 5.0;
    budget.reference_sensitivity = 0.010021; // V/(m/s²): a certificate value, not 1
    CalibrationOptions options;
    options.run_mc = false;
    Result<CalibrationResult> r = evaluate_calibration(nominal_point(budget), options);
    QVERIFY2(r.ok(), r ? "" : r.error().message.c_str());
    const double u_rel = 0.025;
    for (int i = 0; i < 9; ++i) {
        const GumOutput& g = r->gum[static_cast<std::size_t>(i)];
        double shares = 0.0;
        for (const BudgetLine& l : g.budget) {
            shares += l.share;
        }
        TC_COMPARE_ABS(shares, 1.0, 1e-9);
        const BudgetLine* ref = line_of(g, "S_ref");
        QVERIFY(ref != nullptr);
        TC_COMPARE_REL(ref->contribution, g.estimate * u_rel, 1e-6);
        const BudgetLine* gain = line_of(g, "daq_gain");
        QVERIFY(gain != nullptr);
        TC_COMPARE_REL(gain->c, g.estimate, 1e-6);
        if (i % 4 == 0) { // main sensitivities
            const auto largest = std::max_element(
                g.budget.begin(), g.budget.end(), [](const BudgetLine& a, const BudgetLine& b) {
                    return std::abs(a.contribution) < std::abs(b.contribution);
                });
            QCOMPARE(largest->input, std::string("S_ref"));
            QVERIFY(ref->share > 0.9);
        }
    }
}

// Properties of the model the numerical coefficients must show: S is homogeneous of degree 1 in
// the outputs (Σ c·|o| over all output amplitudes = S_ij) and of degree −1 in the reference
// readings (Σ c·a_ref = −S_ij); a common phase of a position's outputs is absorbed by θ_p
// (Σ_k c(o_k phase) = 0 per position).
void TestCalibration::budget_obeys_homogeneity_of_the_model() {
    CalibrationOptions options;
    options.run_mc = false;
    Result<CalibrationResult> r = evaluate_calibration(nominal_point(), options);
    QVERIFY(r.ok());
    for (const GumOutput& g : r->gum) {
        double out_sum = 0.0, aref_sum = 0.0, largest_c = 0.0;
        std::map<std::string, double> phase_sum;
        for (const BudgetLine& l : g.budget) {
            if (l.input.rfind("aref_fit_", 0) == 0) {
                aref_sum += l.c * l.value;
            } else if (l.input.size() > 7 && l.input[0] == 'o' && l.input.substr(2, 5) == "_fit_") {
                out_sum += l.c * l.value;
            } else if (l.input[0] == 'o' && l.input.substr(2, 7) == "_phase_") {
                phase_sum[l.input.substr(9)] += l.c;
                largest_c = std::max(largest_c, std::abs(l.c));
            }
        }
        TC_COMPARE_REL(out_sum, g.estimate, 1e-6);
        TC_COMPARE_REL(aref_sum, -g.estimate, 1e-6);
        QCOMPARE(phase_sum.size(), std::size_t{8});
        for (const auto& [pos, sum] : phase_sum) {
            TC_COMPARE_ABS(sum, 0.0, 1e-6 * largest_c);
        }
    }
}

void TestCalibration::distortion_and_mounting_inputs_data() {
    QTest::addColumn<int>("thd_model");
    QTest::addColumn<double>("expected_halfwidth");
    // THD 2 % on the outputs (reference 0.5 %): the larger one counts.
    QTest::newRow("rms difference") << 0 << 0.5 * 0.02 * 0.02;
    QTest::newRow("fundamental bound") << 1 << 0.02;
}

void TestCalibration::distortion_and_mounting_inputs() {
    QFETCH(int, thd_model);
    QFETCH(double, expected_halfwidth);
    BudgetDefaults budget;
    budget.thd_model = thd_model == 0 ? ThdModel::rms_difference : ThdModel::fundamental_bound;
    CalibrationPoint point = nominal_point(budget);
    point.positions[0].thd_outputs_percent = Eigen::Vector3d(0.3, 2.0, 0.1);
    point.positions[0].u_mounting_rel = 1e-3;
    point.positions[0].mounting_dof = 9.0;
    CalibrationOptions options;
    options.run_mc = false;
    Result<CalibrationResult> r = evaluate_calibration(point, options);
    QVERIFY2(r.ok(), r ? "" : r.error().message.c_str());
    for (const GumOutput& g : r->gum) {
        const BudgetLine* thd = line_of(g, "thd_P0_r0");
        const BudgetLine* mount = line_of(g, "mount_P0_r0");
        QVERIFY(thd != nullptr && mount != nullptr);
        TC_COMPARE_REL(thd->u, expected_halfwidth / std::sqrt(3.0), 1e-12);
        TC_COMPARE_REL(mount->u, 1e-3, 1e-12);
        // Both are relative deviations of the position's ratio outputs/a_ref, applied to a_ref:
        // the same coefficient as that position's a_ref reading, times a_ref.
        const BudgetLine* aref = line_of(g, "aref_fit_P0_r0");
        TC_COMPARE_REL(mount->c, aref->c * aref->value, 1e-6);
        TC_COMPARE_REL(thd->c, aref->c * aref->value, 1e-6);
    }
    const auto mount_input =
        std::find_if(r->inputs.begin(), r->inputs.end(),
                     [](const ModelInput& m) { return m.name == "mount_P0_r0"; });
    QVERIFY(mount_input != r->inputs.end());
    QCOMPARE(mount_input->dof, 9.0);
}

// u(A_rms) = 1/√(12 N) LSB: against quantised records of a sine with subtractive dither (a
// uniform ±½ LSB added before rounding and removed after, which makes the quantisation error
// exactly uniform and independent of the signal), fitted by projection on cos and sin over whole
// periods. 1500 records: the sample sd is within ~2 % (1 σ) of the true one.
void TestCalibration::quantisation_reduced_by_the_fit() {
    TC_COMPARE_REL(quantisation_u_rms(20000), 1.0 / std::sqrt(12.0 * 20000.0), 1e-15);
    TC_COMPARE_REL(quantisation_u_rms(100, 4.0), 4.0 / std::sqrt(1200.0), 1e-15);
    const std::size_t n = 2000;
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> dither(-0.5, 0.5);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
    const int records = 1500;
    double sum = 0.0, sum2 = 0.0;
    for (int r = 0; r < records; ++r) {
        const double ph = phase(gen);
        double a = 0.0, b = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double w = 2.0 * std::numbers::pi * 20.0 * static_cast<double>(i) / n;
            const double d = dither(gen);
            const double y = std::round(300.0 * std::sqrt(2.0) * std::cos(w + ph) + d) - d;
            a += y * std::cos(w);
            b += y * std::sin(w);
        }
        const double rms = std::hypot(a, b) * 2.0 / static_cast<double>(n) / std::sqrt(2.0);
        sum += rms;
        sum2 += rms * rms;
    }
    const double mean = sum / records;
    const double sd = std::sqrt(sum2 / records - mean * mean);
    TC_COMPARE_REL(sd, quantisation_u_rms(n), 0.06);
}

// Where the GUM framework's assumptions hold (every input normal, infinite degrees of freedom),
// the calibration model is linear enough for the GUM interval to be validated by Monte Carlo
// (JCGM 101 §8, two significant digits) for every element. 10⁶ trials (JCGM 101's own M): the
// sampling error of the 95.45 % end points is then ~0.3 % of u, below δ (≥ 1 % of u here).
void TestCalibration::gum_validated_by_monte_carlo_with_normal_inputs() {
    BudgetDefaults budget;
    budget.spurious_phase_dof = std::numeric_limits<double>::infinity();
    Result<CalibrationModel> model = CalibrationModel::create(nominal_point(budget));
    QVERIFY(model.ok());
    std::vector<McInput> inputs = model->mc_inputs();
    for (McInput& in : inputs) {
        if (in.distribution.kind == DistributionKind::rectangular) {
            in.distribution = *Distribution::normal(in.distribution.mean(),
                                                    in.distribution.standard_uncertainty());
        }
    }
    const std::vector<std::string> names(CalibrationModel::output_names().begin(),
                                         CalibrationModel::output_names().end());
    Result<GumResult> gum =
        evaluate_gum(model->gum_inputs(), Eigen::MatrixXd(), names, model->function());
    QVERIFY(gum.ok());
    McOptions mo;
    mo.trials = 1'000'000;
    mo.seed = 11;
    mo.coverage_probability = 0.9545;
    Result<McResult> mc =
        run_monte_carlo(inputs, Eigen::MatrixXd(), names, model->mc_function(), mo);
    QVERIFY2(mc.ok(), mc ? "" : mc.error().message.c_str());
    std::vector<GumValidation> v;
    for (std::size_t i = 0; i < 9; ++i) {
        v.push_back(validate_gum(gum->outputs[i], mc->outputs[i], 2));
    }
    const std::string text = validation_table(gum->outputs, mc->outputs, v);
    qInfo("%s", text.c_str());
    for (std::size_t i = 0; i < 9; ++i) {
        QVERIFY2(v[i].validated, text.c_str());
        TC_COMPARE_REL(mc->outputs[i].u, gum->outputs[i].u, 0.005);
    }
}

// With the METHOD.md §6 defaults the transverse elements are dominated by one rectangular input
// (a position's ω, ±0.5°) or by phases with 4 degrees of freedom, where the GUM interval
// (k from ν_eff, normal shape) is wider than the Monte Carlo one: not validated, but
// conservative. evaluate_calibration reports it per element; u itself agrees (a linear model).
void TestCalibration::gum_conservative_with_method_defaults() {
    CalibrationOptions options;
    options.trials = 200'000;
    options.seed = 11;
    Result<CalibrationResult> r = evaluate_calibration(nominal_point(), options);
    QVERIFY2(r.ok(), r ? "" : r.error().message.c_str());
    QVERIFY(r->mc_run);
    QCOMPARE(r->mc_trials, std::size_t{200'000});
    const std::vector<GumValidation> v(r->validation.begin(), r->validation.end());
    const std::string text = validation_table(r->gum, r->mc, v);
    qInfo("%s", text.c_str());
    bool all = true;
    for (std::size_t i = 0; i < 9; ++i) {
        const GumOutput& g = r->gum[i];
        const McOutput& m = r->mc[i];
        TC_COMPARE_REL(m.u, g.u, 0.015);
        TC_COMPARE_REL(
            r->mc_u_S(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)), m.u,
            1e-15);
        // Same ordering as validate_gum's own result.
        QCOMPARE(r->validation[i].validated, validate_gum(g, m, 2).validated);
        all = all && r->validation[i].validated;
        // Never narrower than the Monte Carlo interval by more than δ.
        QVERIFY2(g.interval_low <= m.interval_symmetric_low + v[i].delta, text.c_str());
        QVERIFY2(g.interval_high >= m.interval_symmetric_high - v[i].delta, text.c_str());
        QVERIFY(m.interval_shortest_high - m.interval_shortest_low <=
                m.interval_symmetric_high - m.interval_symmetric_low);
    }
    QCOMPARE(r->gum_validated, all);
    QVERIFY2(!all, "expected the ω-dominated transverse elements not to validate");
}

// The Monte Carlo layout (fit and quantisation drawn as one normal) and tolerance give the same
// S as the GUM layout to far below u.
void TestCalibration::monte_carlo_layout_matches_gum_layout() {
    Result<CalibrationModel> model = CalibrationModel::create(nominal_point());
    QVERIFY(model.ok());
    const std::vector<McInput> mc = model->mc_inputs();
    const std::vector<ModelInput>& in = model->inputs();
    QCOMPARE(mc.size(), in.size() - 24); // the 24 quantisation inputs are folded in
    const auto fit = std::find_if(mc.begin(), mc.end(),
                                  [](const McInput& m) { return m.name == "ox_fit_P35_r0+quant"; });
    QVERIFY(fit != mc.end());
    TC_COMPARE_REL(fit->distribution.standard_uncertainty(), std::hypot(0.5, 0.002), 1e-12);
    CalibrationOptions options;
    options.run_mc = false;
    Result<CalibrationResult> r = evaluate_calibration(nominal_point(), options);
    QVERIFY(r.ok());
    Rng rng(21);
    std::vector<double> y_mc(9), y_gum(9);
    for (int t = 0; t < 50; ++t) {
        std::vector<double> x_mc(mc.size());
        for (std::size_t i = 0; i < mc.size(); ++i) {
            x_mc[i] = sample(mc[i].distribution, rng);
        }
        // The same point in the GUM layout: quantisation at 0, its error carried by the fit.
        std::vector<double> x_gum = model->nominal_values();
        for (std::size_t i = 0; i < mc.size(); ++i) {
            std::string name = mc[i].name;
            if (name.size() > 6 && name.substr(name.size() - 6) == "+quant") {
                name.resize(name.size() - 6);
            }
            x_gum[index_of(*model, name)] = x_mc[i];
        }
        model->mc_function()(x_mc, y_mc);
        model->function()(x_gum, y_gum);
        for (std::size_t i = 0; i < 9; ++i) {
            TC_COMPARE_ABS(y_mc[i], y_gum[i], 1e-5 * r->gum[i].u);
        }
    }
    // Mismatched layouts give NaN, which the Monte Carlo reports as an error.
    std::vector<double> x_mc(mc.size(), 0.0);
    model->function()(x_mc, y_gum);
    QVERIFY(std::isnan(y_gum[0]));
}

void TestCalibration::block_evaluation_matches_per_trial_data() {
    QTest::addColumn<bool>("mc_layout");
    QTest::addColumn<int>("correction");
    QTest::addColumn<bool>("permuted_axes");
    QTest::newRow("GUM layout") << false << 0 << false;
    QTest::newRow("Monte Carlo layout") << true << 0 << false;
    QTest::newRow("permuted sensor axes") << false << 0 << true;
    QTest::newRow("imeko2020 equations") << false << 1 << false;
}

// The block evaluation (8 trials side by side, each lane frozen once its solve has settled)
// gives every trial the S of the per-trial evaluation to rounding. The trials of a block mix
// nominal inputs with deviations of 1, 3 and 40 u, so that the lanes of a group take different
// numbers of solve iterations and different sine series (40 u reaches the std::sin fallback);
// 53 trials end in a partial group.
void TestCalibration::block_evaluation_matches_per_trial() {
    QFETCH(bool, mc_layout);
    QFETCH(int, correction);
    QFETCH(bool, permuted_axes);
    SyntheticTruth truth = standard_truth();
    if (permuted_axes) { // boards mounted turned and upside down on some positions
        truth.positions[1].axes << 0, 1, 0, 1, 0, 0, 0, 0, -1;
        truth.positions[4].axes << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    }
    CalibrationPoint point = make_point(truth, BudgetDefaults{}, SyntheticNoise{}, 1, false);
    point.model = correction == 0 ? CorrectionModel::rotation : CorrectionModel::imeko2020;
    Result<CalibrationModel> model = CalibrationModel::create(point);
    QVERIFY2(model.ok(), model ? "" : model.error().message.c_str());
    std::vector<double> mean, u;
    if (mc_layout) {
        for (const McInput& in : model->mc_inputs()) {
            mean.push_back(in.distribution.mean());
            u.push_back(in.distribution.standard_uncertainty());
        }
    } else {
        for (const ModelInput& in : model->inputs()) {
            mean.push_back(in.value);
            u.push_back(in.u);
        }
    }
    const std::size_t n = mean.size(), count = 53;
    const double scales[] = {0.0, 1.0, 3.0, 40.0};
    std::mt19937_64 gen(17);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::vector<double> x(n * count);
    for (std::size_t t = 0; t < count; ++t) {
        const double scale = scales[(t * 7 + t / 4) % 4];
        for (std::size_t i = 0; i < n; ++i) {
            x[i * count + t] = mean[i] + scale * u[i] * gauss(gen);
        }
    }
    const BlockModelFunction block =
        mc_layout ? model->mc_block_function() : model->block_function();
    const ModelFunction single = mc_layout ? model->mc_function() : model->function();
    std::vector<double> y(9 * count, 0.0);
    block(count, x, y);
    std::vector<double> xt(n), yt(9);
    std::vector<int> iterations;
    for (std::size_t t = 0; t < count; ++t) {
        for (std::size_t i = 0; i < n; ++i) {
            xt[i] = x[i * count + t];
        }
        single(xt, yt);
        iterations.push_back(model->last_iterations());
        Eigen::Matrix3d from_block;
        for (std::size_t e = 0; e < 9; ++e) {
            from_block(static_cast<Eigen::Index>(e / 3), static_cast<Eigen::Index>(e % 3)) =
                y[e * count + t];
        }
        const Eigen::Matrix3d expected = to_matrix(yt);
        TC_COMPARE_MATRIX(from_block, expected, 1e-12 * expected.cwiseAbs().maxCoeff());
    }
    // The lanes of some group did settle after different numbers of iterations.
    bool mixed = false;
    for (std::size_t g = 0; g + 8 <= count; g += 8) {
        const auto [lo, hi] = std::minmax_element(iterations.begin() + static_cast<long>(g),
                                                  iterations.begin() + static_cast<long>(g + 8));
        mixed = mixed || *lo != *hi;
    }
    QVERIFY(mixed);
    // The AVX2 kernel (taken where the CPU has it) and the baseline one give the same bits.
    CalibrationModelOptions baseline;
    baseline.wide_vectors = false;
    Result<CalibrationModel> narrow = CalibrationModel::create(point, baseline);
    QVERIFY(narrow.ok());
    std::vector<double> y_narrow(9 * count, 0.0);
    (mc_layout ? narrow->mc_block_function() : narrow->block_function())(count, x, y_narrow);
    for (std::size_t k = 0; k < y.size(); ++k) {
        QCOMPARE(std::bit_cast<std::uint64_t>(y_narrow[k]), std::bit_cast<std::uint64_t>(y[k]));
    }
    // Inputs of the other layout give NaN, which the Monte Carlo reports as an error.
    const BlockModelFunction other =
        mc_layout ? model->block_function() : model->mc_block_function();
    other(count, x, y);
    QVERIFY(std::isnan(y[0]) && std::isnan(y.back()));
}

// Monte Carlo over blocks (what evaluate_calibration runs) against Monte Carlo trial by trial:
// the same draws, so the same results up to the rounding of the block evaluation; and the block
// function shares no scratch, so two threads give the single-threaded results bit for bit.
void TestCalibration::monte_carlo_over_blocks_matches_per_trial() {
    Result<CalibrationModel> model = CalibrationModel::create(nominal_point());
    QVERIFY(model.ok());
    const std::vector<McInput> inputs = model->mc_inputs();
    const std::vector<std::string> names(CalibrationModel::output_names().begin(),
                                         CalibrationModel::output_names().end());
    McOptions mo;
    mo.trials = 25'000;
    mo.seed = 3;
    mo.coverage_probability = 0.9545;
    Result<McResult> trial = run_monte_carlo(inputs, {}, names, model->mc_function(), mo);
    Result<McResult> blocks = run_monte_carlo(inputs, {}, names, model->mc_block_function(), mo);
    mo.threads = 2;
    Result<McResult> threaded = run_monte_carlo(inputs, {}, names, model->mc_block_function(), mo);
    QVERIFY(trial.ok() && blocks.ok() && threaded.ok());
    for (std::size_t j = 0; j < 9; ++j) {
        const McOutput& a = trial->outputs[j];
        const McOutput& b = blocks->outputs[j];
        const McOutput& c = threaded->outputs[j];
        const double tol = 1e-12 * 1700.0; // |S| ≤ 1700 LSB/(m/s²)
        TC_COMPARE_ABS(b.mean, a.mean, tol);
        TC_COMPARE_ABS(b.u, a.u, tol);
        TC_COMPARE_ABS(b.interval_symmetric_low, a.interval_symmetric_low, tol);
        TC_COMPARE_ABS(b.interval_symmetric_high, a.interval_symmetric_high, tol);
        TC_COMPARE_ABS(b.interval_shortest_low, a.interval_shortest_low, tol);
        TC_COMPARE_ABS(b.interval_shortest_high, a.interval_shortest_high, tol);
        QCOMPARE(c.mean, b.mean);
        QCOMPARE(c.u, b.u);
        QCOMPARE(c.interval_symmetric_low, b.interval_symmetric_low);
        QCOMPARE(c.interval_shortest_high, b.interval_shortest_high);
    }
    TC_COMPARE_MATRIX(blocks->correlation, trial->correlation, 1e-9);
}

// evaluate_calibration runs the GUM framework (function()) before the Monte Carlo on the same
// model: the GUM layout's quantisation inputs, which the Monte Carlo layout folds into the fits,
// must not linger from those calls into mc_function()'s results (they did, by ~10⁻¹⁰ of S).
void TestCalibration::monte_carlo_layout_forgets_earlier_calls() {
    Result<CalibrationModel> used = CalibrationModel::create(nominal_point());
    Result<CalibrationModel> fresh = CalibrationModel::create(nominal_point());
    QVERIFY(used.ok() && fresh.ok());
    std::vector<double> x_gum = used->nominal_values();
    const auto& in = used->inputs();
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (in[i].name.find("_quant_") != std::string::npos) {
            x_gum[i] += 1.0; // 1 LSB, 500 u
        }
    }
    std::vector<double> y(9), y_used(9), y_fresh(9);
    used->function()(x_gum, y);
    std::vector<double> x_mc;
    for (const McInput& m : used->mc_inputs()) {
        x_mc.push_back(m.distribution.mean() + 0.5 * m.distribution.standard_uncertainty());
    }
    used->mc_function()(x_mc, y_used);
    fresh->mc_function()(x_mc, y_fresh);
    for (std::size_t e = 0; e < 9; ++e) {
        QCOMPARE(std::bit_cast<std::uint64_t>(y_used[e]), std::bit_cast<std::uint64_t>(y_fresh[e]));
    }
}

void TestCalibration::errors_name_the_problem_data() {
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("expected");
    QTest::newRow("unknown plane") << 0 << "refers to plane \"P99\"";
    QTest::newRow("fewer than 3 positions") << 1 << "need at least 3 positions, got 2";
    QTest::newRow("degenerate plan") << 2 << "degenerate";
    QTest::newRow("plane given twice") << 3 << "plane \"P35\" is given twice";
    QTest::newRow("non-positive a_ref") << 4 << "reference acceleration of -1";
    QTest::newRow("negative uncertainty") << 5 << "negative";
    QTest::newRow("zero frequency") << 6 << "frequency must be positive";
}

void TestCalibration::errors_name_the_problem() {
    QFETCH(int, which);
    QFETCH(QString, expected);
    CalibrationPoint point = nominal_point();
    switch (which) {
    case 0:
        point.positions[3].plane_id = "P99";
        break;
    case 1:
        point.positions.resize(2);
        break;
    case 2: // only the bare table without spurious motion: neither x nor y is excited
        point.planes[0].phasors = PlanePhasors{};
        for (PositionMeasurement& p : point.positions) {
            p.plane_id = "P0";
        }
        break;
    case 3:
        point.planes.push_back(point.planes[1]);
        break;
    case 4:
        point.positions[1].a_ref_rms = -1.0;
        break;
    case 5:
        point.positions[1].u_outputs_fit(2) = -0.1;
        break;
    case 6:
        point.frequency_hz = 0.0;
        break;
    default:
        break;
    }
    Result<CalibrationModel> model = CalibrationModel::create(point);
    QVERIFY(!model.ok());
    const QString message = QString::fromStdString(model.error().message);
    QVERIFY2(message.contains(expected), qPrintable(message));
    if (which != 6) {
        QVERIFY2(message.startsWith("at 160 Hz: "), qPrintable(message));
    }
    if (which == 0) {
        QVERIFY2(message.contains("P0, P35, P55, P90"), qPrintable(message));
    }
    if (which == 2) {
        QVERIFY2(message.contains("x") && message.contains("y"), qPrintable(message));
    }
    Result<CalibrationResult> r = evaluate_calibration(point);
    QVERIFY(!r.ok());
    QCOMPARE(QString::fromStdString(r.error().message), message);
}

QTEST_APPLESS_MAIN(TestCalibration)
#include "test_calibration.moc"
