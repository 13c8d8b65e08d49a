// JCGM 101:2008 §6.4 distributions (parameters, moments, the sampling formulas of the
// standard) and the xoshiro256++ generator with a ziggurat normal.
#include "text.hpp"

#include <triaxcal/engine/distributions.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace triaxcal::engine {

namespace {

std::string num(double v) {
    return detail::format_number(v, 10);
}

Error param_error(std::string_view dist, const std::string& what) {
    return make_error(std::string(dist) + ": " + what);
}

bool finite(double v) {
    return std::isfinite(v);
}

constexpr double inf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// Ziggurat for the standard normal (Marsaglia & Tsang 2000), 256 layers of equal area v under
// the unnormalised density f(x) = exp(−x²/2). x[0] = v/f(r) is the width of the base strip
// (rectangle plus tail), x[1] = r, x[256] = 0. Built once; immutable afterwards.
struct ZigguratTable {
    double x[257];
    double f[257];
};

ZigguratTable make_ziggurat() {
    constexpr double r = 3.6541528853610088;
    constexpr double v = 4.92867323399e-3;
    ZigguratTable t{};
    const auto fn = [](double x) {
        return std::exp(-0.5 * x * x);
    };
    t.x[0] = v / fn(r);
    t.x[1] = r;
    for (int i = 1; i < 255; ++i) {
        t.x[i + 1] = std::sqrt(-2.0 * std::log(v / t.x[i] + fn(t.x[i])));
    }
    t.x[256] = 0.0;
    for (int i = 0; i < 257; ++i)
        t.f[i] = fn(t.x[i]);
    return t;
}

const ZigguratTable& ziggurat() {
    static const ZigguratTable table = make_ziggurat();
    return table;
}

// k·2⁻⁵³ with k the top 53 bits of a draw, exact; k = 0 (probability 2⁻⁵³) is redrawn so that
// the logarithms of the exponential and gamma samplers stay finite. The signed conversion is a
// single instruction (k < 2⁵³), the unsigned one is not on x86-64 before AVX-512.
inline double uniform_open(Rng& rng) {
    std::uint64_t k = 0;
    do {
        k = rng.next() >> 11;
    } while (k == 0);
    return static_cast<double>(static_cast<std::int64_t>(k)) * 0x1.0p-53;
}

// The rare part of the ziggurat (~1 % of draws): the base strip's tail or a wedge. Returns
// false when the candidate x is rejected, and the caller draws again.
[[gnu::noinline]] bool normal_slow(const ZigguratTable& z, Rng& rng, unsigned i, double u, double x,
                                   double& out) {
    if (i == 0) {
        // Base strip beyond r: the tail by Marsaglia's exponential rejection (2000, §4).
        double tx = 0.0;
        double ty = 0.0;
        do {
            tx = -std::log(uniform_open(rng)) / z.x[1];
            ty = -std::log(uniform_open(rng));
        } while (2.0 * ty < tx * tx);
        out = u < 0.0 ? -(z.x[1] + tx) : z.x[1] + tx;
        return true;
    }
    // Wedge: accept if a uniform height under the layer falls below the density.
    if (z.f[i] + (z.f[i + 1] - z.f[i]) * uniform_open(rng) < std::exp(-0.5 * x * x)) {
        out = x;
        return true;
    }
    return false;
}

// Standard normal by the ziggurat; the common case (inside a layer's core rectangle, ~99 %)
// inline, so that bulk draws run without calls.
inline double normal_fast(const ZigguratTable& z, Rng& rng) {
    for (;;) {
        const std::uint64_t bits = rng.next();
        const auto i = static_cast<unsigned>(bits & 0xffU);
        // Top 53 bits → u on [−1, 1) in steps of 2⁻⁵²; the low 8 bits chose the layer.
        const double u =
            static_cast<double>(static_cast<std::int64_t>(bits >> 11)) * 0x1.0p-52 - 1.0;
        const double x = u * z.x[i];
        if (std::abs(x) < z.x[i + 1])
            return x;
        // Through a copy: the caller's generator is not address-taken, so that its state can
        // stay in registers along the fast path.
        double out = 0.0;
        Rng slow = rng;
        const bool accepted = normal_slow(z, slow, i, u, x, out);
        rng = slow;
        if (accepted)
            return out;
    }
}

constexpr std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// Marsaglia & Tsang (2000) for shape ≥ 1; shape < 1 through G(a) = G(a+1)·U^{1/a} (ibid. §6).
double gamma_unit(double shape, Rng& rng) {
    if (shape < 1.0) {
        const double g = gamma_unit(shape + 1.0, rng);
        return g * std::pow(rng.uniform(), 1.0 / shape);
    }
    const double d = shape - 1.0 / 3.0;
    const double c = 1.0 / std::sqrt(9.0 * d);
    for (;;) {
        double x = 0.0;
        double v = 0.0;
        do {
            x = rng.normal();
            v = 1.0 + c * x;
        } while (v <= 0.0);
        v = v * v * v;
        const double u = rng.uniform();
        const double x2 = x * x;
        if (u < 1.0 - 0.0331 * x2 * x2)
            return d * v;
        if (std::log(u) < 0.5 * x2 + d * (1.0 - v + std::log(v)))
            return d * v;
    }
}

// The JCGM 101 §6.4 sampling formula for each kind; r, r1, r2 are uniform on (0, 1).
inline double draw(const Distribution& d, Rng& rng) {
    switch (d.kind) {
    case DistributionKind::constant:
        return d.a;
    case DistributionKind::normal:
        return d.a + d.b * rng.normal();
    case DistributionKind::rectangular:
        return d.a + (d.b - d.a) * rng.uniform();
    case DistributionKind::trapezoidal: { // §6.4.4.4
        const double r1 = rng.uniform();
        const double r2 = rng.uniform();
        return d.a + 0.5 * (d.b - d.a) * ((1.0 + d.c) * r1 + (1.0 - d.c) * r2);
    }
    case DistributionKind::curvilinear_trapezoid: { // §6.4.3.4: a_s ∈ [a−d, a+d], b_s = a+b−a_s
        const double a = d.a - d.b;
        const double r1 = rng.uniform();
        const double r2 = rng.uniform();
        const double as = (a - d.c) + 2.0 * d.c * r1;
        const double bs = 2.0 * d.a - as;
        return as + (bs - as) * r2;
    }
    case DistributionKind::triangular: { // §6.4.5.4
        const double r1 = rng.uniform();
        const double r2 = rng.uniform();
        return d.a + 0.5 * (d.b - d.a) * (r1 + r2);
    }
    case DistributionKind::arcsine: // §6.4.6.4
        return d.a + d.b * std::sin(2.0 * std::numbers::pi * rng.uniform());
    case DistributionKind::student_t: { // §6.4.9.5: μ + s·t_ν, t_ν = z/√(χ²_ν/ν)
        const double z = rng.normal();
        const double chi2 = 2.0 * gamma_unit(0.5 * d.c, rng);
        return d.a + d.b * z / std::sqrt(chi2 / d.c);
    }
    case DistributionKind::exponential:
        return -d.a * std::log(rng.uniform()); // §6.4.10.4
    case DistributionKind::gamma:
        return d.b * gamma_unit(d.a, rng);
    }
    return std::numeric_limits<double>::quiet_NaN();
}

} // namespace

