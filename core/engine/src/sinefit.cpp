// Sine approximation after IEEE Std 1057 (METHOD.md §4), written for throughput.
//
// No sin/cos per sample: with ν = f/fs (cycles per sample) and samples split into blocks of B,
// e^{i2πν(kB+m)} = P_k·T_m with a table T_m = e^{i2πνm} (m < B) and one phasor P_k per block.
// The data pass then only forms per-block dot products with the table, which the phasors
// rotate into place; the Gram matrix of the cos/sin/1 columns needs no data at all and comes
// from table sums times phasors in O(B + N/B). The residual is a second pass (not Σy²
// cancellation), so it stays accurate for clean signals.
#include <triaxcal/engine/quality.hpp>
#include "text.hpp"
#include <triaxcal/engine/sinefit.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::engine {

double SineFit::amplitude_rms() const { return amplitude_peak / std::numbers::sqrt2; }

Complex SineFit::phasor_rms() const {
    return std::polar(amplitude_rms(), phase_rad - std::numbers::pi / 2.0);
}

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

std::string fmt(const char* format, double value) {
    return detail::format_printf(format, value);
}

/// e^{i2π·count·ratio}. The product is split into its rounded value and exact rounding error
/// (fma) and reduced to a fraction of a cycle before scaling by 2π, so a block late in a long
/// record gets its phase to ~1e-16 cycles instead of ~1e-16 of the accumulated cycles.
Complex unit_phasor(double count, double ratio) {
    const double p = count * ratio;
    const double rounding = std::fma(count, ratio, -p);
    const double angle = two_pi * ((p - std::floor(p)) + rounding);
    return {std::cos(angle), std::sin(angle)};
}

/// Block length ~√N balances table set-up (B sin/cos) against per-block work (N/B phasors).
std::size_t block_length(std::size_t n) {
    std::size_t b = 64;
    while (b * b < n && b < 4096) {
        b *= 2;
    }
    return std::min(b, n);
}

struct PhaseTable {
    double ratio = 0.0; // ν, cycles per sample
    std::size_t block = 0;
    std::vector<double> c, s;   // cos, sin of 2πνm
    std::vector<double> mc, ms; // m·cos, m·sin (4-parameter fit only)
};

PhaseTable make_table(double ratio, std::size_t block, bool weighted) {
    PhaseTable t;
    t.ratio = ratio;
    t.block = block;
    t.c.resize(block);
    t.s.resize(block);
    for (std::size_t m = 0; m < block; ++m) {
        const Complex e = unit_phasor(static_cast<double>(m), ratio);
        t.c[m] = e.real();
        t.s[m] = e.imag();
    }
    if (weighted) {
        t.mc.resize(block);
        t.ms.resize(block);
        for (std::size_t m = 0; m < block; ++m) {
            t.mc[m] = static_cast<double>(m) * t.c[m];
            t.ms[m] = static_cast<double>(m) * t.s[m];
        }
    }
    return t;
}

/// Data sums of a pass: Σ y·e^{iθ}, Σ y, and optionally Σ y² and Σ y·(n − n0)·e^{iθ}.
struct DataSums {
    Complex ye{};
    Complex yne{}; // weighted by n − n0 (4-parameter fit)
    double y = 0.0;
    double yy = 0.0;
};

template <bool Square>
DataSums data_pass3(std::span<const double> y, const PhaseTable& t) {
    DataSums out;
    const std::size_t n = y.size();
    const std::size_t b = t.block;
    const double* tc = t.c.data();
    const double* ts = t.s.data();
    for (std::size_t start = 0, k = 0; start < n; start += b, ++k) {
        const std::size_t len = std::min(b, n - start);
        const double* yb = y.data() + start;
        double sc = 0.0, ss = 0.0, s1 = 0.0, s2 = 0.0;
#pragma omp simd reduction(+ : sc, ss, s1, s2)
        for (std::size_t m = 0; m < len; ++m) {
            const double v = yb[m];
            sc += v * tc[m];
            ss += v * ts[m];
            s1 += v;
            if constexpr (Square) {
                s2 += v * v;
            }
        }
        out.ye += unit_phasor(static_cast<double>(start), t.ratio) * Complex(sc, ss);
        out.y += s1;
        out.yy += s2;
    }
    return out;
}

