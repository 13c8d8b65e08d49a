// Sensitivities (METHOD.md §5): the 3×3 matrix and per-position clock phases recovered from
// synthetic positions, the sign convention, degenerate plans, the apparent sensitivities, the
// transverse figures and the deviation from nominal.
#include "near.hpp"

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/sensitivity.hpp>

#include <Eigen/QR>
#include <QTest>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::engine;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double a_ref = 10.0; // m/s² RMS

struct Plan {
    double tilt_deg;
    double rotation_deg;
};

// The standard plan: bare table, the four planes and the 90° bracket, ω = 0° and 45° on the
// inclined ones.
std::vector<Plan> standard_plan() {
    std::vector<Plan> plan{{0.0, 0.0}};
    for (double a : {15.0, 35.0, 55.0, 75.0, 90.0}) {
        plan.push_back({a, 0.0});
        plan.push_back({a, 45.0});
    }
    return plan;
}

// A sensor near 16384 LSB/g with transverse terms of 0.5-3 % of the main, random signs.
Eigen::Matrix3d random_matrix(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    Eigen::Matrix3d S;
    for (int k = 0; k < 3; ++k) {
        const double main = 16384.0 / standard_gravity * (0.95 + 0.1 * uni(rng));
        for (int j = 0; j < 3; ++j) {
            const double sign = uni(rng) < 0.5 ? -1.0 : 1.0;
            S(k, j) = k == j ? main : sign * main * (0.005 + 0.025 * uni(rng));
        }
    }
    return S;
}

struct Synthetic {
    std::vector<PositionObservation> positions;
    std::vector<double> theta;
};

// A_p from the engine's correction with spurious phasors of spur_lo..spur_hi (any phase),
// outputs o_p = e^{iθ_p}·S·A_p without noise.
Synthetic synthesise(const Eigen::Matrix3d& S, const std::vector<Plan>& plan, std::mt19937_64& rng,
                     bool random_theta, double spur_lo = 0.002, double spur_hi = 0.10) {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    auto spurious = [&] {
        return std::polar(spur_lo + (spur_hi - spur_lo) * uni(rng), 2.0 * pi * uni(rng));
    };
    Synthetic out;
    for (const Plan& p : plan) {
        Mounting m;
        m.tilt_deg = p.tilt_deg;
        m.rotation_deg = p.rotation_deg;
        const PlanePhasors plane{spurious(), spurious(), 1.0 + spurious()};
        PositionObservation obs;
        obs.label = "α=" + std::to_string(p.tilt_deg) + " ω=" + std::to_string(p.rotation_deg);
        obs.A = a_ref * corrected_axis_accelerations(m, plane);
        const double theta = random_theta ? 2.0 * pi * uni(rng) - pi : 0.0;
        obs.outputs = std::polar(1.0, theta) * (S.cast<Complex>() * obs.A);
        obs.u_outputs = Eigen::Vector3d(0.5 + uni(rng), 0.5 + uni(rng), 0.5 + uni(rng));
        out.positions.push_back(obs);
        out.theta.push_back(theta);
    }
    return out;
}

double max_theta_error(const std::vector<double>& got, const std::vector<double>& expected) {
    double worst = 0.0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        worst = std::max(worst, std::abs(std::remainder(got[i] - expected[i], 2.0 * pi)));
    }
    return worst;
}

double weighted_cost(std::span<const PositionObservation> pos, const Eigen::Matrix3d& S,
                     const std::vector<double>& theta) {
    double sum = 0.0;
    for (std::size_t i = 0; i < pos.size(); ++i) {
        const Vector3c r =
            pos[i].outputs * std::polar(1.0, -theta[i]) - S.cast<Complex>() * pos[i].A;
        sum += (r.cwiseAbs2().array() / pos[i].u_outputs.array().square()).sum();
    }
    return sum;
}

QString message_of(const Result<SensitivitySolution>& r) {
    return r.ok() ? QString("(no error)") : QString::fromStdString(r.error().message);
}

} // namespace

class TestSensitivity : public QObject {
    Q_OBJECT

private slots:
    void recovers_known_matrix_data();
    void recovers_known_matrix();
    void warm_start_gives_the_same_solution();
    void noisy_data_reaches_the_least_squares_minimum();
    void sign_is_fixed_by_positive_main_sensitivities();
    void degenerate_positions_are_rejected_data();
    void degenerate_positions_are_rejected();
    void bad_inputs_are_rejected();
    void apparent_sensitivity_of_a_diagonal_sensor();
    void transverse_figures_by_hand();
    void deviation_from_nominal_by_hand();
    void magnitude_shortcut_is_worse();
};