std::string_view to_string(DistributionKind kind) {
    switch (kind) {
    case DistributionKind::constant:
        return "constant";
    case DistributionKind::normal:
        return "normal";
    case DistributionKind::rectangular:
        return "rectangular";
    case DistributionKind::trapezoidal:
        return "trapezoidal";
    case DistributionKind::curvilinear_trapezoid:
        return "curvilinear_trapezoid";
    case DistributionKind::triangular:
        return "triangular";
    case DistributionKind::arcsine:
        return "arcsine";
    case DistributionKind::student_t:
        return "t";
    case DistributionKind::exponential:
        return "exponential";
    case DistributionKind::gamma:
        return "gamma";
    }
    return "unknown";
}

// ---------------------------------------------------------------------------------------------
// Named constructors: every parameter is checked, and the message names it with its value.

Distribution Distribution::constant(double value) {
    return {DistributionKind::constant, value, 0.0, 0.0};
}

Result<Distribution> Distribution::normal(double mean, double sd) {
    if (!finite(mean))
        return param_error("normal", "mean " + num(mean) + " must be finite");
    // sd = 0 is allowed: a computed input whose uncertainty happens to vanish stays valid.
    if (!finite(sd) || sd < 0.0)
        return param_error("normal", "sd " + num(sd) + " must be finite and not negative");
    return Distribution{DistributionKind::normal, mean, sd, 0.0};
}

Result<Distribution> Distribution::rectangular(double low, double high) {
    if (!finite(low) || !finite(high))
        return param_error("rectangular",
                           "low " + num(low) + " and high " + num(high) + " must be finite");
    if (!(low < high))
        return param_error("rectangular", "low " + num(low) + " must be below high " + num(high));
    return Distribution{DistributionKind::rectangular, low, high, 0.0};
}