DataSums data_pass4(std::span<const double> y, const PhaseTable& t, double n0) {
    DataSums out;
    const std::size_t n = y.size();
    const std::size_t b = t.block;
    const double* tc = t.c.data();
    const double* ts = t.s.data();
    const double* tmc = t.mc.data();
    const double* tms = t.ms.data();
    for (std::size_t start = 0; start < n; start += b) {
        const std::size_t len = std::min(b, n - start);
        const double* yb = y.data() + start;
        double sc = 0.0, ss = 0.0, s1 = 0.0, smc = 0.0, sms = 0.0;
#pragma omp simd reduction(+ : sc, ss, s1, smc, sms)
        for (std::size_t m = 0; m < len; ++m) {
            const double v = yb[m];
            sc += v * tc[m];
            ss += v * ts[m];
            smc += v * tmc[m];
            sms += v * tms[m];
            s1 += v;
        }
        const Complex p = unit_phasor(static_cast<double>(start), t.ratio);
        const double d = static_cast<double>(start) - n0;
        out.ye += p * Complex(sc, ss);
        out.yne += p * (d * Complex(sc, ss) + Complex(smc, sms));
        out.y += s1;
    }
    return out;
}

/// Σ (y − model)² with model = a·cos θ + b·sin θ + offset; per block the coefficients are
/// rotated by the block phasor so the table serves every block.
double residual_pass(std::span<const double> y, const PhaseTable& t, double a, double b,
                     double offset) {
    const std::size_t n = y.size();
    const double* tc = t.c.data();
    const double* ts = t.s.data();
    double total = 0.0;
    for (std::size_t start = 0; start < n; start += t.block) {
        const std::size_t len = std::min(t.block, n - start);
        const double* yb = y.data() + start;
        const Complex rot = Complex(a, -b) * unit_phasor(static_cast<double>(start), t.ratio);
        const double alpha = rot.real();
        const double beta = rot.imag();
        double acc = 0.0;
#pragma omp simd reduction(+ : acc)
        for (std::size_t m = 0; m < len; ++m) {
            const double r = yb[m] - (alpha * tc[m] - beta * ts[m] + offset);
            acc += r * r;
        }
        total += acc;
    }
    return total;
}

/// Data-free sums Σ w·e^{iθ}, Σ w·e^{2iθ}, Σ w for w = (n − n0)^j, j ≤ order.
struct GramSums {
    std::array<Complex, 3> e1{};
    std::array<Complex, 3> e2{};
    std::array<double, 3> w{};
};

GramSums gram_sums(std::size_t n, const PhaseTable& t, int order, double n0) {
    const std::size_t b = t.block;
    // Table moments Σ_{m<L} m^j T_m^p for the full block length and the last, shorter one.
    struct Moments {
        std::array<Complex, 3> t1{}, t2{};
        std::array<double, 3> r{};
    };
    auto moments = [&](std::size_t len) {
        Moments mo;
        for (std::size_t m = 0; m < len; ++m) {
            const double md = static_cast<double>(m);
            const Complex e(t.c[m], t.s[m]);
            const Complex e2 = e * e;
            double power = 1.0;
            for (int j = 0; j <= order; ++j) {
                mo.t1[j] += power * e;
                mo.t2[j] += power * e2;
                mo.r[j] += power;
                power *= md;
            }
        }
        return mo;
    };
    const Moments full = moments(std::min(b, n));
    const std::size_t tail = n % b;
    const Moments last = tail != 0 ? moments(tail) : full;

    GramSums g;
    for (std::size_t start = 0; start < n; start += b) {
        const Moments& mo = (n - start < b) ? last : full;
        const Complex p = unit_phasor(static_cast<double>(start), t.ratio);
        const Complex p2 = p * p;
        const double d = static_cast<double>(start) - n0;
        // (d + m)^j expanded binomially.
        const std::array<std::array<double, 3>, 3> coef{{{1.0, 0.0, 0.0},
                                                         {d, 1.0, 0.0},
                                                         {d * d, 2.0 * d, 1.0}}};
        for (int j = 0; j <= order; ++j) {
            Complex s1{}, s2{};
            double sr = 0.0;
            for (int i = 0; i <= j; ++i) {
                s1 += coef[j][i] * mo.t1[i];
                s2 += coef[j][i] * mo.t2[i];
                sr += coef[j][i] * mo.r[i];
            }
            g.e1[j] += p * s1;
            g.e2[j] += p2 * s2;
            g.w[j] += sr;
        }
    }
    return g;
}