void TestSensitivity::recovers_known_matrix_data() {
    QTest::addColumn<bool>("random_theta");
    QTest::addColumn<double>("spur_hi");
    QTest::addColumn<int>("seed");
    QTest::newRow("common clock, spurious ≤ 10 %") << false << 0.10 << 11;
    QTest::newRow("own clock phase per position, spurious ≤ 10 %") << true << 0.10 << 12;
    QTest::newRow("own clock phase per position, spurious ≤ 1 %") << true << 0.01 << 13;
    QTest::newRow("own clock phase per position, spurious ≤ 30 %") << true << 0.30 << 14;
    QTest::newRow("stress: spurious ≤ 80 %") << true << 0.80 << 15;
}

void TestSensitivity::recovers_known_matrix() {
    QFETCH(bool, random_theta);
    QFETCH(double, spur_hi);
    QFETCH(int, seed);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    int most_iterations = 0;
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Matrix3d S = random_matrix(rng);
        const Synthetic syn = synthesise(S, standard_plan(), rng, random_theta, 0.002, spur_hi);
        const Result<SensitivitySolution> r = solve_sensitivity(syn.positions);
        QVERIFY2(r.ok(), qPrintable(message_of(r)));
        most_iterations = std::max(most_iterations, r->iterations);
        TC_COMPARE_MATRIX(r->S, S, 1e-12 * S.cwiseAbs().maxCoeff());
        TC_COMPARE_ABS(max_theta_error(r->theta_rad, syn.theta), 0.0, 1e-12);
        TC_COMPARE_ABS(r->residual_rms, 0.0, 1e-9);
        QVERIFY(r->condition_number >= 1.0 && r->condition_number < 10.0);
    }
    qInfo("at most %d iterations", most_iterations);
}

void TestSensitivity::warm_start_gives_the_same_solution() {
    std::mt19937_64 rng(21);
    std::normal_distribution<double> jitter(0.0, 0.01);
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::Matrix3d S = random_matrix(rng);
        const Synthetic syn = synthesise(S, standard_plan(), rng, true);
        std::vector<double> start = syn.theta;
        for (double& t : start) {
            t += jitter(rng);
        }
        const Result<SensitivitySolution> warm = solve_sensitivity(syn.positions, start, {});
        QVERIFY2(warm.ok(), qPrintable(message_of(warm)));
        TC_COMPARE_MATRIX(warm->S, S, 1e-12 * S.cwiseAbs().maxCoeff());
        TC_COMPARE_ABS(max_theta_error(warm->theta_rad, syn.theta), 0.0, 1e-12);
    }
    const Synthetic syn = synthesise(random_matrix(rng), standard_plan(), rng, true);
    const std::vector<double> short_start(3, 0.0);
    const Result<SensitivitySolution> bad = solve_sensitivity(syn.positions, short_start, {});
    QVERIFY(!bad.ok());
    QVERIFY2(message_of(bad).contains("3 phases for 11 positions"), qPrintable(message_of(bad)));
}

void TestSensitivity::noisy_data_reaches_the_least_squares_minimum() {
    // With noise there is no exact answer; the solution must be a minimum of the weighted
    // objective: no worse than the truth, and not improved by perturbing any unknown.
    std::mt19937_64 rng(31);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (int trial = 0; trial < 30; ++trial) {
        const Eigen::Matrix3d S_true = random_matrix(rng);
        Synthetic syn = synthesise(S_true, standard_plan(), rng, true);
        for (PositionObservation& p : syn.positions) {
            for (int k = 0; k < 3; ++k) {
                const double sd = 2.0 * p.u_outputs(k); // LSB, complex noise
                p.outputs(k) += Complex(sd * noise(rng), sd * noise(rng));
            }
        }
        const Result<SensitivitySolution> r = solve_sensitivity(syn.positions);
        QVERIFY2(r.ok(), qPrintable(message_of(r)));
        const double cost = weighted_cost(syn.positions, r->S, r->theta_rad);
        QVERIFY(cost <= weighted_cost(syn.positions, S_true, syn.theta));
        const double n = 3.0 * static_cast<double>(syn.positions.size());
        TC_COMPARE_REL(r->residual_rms, std::sqrt(cost / n), 1e-12);
        for (int i = 0; i < 9; ++i) {
            for (double h : {-1e-4, 1e-4}) {
                Eigen::Matrix3d S = r->S;
                S(i / 3, i % 3) += h;
                QVERIFY(weighted_cost(syn.positions, S, r->theta_rad) >= cost);
            }
        }
        for (std::size_t p = 0; p < syn.positions.size(); ++p) {
            for (double h : {-1e-6, 1e-6}) {
                std::vector<double> theta = r->theta_rad;
                theta[p] += h;
                QVERIFY(weighted_cost(syn.positions, r->S, theta) >= cost);
            }
        }
        // Errors of the order of noise/excitation (2 LSB / 10 m/s²), below the transverse terms.
        TC_COMPARE_MATRIX(r->S, S_true, 1.5); // σ ≈ 0.1 LSB/(m/s²) per element
    }
}

