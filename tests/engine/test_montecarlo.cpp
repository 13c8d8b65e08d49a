// Tests of the Monte Carlo propagation of distributions (JCGM 101:2008): the GUM H.2 and
// JCGM 101 §9.2 examples, agreement with the GUM for linear Gaussian models, the §8
// validation, the adaptive procedure of §7.9, reproducibility, the §7.7 intervals,
// correlated inputs and the errors.
//
// Trial counts: 10⁶ where a published example is quoted at 10⁶ trials; otherwise chosen from
// the standard errors the assertions need, which keeps the program well under a minute with
// AddressSanitizer.
#include "near.hpp"

#include <triaxcal/engine/montecarlo.hpp>

#include <QTest>

#include <atomic>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

using namespace triaxcal;
using namespace triaxcal::engine;

namespace {

std::vector<std::string> names(std::initializer_list<const char*> list) {
    return {list.begin(), list.end()};
}

McInput normal_input(const char* name, double mean, double sd) {
    return {name, *Distribution::normal(mean, sd)};
}

const ModelFunction sum_model = [](std::span<const double> x, std::span<double> y) {
    double s = 0.0;
    for (double v : x)
        s += v;
    y[0] = s;
};

std::vector<GumInput> as_gum(std::span<const McInput> in) {
    std::vector<GumInput> g;
    for (const McInput& i : in)
        g.push_back({i.name, i.distribution.mean(), i.distribution.standard_uncertainty()});
    return g;
}

// Sum of four U(0, 1): the Irwin-Hall CDF and density, for the exact §9.2.3 quantile.
double irwin_hall4_cdf(double t) {
    double s = 0.0;
    const double binom[] = {1, 4, 6, 4, 1};
    for (int k = 0; k <= 4 && k < t; ++k)
        s += (k % 2 ? -1 : 1) * binom[k] * std::pow(t - k, 4);
    return s / 24.0;
}
double irwin_hall4_pdf(double t) {
    double s = 0.0;
    const double binom[] = {1, 4, 6, 4, 1};
    for (int k = 0; k <= 4 && k < t; ++k)
        s += (k % 2 ? -1 : 1) * binom[k] * std::pow(t - k, 3);
    return s / 6.0;
}

// Standard error of the sample p-quantile: √(p(1−p)/M) / density at the quantile.
double quantile_se(double p, double density, std::size_t m) {
    return std::sqrt(p * (1.0 - p) / static_cast<double>(m)) / density;
}

double phi_pdf(double z) {
    return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
}

} // namespace