/// Symmetric positive (semi)definite solve with a conditioning check. Columns are scaled to
/// unit diagonal first so the check measures collinearity, not units.
template <int P> struct SymSolve {
    using Mat = Eigen::Matrix<double, P, P>;
    using Vec = Eigen::Matrix<double, P, 1>;
    bool ok = false;
    double rcond = 0.0;
    Mat inverse = Mat::Zero();

    explicit SymSolve(const Mat& g) {
        Vec d = g.diagonal();
        if ((d.array() <= 0.0).any() || !d.allFinite()) {
            return;
        }
        d = d.cwiseSqrt().cwiseInverse();
        const Mat scaled = d.asDiagonal() * g * d.asDiagonal();
        const Eigen::SelfAdjointEigenSolver<Mat> es(scaled);
        const Vec lambda = es.eigenvalues();
        rcond = lambda.minCoeff() / lambda.maxCoeff();
        // rcond falls as (periods)⁴: 1e-8 is about 0.02 periods, where the normal equations
        // would already lose half the digits of double precision.
        if (!(rcond > 1e-8)) {
            return;
        }
        inverse = d.asDiagonal() * es.eigenvectors() * lambda.cwiseInverse().asDiagonal() *
                  es.eigenvectors().transpose() * d.asDiagonal();
        ok = true;
    }
};

Eigen::Matrix3d gram3(const GramSums& g) {
    const double nn = g.w[0];
    const double cc = 0.5 * (nn + g.e2[0].real());
    const double ss = 0.5 * (nn - g.e2[0].real());
    const double cs = 0.5 * g.e2[0].imag();
    Eigen::Matrix3d m;
    m << cc, cs, g.e1[0].real(), cs, ss, g.e1[0].imag(), g.e1[0].real(), g.e1[0].imag(), nn;
    return m;
}

/// 4×4 Gram of the columns cos θ, sin θ, 1, g = (n − n0)(b·cos θ − a·sin θ) = ∂model/∂ω with
/// the time origin moved to the record's centre (same span as n·(…), far better conditioned).
Eigen::Matrix4d gram4(const GramSums& g, double a, double b) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m.topLeftCorner<3, 3>() = gram3(g);
    const double cc1 = 0.5 * (g.w[1] + g.e2[1].real());
    const double ss1 = 0.5 * (g.w[1] - g.e2[1].real());
    const double cs1 = 0.5 * g.e2[1].imag();
    const double cc2 = 0.5 * (g.w[2] + g.e2[2].real());
    const double ss2 = 0.5 * (g.w[2] - g.e2[2].real());
    const double cs2 = 0.5 * g.e2[2].imag();
    m(0, 3) = m(3, 0) = b * cc1 - a * cs1;
    m(1, 3) = m(3, 1) = b * cs1 - a * ss1;
    m(2, 3) = m(3, 2) = b * g.e1[1].real() - a * g.e1[1].imag();
    m(3, 3) = b * b * cc2 - 2.0 * a * b * cs2 + a * a * ss2;
    return m;
}

std::optional<Error> check_input(std::span<const double> y, double fs, double f,
                                 std::size_t min_samples, const char* what) {
    if (y.size() < min_samples) {
        return make_error(std::string(what) + ": the record has " + std::to_string(y.size()) +
                          " samples, at least " + std::to_string(min_samples) + " are needed");
    }
    if (!(fs > 0.0) || !std::isfinite(fs)) {
        return make_error(std::string(what) + ": the sample rate " + fmt("%g", fs) +
                          " Hz is not a positive number");
    }
    if (!(f > 0.0 && f < fs / 2.0)) {
        return make_error(std::string(what) + ": the frequency " + fmt("%g", f) +
                          " Hz is not between 0 and the Nyquist frequency " + fmt("%g", fs / 2.0) +
                          " Hz (half the sample rate)");
    }
    return std::nullopt;
}

/// Called when a pass's sums are not finite: names the first bad sample (the fast path never
/// tests samples one by one; NaN and infinity always reach the sums).
Error non_finite_error(std::span<const double> y, const char* what) {
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (!std::isfinite(y[i])) {
            return make_error(std::string(what) + ": sample " + std::to_string(i) +
                              " is not a finite number (NaN or infinity); remove or repair it");
        }
    }
    return make_error(std::string(what) +
                      ": the samples are too large to sum (overflow); rescale the record");
}

