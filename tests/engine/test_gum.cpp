// Tests of the GUM uncertainty framework (JCGM 100:2008): the H.2 impedance example with
// correlated inputs and three outputs, exact propagation for linear models, the
// Welch-Satterthwaite example of G.4, Table G.2 coverage factors, the higher-order terms of
// the note to §5.1.2 against closed forms, and the errors.
#include "near.hpp"

#include <triaxcal/engine/gum.hpp>

#include <QTest>

#include <cmath>
#include <random>

using namespace triaxcal;
using namespace triaxcal::engine;

Q_DECLARE_METATYPE(Eigen::MatrixXd)

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// GUM H.2: V, I, φ from five simultaneous observations (the u are those of the means).
std::vector<GumInput> h2_inputs() {
    return {{"V", 4.999, 3.2e-3}, {"I", 19.661e-3, 9.5e-6}, {"phi", 1.04446, 7.5e-4}};
}
Eigen::MatrixXd h2_correlation() {
    Eigen::MatrixXd r(3, 3);
    r << 1, -0.36, 0.86, -0.36, 1, -0.65, 0.86, -0.65, 1;
    return r;
}
const ModelFunction h2_model = [](std::span<const double> x, std::span<double> y) {
    y[0] = x[0] * std::cos(x[2]) / x[1]; // R
    y[1] = x[0] * std::sin(x[2]) / x[1]; // X
    y[2] = x[0] / x[1];                  // Z
};

std::vector<std::string> names(std::initializer_list<const char*> list) {
    return {list.begin(), list.end()};
}

} // namespace

class TestGum : public QObject {
    Q_OBJECT

private slots:
    void h2_impedance() {
        const auto outs = names({"R", "X", "Z"});
        auto res = evaluate_gum(h2_inputs(), h2_correlation(), outs, h2_model);
        QVERIFY2(res.ok(), res.ok() ? "" : res.error().message.c_str());
        // JCGM 100 H.2.4 (propagation from the means with their correlations), to the printed
        // digits: half a unit of the last printed digit.
        const auto& o = res->outputs;
        TC_COMPARE_ABS(o[0].estimate, 127.732, 5e-4);
        TC_COMPARE_ABS(o[0].u, 0.070, 5e-4);
        TC_COMPARE_ABS(o[1].estimate, 219.847, 5e-4);
        TC_COMPARE_ABS(o[1].u, 0.296, 5e-4);
        TC_COMPARE_ABS(o[2].estimate, 254.260, 5e-4);
        TC_COMPARE_ABS(o[2].u, 0.237, 5e-4);
        TC_COMPARE_ABS(res->correlation(0, 1), -0.591, 5e-4);
        TC_COMPARE_ABS(res->correlation(0, 2), -0.491, 5e-4);
        TC_COMPARE_ABS(res->correlation(1, 2), 0.993, 5e-4);
        QCOMPARE(res->correlation(1, 0), res->correlation(0, 1));
        // Sensitivities of Z = V/I against the analytic derivatives.
        TC_COMPARE_REL(res->sensitivity(2, 0), 1.0 / 19.661e-3, 1e-9);
        TC_COMPARE_REL(res->sensitivity(2, 1), -4.999 / (19.661e-3 * 19.661e-3), 1e-8);
        TC_COMPARE_ABS(res->sensitivity(2, 2), 0.0, 1e-9);
        QCOMPARE(o[0].name, std::string("R"));
        QCOMPARE(o[0].budget.size(), std::size_t{3});
        // k = 2.000 at the default p = 95.45 % with infinite ν; interval y ± U.
        TC_COMPARE_ABS(o[2].k, 2.0, 5e-4);
        TC_COMPARE_REL(o[2].interval_high - o[2].interval_low, 2.0 * o[2].k * o[2].u, 1e-12);
    }

    void linear_model_exact_data() {
        QTest::addColumn<int>("inputs");
        QTest::addColumn<bool>("correlated");
        QTest::addColumn<unsigned>("seed");
        QTest::newRow("2 inputs, independent") << 2 << false << 1U;
        QTest::newRow("5 inputs, correlated") << 5 << true << 2U;
        QTest::newRow("8 inputs, correlated") << 8 << true << 3U;
    }