void TestSensitivity::sign_is_fixed_by_positive_main_sensitivities() {
    // o = e^{iθ}·S·A = e^{i(θ+π)}·(−S)·A: the data cannot tell the two apart; the convention
    // picks the one with positive main sensitivities (non-negative trace).
    std::mt19937_64 rng(41);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Matrix3d S = random_matrix(rng);
        const Synthetic syn = synthesise(S, standard_plan(), rng, true);
        Synthetic flipped = syn;
        for (std::size_t i = 0; i < flipped.positions.size(); ++i) {
            flipped.positions[i].outputs = -flipped.positions[i].outputs;
            flipped.theta[i] += pi;
        }
        const Result<SensitivitySolution> r = solve_sensitivity(flipped.positions);
        QVERIFY2(r.ok(), qPrintable(message_of(r)));
        // −o = e^{i(θ+π)}·S·A: the answer is S again, with every θ shifted by π.
        TC_COMPARE_MATRIX(r->S, S, 1e-12 * S.cwiseAbs().maxCoeff());
        TC_COMPARE_ABS(max_theta_error(r->theta_rad, flipped.theta), 0.0, 1e-12);
        QVERIFY(r->S.diagonal().minCoeff() > 0.0);

        // A sensor wired with two inverted axes has a negative trace; it comes back as −S, θ + π.
        Eigen::Matrix3d S_neg = S;
        S_neg.row(0) *= -1.0;
        S_neg.row(1) *= -1.0;
        const Synthetic neg = synthesise(S_neg, standard_plan(), rng, true);
        const Result<SensitivitySolution> rn = solve_sensitivity(neg.positions);
        QVERIFY2(rn.ok(), qPrintable(message_of(rn)));
        TC_COMPARE_MATRIX(rn->S, Eigen::Matrix3d(-S_neg), 1e-12 * S.cwiseAbs().maxCoeff());
        std::vector<double> shifted = neg.theta;
        for (double& t : shifted) {
            t += pi;
        }
        TC_COMPARE_ABS(max_theta_error(rn->theta_rad, shifted), 0.0, 1e-12);
        QVERIFY(rn->S.trace() > 0.0);

        // A warm start half a turn off converges to −S at θ + π and is flipped back.
        std::vector<double> opposite = syn.theta;
        for (double& t : opposite) {
            t += pi;
        }
        const Result<SensitivitySolution> rw = solve_sensitivity(syn.positions, opposite, {});
        QVERIFY2(rw.ok(), qPrintable(message_of(rw)));
        TC_COMPARE_MATRIX(rw->S, S, 1e-12 * S.cwiseAbs().maxCoeff());
        TC_COMPARE_ABS(max_theta_error(rw->theta_rad, syn.theta), 0.0, 1e-12);
    }
}

void TestSensitivity::degenerate_positions_are_rejected_data() {
    QTest::addColumn<QString>("plan_name");
    QTest::addColumn<double>("spur_hi");
    QTest::addColumn<QStringList>("message_parts");
    QTest::newRow("only ω = 0°, still")
        << "omega0" << 0.0 << QStringList{"sensor's y axis", "(0.00, 1.00, 0.00)", "ω ≠ 0°"};
    QTest::newRow("only ω = 0°, 0.01 % spurious")
        << "omega0" << 1e-4 << QStringList{"sensor's y axis", "ω ≠ 0°"};
    QTest::newRow("only the bare table")
        << "table" << 1e-4
        << QStringList{"only the direction (0.00, 0.00, 1.00)", "x and y axes", "ω = 0°", "ω ≠ 0°"};
    QTest::newRow("only the 90° bracket")
        << "bracket" << 1e-4 << QStringList{"sensor's z axis", "bare table"};
    QTest::newRow("two positions")
        << "two" << 0.05 << QStringList{"need at least 3 positions, got 2"};
    QTest::newRow("no positions") << "none" << 0.05
                                  << QStringList{"need at least 3 positions, got 0"};
}