Error singular_error(std::size_t n, double ratio, const char* what) {
    return make_error(std::string(what) + ": the record (" + std::to_string(n) + " samples, " +
                      fmt("%.3g", static_cast<double>(n) * ratio) +
                      " periods) cannot separate the sine from its offset; record at least "
                      "one full period, and a frequency clearly below Nyquist");
}

/// Amplitude, phase and their u from (a, b) and their 2×2 covariance.
void set_amplitude_phase(SineFit& fit, double a, double b, const Eigen::Matrix2d& cov) {
    const double amp = std::hypot(a, b);
    fit.amplitude_peak = amp;
    double phase = std::atan2(a, b); // a·cos + b·sin = amp·sin(θ + φ): sin φ ∝ a, cos φ ∝ b
    if (phase <= -std::numbers::pi) {
        phase = std::numbers::pi;
    }
    fit.phase_rad = phase;
    if (amp > 0.0) {
        const Eigen::Vector2d ja(a / amp, b / amp);
        const Eigen::Vector2d jp(b / (amp * amp), -a / (amp * amp));
        fit.u_amplitude_peak = std::sqrt(std::max(0.0, ja.dot(cov * ja)));
        fit.u_phase_rad = std::sqrt(std::max(0.0, jp.dot(cov * jp)));
    }
}

} // namespace

Result<SineFit> fit_sine3(std::span<const double> y, double sample_rate_hz, double frequency_hz,
                          const FitOptions& options) {
    constexpr const char* what = "3-parameter sine fit";
    if (auto e = check_input(y, sample_rate_hz, frequency_hz, 4, what)) {
        return *e;
    }
    const std::size_t n = y.size();
    const double ratio = frequency_hz / sample_rate_hz;
    const PhaseTable table = make_table(ratio, block_length(n), false);
    const DataSums d = options.compute_residual ? data_pass3<false>(y, table)
                                                : data_pass3<true>(y, table);
    if (!std::isfinite(d.y) || !std::isfinite(d.ye.real()) || !std::isfinite(d.ye.imag()) ||
        !std::isfinite(d.yy)) {
        return non_finite_error(y, what);
    }
    const SymSolve<3> solve(gram3(gram_sums(n, table, 0, 0.0)));
    if (!solve.ok) {
        return singular_error(n, ratio, what);
    }
    const Eigen::Vector3d rhs(d.ye.real(), d.ye.imag(), d.y);
    const Eigen::Vector3d p = solve.inverse * rhs;

    double ssr = 0.0;
    if (options.compute_residual) {
        ssr = residual_pass(y, table, p(0), p(1), p(2));
    } else {
        // Σy² − pᵀ·rhs: no second pass, at the price of cancellation for clean signals.
        ssr = std::max(0.0, d.yy - p.dot(rhs));
    }
    SineFit fit;
    fit.offset = p(2);
    fit.frequency_hz = frequency_hz;
    fit.samples = n;
    fit.parameters = 3;
    fit.residual_rms = std::sqrt(ssr / static_cast<double>(n));
    const double sigma2 = ssr / static_cast<double>(n - 3);
    const Eigen::Matrix3d cov = sigma2 * solve.inverse;
    set_amplitude_phase(fit, p(0), p(1), cov.topLeftCorner<2, 2>());
    fit.u_offset = std::sqrt(std::max(0.0, cov(2, 2)));
    return fit;
}