class TestMonteCarlo : public QObject {
    Q_OBJECT

private slots:
    void h2_impedance_agrees_with_gum() {
        const std::vector<McInput> in = {normal_input("V", 4.999, 3.2e-3),
                                         normal_input("I", 19.661e-3, 9.5e-6),
                                         normal_input("phi", 1.04446, 7.5e-4)};
        Eigen::MatrixXd r(3, 3);
        r << 1, -0.36, 0.86, -0.36, 1, -0.65, 0.86, -0.65, 1;
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] * std::cos(x[2]) / x[1];
            y[1] = x[0] * std::sin(x[2]) / x[1];
            y[2] = x[0] / x[1];
        };
        const auto outs = names({"R", "X", "Z"});
        auto gum = evaluate_gum(as_gum(in), r, outs, f);
        McOptions opt;
        opt.trials = 1'000'000; // EXAMPLES.md: 10⁶ trials
        auto mc = run_monte_carlo(in, r, outs, f, opt);
        QVERIFY(gum.ok());
        QVERIFY2(mc.ok(), mc.ok() ? "" : mc.error().message.c_str());
        QCOMPARE(mc->trials, std::size_t{1'000'000});
        for (std::size_t j = 0; j < 3; ++j) {
            // Two significant digits: within the numerical tolerance of u at n_dig = 2.
            const double delta = numerical_tolerance(gum->outputs[j].u, 2);
            TC_COMPARE_ABS(mc->outputs[j].u, gum->outputs[j].u, delta);
            TC_COMPARE_ABS(mc->outputs[j].mean, gum->outputs[j].estimate, delta);
        }
        // Output correlations (−0.591, −0.491, 0.993): MC noise is about (1 − r²)/√M.
        TC_COMPARE_MATRIX(mc->correlation, gum->correlation, 0.005);
    }

    void jcgm101_9_2_3_rectangular() {
        // Y = X1 + X2 + X3 + X4, each rectangular with unit standard deviation.
        const double a = std::sqrt(3.0);
        std::vector<McInput> in;
        for (const char* n : {"X1", "X2", "X3", "X4"})
            in.push_back({n, *Distribution::rectangular(-a, a)});
        GumOptions gopt;
        gopt.coverage_probability = 0.95;
        auto gum = evaluate_gum(as_gum(in), {}, names({"Y"}), sum_model, gopt);
        QVERIFY(gum.ok());
        const GumOutput& g = gum->outputs[0];
        TC_COMPARE_ABS(g.estimate, 0.00, 0.005);
        TC_COMPARE_ABS(g.u, 2.00, 0.005);
        TC_COMPARE_ABS(g.U, 3.92, 0.005);

        McOptions opt;
        opt.trials = 1'000'000;
        auto mc = run_monte_carlo(in, {}, names({"Y"}), sum_model, opt);
        QVERIFY(mc.ok());
        const McOutput& m = mc->outputs[0];
        TC_COMPARE_ABS(m.u, 2.00, 0.005);
        // The exact 97.5 % point of the sum from the Irwin-Hall CDF (bisection) is the
        // published 3.88 to its digits, and the Monte Carlo end points are within 5 standard
        // errors of it.
        double lo = 2.0, hi = 4.0;
        for (int k = 0; k < 100; ++k)
            (irwin_hall4_cdf(0.5 * (lo + hi)) < 0.975 ? lo : hi) = 0.5 * (lo + hi);
        const double q = 2.0 * a * (0.5 * (lo + hi) - 2.0);
        TC_COMPARE_ABS(q, 3.88, 0.005);
        const double se =
            quantile_se(0.975, irwin_hall4_pdf(0.5 * (lo + hi)) / (2.0 * a), opt.trials);
        TC_COMPARE_ABS(m.interval_symmetric_high, q, 5.0 * se);
        TC_COMPARE_ABS(m.interval_symmetric_low, -q, 5.0 * se);
        // The published end points (±3.92 against ±3.88) differ by 0.04: within δ = 0.05 of
        // u = 2.00 at n_dig = 2 (validated), beyond δ = 0.005 at n_dig = 3 (not validated).
        const GumValidation v2 = validate_gum(g, m, 2);
        TC_COMPARE_ABS(v2.delta, 0.05, 1e-15);
        QVERIFY(v2.validated);
        TC_COMPARE_ABS(v2.d_high, 0.04, 0.01);
        QVERIFY(!validate_gum(g, m, 3).validated);
    }

    void jcgm101_9_2_2_normal() {
        std::vector<McInput> in;
        for (const char* n : {"X1", "X2", "X3", "X4"})
            in.push_back(normal_input(n, 0, 1));
        GumOptions gopt;
        gopt.coverage_probability = 0.95;
        auto gum = evaluate_gum(as_gum(in), {}, names({"Y"}), sum_model, gopt);
        McOptions opt;
        opt.trials = 1'000'000;
        auto mc = run_monte_carlo(in, {}, names({"Y"}), sum_model, opt);
        QVERIFY(gum.ok() && mc.ok());
        const McOutput& m = mc->outputs[0];
        TC_COMPARE_ABS(gum->outputs[0].U, 3.92, 0.005);
        TC_COMPARE_ABS(m.mean, 0.00, 0.005);
        TC_COMPARE_ABS(m.u, 2.00, 0.005);
        // ±3.92 to the printed digits, widened by the sampling error of the end points (±0.01).
        const double se = quantile_se(0.975, phi_pdf(1.959964) / 2.0, opt.trials);
        TC_COMPARE_ABS(m.interval_symmetric_high, 3.92, 0.005 + 3.0 * se);
        TC_COMPARE_ABS(m.interval_symmetric_low, -3.92, 0.005 + 3.0 * se);
        QVERIFY(validate_gum(gum->outputs[0], m, 2).validated);
    }

    void linear_gaussian_gum_vs_mc_data() {
        QTest::addColumn<unsigned>("seed");
        QTest::newRow("model 1") << 11U;
        QTest::newRow("model 2") << 12U;
    }

    void linear_gaussian_gum_vs_mc() {
        // Two outputs of random linear combinations of five correlated normal inputs. Each
        // output is scaled to u = 3 so that δ(n_dig = 2) = 0.05 sits well above the sampling
        // error of the end points (≈ 0.008 at 10⁶ trials).
        QFETCH(unsigned, seed);
        std::mt19937_64 gen(seed);
        std::uniform_real_distribution<double> coef(-2.0, 2.0), sd(0.2, 3.0);
        constexpr Eigen::Index n = 5;
        std::vector<McInput> in;
        Eigen::VectorXd u(n);
        for (Eigen::Index i = 0; i < n; ++i) {
            u(i) = sd(gen);
            in.push_back({"x" + std::to_string(i), *Distribution::normal(coef(gen), u(i))});
        }
        Eigen::MatrixXd g(n, n + 3);
        for (Eigen::Index i = 0; i < g.size(); ++i)
            g(i) = coef(gen);
        Eigen::MatrixXd r = g * g.transpose();
        const Eigen::VectorXd d = r.diagonal().cwiseSqrt().cwiseInverse();
        r = (d.asDiagonal() * r * d.asDiagonal()).eval();
        r.diagonal().setOnes();
        Eigen::MatrixXd a(2, n);
        for (Eigen::Index i = 0; i < a.size(); ++i)
            a(i) = coef(gen);
        const Eigen::MatrixXd v = u.asDiagonal() * r * u.asDiagonal();
        for (Eigen::Index k = 0; k < 2; ++k)
            a.row(k) *= 3.0 / std::sqrt((a.row(k) * v * a.row(k).transpose())(0));
        const ModelFunction f = [&a](std::span<const double> x, std::span<double> y) {
            const Eigen::Map<const Eigen::VectorXd> xv(x.data(), n);
            y[0] = a.row(0).dot(xv);
            y[1] = a.row(1).dot(xv);
        };
        const auto outs = names({"y1", "y2"});
        GumOptions gopt;
        gopt.coverage_probability = 0.95;
        auto gum = evaluate_gum(as_gum(in), r, outs, f, gopt);
        McOptions opt;
        opt.trials = 1'000'000;
        opt.seed = seed;
        auto mc = run_monte_carlo(in, r, outs, f, opt);
        QVERIFY(gum.ok());
        QVERIFY2(mc.ok(), mc.ok() ? "" : mc.error().message.c_str());
        const double m = static_cast<double>(opt.trials);
        for (std::size_t j = 0; j < 2; ++j) {
            const GumOutput& go = gum->outputs[j];
            const McOutput& mo = mc->outputs[j];
            TC_COMPARE_ABS(go.u, 3.0, 1e-9);
            TC_COMPARE_ABS(mo.mean, go.estimate, 5.0 * go.u / std::sqrt(m));
            TC_COMPARE_ABS(mo.u, go.u, 5.0 * go.u / std::sqrt(2.0 * m));
            const double se = quantile_se(0.975, phi_pdf(1.959964) / go.u, opt.trials);
            TC_COMPARE_ABS(mo.interval_symmetric_low, go.interval_low, 5.0 * se);
            TC_COMPARE_ABS(mo.interval_symmetric_high, go.interval_high, 5.0 * se);
            const GumValidation val = validate_gum(go, mo, 2);
            QVERIFY2(val.validated, qPrintable(QString("d_low %1 d_high %2 δ %3")
                                                   .arg(val.d_low)
                                                   .arg(val.d_high)
                                                   .arg(val.delta)));
        }
        const double rg = gum->correlation(0, 1);
        TC_COMPARE_ABS(mc->correlation(0, 1), rg, 5.0 * (1.0 - rg * rg) / std::sqrt(m) + 1e-6);
    }

    void nonlinear_model_fails_validation() {
        // y = x², x ~ N(1, 1): the GUM gives 1 ± 3.92 (u = 2); the output is a non-central χ²
        // with mean μ² + σ² = 2 and variance 4μ²σ² + 2σ⁴ = 6, skewed and bounded below by 0.
        const std::vector<McInput> in = {normal_input("x", 1.0, 1.0)};
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] * x[0];
        };
        GumOptions gopt;
        gopt.coverage_probability = 0.95;
        auto gum = evaluate_gum(as_gum(in), {}, names({"y"}), f, gopt);
        McOptions opt;
        opt.trials = 200'000;
        auto mc = run_monte_carlo(in, {}, names({"y"}), f, opt);
        QVERIFY(gum.ok() && mc.ok());
        const McOutput& m = mc->outputs[0];
        TC_COMPARE_ABS(m.mean, 2.0, 5.0 * std::sqrt(6.0 / 2e5));
        // SE of u: u·√((κ − 1)/4M) with kurtosis κ = 3 + 12(1 + 4)/3² for χ'²(1, λ = 1).
        TC_COMPARE_ABS(m.u, std::sqrt(6.0),
                       5.0 * std::sqrt(6.0) * std::sqrt((2.0 + 60.0 / 9.0) / 8e5));
        QVERIFY(m.interval_symmetric_low >= 0.0);
        const GumValidation v = validate_gum(gum->outputs[0], m, 2);
        QVERIFY(!v.validated);
        QVERIFY2(v.d_low > 2.0, qPrintable(QString("d_low %1").arg(v.d_low))); // −2.92 vs ≈ 0.0
        QVERIFY(v.note.empty());
    }

    void adaptive_stops_and_reports_trials() {
        // Four N(0, 4.5²): u(y) = 9.0, so δ = 0.5 at n_dig = 1 and 0.05 at n_dig = 2, while one
        // block's 97.5 % point scatters by s ≈ 0.24: the rule 2s/√h ≤ δ needs h of about 1-2
        // blocks at one digit and about 90 at two (10⁶ trials).
        std::vector<McInput> in;
        for (const char* n : {"X1", "X2", "X3", "X4"})
            in.push_back(normal_input(n, 0, 4.5));
        McOptions opt;
        opt.adaptive = true;
        opt.significant_digits = 1;
        auto one = run_monte_carlo(in, {}, names({"Y"}), sum_model, opt);
        opt.significant_digits = 2;
        auto two = run_monte_carlo(in, {}, names({"Y"}), sum_model, opt);
        QVERIFY(one.ok() && two.ok());
        QVERIFY(one->converged && two->converged);
        QCOMPARE(one->block_size, std::size_t{10'000}); // max(100/(1 − 0.95), 10⁴)
        QCOMPARE(one->trials % one->block_size, std::size_t{0});
        QCOMPARE(two->trials % two->block_size, std::size_t{0});
        QVERIFY(one->trials >= 2 * one->block_size);
        QVERIFY2(one->trials <= 10 * one->block_size, qPrintable(QString::number(one->trials)));
        QVERIFY2(two->trials >= 20 * two->block_size, qPrintable(QString::number(two->trials)));
        // The stabilised results agree with the exact ones (u = 9, ±17.64) within δ = 0.05.
        TC_COMPARE_ABS(two->outputs[0].u, 9.0, 0.05);
        TC_COMPARE_ABS(two->outputs[0].interval_symmetric_high, 9.0 * 1.959964, 0.05);
        TC_COMPARE_ABS(two->outputs[0].interval_symmetric_low, -9.0 * 1.959964, 0.05);
        // An adaptive run that stopped after h blocks is the fixed run of h blocks, bit for bit.
        McOptions fixed;
        fixed.trials = two->trials;
        auto same = run_monte_carlo(in, {}, names({"Y"}), sum_model, fixed);
        QVERIFY(same.ok());
        QCOMPARE(same->outputs[0].u, two->outputs[0].u);
        QCOMPARE(same->outputs[0].interval_symmetric_high, two->outputs[0].interval_symmetric_high);
        // A minimum number of trials is honoured, in whole blocks.
        opt.significant_digits = 1;
        opt.min_trials = 95'000;
        auto floor = run_monte_carlo(in, {}, names({"Y"}), sum_model, opt);
        QVERIFY(floor.ok() && floor->converged);
        QCOMPARE(floor->trials, std::size_t{100'000});
        // Too few trials allowed: stops at max_trials and says it did not converge.
        opt.significant_digits = 4;
        opt.max_trials = 30'000;
        auto capped = run_monte_carlo(in, {}, names({"Y"}), sum_model, opt);
        QVERIFY(capped.ok());
        QVERIFY(!capped->converged);
        QCOMPARE(capped->trials, std::size_t{30'000});
    }

    void reproducible_from_seed() {
        const std::vector<McInput> in = {normal_input("a", 1, 0.1),
                                         normal_input("b", 2, 0.3),
                                         {"c", *Distribution::rectangular(0, 1)},
                                         {"d", *Distribution::student_t(0, 1, 3)}};
        Eigen::MatrixXd r = Eigen::MatrixXd::Identity(4, 4);
        r(0, 1) = r(1, 0) = 0.4;
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] * x[1] + x[2];
            y[1] = x[3] - x[0];
        };
        McOptions opt;
        opt.trials = 45'000; // not a whole number of blocks
        opt.seed = 42;
        auto a = run_monte_carlo(in, r, names({"p", "q"}), f, opt);
        auto b = run_monte_carlo(in, r, names({"p", "q"}), f, opt);
        opt.threads = 2; // blocks spread over two threads: still the same numbers
        auto c = run_monte_carlo(in, r, names({"p", "q"}), f, opt);
        opt.threads = 1;
        opt.seed = 43;
        auto d = run_monte_carlo(in, r, names({"p", "q"}), f, opt);
        QVERIFY(a.ok() && b.ok() && c.ok() && d.ok());
        for (std::size_t j = 0; j < 2; ++j) {
            for (const auto* other : {&*b, &*c}) {
                QCOMPARE(other->outputs[j].mean, a->outputs[j].mean);
                QCOMPARE(other->outputs[j].u, a->outputs[j].u);
                QCOMPARE(other->outputs[j].interval_symmetric_low,
                         a->outputs[j].interval_symmetric_low);
                QCOMPARE(other->outputs[j].interval_shortest_high,
                         a->outputs[j].interval_shortest_high);
            }
            QVERIFY(d->outputs[j].mean != a->outputs[j].mean);
            QVERIFY(d->outputs[j].u != a->outputs[j].u);
        }
        QCOMPARE(c->correlation(0, 1), a->correlation(0, 1));
    }

    void shortest_vs_symmetric_for_skewed_output() {
        // y = x, x exponential with mean 1: symmetric [−ln 0.975, −ln 0.025], shortest
        // [0, −ln 0.05] (the density falls from its maximum at 0).
        const std::vector<McInput> in = {{"x", *Distribution::exponential(1.0)}};
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0];
        };
        McOptions opt;
        opt.trials = 200'000;
        auto mc = run_monte_carlo(in, {}, names({"y"}), f, opt);
        QVERIFY(mc.ok());
        const McOutput& m = mc->outputs[0];
        const std::size_t n = opt.trials;
        TC_COMPARE_ABS(m.interval_symmetric_low, -std::log(0.975),
                       5.0 * quantile_se(0.025, 0.975, n));
        TC_COMPARE_ABS(m.interval_symmetric_high, -std::log(0.025),
                       5.0 * quantile_se(0.975, 0.025, n));
        TC_COMPARE_ABS(m.interval_shortest_low, 0.0, 1e-3);
        TC_COMPARE_ABS(m.interval_shortest_high, -std::log(0.05), 5.0 * quantile_se(0.95, 0.05, n));
        QVERIFY(m.interval_shortest_high - m.interval_shortest_low <
                m.interval_symmetric_high - m.interval_symmetric_low);
    }

    void kept_values_give_the_same_intervals_data() {
        QTest::addColumn<std::size_t>("trials");
        QTest::addColumn<bool>("discrete");
        QTest::newRow("30001 trials (nth_element)") << std::size_t{30'001} << false;
        QTest::newRow("200000 trials (thresholds)") << std::size_t{200'000} << false;
        QTest::newRow("200000 ties (fallback)") << std::size_t{200'000} << true;
    }

    void kept_values_give_the_same_intervals() {
        // The intervals come from the ordered tails only (selected through thresholds for
        // large M); with every value kept (full sort) they must be the same, and the kept
        // values sorted.
        QFETCH(std::size_t, trials);
        QFETCH(bool, discrete);
        const std::vector<McInput> in = {{"x", *Distribution::gamma(2.0, 1.0)},
                                         normal_input("z", 0, 1)};
        const ModelFunction f = [discrete](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] + 0.3 * x[1];
            y[1] = discrete ? std::round(0.2 * x[1]) : x[0] * x[1]; // mostly 0 when discrete
        };
        McOptions opt;
        opt.trials = trials;
        auto tails = run_monte_carlo(in, {}, names({"s", "p"}), f, opt);
        opt.keep_values = true;
        auto full = run_monte_carlo(in, {}, names({"s", "p"}), f, opt);
        QVERIFY(tails.ok() && full.ok());
        for (std::size_t j = 0; j < 2; ++j) {
            const McOutput& a = tails->outputs[j];
            const McOutput& b = full->outputs[j];
            QVERIFY(a.values.empty());
            QCOMPARE(b.values.size(), opt.trials);
            QVERIFY(std::is_sorted(b.values.begin(), b.values.end()));
            QCOMPARE(a.interval_symmetric_low, b.interval_symmetric_low);
            QCOMPARE(a.interval_symmetric_high, b.interval_symmetric_high);
            QCOMPARE(a.interval_shortest_low, b.interval_shortest_low);
            QCOMPARE(a.interval_shortest_high, b.interval_shortest_high);
            const CoverageInterval s = shortest_interval(b.values, 0.95);
            QCOMPARE(s.low, b.interval_shortest_low);
        }
    }

    void order_tails_matches_full_sort_data() {
        QTest::addColumn<std::size_t>("m");
        QTest::addColumn<double>("p");
        QTest::addColumn<int>("levels"); // 0: continuous values, else that many distinct values
        QTest::newRow("small M") << std::size_t{1'001} << 0.95 << 0;
        QTest::newRow("large M, thresholds") << std::size_t{300'000} << 0.95 << 0;
        QTest::newRow("large M, p = 0.99") << std::size_t{300'000} << 0.99 << 0;
        QTest::newRow("large M, many ties") << std::size_t{300'000} << 0.95 << 7;
        QTest::newRow("p = 0.5: full sort") << std::size_t{5'000} << 0.5 << 0;
        // Normal values of both signs with exact zeros of both signs: the radix sort's order of
        // bit patterns must be the numeric one.
        QTest::newRow("both signs, ±0, thresholds") << std::size_t{300'000} << 0.95 << -1;
        QTest::newRow("both signs, ±0, exact") << std::size_t{60'000} << 0.9545 << -1;
    }

    void order_tails_matches_full_sort() {
        QFETCH(std::size_t, m);
        QFETCH(double, p);
        QFETCH(int, levels);
        std::mt19937_64 gen(5);
        std::lognormal_distribution<double> dist(0.0, 0.7);
        std::normal_distribution<double> gauss(0.0, 1.0);
        std::vector<double> v(m);
        for (std::size_t i = 0; i < m; ++i) {
            if (levels < 0)
                v[i] = i % 97 == 0 ? (i % 2 ? -0.0 : 0.0) : gauss(gen);
            else
                v[i] = levels ? std::floor(levels * std::min(dist(gen) / 4.0, 0.999)) : dist(gen);
        }
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        order_tails(v, p);
        const std::size_t q =
            static_cast<std::size_t>(std::floor(p * static_cast<double>(m) + 0.5));
        for (std::size_t i = 0; i < m - q; ++i) {
            QCOMPARE(v[i], sorted[i]);
            QCOMPARE(v[q + i], sorted[q + i]);
        }
        QCOMPARE(symmetric_interval(v, p).low, symmetric_interval(sorted, p).low);
        QCOMPARE(shortest_interval(v, p).high, shortest_interval(sorted, p).high);
    }

    void interval_rules_data() {
        QTest::addColumn<std::vector<double>>("sorted");
        QTest::addColumn<double>("p");
        QTest::addColumn<double>("sym_low");
        QTest::addColumn<double>("sym_high");
        QTest::addColumn<double>("short_low");
        QTest::addColumn<double>("short_high");
        // JCGM 101 §7.7 by hand. M = 10, p = 0.8: q = 8, r = 1 → [y1, y9]; widths y9−y1 = 8.5,
        // y10−y2 = 8.2 → shortest [y2, y10].
        QTest::newRow("M=10 p=0.8") << std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8.5, 9.2} << 0.8
                                    << 0.0 << 8.5 << 1.0 << 9.2;
        // M = 11, p = 0.8: pM = 8.8 → q = 9, M − q = 2 → r = 1 → [y1, y10].
        QTest::newRow("M=11 p=0.8") << std::vector<double>{0, 0.1, 0.2, 0.3, 1, 2, 3, 4, 5, 6, 7}
                                    << 0.8 << 0.0 << 6.0 << 0.0 << 6.0;
        // M = 12, p = 0.5: q = 6, r = 3 → [y3, y9]; the values crowd at the start → shortest [y1,
        // y7].
        QTest::newRow("M=12 p=0.5")
            << std::vector<double>{0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 5, 6, 7, 8, 9} << 0.5 << 0.2
            << 6.0 << 0.0 << 0.6;
        // M = 13, p = 0.5: pM = 6.5 → q = 7, M − q = 6 → r = 3 → [y3, y10].
        QTest::newRow("M=13 p=0.5") << std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}
                                    << 0.5 << 2.0 << 9.0 << 0.0 << 7.0;
    }

    void interval_rules() {
        QFETCH(std::vector<double>, sorted);
        QFETCH(double, p);
        QFETCH(double, sym_low);
        QFETCH(double, sym_high);
        QFETCH(double, short_low);
        QFETCH(double, short_high);
        const CoverageInterval s = symmetric_interval(sorted, p);
        const CoverageInterval h = shortest_interval(sorted, p);
        QCOMPARE(s.low, sym_low);
        QCOMPARE(s.high, sym_high);
        QCOMPARE(h.low, short_low);
        QCOMPARE(h.high, short_high);
    }

    void numerical_tolerance_values_data() {
        QTest::addColumn<double>("u");
        QTest::addColumn<int>("digits");
        QTest::addColumn<double>("delta");
        QTest::newRow("2.00, 2") << 2.0 << 2 << 0.05;        // 20·10⁻¹
        QTest::newRow("0.0123, 2") << 0.0123 << 2 << 0.0005; // 12·10⁻³
        QTest::newRow("0.0999, 2") << 0.0999 << 2 << 0.005;  // rounds to 10·10⁻²
        QTest::newRow("1000, 2") << 1000.0 << 2 << 50.0;     // 10·10²
        QTest::newRow("0.070, 2") << 0.070 << 2 << 0.0005;
        QTest::newRow("1.5, 1") << 1.5 << 1 << 0.5; // 2·10⁰
        QTest::newRow("0.236603, 3") << 0.236603 << 3 << 0.0005;
        QTest::newRow("0") << 0.0 << 2 << 0.0;
    }

    void numerical_tolerance_values() {
        QFETCH(double, u);
        QFETCH(int, digits);
        QFETCH(double, delta);
        TC_COMPARE_REL(numerical_tolerance(u, digits), delta, 1e-12);
    }

    void correlated_and_independent_inputs_combine() {
        // y = Σ x over two correlated normals, a rectangular, an arcsine and a constant:
        // Var = σa² + σb² + 2rσaσb + w²/12 + h²/2, and the marginals keep their sd.
        const std::vector<McInput> in = {normal_input("a", 1, 0.5),
                                         {"c", *Distribution::rectangular(0, 2)},
                                         normal_input("b", -1, 2.0),
                                         {"s", *Distribution::arcsine(0, 1)},
                                         {"k", Distribution::constant(3)}};
        Eigen::MatrixXd r = Eigen::MatrixXd::Identity(5, 5);
        r(0, 2) = r(2, 0) = -0.7;
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] + x[1] + x[2] + x[3] + x[4];
            y[1] = x[0];
            y[2] = x[2];
        };
        McOptions opt;
        opt.trials = 200'000;
        auto mc = run_monte_carlo(in, r, names({"sum", "a", "b"}), f, opt);
        QVERIFY2(mc.ok(), mc.ok() ? "" : mc.error().message.c_str());
        const double var = 0.25 + 4.0 - 2 * 0.7 * 0.5 * 2.0 + 4.0 / 12.0 + 0.5;
        const double m = static_cast<double>(opt.trials);
        TC_COMPARE_ABS(mc->outputs[0].mean, 1 + 1 - 1 + 0 + 3, 5 * std::sqrt(var / m));
        TC_COMPARE_ABS(mc->outputs[0].u, std::sqrt(var), 5 * std::sqrt(var / (2 * m)) * 1.2);
        TC_COMPARE_ABS(mc->outputs[1].u, 0.5, 5 * 0.5 / std::sqrt(2 * m));
        TC_COMPARE_ABS(mc->outputs[2].u, 2.0, 5 * 2.0 / std::sqrt(2 * m));
        TC_COMPARE_ABS(mc->correlation(1, 2), -0.7, 5 * (1 - 0.49) / std::sqrt(m));
    }

    void fully_correlated_inputs() {
        // r = 1 is positive semi-definite but singular: drawn through the eigen-decomposition.
        const std::vector<McInput> in = {normal_input("a", 0, 1), normal_input("b", 5, 2)};
        Eigen::MatrixXd r(2, 2);
        r << 1, 1, 1, 1;
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0];
            y[1] = x[1] - 2.0 * x[0]; // = 5 exactly when b moves with a
        };
        McOptions opt;
        opt.trials = 20'000;
        auto mc = run_monte_carlo(in, r, names({"a", "d"}), f, opt);
        QVERIFY2(mc.ok(), mc.ok() ? "" : mc.error().message.c_str());
        TC_COMPARE_ABS(mc->outputs[1].mean, 5.0, 1e-9);
        TC_COMPARE_ABS(mc->outputs[1].u, 0.0, 1e-9);
        TC_COMPARE_ABS(mc->outputs[0].u, 1.0, 5.0 / std::sqrt(2.0 * 20'000));
    }

    void errors_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("message");
        QTest::newRow("correlated rectangular")
            << 0 << "correlation 0.5 between 'a' and 'c' couples the rectangular input 'c'";
        QTest::newRow("not PSD") << 1 << "correlation matrix is not positive semi-definite";
        QTest::newRow("bad hand-built distribution")
            << 2 << "input 'c': rectangular: low 3 must be below high 1";
        QTest::newRow("trials") << 3 << "trials 1 must be at least 2";
        QTest::newRow("digits") << 4 << "significant digits 0";
        QTest::newRow("max_trials") << 5 << "max_trials 15000 is below two blocks of 10000 trials";
        QTest::newRow("p") << 6 << "coverage probability 0";
        QTest::newRow("model NaN") << 7 << "model output 'y' is NaN in trial ";
        QTest::newRow("cancelled before start") << 8 << "cancelled";
        QTest::newRow("cancelled during the run") << 9 << "cancelled";
        QTest::newRow("correlation size") << 10 << "correlation matrix is 2×2 for 3 inputs";
        QTest::newRow("model throws") << 11 << "the model threw in block ";
    }

    void errors() {
        QFETCH(int, which);
        QFETCH(QString, message);
        std::vector<McInput> in = {normal_input("a", 0, 1),
                                   normal_input("b", 0, 1),
                                   {"c", *Distribution::rectangular(0, 1)}};
        Eigen::MatrixXd r;
        McOptions opt;
        opt.trials = 50'000;
        std::atomic<bool> cancel{false};
        std::atomic<int> calls{0};
        ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] + x[2];
        };
        if (which == 0) {
            r = Eigen::MatrixXd::Identity(3, 3);
            r(0, 2) = r(2, 0) = 0.5;
        }
        if (which == 1) {
            r = Eigen::MatrixXd::Identity(3, 3);
            r(0, 1) = r(1, 0) = 0.9;
            r(0, 2) = r(2, 0) = 0.9;
            r(1, 2) = r(2, 1) = -0.9;
        }
        if (which == 2)
            in[2].distribution = Distribution{DistributionKind::rectangular, 3, 1, 0};
        if (which == 3)
            opt.trials = 1;
        if (which == 4) {
            opt.adaptive = true;
            opt.significant_digits = 0;
        }
        if (which == 5) {
            opt.adaptive = true;
            opt.max_trials = 15'000;
        }
        if (which == 6)
            opt.coverage_probability = 0.0;
        if (which == 7)
            f = [](std::span<const double> x, std::span<double> y) {
                y[0] = std::log(x[0]);
            };
        if (which == 8) {
            cancel = true;
            opt.cancel = &cancel;
        }
        if (which == 9) { // the user presses cancel while the second block runs
            opt.cancel = &cancel;
            f = [&](std::span<const double> x, std::span<double> y) {
                if (++calls == 15'000)
                    cancel = true;
                y[0] = x[0];
            };
        }
        if (which == 10)
            r = Eigen::MatrixXd::Identity(2, 2);
        if (which == 11) {
            opt.threads = 2; // thrown on a worker thread, reported as a value
            f = [](std::span<const double> x, std::span<double> y) {
                if (x[2] > 0.99995)
                    throw std::out_of_range("out of range");
                y[0] = x[2];
            };
        }
        auto res = run_monte_carlo(in, r, names({"y"}), f, opt);
        QVERIFY(!res.ok());
        QVERIFY2(QString::fromStdString(res.error().message).startsWith(message),
                 res.error().message.c_str());
        if (which == 9)
            QCOMPARE(calls.load(), 20'000); // stopped at the end of that block
        if (which == 11)
            QVERIFY2(QString::fromStdString(res.error().message).endsWith(": out of range"),
                     res.error().message.c_str());
        if (which == 7) // the message shows the inputs of the failing trial
            QVERIFY2(res.error().message.find("a = -") != std::string::npos,
                     res.error().message.c_str());
    }

    void cancel_flag_left_false_runs_to_the_end() {
        std::atomic<bool> cancel{false};
        McOptions opt;
        opt.trials = 25'000;
        opt.cancel = &cancel;
        auto res = run_monte_carlo(std::vector<McInput>{normal_input("a", 0, 1)}, {}, names({"y"}),
                                   sum_model, opt);
        QVERIFY(res.ok());
        QCOMPARE(res->trials, std::size_t{25'000});
    }

    void block_model_gives_the_per_trial_results() {
        // The same model written per trial and over blocks: the same draws for every trial (also
        // for correlated inputs and the rejection samplers), so the same results bit for bit, in
        // fixed, adaptive and threaded runs; every trial is handed to the block model once.
        const std::vector<McInput> in = {
            normal_input("a", 1, 0.1),           {"c", *Distribution::rectangular(0, 1)},
            normal_input("b", 2, 0.3),           {"d", *Distribution::student_t(0, 1, 3)},
            {"g", *Distribution::gamma(0.7, 2)}, {"k", Distribution::constant(4)}};
        Eigen::MatrixXd r = Eigen::MatrixXd::Identity(6, 6);
        r(0, 2) = r(2, 0) = 0.4;
        const auto formula = [](const double* x, std::size_t s, double* y, std::size_t ys) {
            y[0] = x[0] * x[2 * s] + x[s] * x[5 * s];
            y[ys] = std::exp(0.1 * x[3 * s]) - x[4 * s];
        };
        const ModelFunction f = [&](std::span<const double> x, std::span<double> y) {
            formula(x.data(), 1, y.data(), 1);
        };
        std::vector<std::size_t> calls;
        const BlockModelFunction g = [&](std::size_t trials, std::span<const double> x,
                                         std::span<double> y) {
            calls.push_back(trials);
            for (std::size_t t = 0; t < trials; ++t)
                formula(x.data() + t, trials, y.data() + t, trials);
        };
        const auto same = [](const McResult& a, const McResult& b) {
            QCOMPARE(a.trials, b.trials);
            for (std::size_t j = 0; j < a.outputs.size(); ++j) {
                QCOMPARE(a.outputs[j].mean, b.outputs[j].mean);
                QCOMPARE(a.outputs[j].u, b.outputs[j].u);
                QCOMPARE(a.outputs[j].interval_symmetric_low, b.outputs[j].interval_symmetric_low);
                QCOMPARE(a.outputs[j].interval_symmetric_high,
                         b.outputs[j].interval_symmetric_high);
                QCOMPARE(a.outputs[j].interval_shortest_low, b.outputs[j].interval_shortest_low);
                QCOMPARE(a.outputs[j].interval_shortest_high, b.outputs[j].interval_shortest_high);
            }
            QCOMPARE(a.correlation(0, 1), b.correlation(0, 1));
        };
        McOptions opt;
        opt.trials = 45'001;
        opt.seed = 7;
        auto per_trial = run_monte_carlo(in, r, names({"p", "q"}), f, opt);
        auto blocks = run_monte_carlo(in, r, names({"p", "q"}), g, opt);
        QVERIFY(per_trial.ok() && blocks.ok());
        same(*per_trial, *blocks);
        std::size_t sum = 0;
        for (const std::size_t c : calls) {
            QVERIFY(c >= 1 && c <= 32'768 / in.size());
            sum += c;
        }
        QCOMPARE(sum, opt.trials);
        opt.threads = 2;
        auto threaded = run_monte_carlo(in, r, names({"p", "q"}), f, opt);
        QVERIFY(threaded.ok());
        same(*per_trial, *threaded);
        opt.threads = 1;
        opt.adaptive = true;
        opt.significant_digits = 1;
        opt.min_trials = 40'000;
        per_trial = run_monte_carlo(in, r, names({"p", "q"}), f, opt);
        blocks = run_monte_carlo(in, r, names({"p", "q"}), g, opt);
        QVERIFY(per_trial.ok() && blocks.ok());
        QVERIFY(per_trial->trials >= 40'000);
        same(*per_trial, *blocks);
    }

    void moments_are_those_of_all_values() {
        // Mean, u and correlations come from moments merged chunk by chunk and block by block:
        // against two passes over all the (kept) values, exact relations between outputs, and
        // an offset of 10⁸ that a one-pass sum of squares would not survive.
        const std::vector<McInput> in = {normal_input("x", 0, 1),
                                         {"w", *Distribution::rectangular(-1, 1)}};
        const ModelFunction f = [](std::span<const double> x, std::span<double> y) {
            y[0] = x[0] + x[1];
            y[1] = 2.0 * (x[0] + x[1]) + 3.0;
            y[2] = -(x[0] + x[1]);
            y[3] = 1e8 + x[0] + x[1];
            y[4] = x[0] * x[1];
        };
        McOptions opt;
        opt.trials = 123'457;
        opt.keep_values = true;
        auto mc = run_monte_carlo(in, {}, names({"s", "t", "n", "o", "p"}), f, opt);
        QVERIFY(mc.ok());
        for (const McOutput& out : mc->outputs) {
            double sum = 0.0;
            for (const double v : out.values)
                sum += v;
            const double mean = sum / static_cast<double>(out.values.size());
            double ss = 0.0;
            for (const double v : out.values)
                ss += (v - mean) * (v - mean);
            const double u = std::sqrt(ss / static_cast<double>(out.values.size() - 1));
            TC_COMPARE_ABS(out.mean, mean, 1e-12 * std::max(1.0, std::abs(mean)));
            TC_COMPARE_REL(out.u, u, 1e-10);
        }
        const std::vector<McOutput>& o = mc->outputs;
        TC_COMPARE_REL(o[1].u, 2.0 * o[0].u, 1e-12);
        TC_COMPARE_REL(o[2].u, o[0].u, 1e-12);
        TC_COMPARE_REL(o[3].u, o[0].u, 1e-7); // 10⁸ + s is stored to ~1.5·10⁻⁸
        TC_COMPARE_ABS(mc->correlation(0, 1), 1.0, 1e-12);
        TC_COMPARE_ABS(mc->correlation(0, 2), -1.0, 1e-12);
        TC_COMPARE_ABS(mc->correlation(1, 2), -1.0, 1e-12);
        TC_COMPARE_ABS(mc->correlation(0, 3), 1.0, 1e-7);
        // x·w is uncorrelated with x + w (odd moments vanish): within 5 standard errors.
        TC_COMPARE_ABS(mc->correlation(0, 4), 0.0, 5.0 / std::sqrt(123'457.0));
    }

    void block_model_errors_name_the_trial_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("message");
        QTest::newRow("NaN") << 0 << "model output 'y' is NaN in trial ";
        QTest::newRow("forgotten output") << 1 << "model output 'z' is NaN in trial 1 at ";
        QTest::newRow("throws") << 2 << "the model threw in block ";
    }

    void block_model_errors_name_the_trial() {
        // As with a per-trial model: the first failing trial with its inputs, the same text.
        QFETCH(int, which);
        QFETCH(QString, message);
        const std::vector<McInput> in = {normal_input("a", 0, 1),
                                         {"c", *Distribution::rectangular(0, 1)}};
        const ModelFunction f = [which](std::span<const double> x, std::span<double> y) {
            y[0] = std::log(x[0]);
            if (which != 1)
                y[1] = x[1];
        };
        const BlockModelFunction g = [which](std::size_t trials, std::span<const double> x,
                                             std::span<double> y) {
            for (std::size_t t = 0; t < trials; ++t) {
                if (which == 2 && x[trials + t] > 0.99995)
                    throw std::out_of_range("out of range");
                y[t] = which == 2 ? x[t] : std::log(x[t]);
                if (which != 1)
                    y[trials + t] = x[trials + t];
            }
        };
        McOptions opt;
        opt.trials = 50'000;
        auto res = run_monte_carlo(in, {}, names({"y", "z"}), g, opt);
        QVERIFY(!res.ok());
        QVERIFY2(QString::fromStdString(res.error().message).startsWith(message),
                 res.error().message.c_str());
        if (which == 2)
            QVERIFY2(QString::fromStdString(res.error().message).endsWith(": out of range"),
                     res.error().message.c_str());
        if (which != 2) {
            auto per_trial = run_monte_carlo(in, {}, names({"y", "z"}), f, opt);
            QVERIFY(!per_trial.ok());
            QCOMPARE(QString::fromStdString(res.error().message),
                     QString::fromStdString(per_trial.error().message));
        }
    }

    void validation_needs_the_same_coverage_probability() {
        GumOutput g;
        g.u = 1.0;
        g.U = 2.0;
        g.coverage_probability = 0.9545;
        McOutput m;
        m.interval_symmetric_low = -2.0;
        m.interval_symmetric_high = 2.0;
        m.coverage_probability = 0.95;
        const GumValidation v = validate_gum(g, m);
        QVERIFY(!v.validated);
        QVERIFY(v.note.find("coverage probabilities differ") != std::string::npos);
        m.coverage_probability = 0.9545;
        QVERIFY(validate_gum(g, m).validated);
    }
};

QTEST_APPLESS_MAIN(TestMonteCarlo)
#include "test_montecarlo.moc"
