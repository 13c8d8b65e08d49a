// Tests of the JCGM 101 §6.4 distributions and the random number generator: reference
// sequences of xoshiro256++ and splitmix64, moments and support of every distribution from
// 10⁶ draws against the analytic values, Kolmogorov-Smirnov tests against Boost's CDFs,
// and the parameter errors.
#include "near.hpp"

#include <triaxcal/engine/distributions.hpp>

#include <QTest>
#include <boost/math/distributions/arcsine.hpp>
#include <boost/math/distributions/exponential.hpp>
#include <boost/math/distributions/gamma.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/distributions/triangular.hpp>
#include <boost/math/distributions/uniform.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::engine;

Q_DECLARE_METATYPE(triaxcal::engine::Distribution)
Q_DECLARE_METATYPE(std::function<double(double)>)

namespace {

struct Moments {
    double mean = 0.0;
    double var = 0.0;
    double m4 = 0.0; ///< fourth central moment
    double min = 0.0;
    double max = 0.0;
};

Moments moments(const std::vector<double>& v) {
    Moments m;
    double s = 0.0;
    for (double x : v)
        s += x;
    m.mean = s / static_cast<double>(v.size());
    double s2 = 0.0, s4 = 0.0;
    for (double x : v) {
        const double d = (x - m.mean) * (x - m.mean);
        s2 += d;
        s4 += d * d;
    }
    m.var = s2 / static_cast<double>(v.size() - 1);
    m.m4 = s4 / static_cast<double>(v.size());
    m.min = *std::min_element(v.begin(), v.end());
    m.max = *std::max_element(v.begin(), v.end());
    return m;
}

std::vector<double> draws(const Distribution& d, std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<double> v(n);
    for (double& x : v)
        x = sample(d, rng);
    return v;
}

// Kolmogorov-Smirnov statistic of the values against a CDF.
double ks_statistic(std::vector<double> v, const std::function<double(double)>& cdf) {
    std::sort(v.begin(), v.end());
    const double n = static_cast<double>(v.size());
    double d = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double f = cdf(v[i]);
        d = std::max({d, std::abs(static_cast<double>(i + 1) / n - f),
                      std::abs(f - static_cast<double>(i) / n)});
    }
    return d;
}

// CDF of the trapezoid on [a, b] whose top is beta·(b − a) wide, written from its geometry.
double trapezoid_cdf(double x, double a, double b, double beta) {
    const double w = b - a;
    const double ramp = 0.5 * w * (1.0 - beta);
    const double h = 2.0 / (w * (1.0 + beta));
    if (x <= a)
        return 0.0;
    if (x >= b)
        return 1.0;
    const double t = x - a;
    if (t < ramp)
        return 0.5 * h * t * t / ramp;
    if (t <= w - ramp)
        return 0.5 * h * ramp + h * (t - ramp);
    const double s = b - x;
    return 1.0 - 0.5 * h * s * s / ramp;
}

double normal_tail(double z) {
    return std::erfc(z / std::sqrt(2.0));
} // P(|Z| > z)

} // namespace

class TestDistributions : public QObject {
    Q_OBJECT

private slots:
    // --- the generator ----------------------------------------------------------------------

    void xoshiro_reference_sequence() {
        // Reference implementation (prng.di.unimi.it) from state {0, 0, 0, 1}, as tabulated in
        // the test data of DSCF-1224/xoshiro-fortran: ten outputs, a jump, ten more.
        Rng rng = Rng::from_state({0, 0, 0, 1});
        const std::uint64_t expected[] = {0x0000000000800000ULL, 0x0000000000800011ULL,
                                          0x0002200000800011ULL, 0x0002200044000020ULL,
                                          0x00022000448008A1ULL, 0x01102100802208A0ULL,
                                          0x0114002284200880ULL, 0x0402896644A64095ULL,
                                          0x8A14A0A244ACC891ULL, 0x8C88BA4680B20495ULL};
        for (const std::uint64_t e : expected)
            QCOMPARE(rng.next(), e);

        Rng jumped = Rng::from_state({0, 0, 0, 1});
        jumped.jump();
        const std::array<std::uint64_t, 4> state = {0x934D05E8B2076310ULL, 0xEABDD0BF76A1BE51ULL,
                                                    0x75DD6A992ACCB1E8ULL, 0xC660C602A7330187ULL};
        QCOMPARE(jumped.state(), state);
        const std::uint64_t after_jump[] = {0x88F9A31AFDB439F5ULL, 0x38134A20DFA1A232ULL,
                                            0x21D6A25A297797C7ULL, 0xFCA0846CC616D4F8ULL};
        for (const std::uint64_t e : after_jump)
            QCOMPARE(jumped.next(), e);
    }