void TestSensitivity::degenerate_positions_are_rejected() {
    QFETCH(QString, plan_name);
    QFETCH(double, spur_hi);
    QFETCH(QStringList, message_parts);
    std::vector<Plan> plan;
    if (plan_name == "omega0") {
        plan = {{0.0, 0.0}, {15.0, 0.0}, {35.0, 0.0}, {55.0, 0.0}, {75.0, 0.0}, {90.0, 0.0}};
    } else if (plan_name == "table") {
        plan = {{0.0, 0.0}, {0.0, 45.0}, {0.0, 90.0}, {0.0, 0.0}};
    } else if (plan_name == "bracket") {
        plan = {{90.0, 0.0}, {90.0, 45.0}, {90.0, 90.0}};
    } else if (plan_name == "two") {
        plan = {{35.0, 0.0}, {55.0, 45.0}};
    }
    std::mt19937_64 rng(51);
    const Synthetic syn = synthesise(random_matrix(rng), plan, rng, true, spur_hi * 0.5, spur_hi);
    const Result<SensitivitySolution> r = solve_sensitivity(syn.positions);
    QVERIFY(!r.ok());
    const Result<double> c = check_positions(syn.positions);
    QVERIFY(!c.ok());
    QCOMPARE(QString::fromStdString(c.error().message), message_of(r));
    for (const QString& part : message_parts) {
        QVERIFY2(message_of(r).contains(part),
                 qPrintable("missing \"" + part + "\" in: " + message_of(r)));
    }
}

void TestSensitivity::bad_inputs_are_rejected() {
    std::mt19937_64 rng(61);
    Synthetic syn = synthesise(random_matrix(rng), standard_plan(), rng, true);
    const Result<double> good = check_positions(syn.positions);
    QVERIFY(good.ok());
    syn.positions[3].u_outputs(1) = 0.0;
    const Result<SensitivitySolution> r = solve_sensitivity(syn.positions);
    QVERIFY(!r.ok());
    QVERIFY2(message_of(r).contains(QString::fromStdString("\"" + syn.positions[3].label + "\"")),
             qPrintable(message_of(r)));
    syn.positions[3].u_outputs(1) = 1.0;
    QVERIFY(solve_sensitivity(syn.positions).ok());
    // An iteration budget too small to settle is an error, not a half-converged matrix.
    SolveOptions one;
    one.max_iterations = 1;
    const Result<SensitivitySolution> unsettled = solve_sensitivity(syn.positions, one);
    QVERIFY(!unsettled.ok());
    QVERIFY2(message_of(unsettled).contains("did not settle in 1 iteration ("),
             qPrintable(message_of(unsettled)));
    syn.positions[5].outputs(2) = Complex(std::nan(""), 0.0);
    const Result<SensitivitySolution> nan = solve_sensitivity(syn.positions);
    QVERIFY(!nan.ok());
    QVERIFY2(message_of(nan).contains(QString::fromStdString("\"" + syn.positions[5].label + "\"")),
             qPrintable(message_of(nan)));
}

void TestSensitivity::apparent_sensitivity_of_a_diagonal_sensor() {
    const Eigen::Matrix3d S = Eigen::Vector3d(1650.0, 1700.0, 1680.0).asDiagonal();
    for (const Plan& p : standard_plan()) {
        Mounting m;
        m.tilt_deg = p.tilt_deg;
        m.rotation_deg = p.rotation_deg + 10.0; // every axis excited
        PositionObservation obs;
        obs.A = a_ref * corrected_axis_accelerations(m, PlanePhasors{});
        obs.outputs = std::polar(1.0, 0.7) * (S.cast<Complex>() * obs.A);
        const Eigen::Vector3d s = apparent_sensitivity(obs);
        for (int k = 0; k < 3; ++k) {
            if (std::abs(obs.A(k)) > 1e-9 * obs.A.norm()) {
                TC_COMPARE_REL(s(k), S(k, k), 1e-14);
            } else if (obs.A(k) == 0.0) { // the bare table's x and y
                QVERIFY(std::isnan(s(k)));
            }
        }
    }
}