Result<SineFit> fit_sine4(std::span<const double> y, double sample_rate_hz,
                          double start_frequency_hz, const FitOptions& options) {
    constexpr const char* what = "4-parameter sine fit";
    if (auto e = check_input(y, sample_rate_hz, start_frequency_hz, 5, what)) {
        return *e;
    }
    if (options.max_iterations < 1) {
        return make_error(std::string(what) + ": the iteration limit must be at least 1");
    }
    const std::size_t n = y.size();
    const std::size_t block = block_length(n);
    const double n0 = 0.5 * static_cast<double>(n - 1);
    const double tolerance = std::max(options.frequency_tolerance, 0.0);

    double ratio = start_frequency_hz / sample_rate_hz;
    double previous_ratio = ratio;
    double previous_step = 0.0;
    double previous_energy = -1.0;
    double last_relative_step = std::numeric_limits<double>::infinity();
    bool converged = false;
    int iterations = 0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    PhaseTable table;
    GramSums gs;

    while (iterations < options.max_iterations) {
        ++iterations;
        table = make_table(ratio, block, true);
        const DataSums d = data_pass4(y, table, n0);
        if (!std::isfinite(d.y) || !std::isfinite(d.ye.real()) || !std::isfinite(d.ye.imag()) ||
            !std::isfinite(d.yne.real()) || !std::isfinite(d.yne.imag())) {
            return non_finite_error(y, what);
        }
        gs = gram_sums(n, table, 2, n0);
        const SymSolve<3> s3(gram3(gs));
        if (!s3.ok) {
            return singular_error(n, ratio, what);
        }
        const Eigen::Vector3d rhs3(d.ye.real(), d.ye.imag(), d.y);
        p = s3.inverse * rhs3;
        // Energy of the fitted sine (= Σy² − SSR up to a constant): a Gauss-Newton step that
        // lowered it overshot, so it is halved instead of taken.
        const double energy = p.dot(rhs3);
        if (previous_energy >= 0.0 && energy < previous_energy * (1.0 - 1e-10)) {
            previous_step *= 0.5;
            ratio = previous_ratio + previous_step;
            continue;
        }
        const Eigen::Matrix4d g4 = gram4(gs, p(0), p(1));
        const SymSolve<4> s4(g4);
        if (!s4.ok) {
            return singular_error(n, ratio, what);
        }
        const double gy = p(1) * d.yne.real() - p(0) * d.yne.imag();
        const Eigen::Vector4d jy(rhs3(0), rhs3(1), rhs3(2), gy);
        const Eigen::Vector4d q(p(0), p(1), p(2), 0.0);
        const Eigen::Vector4d delta = s4.inverse * (jy - g4 * q);
        // Δω → Δν, at most one bin: beyond that the linearisation no longer holds (the model's
        // phase at the record's ends would move by more than π).
        const double max_step = 1.0 / static_cast<double>(n);
        const double step = std::clamp(delta(3) / two_pi, -max_step, max_step);
        last_relative_step = std::abs(step) / ratio;
        if (last_relative_step <= tolerance) {
            converged = true;
            break;
        }
        if (iterations == options.max_iterations) {
            break;
        }
        previous_ratio = ratio;
        previous_step = step;
        previous_energy = energy;
        ratio += step;
        if (!(ratio > 0.0 && ratio < 0.5)) {
            return make_error(std::string(what) + ": the frequency left the range between 0 and "
                              "the Nyquist frequency (" + fmt("%g", sample_rate_hz / 2.0) +
                              " Hz) while iterating from " + fmt("%g", start_frequency_hz) +
                              " Hz; start nearer the signal's frequency (e.g. from "
                              "estimate_frequency)");
        }
    }
    if (!converged) {
        return make_error(std::string(what) + ": did not converge in " +
                          std::to_string(options.max_iterations) + " iteration(s) from " +
                          fmt("%.9g", start_frequency_hz) + " Hz (last relative frequency step " +
                          fmt("%.2g", last_relative_step) + ", limit " + fmt("%.2g", tolerance) +
                          "); start nearer the signal's frequency (e.g. from estimate_frequency) "
                          "or allow more iterations");
    }

    // The result is the 3-parameter solution at the frequency whose step passed the criterion,
    // so amplitude, phase and offset are exactly consistent with the reported frequency.
    SineFit fit;
    fit.offset = p(2);
    fit.frequency_hz = ratio * sample_rate_hz;
    fit.samples = n;
    fit.parameters = 4;
    fit.iterations = iterations;
    fit.converged = true;
    double ssr = 0.0;
    if (options.compute_residual) {
        ssr = residual_pass(y, table, p(0), p(1), p(2));
    } else {
        double yy = 0.0;
#pragma omp simd reduction(+ : yy)
        for (std::size_t i = 0; i < n; ++i) {
            yy += y[i] * y[i];
        }
        const DataSums d = data_pass3<false>(y, table);
        ssr = std::max(0.0, yy - p.dot(Eigen::Vector3d(d.ye.real(), d.ye.imag(), d.y)));
    }
    fit.residual_rms = std::sqrt(ssr / static_cast<double>(n));

    // Covariance in the centred parametrisation, then moved to t = 0: with columns J_q = J_p·K
    // (K adds −n0·b, +n0·a of the ω column to a, b), Cov_p = K·Cov_q·Kᵀ.
    const SymSolve<4> s4(gram4(gs, p(0), p(1)));
    if (s4.ok) {
        const double sigma2 = ssr / static_cast<double>(n - 4);
        Eigen::Matrix4d k = Eigen::Matrix4d::Identity();
        k(0, 3) = -n0 * p(1);
        k(1, 3) = n0 * p(0);
        const Eigen::Matrix4d cov = sigma2 * (k * s4.inverse * k.transpose());
        set_amplitude_phase(fit, p(0), p(1), cov.topLeftCorner<2, 2>());
        fit.u_offset = std::sqrt(std::max(0.0, cov(2, 2)));
        fit.u_frequency_hz = std::sqrt(std::max(0.0, cov(3, 3))) * sample_rate_hz / two_pi;
    } else {
        set_amplitude_phase(fit, p(0), p(1), Eigen::Matrix2d::Zero());
    }
    return fit;
}