    void linear_model_exact() {
        // Y = A·X + b with two outputs: the GUM is exact, cov(Y) = A·V·Aᵀ.
        QFETCH(int, inputs);
        QFETCH(bool, correlated);
        QFETCH(unsigned, seed);
        std::mt19937_64 gen(seed);
        std::uniform_real_distribution<double> coef(-3.0, 3.0), sd(0.1, 2.0);
        const Eigen::Index n = inputs;
        Eigen::MatrixXd a(2, n);
        for (Eigen::Index i = 0; i < a.size(); ++i)
            a(i) = coef(gen);
        std::vector<GumInput> in;
        Eigen::VectorXd u(n);
        for (Eigen::Index i = 0; i < n; ++i) {
            u(i) = sd(gen);
            in.push_back({"x" + std::to_string(i), coef(gen), u(i)});
        }
        Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n, n);
        if (correlated) { // a random correlation matrix: normalised Gram matrix
            Eigen::MatrixXd g(n, n + 2);
            for (Eigen::Index i = 0; i < g.size(); ++i)
                g(i) = coef(gen);
            const Eigen::MatrixXd s = g * g.transpose();
            const Eigen::VectorXd d = s.diagonal().cwiseSqrt().cwiseInverse();
            r = d.asDiagonal() * s * d.asDiagonal();
            r.diagonal().setOnes();
        }
        const ModelFunction f = [&a](std::span<const double> x, std::span<double> y) {
            const Eigen::Map<const Eigen::VectorXd> xv(x.data(),
                                                       static_cast<Eigen::Index>(x.size()));
            const Eigen::VectorXd v = a * xv;
            y[0] = v(0) + 1.0;
            y[1] = v(1) - 2.0;
        };
        auto res = evaluate_gum(in, correlated ? r : Eigen::MatrixXd(), names({"y1", "y2"}), f);
        QVERIFY2(res.ok(), res.ok() ? "" : res.error().message.c_str());
        const Eigen::MatrixXd v = u.asDiagonal() * r * u.asDiagonal();
        const Eigen::MatrixXd cov = a * v * a.transpose();
        TC_COMPARE_MATRIX(res->sensitivity, a, 1e-9);
        TC_COMPARE_MATRIX(res->covariance, cov, 1e-9 * cov.cwiseAbs().maxCoeff());
        TC_COMPARE_REL(res->outputs[0].u, std::sqrt(cov(0, 0)), 1e-10);
        TC_COMPARE_REL(res->outputs[1].u, std::sqrt(cov(1, 1)), 1e-10);
        TC_COMPARE_ABS(res->correlation(0, 1), cov(0, 1) / std::sqrt(cov(0, 0) * cov(1, 1)), 1e-10);
        // Budget: contribution c·u, and (uncorrelated) shares that add up to 1.
        double shares = 0.0;
        for (Eigen::Index i = 0; i < n; ++i) {
            const BudgetLine& line = res->outputs[0].budget[static_cast<std::size_t>(i)];
            QCOMPARE(line.input, "x" + std::to_string(i));
            TC_COMPARE_REL(line.contribution, a(0, i) * u(i), 1e-9);
            TC_COMPARE_REL(line.share, (a(0, i) * u(i)) * (a(0, i) * u(i)) / cov(0, 0), 1e-9);
            shares += line.share;
        }
        if (!correlated)
            TC_COMPARE_ABS(shares, 1.0, 1e-9);
    }

    void steps_follow_the_uncertainty() {
        // For y = eˣ a central difference with step h gives eˣ·sinh(h)/h exactly: this shows
        // the step is step_fraction·u.
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = std::exp(x[0]);
        };
        const std::vector<GumInput> in = {{"x", 0.3, 0.2}};
        GumOptions opt;
        opt.step_fraction = 0.5;
        auto res = evaluate_gum(in, {}, names({"y"}), f, opt);
        QVERIFY(res.ok());
        const double h = 0.1;
        TC_COMPARE_REL(res->sensitivity(0, 0), std::exp(0.3) * std::sinh(h) / h, 1e-12);
        // The default 1 % step is accurate to (h²/6) relative.
        res = evaluate_gum(in, {}, names({"y"}), f);
        TC_COMPARE_REL(res->sensitivity(0, 0), std::exp(0.3), 1e-6);
    }

    void zero_uncertainty_input_reports_c_data() {
        QTest::addColumn<double>("x2");
        QTest::newRow("x2 = 4") << 4.0;
        QTest::newRow("x2 = 0") << 0.0;
        QTest::newRow("x2 = 1e-9") << 1e-9;
    }

    void zero_uncertainty_input_reports_c() {
        QFETCH(double, x2);
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] * x[1] + x[1] * x[1];
        };
        const std::vector<GumInput> in = {{"x1", 3.0, 0.1}, {"x2", x2, 0.0}};
        auto res = evaluate_gum(in, {}, names({"y"}), f);
        QVERIFY(res.ok());
        const BudgetLine& line = res->outputs[0].budget[1];
        TC_COMPARE_ABS(line.c, 3.0 + 2.0 * x2, 1e-8 * (3.0 + 2.0 * x2));
        QCOMPARE(line.contribution, 0.0);
        QCOMPARE(line.share, 0.0);
        TC_COMPARE_ABS(res->outputs[0].u, std::abs(x2) * 0.1, 1e-12);
    }

    void welch_satterthwaite_gum_g4() {
        // JCGM 100 G.4.2: Y = b·X1·X2·X3, means of 10, 5 and 15 observations with relative
        // standard uncertainties 0.25 %, 0.57 %, 0.82 %: u_c/y = 1.03 %, ν_eff = 19.0,
        // t_95(19) = 2.09, U_95 = 2.2 %.
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = 1.7 * x[0] * x[1] * x[2];
        };
        const std::vector<GumInput> in = {{"X1", 2.0, 0.0025 * 2.0, 9},
                                          {"X2", 5.0, 0.0057 * 5.0, 4},
                                          {"X3", 0.4, 0.0082 * 0.4, 14}};
        GumOptions opt;
        opt.coverage_probability = 0.95;
        auto res = evaluate_gum(in, {}, names({"Y"}), f, opt);
        QVERIFY(res.ok());
        const GumOutput& o = res->outputs[0];
        const double y = 1.7 * 2.0 * 5.0 * 0.4;
        TC_COMPARE_ABS(100.0 * o.u / y, 1.03, 0.005);
        TC_COMPARE_ABS(o.nu_eff, 19.0, 0.05);
        TC_COMPARE_ABS(o.k, 2.09, 0.005);
        TC_COMPARE_ABS(100.0 * o.U / y, 2.2, 0.05);
    }

    void welch_satterthwaite_formula_data() {
        QTest::addColumn<std::vector<double>>("c");
        QTest::addColumn<std::vector<double>>("dof");
        QTest::addColumn<double>("expected");
        // Two equal contributions with ν each: u⁴ = 4c⁴, Σ c⁴/ν = 2c⁴/ν → 2ν.
        QTest::newRow("equal, ν=7")
            << std::vector<double>{1.5, 1.5} << std::vector<double>{7, 7} << 14.0;
        // One Type A term (ν = 4) and one Type B term (ν = ∞), u² = 1 + 3: 16/(1/4) = 64.
        QTest::newRow("A and B") << std::vector<double>{1.0, std::sqrt(3.0)}
                                 << std::vector<double>{4, inf} << 64.0;
        QTest::newRow("all infinite")
            << std::vector<double>{1.0, 2.0} << std::vector<double>{inf, inf} << inf;
        QTest::newRow("single term keeps its ν")
            << std::vector<double>{0.3} << std::vector<double>{5} << 5.0;
    }

    void welch_satterthwaite_formula() {
        QFETCH(std::vector<double>, c);
        QFETCH(std::vector<double>, dof);
        QFETCH(double, expected);
        double u2 = 0.0;
        for (double v : c)
            u2 += v * v;
        const double nu = welch_satterthwaite(std::sqrt(u2), c, dof);
        if (std::isinf(expected))
            QVERIFY(std::isinf(nu));
        else
            TC_COMPARE_REL(nu, expected, 1e-12);
    }

    void welch_satterthwaite_correlated() {
        // y = x1 − x2, u = 1, ν = 10 each, r = 0.99: a = (1, −1), g = R·a = (0.01, −0.01),
        // ν_eff = u⁴/Σ(a_i g_i)²/ν_i = 0.02²/(2·10⁻⁴/10) = 20 (eq. G.2b with the correlated
        // u(y) would give 0.002). y = x1 + x2 with u = (1, 2), r = 0.5, ν = (5, ∞): g₁ = 2,
        // u² = 7, ν_eff = 49·5/4.
        const ModelFunction diff = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] - x[1];
        };
        Eigen::MatrixXd r(2, 2);
        r << 1, 0.99, 0.99, 1;
        auto res = evaluate_gum(std::vector<GumInput>{{"x1", 1, 1, 10}, {"x2", 0, 1, 10}}, r,
                                names({"y"}), diff);
        QVERIFY(res.ok());
        TC_COMPARE_REL(res->outputs[0].u, std::sqrt(0.02), 1e-9);
        TC_COMPARE_REL(res->outputs[0].nu_eff, 20.0, 1e-6);
        const ModelFunction sum = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] + x[1];
        };
        r << 1, 0.5, 0.5, 1;
        res = evaluate_gum(std::vector<GumInput>{{"x1", 1, 1, 5}, {"x2", 0, 2, inf}}, r,
                           names({"y"}), sum);
        QVERIFY(res.ok());
        TC_COMPARE_REL(res->outputs[0].u, std::sqrt(7.0), 1e-9);
        TC_COMPARE_REL(res->outputs[0].nu_eff, 49.0 * 5.0 / 4.0, 1e-6);
    }

    void coverage_factor_table_g2_data() {
        QTest::addColumn<double>("nu");
        QTest::addColumn<double>("p");
        QTest::addColumn<double>("k");
        // JCGM 100 Table G.2 (printed to 2 decimals, 3 for ν = ∞).
        QTest::newRow("inf 95.45") << inf << 0.9545 << 2.000;
        QTest::newRow("inf 95") << inf << 0.95 << 1.960;
        // The 68.27 / 95.45 / 99.73 % columns are the normal coverage of ±1, 2, 3 σ exactly.
        const double p3 = std::erf(3.0 / std::sqrt(2.0));
        QTest::newRow("inf 99.73") << inf << p3 << 3.000;
        QTest::newRow("4 95.45") << 4.0 << 0.9545 << 2.87;
        QTest::newRow("1 68.27") << 1.0 << 0.6827 << 1.84;
        QTest::newRow("2 95") << 2.0 << 0.95 << 4.30;
        QTest::newRow("10 99") << 10.0 << 0.99 << 3.17;
        QTest::newRow("20 95") << 20.0 << 0.95 << 2.09;
        QTest::newRow("1 99.73") << 1.0 << p3 << 235.80;
    }

    void coverage_factor_table_g2() {
        QFETCH(double, nu);
        QFETCH(double, p);
        QFETCH(double, k);
        TC_COMPARE_ABS(coverage_factor(nu, p), k, std::isinf(nu) ? 5e-4 : 5e-3);
    }

    void coverage_factor_rejects_nonsense() {
        QVERIFY(std::isnan(coverage_factor(4, 1.0)));
        QVERIFY(std::isnan(coverage_factor(4, 0.0)));
        QVERIFY(std::isnan(coverage_factor(0, 0.95)));
    }

    void higher_order_terms_data() {
        QTest::addColumn<int>("model");
        QTest::addColumn<double>("mu");
        QTest::addColumn<double>("sigma");
        QTest::addColumn<double>("expected_u");
        QTest::addColumn<double>("first_order_u");
        // x²: Var = 4μ²σ² + 2σ⁴ exactly (the note's terms are exact for a quadratic).
        QTest::newRow("x² at 0") << 0 << 0.0 << 1.0 << std::sqrt(2.0) << 0.0;
        QTest::newRow("x² at 1") << 0 << 1.0 << 0.5 << std::sqrt(4 * 0.25 + 2 * 0.0625) << 1.0;
        // x³: the note's expression is 9μ⁴σ² + 36μ²σ⁴ (it leaves out the 15σ⁶ of the exact
        // variance).
        QTest::newRow("x³ at 2") << 1 << 2.0 << 0.3 << std::sqrt(9 * 16 * 0.09 + 36 * 4 * 0.0081)
                                 << 12 * 0.3;
        // x1·x2 with x2 = x1's twin: Var = μ2²σ1² + μ1²σ2² + σ1²σ2² exactly.
        QTest::newRow("x1·x2") << 2 << 0.5 << 0.4
                               << std::sqrt(0.25 * 0.16 + 0.25 * 0.16 + 0.16 * 0.16)
                               << std::sqrt(0.25 * 0.16 * 2);
    }

    void higher_order_terms() {
        QFETCH(int, model);
        QFETCH(double, mu);
        QFETCH(double, sigma);
        QFETCH(double, expected_u);
        QFETCH(double, first_order_u);
        const ModelFunction f = [model](std::span<const double> x, std::span<double> y) {
            if (model == 0)
                y[0] = x[0] * x[0];
            else if (model == 1)
                y[0] = x[0] * x[0] * x[0];
            else
                y[0] = x[0] * x[1];
            y[1] = 2.0 * y[0]; // a second output: fully correlated, twice the u
        };
        std::vector<GumInput> in = {{"x1", mu, sigma}, {"x2", mu, sigma}};
        GumOptions opt;
        auto first = evaluate_gum(in, {}, names({"y", "2y"}), f, opt);
        opt.higher_order = true;
        auto higher = evaluate_gum(in, {}, names({"y", "2y"}), f, opt);
        QVERIFY(first.ok() && higher.ok());
        // First order: central differences on a cubic are off by h²/6·f''' (h = 1 % of u).
        TC_COMPARE_ABS(first->outputs[0].u, first_order_u, 1e-5 * first_order_u + 1e-12);
        TC_COMPARE_REL(higher->outputs[0].u, expected_u, 1e-6);
        TC_COMPARE_REL(higher->outputs[1].u, 2.0 * expected_u, 1e-6);
        TC_COMPARE_ABS(higher->correlation(0, 1), 1.0, 1e-9);
    }

    void higher_order_needs_independent_inputs() {
        Eigen::MatrixXd r(2, 2);
        r << 1, 0.3, 0.3, 1;
        GumOptions opt;
        opt.higher_order = true;
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] * x[1];
        };
        auto res =
            evaluate_gum(std::vector<GumInput>{{"a", 1, 1}, {"b", 1, 1}}, r, names({"y"}), f, opt);
        QVERIFY(!res.ok());
        QVERIFY(res.error().message.find("uncorrelated") != std::string::npos);
    }

    void check_correlation_errors_data() {
        QTest::addColumn<Eigen::MatrixXd>("r");
        QTest::addColumn<QString>("message");
        Eigen::MatrixXd m;
        m = Eigen::MatrixXd::Identity(3, 3);
        m(0, 1) = 0.5;
        m(1, 0) = 0.4;
        QTest::newRow("asymmetric")
            << m << "correlation between 'a' and 'b' is 0.5 one way and 0.4";
        m = Eigen::MatrixXd::Identity(3, 3);
        m(2, 2) = 0.9;
        QTest::newRow("diagonal") << m << "correlation of 'c' with itself is 0.9";
        m = Eigen::MatrixXd::Identity(3, 3);
        m(1, 2) = m(2, 1) = 1.2;
        QTest::newRow("above 1") << m << "correlation between 'b' and 'c' is 1.2";
        m = Eigen::MatrixXd::Identity(3, 3);
        m(0, 1) = m(1, 0) = 0.9;
        m(0, 2) = m(2, 0) = 0.9;
        m(1, 2) = m(2, 1) = -0.9;
        QTest::newRow("not PSD") << m << "correlation matrix is not positive semi-definite";
        QTest::newRow("not square")
            << Eigen::MatrixXd(Eigen::MatrixXd::Identity(3, 2)) << "correlation matrix is 3×2";
        QTest::newRow("wrong size") << Eigen::MatrixXd(Eigen::MatrixXd::Identity(2, 2))
                                    << "correlation matrix is 2×2 for 3 inputs";
    }

    void check_correlation_errors() {
        QFETCH(Eigen::MatrixXd, r);
        QFETCH(QString, message);
        const auto n = names({"a", "b", "c"});
        auto res = check_correlation(r, n);
        QVERIFY(!res.ok());
        QVERIFY2(QString::fromStdString(res.error().message).startsWith(message),
                 res.error().message.c_str());
    }

    void check_correlation_accepts_semidefinite() {
        // r = 1 between two inputs is singular but a valid (fully correlated) model.
        Eigen::MatrixXd r(2, 2);
        r << 1, 1, 1, 1;
        QVERIFY(check_correlation(r, names({"a", "b"})).ok());
        // The not-PSD message names the inputs of the contradiction.
        Eigen::MatrixXd bad = Eigen::MatrixXd::Identity(4, 4);
        bad(0, 1) = bad(1, 0) = 0.9;
        bad(0, 2) = bad(2, 0) = 0.9;
        bad(1, 2) = bad(2, 1) = -0.9;
        auto res = check_correlation(bad, names({"a", "b", "c", "d"}));
        QVERIFY(!res.ok());
        const std::string& msg = res.error().message;
        QVERIFY2(msg.find("'a'") != std::string::npos && msg.find("'b'") != std::string::npos &&
                     msg.find("'c'") != std::string::npos && msg.find("'d'") == std::string::npos,
                 msg.c_str());
    }

    void evaluate_errors_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("message");
        QTest::newRow("negative u") << 0 << "input 'b' has standard uncertainty -1";
        QTest::newRow("NaN value") << 1 << "input 'a' has value NaN";
        QTest::newRow("correlation size") << 2 << "correlation matrix is 3×3 for 2 inputs";
        QTest::newRow("model NaN") << 3 << "model output 'y' is NaN";
        QTest::newRow("p") << 4 << "coverage probability 1.5";
        QTest::newRow("no inputs") << 5 << "the GUM evaluation needs at least one input";
        QTest::newRow("dof") << 6 << "input 'a' has 0 degrees of freedom";
        QTest::newRow("bad correlation") << 7 << "correlation of 'a' with itself is 2";
    }

    void evaluate_errors() {
        QFETCH(int, which);
        QFETCH(QString, message);
        std::vector<GumInput> in = {{"a", 1, 0.1}, {"b", 2, 0.1}};
        Eigen::MatrixXd r;
        GumOptions opt;
        ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] + x[1];
        };
        if (which == 0)
            in[1].u = -1;
        if (which == 1)
            in[0].value = std::numeric_limits<double>::quiet_NaN();
        if (which == 2)
            r = Eigen::MatrixXd::Identity(3, 3);
        if (which == 3) // √ of a negative number when b is lowered: the message says so
            f = [](std::span<const double> x, std::span<double> y) {
                y[0] = std::sqrt(x[1] - 2.0);
            };
        if (which == 4)
            opt.coverage_probability = 1.5;
        if (which == 5)
            in.clear();
        if (which == 6)
            in[0].dof = 0;
        if (which == 7)
            r = Eigen::MatrixXd::Identity(2, 2) * 2.0;
        auto res = evaluate_gum(in, r, names({"y"}), f, opt);
        QVERIFY(!res.ok());
        QVERIFY2(QString::fromStdString(res.error().message).startsWith(message),
                 res.error().message.c_str());
        if (which == 3)
            QVERIFY2(res.error().message.find("'b' is lowered") != std::string::npos,
                     res.error().message.c_str());
    }
};

QTEST_APPLESS_MAIN(TestGum)
#include "test_gum.moc"