void TestSensitivity::transverse_figures_by_hand() {
    Eigen::Matrix3d S;
    S << 100.0, 2.0, -1.0, //
        0.5, 200.0, 3.0,   //
        4.0, -3.0, 50.0;
    const TransverseFigures t = transverse_figures(S);
    TC_COMPARE_ABS(t.ratio_percent[0][0], 2.0, 1e-13);
    TC_COMPARE_ABS(t.ratio_percent[0][1], -1.0, 1e-13);
    TC_COMPARE_ABS(t.ratio_percent[1][0], 0.25, 1e-13);
    TC_COMPARE_ABS(t.ratio_percent[1][1], 1.5, 1e-13);
    TC_COMPARE_ABS(t.ratio_percent[2][0], 8.0, 1e-13);
    TC_COMPARE_ABS(t.ratio_percent[2][1], -6.0, 1e-13);
    TC_COMPARE_ABS(t.max_percent[0], std::sqrt(5.0), 1e-13);
    TC_COMPARE_ABS(t.max_percent[1], std::sqrt(0.25 * 0.25 + 1.5 * 1.5), 1e-13);
    TC_COMPARE_ABS(t.max_percent[2], 10.0, 1e-13);
    // x: from y towards z; y: from x towards z; z: from x towards y.
    TC_COMPARE_ABS(t.direction_deg[0], -26.565051177077990, 1e-12);
    TC_COMPARE_ABS(t.direction_deg[1], 80.537677791974382, 1e-12);
    TC_COMPARE_ABS(t.direction_deg[2], -36.869897645844021, 1e-12);
}

void TestSensitivity::deviation_from_nominal_by_hand() {
    const double nominal = 16384.0 / standard_gravity; // 1670.70... LSB/(m/s²)
    const Eigen::Matrix3d S = Eigen::Vector3d(1.01 * nominal, 0.98 * nominal, nominal).asDiagonal();
    const NominalDeviation d = deviation_from_nominal(S, nominal);
    TC_COMPARE_ABS(d.percent(0), 1.0, 1e-12);
    TC_COMPARE_ABS(d.percent(1), -2.0, 1e-12);
    TC_COMPARE_ABS(d.percent(2), 0.0, 1e-12);
    TC_COMPARE_ABS(d.db(0), 0.086427475653188, 1e-12);  // 20·log10(1.01)
    TC_COMPARE_ABS(d.db(1), -0.175478486150449, 1e-12); // 20·log10(0.98)
    TC_COMPARE_ABS(d.db(2), 0.0, 1e-12);
}

void TestSensitivity::magnitude_shortcut_is_worse() {
    // METHOD.md §5: fitting ±|o_k| against ±|A_j| (signs of the still projection) ignores the
    // phases of the spurious motion; the phasor solution does not.
    std::mt19937_64 rng(71);
    double worst_shortcut_main = 0.0, worst_shortcut_transverse = 0.0, worst_phasor = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Matrix3d S = random_matrix(rng);
        const std::vector<Plan> plan = standard_plan();
        const Synthetic syn = synthesise(S, plan, rng, true, 0.002, 0.08);
        const Result<SensitivitySolution> r = solve_sensitivity(syn.positions);
        QVERIFY2(r.ok(), qPrintable(message_of(r)));
        worst_phasor = std::max(worst_phasor, ((r->S - S).array().abs() / S(0, 0)).maxCoeff());

        const Eigen::Index n = static_cast<Eigen::Index>(plan.size());
        Eigen::MatrixXd design(n, 3);
        Eigen::MatrixXd magnitudes(n, 3);
        for (Eigen::Index p = 0; p < n; ++p) {
            Mounting m;
            m.tilt_deg = plan[static_cast<std::size_t>(p)].tilt_deg;
            m.rotation_deg = plan[static_cast<std::size_t>(p)].rotation_deg;
            const Eigen::Vector3d still = nominal_axis_accelerations(m);
            const PositionObservation& obs = syn.positions[static_cast<std::size_t>(p)];
            for (int j = 0; j < 3; ++j) {
                const double sign = still(j) < 0.0 ? -1.0 : 1.0;
                design(p, j) = sign * std::abs(obs.A(j));
                magnitudes(p, j) = sign * std::abs(obs.outputs(j));
            }
        }
        const Eigen::Matrix3d shortcut = design.colPivHouseholderQr().solve(magnitudes).transpose();
        for (int k = 0; k < 3; ++k) {
            worst_shortcut_main =
                std::max(worst_shortcut_main, std::abs(shortcut(k, k) / S(k, k) - 1.0));
            for (int j = 0; j < 3; ++j) {
                if (j != k) {
                    worst_shortcut_transverse = std::max(
                        worst_shortcut_transverse, std::abs(shortcut(k, j) - S(k, j)) / S(k, k));
                }
            }
        }
    }
    qInfo("worst relative error: shortcut main %.2e, transverse %.2e (of the main); phasor %.2e",
          worst_shortcut_main, worst_shortcut_transverse, worst_phasor);
    QVERIFY(worst_phasor < 1e-12);
    QVERIFY(worst_shortcut_main > 1e-3);       // well above the phasor error and a typical budget
    QVERIFY(worst_shortcut_transverse > 1e-3); // comparable to the transverse terms themselves
}

QTEST_APPLESS_MAIN(TestSensitivity)
#include "test_sensitivity.moc"