Result<Distribution> Distribution::trapezoidal(double low, double high, double beta) {
    if (!finite(low) || !finite(high))
        return param_error("trapezoidal",
                           "low " + num(low) + " and high " + num(high) + " must be finite");
    if (!(low < high))
        return param_error("trapezoidal", "low " + num(low) + " must be below high " + num(high));
    if (!(beta >= 0.0 && beta <= 1.0))
        return param_error("trapezoidal",
                           "beta " + num(beta) + " (top width / base width) must be in [0, 1]");
    return Distribution{DistributionKind::trapezoidal, low, high, beta};
}

Result<Distribution> Distribution::curvilinear_trapezoid(double mean, double halfwidth, double d) {
    if (!finite(mean))
        return param_error("curvilinear_trapezoid", "mean " + num(mean) + " must be finite");
    if (!finite(halfwidth) || !(halfwidth > 0.0))
        return param_error("curvilinear_trapezoid",
                           "halfwidth " + num(halfwidth) + " must be positive");
    if (!(d >= 0.0 && d <= halfwidth))
        return param_error("curvilinear_trapezoid",
                           "d " + num(d) + " must be in [0, halfwidth " + num(halfwidth) + "]");
    return Distribution{DistributionKind::curvilinear_trapezoid, mean, halfwidth, d};
}

Result<Distribution> Distribution::triangular(double low, double high) {
    if (!finite(low) || !finite(high))
        return param_error("triangular",
                           "low " + num(low) + " and high " + num(high) + " must be finite");
    if (!(low < high))
        return param_error("triangular", "low " + num(low) + " must be below high " + num(high));
    return Distribution{DistributionKind::triangular, low, high, 0.0};
}

Result<Distribution> Distribution::arcsine(double mean, double halfwidth) {
    if (!finite(mean))
        return param_error("arcsine", "mean " + num(mean) + " must be finite");
    if (!finite(halfwidth) || !(halfwidth > 0.0))
        return param_error("arcsine", "halfwidth " + num(halfwidth) + " must be positive");
    return Distribution{DistributionKind::arcsine, mean, halfwidth, 0.0};
}

Result<Distribution> Distribution::student_t(double mean, double scale, double dof) {
    if (!finite(mean))
        return param_error("t", "mean " + num(mean) + " must be finite");
    if (!finite(scale) || !(scale > 0.0))
        return param_error("t", "scale " + num(scale) + " must be positive");
    if (!finite(dof) || !(dof > 0.0))
        return param_error("t", "dof " + num(dof) +
                                    " must be positive and finite (use normal for infinite dof)");
    return Distribution{DistributionKind::student_t, mean, scale, dof};
}

Result<Distribution> Distribution::exponential(double mean) {
    if (!finite(mean) || !(mean > 0.0))
        return param_error("exponential", "mean " + num(mean) + " must be positive");
    return Distribution{DistributionKind::exponential, mean, 0.0, 0.0};
}

Result<Distribution> Distribution::gamma(double shape, double scale) {
    if (!finite(shape) || !(shape > 0.0))
        return param_error("gamma", "shape " + num(shape) + " must be positive");
    if (!finite(scale) || !(scale > 0.0))
        return param_error("gamma", "scale " + num(scale) + " must be positive");
    return Distribution{DistributionKind::gamma, shape, scale, 0.0};
}

Result<Distribution> validate(const Distribution& d) {
    switch (d.kind) {
    case DistributionKind::constant:
        if (!finite(d.a))
            return param_error("constant", "value " + num(d.a) + " must be finite");
        return d;
    case DistributionKind::normal:
        return Distribution::normal(d.a, d.b);
    case DistributionKind::rectangular:
        return Distribution::rectangular(d.a, d.b);
    case DistributionKind::trapezoidal:
        return Distribution::trapezoidal(d.a, d.b, d.c);
    case DistributionKind::curvilinear_trapezoid:
        return Distribution::curvilinear_trapezoid(d.a, d.b, d.c);
    case DistributionKind::triangular:
        return Distribution::triangular(d.a, d.b);
    case DistributionKind::arcsine:
        return Distribution::arcsine(d.a, d.b);
    case DistributionKind::student_t:
        return Distribution::student_t(d.a, d.b, d.c);
    case DistributionKind::exponential:
        return Distribution::exponential(d.a);
    case DistributionKind::gamma:
        return Distribution::gamma(d.a, d.b);
    }
    return make_error("unknown distribution kind");
}