    void splitmix_seeding() {
        // splitmix64 from 0: the published first outputs of Vigna's splitmix64.c.
        const std::array<std::uint64_t, 4> expected = {0xE220A8397B1DCDAFULL, 0x6E789E6AA1B965F4ULL,
                                                       0x06C45D188009454FULL,
                                                       0xF88BB8A8724C81ECULL};
        QCOMPARE(Rng(0).state(), expected);
        QVERIFY(Rng(1).state() != Rng(2).state());
    }

    void uniform_is_open_and_flat() {
        Rng rng(7);
        constexpr int n = 1'000'000;
        std::vector<double> v(n);
        for (double& x : v) {
            x = rng.uniform();
            QVERIFY(x > 0.0 && x < 1.0);
        }
        const Moments m = moments(v);
        TC_COMPARE_ABS(m.mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
        TC_COMPARE_ABS(m.var, 1.0 / 12.0, 5.0 * std::sqrt((1.0 / 80.0 - 1.0 / 144.0) / n));
        QVERIFY(ks_statistic(v, [](double x) { return x; }) < 1.95 / std::sqrt(double(n)));
    }

    void ziggurat_normal_matches_gaussian() {
        // Moments, tail fractions (including beyond the ziggurat's base r = 3.654, drawn by the
        // separate tail algorithm) and the KS distance to Φ.
        Rng rng(11);
        constexpr std::size_t n = 4'000'000;
        std::vector<double> v(n);
        for (double& x : v)
            x = rng.normal();
        const Moments m = moments(v);
        const double nd = static_cast<double>(n);
        TC_COMPARE_ABS(m.mean, 0.0, 5.0 / std::sqrt(nd));
        TC_COMPARE_ABS(m.var, 1.0, 5.0 * std::sqrt(2.0 / nd));
        TC_COMPARE_ABS(m.m4, 3.0, 5.0 * std::sqrt(96.0 / nd)); // Var(z⁴) = 105 − 9
        for (const double z : {1.0, 2.0, 3.6541528853610088, 4.5}) {
            const double p = normal_tail(z);
            const auto count =
                std::count_if(v.begin(), v.end(), [z](double x) { return std::abs(x) > z; });
            TC_COMPARE_ABS(static_cast<double>(count) / nd, p, 5.0 * std::sqrt(p * (1 - p) / nd));
        }
        const boost::math::normal_distribution<double> phi;
        QVERIFY(ks_statistic(v, [&](double x) { return boost::math::cdf(phi, x); }) <
                1.95 / std::sqrt(nd));
    }

    void strided_draws_match_single_draws() {
        const Distribution kinds[] = {*Distribution::normal(1, 2), *Distribution::rectangular(0, 3),
                                      *Distribution::student_t(0, 1, 4),
                                      *Distribution::gamma(0.7, 2), Distribution::constant(4)};
        for (const Distribution& d : kinds) {
            Rng a(3), b(3);
            std::vector<double> block(3 * 50, -1.0);
            sample_strided(d, a, std::span<double>(block.data() + 1, 49 * 3 + 1), 3);
            for (std::size_t k = 0; k < 50; ++k)
                QCOMPARE(block[1 + 3 * k], sample(d, b));
            QCOMPARE(block[0], -1.0); // untouched between the strides
            QCOMPARE(block[2], -1.0);
        }
    }

    void bulk_draws_match_single_draws_in_the_rare_paths() {
        // 10⁶ normal draws pass through the ziggurat's wedges (~1 %) and its tail beyond
        // r = 3.654 (~2.6·10⁻⁴): the bulk loop, which keeps the generator's state in registers
        // and takes those paths out of line, gives the values of one draw at a time and leaves
        // the generator in the same state. The same for rectangular draws.
        for (const Distribution& d :
             {*Distribution::normal(-1, 3), *Distribution::rectangular(-2, 5)}) {
            Rng a(99), b(99);
            std::vector<double> bulk(1'000'000);
            sample_strided(d, a, bulk, 1);
            std::size_t mismatches = 0, tail = 0;
            for (const double v : bulk) {
                mismatches += v != sample(d, b);
                tail += std::abs((v + 1.0) / 3.0) > 3.6541528853610088;
            }
            QCOMPARE(mismatches, std::size_t{0});
            QCOMPARE(a.state(), b.state());
            if (d.kind == DistributionKind::normal)
                QVERIFY2(tail > 150, qPrintable(QString::number(tail))); // expected ≈ 260
        }
    }

    // --- every distribution -------------------------------------------------------------------

    void moments_and_support_data() {
        QTest::addColumn<Distribution>("dist");
        QTest::addColumn<double>("mean"); // analytic, from the definitions in JCGM 101 §6.4
        QTest::addColumn<double>("var");
        QTest::addColumn<double>("low"); // support
        QTest::addColumn<double>("high");
        const double inf = std::numeric_limits<double>::infinity();
        QTest::newRow("rectangular")
            << *Distribution::rectangular(-1, 3) << 1.0 << 16.0 / 12.0 << -1.0 << 3.0;
        QTest::newRow("trapezoidal β=0.5")
            << *Distribution::trapezoidal(0, 2, 0.5) << 1.0 << 4.0 * 1.25 / 24.0 << 0.0 << 2.0;
        QTest::newRow("trapezoidal β=0 (triangle)")
            << *Distribution::trapezoidal(0, 2, 0.0) << 1.0 << 4.0 / 24.0 << 0.0 << 2.0;
        QTest::newRow("trapezoidal β=1 (rectangle)")
            << *Distribution::trapezoidal(0, 2, 1.0) << 1.0 << 4.0 / 12.0 << 0.0 << 2.0;
        // Limits a = −1 ± 0.5 and b = 3 ± 0.5: (b − a)²/12 + d²/9.
        QTest::newRow("curvilinear trapezoid") << *Distribution::curvilinear_trapezoid(1, 2, 0.5)
                                               << 1.0 << 16.0 / 12.0 + 0.25 / 9.0 << -1.5 << 3.5;
        QTest::newRow("triangular")
            << *Distribution::triangular(-2, 4) << 1.0 << 36.0 / 24.0 << -2.0 << 4.0;
        QTest::newRow("arcsine") << *Distribution::arcsine(3, 2) << 3.0 << 2.0 << 1.0 << 5.0;
        QTest::newRow("normal") << *Distribution::normal(5, 0.3) << 5.0 << 0.09 << -inf << inf;
        QTest::newRow("t ν=10") << *Distribution::student_t(1, 2, 10) << 1.0 << 4.0 * 10.0 / 8.0
                                << -inf << inf;
        QTest::newRow("exponential")
            << *Distribution::exponential(2.5) << 2.5 << 6.25 << 0.0 << inf;
        QTest::newRow("gamma shape 3.5")
            << *Distribution::gamma(3.5, 0.5) << 1.75 << 0.875 << 0.0 << inf;
        QTest::newRow("gamma shape 0.4")
            << *Distribution::gamma(0.4, 2) << 0.8 << 1.6 << 0.0 << inf;
        QTest::newRow("constant") << Distribution::constant(7) << 7.0 << 0.0 << 7.0 << 7.0;
    }

    void moments_and_support() {
        QFETCH(Distribution, dist);
        QFETCH(double, mean);
        QFETCH(double, var);
        QFETCH(double, low);
        QFETCH(double, high);
        // The closed forms of the class against the independent values of the table.
        TC_COMPARE_ABS(dist.mean(), mean, 1e-12);
        TC_COMPARE_ABS(dist.standard_uncertainty(), std::sqrt(var), 1e-12);

        constexpr std::size_t n = 1'000'000;
        const auto v = draws(dist, n, 2024);
        const Moments m = moments(v);
        const double nd = static_cast<double>(n);
        // 5 standard errors: σ/√N for the mean, √((μ₄ − σ⁴)/N) for the variance.
        TC_COMPARE_ABS(m.mean, mean, 5.0 * std::sqrt(var / nd) + 1e-15);
        TC_COMPARE_ABS(m.var, var,
                       5.0 * std::sqrt(std::max(m.m4 - m.var * m.var, 0.0) / nd) + 1e-15);
        QVERIFY2(m.min >= low && m.max <= high,
                 qPrintable(QString("draws in [%1, %2], support [%3, %4]")
                                .arg(m.min)
                                .arg(m.max)
                                .arg(low)
                                .arg(high)));
        // The draws fill the support: the extremes come close to finite limits.
        if (std::isfinite(low) && var > 0)
            QVERIFY(m.min - low < 0.01 * (high - low));
        if (std::isfinite(high) && var > 0)
            QVERIFY(high - m.max < 0.01 * (high - low));
    }

    void kolmogorov_smirnov_data() {
        QTest::addColumn<Distribution>("dist");
        QTest::addColumn<std::function<double(double)>>("cdf");
        using namespace boost::math;
        QTest::newRow("normal") << *Distribution::normal(-1, 3)
                                << std::function<double(double)>([](double x) {
                                       return cdf(normal_distribution<double>(-1, 3), x);
                                   });
        QTest::newRow("rectangular")
            << *Distribution::rectangular(2, 5) << std::function<double(double)>([](double x) {
                   return cdf(uniform_distribution<double>(2, 5), x);
               });
        QTest::newRow("triangular")
            << *Distribution::triangular(-1, 3) << std::function<double(double)>([](double x) {
                   return cdf(triangular_distribution<double>(-1, 1, 3), x);
               });
        QTest::newRow("trapezoidal")
            << *Distribution::trapezoidal(-1, 3, 0.4)
            << std::function<double(double)>([](double x) { return trapezoid_cdf(x, -1, 3, 0.4); });
        QTest::newRow("arcsine") << *Distribution::arcsine(1, 2)
                                 << std::function<double(double)>([](double x) {
                                        return cdf(arcsine_distribution<double>(-1, 3), x);
                                    });
        // ν = 1.5: infinite variance, so only the distribution itself can be checked.
        QTest::newRow("t ν=1.5") << *Distribution::student_t(2, 0.5, 1.5)
                                 << std::function<double(double)>([](double x) {
                                        return cdf(students_t_distribution<double>(1.5),
                                                   (x - 2) / 0.5);
                                    });
        QTest::newRow("t ν=4") << *Distribution::student_t(0, 1, 4)
                               << std::function<double(double)>([](double x) {
                                      return cdf(students_t_distribution<double>(4), x);
                                  });
        QTest::newRow("exponential")
            << *Distribution::exponential(0.5) << std::function<double(double)>([](double x) {
                   return cdf(exponential_distribution<double>(2.0), x);
               });
        QTest::newRow("gamma 0.4")
            << *Distribution::gamma(0.4, 3) << std::function<double(double)>([](double x) {
                   return cdf(gamma_distribution<double>(0.4, 3), x);
               });
        QTest::newRow("gamma 3.5")
            << *Distribution::gamma(3.5, 0.2) << std::function<double(double)>([](double x) {
                   return cdf(gamma_distribution<double>(3.5, 0.2), x);
               });
    }

    void kolmogorov_smirnov() {
        QFETCH(Distribution, dist);
        QFETCH(std::function<double(double)>, cdf);
        constexpr std::size_t n = 500'000;
        // 1.95/√N: the KS critical value at the 0.1 % level.
        const double d = ks_statistic(draws(dist, n, 99), cdf);
        QVERIFY2(d < 1.95 / std::sqrt(double(n)),
                 qPrintable(
                     QString("KS distance %1, limit %2").arg(d).arg(1.95 / std::sqrt(double(n)))));
    }

    void t_without_variance() {
        QVERIFY(std::isinf(Distribution::student_t(0, 1, 2)->standard_uncertainty()));
        QVERIFY(std::isinf(Distribution::student_t(0, 1, 1)->standard_uncertainty()));
        TC_COMPARE_REL(Distribution::student_t(0, 1, 3)->standard_uncertainty(), std::sqrt(3.0),
                       1e-14);
    }

    // --- errors --------------------------------------------------------------------------------

    void bad_parameters_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("message");
        QTest::newRow("rectangular reversed") << 0 << "rectangular: low 2 must be below high 1";
        QTest::newRow("rectangular empty") << 1 << "rectangular: low 1 must be below high 1";
        QTest::newRow("normal negative sd") << 2 << "normal: sd -1";
        QTest::newRow("normal NaN mean") << 3 << "normal: mean NaN";
        QTest::newRow("trapezoidal beta") << 4 << "trapezoidal: beta 1.5";
        QTest::newRow("curvilinear d")
            << 5 << "curvilinear_trapezoid: d 3 must be in [0, halfwidth 2]";
        QTest::newRow("curvilinear halfwidth") << 6 << "curvilinear_trapezoid: halfwidth 0";
        QTest::newRow("triangular") << 7 << "triangular: low 3 must be below high -3";
        QTest::newRow("arcsine") << 8 << "arcsine: halfwidth -1";
        QTest::newRow("t dof") << 9 << "t: dof 0";
        QTest::newRow("t scale") << 10 << "t: scale 0";
        QTest::newRow("exponential") << 11 << "exponential: mean -2";
        QTest::newRow("gamma shape") << 12 << "gamma: shape 0";
        QTest::newRow("gamma scale") << 13 << "gamma: scale inf";
        QTest::newRow("validate a hand-built one")
            << 14 << "rectangular: low 5 must be below high 4";
    }