Result<double> estimate_frequency(std::span<const double> y, double sample_rate_hz) {
    return estimate_frequency(y, sample_rate_hz, 0.0, sample_rate_hz / 2.0);
}

Result<double> estimate_frequency(std::span<const double> y, double sample_rate_hz,
                                  double low_hz, double high_hz) {
    constexpr const char* what = "frequency estimate";
    if (y.size() < 8) {
        return make_error(std::string(what) + ": the record has " + std::to_string(y.size()) +
                          " samples, at least 8 are needed");
    }
    if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) {
        return make_error(std::string(what) + ": the sample rate " + fmt("%g", sample_rate_hz) +
                          " Hz is not a positive number");
    }
    if (!(low_hz < high_hz) || !std::isfinite(low_hz) || !std::isfinite(high_hz)) {
        return make_error(std::string(what) + ": the search band " + fmt("%g", low_hz) + " to " +
                          fmt("%g", high_hz) + " Hz is empty");
    }
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (!std::isfinite(y[i])) {
            return make_error(std::string(what) + ": sample " + std::to_string(i) +
                              " is not a finite number (NaN or infinity); remove or repair it");
        }
    }
    y = y.first(fft_length(y.size())); // keeps FFTW fast for any record length
    const std::vector<Complex> spectrum = windowed_spectrum(y, SpectrumWindow::hann);
    const std::size_t n = y.size();
    const std::size_t last = spectrum.size() - 1; // N/2
    const double bin_hz = sample_rate_hz / static_cast<double>(n);
    const auto clamp_bin = [&](double hz) {
        return std::clamp(hz / bin_hz, 1.0, static_cast<double>(last));
    };
    auto lo = static_cast<std::size_t>(std::ceil(clamp_bin(low_hz)));
    auto hi = static_cast<std::size_t>(std::floor(clamp_bin(high_hz)));
    if (hi < lo) { // band narrower than a bin: the nearest bin
        lo = hi = static_cast<std::size_t>(std::lround(clamp_bin(0.5 * (low_hz + high_hz))));
    }
    std::size_t k = lo;
    for (std::size_t i = lo; i <= hi; ++i) {
        if (std::norm(spectrum[i]) > std::norm(spectrum[k])) {
            k = i;
        }
    }
    const double peak = std::abs(spectrum[k]);
    const auto [min_y, max_y] = std::minmax_element(y.begin(), y.end());
    // Σ|y − ȳ| bounds every bin; a peak at rounding level of it is no peak.
    double spread = 0.0;
    for (double v : y) {
        spread += std::abs(v - *min_y);
    }
    if (*min_y == *max_y || !(peak > 1e-13 * spread)) {
        return make_error(std::string(what) +
                          ": the record has no spectral peak (it is constant); check the signal");
    }
    // Hann window: the ratio α of the larger neighbour to the peak bin gives the offset
    // δ = (2α − 1)/(α + 1) bins exactly for a single tone (|W(δ)| ∝ sinc(δ)/(1 − δ²)).
    const double left = k > 1 ? std::abs(spectrum[k - 1]) : 0.0;
    const double right = k < last ? std::abs(spectrum[k + 1]) : 0.0;
    double offset = 0.0;
    if (right >= left && right > 0.0) {
        const double alpha = right / peak;
        offset = (2.0 * alpha - 1.0) / (alpha + 1.0);
    } else if (left > 0.0) {
        const double alpha = left / peak;
        offset = -(2.0 * alpha - 1.0) / (alpha + 1.0);
    }
    offset = std::clamp(offset, -0.5, 0.5);
    return (static_cast<double>(k) + offset) * bin_hz;
}

} // namespace triaxcal::engine