double Distribution::mean() const {
    switch (kind) {
    case DistributionKind::constant:
    case DistributionKind::normal:
    case DistributionKind::curvilinear_trapezoid:
    case DistributionKind::arcsine:
    case DistributionKind::student_t: // the location; the expectation exists only for dof > 1
    case DistributionKind::exponential:
        return a;
    case DistributionKind::rectangular:
    case DistributionKind::trapezoidal:
    case DistributionKind::triangular:
        return 0.5 * (a + b);
    case DistributionKind::gamma:
        return a * b;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

double Distribution::standard_uncertainty() const {
    switch (kind) {
    case DistributionKind::constant:
        return 0.0;
    case DistributionKind::normal:
        return b;
    case DistributionKind::rectangular:
        return (b - a) / std::sqrt(12.0); // §6.4.2.3
    case DistributionKind::trapezoidal:   // §6.4.4.3
        return (b - a) * std::sqrt((1.0 + c * c) / 24.0);
    case DistributionKind::curvilinear_trapezoid:    // §6.4.3.3
        return std::sqrt(b * b / 3.0 + c * c / 9.0); // (b−a)²/12 + d²/9 with b−a = 2·halfwidth
    case DistributionKind::triangular:
        return (b - a) / std::sqrt(24.0); // §6.4.5.3
    case DistributionKind::arcsine:
        return b / std::numbers::sqrt2; // §6.4.6.3
    case DistributionKind::student_t:   // §6.4.9.3
        return c > 2.0 ? b * std::sqrt(c / (c - 2.0)) : inf;
    case DistributionKind::exponential:
        return a; // §6.4.10.3
    case DistributionKind::gamma:
        return std::sqrt(a) * b; // §6.4.11.3
    }
    return std::numeric_limits<double>::quiet_NaN();
}

// ---------------------------------------------------------------------------------------------
// Rng

Rng::Rng(std::uint64_t seed) {
    for (auto& s : s_)
        s = splitmix64(seed);
}

Rng Rng::from_state(const std::array<std::uint64_t, 4>& state) {
    Rng r(0);
    for (int i = 0; i < 4; ++i)
        r.s_[i] = state[static_cast<std::size_t>(i)];
    return r;
}

std::array<std::uint64_t, 4> Rng::state() const {
    return {s_[0], s_[1], s_[2], s_[3]};
}

double Rng::uniform() {
    return uniform_open(*this);
}

double Rng::normal() {
    return normal_fast(ziggurat(), *this);
}

void Rng::jump() {
    constexpr std::uint64_t jump_poly[] = {0x180ec6d33cfd0abaULL, 0xd5a61266f0c9392cULL,
                                           0xa9582618e03fc9aaULL, 0x39abdc4529b1661cULL};
    std::uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    for (const std::uint64_t word : jump_poly) {
        for (int b = 0; b < 64; ++b) {
            if (word & (std::uint64_t{1} << b)) {
                s0 ^= s_[0];
                s1 ^= s_[1];
                s2 ^= s_[2];
                s3 ^= s_[3];
            }
            next();
        }
    }
    s_[0] = s0;
    s_[1] = s1;
    s_[2] = s2;
    s_[3] = s3;
}

// ---------------------------------------------------------------------------------------------

double sample(const Distribution& distribution, Rng& rng) {
    return draw(distribution, rng);
}

void sample_strided(const Distribution& distribution, Rng& rng, std::span<double> out,
                    std::size_t stride) {
    const std::size_t n = out.size();
    double* p = out.data();
    // The common kinds get their own loops (no per-draw dispatch); the rest share draw().
    switch (distribution.kind) {
    case DistributionKind::constant:
        for (std::size_t k = 0; k < n; k += stride)
            p[k] = distribution.a;
        return;
    case DistributionKind::normal: {
        // The generator's state in a local copy stays in registers (the stores through p
        // could otherwise alias it as far as the compiler knows).
        const ZigguratTable& z = ziggurat();
        const double m = distribution.a;
        const double s = distribution.b;
        Rng local = rng;
        for (std::size_t k = 0; k < n; k += stride)
            p[k] = m + s * normal_fast(z, local);
        rng = local;
        return;
    }
    case DistributionKind::rectangular: {
        const double lo = distribution.a;
        const double w = distribution.b - distribution.a;
        Rng local = rng;
        for (std::size_t k = 0; k < n; k += stride)
            p[k] = lo + w * uniform_open(local);
        rng = local;
        return;
    }
    default:
        for (std::size_t k = 0; k < n; k += stride)
            p[k] = draw(distribution, rng);
        return;
    }
}

} // namespace triaxcal::engine