    void bad_parameters() {
        QFETCH(int, which);
        QFETCH(QString, message);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        const Result<Distribution> results[] = {
            Distribution::rectangular(2, 1),
            Distribution::rectangular(1, 1),
            Distribution::normal(0, -1),
            Distribution::normal(nan, 1),
            Distribution::trapezoidal(0, 1, 1.5),
            Distribution::curvilinear_trapezoid(0, 2, 3),
            Distribution::curvilinear_trapezoid(0, 0, 0),
            Distribution::triangular(3, -3),
            Distribution::arcsine(0, -1),
            Distribution::student_t(0, 1, 0),
            Distribution::student_t(0, 0, 3),
            Distribution::exponential(-2),
            Distribution::gamma(0, 1),
            Distribution::gamma(1, inf),
            validate(Distribution{DistributionKind::rectangular, 5, 4, 0})};
        const Result<Distribution>& r = results[which];
        QVERIFY(!r.ok());
        QVERIFY2(QString::fromStdString(r.error().message).startsWith(message),
                 r.error().message.c_str());
    }

    void good_parameters_pass() {
        QVERIFY(Distribution::normal(0, 0).ok()); // a vanishing sd is a valid (degenerate) input
        QVERIFY(Distribution::curvilinear_trapezoid(0, 2, 2).ok());
        QVERIFY(Distribution::trapezoidal(0, 1, 0).ok());
        QVERIFY(validate(*Distribution::gamma(2, 3)).ok());
        QCOMPARE(to_string(DistributionKind::student_t), std::string_view("t"));
    }
};

QTEST_APPLESS_MAIN(TestDistributions)
#include "test_distributions.moc"
