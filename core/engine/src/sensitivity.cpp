// Sensitivities (METHOD.md §5): the real 3×3 matrix with one unknown clock phase per position.
//
// The solve runs millions of times inside the Monte Carlo, so the iteration works on fixed-size
// Eigen types and a stack buffer of per-position data; the only heap allocation of a solve is
// the θ vector of its result (and a scratch buffer above 32 positions).
#include <triaxcal/engine/sensitivity.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace triaxcal::engine {

namespace {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;

constexpr std::size_t stack_positions = 32;

// Joins the parts by appending (GCC 12 at -O3 reports a false -Wrestrict on "literal" + string).
template <class... Parts> std::string concat(const Parts&... parts) {
    std::string s;
    (s.append(parts), ...);
    return s;
}

std::string fixed2(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", std::abs(v) < 0.005 ? 0.0 : v); // no "-0.00"
    return buf;
}

std::string direction_text(const Eigen::Vector3d& v) {
    return concat("(", fixed2(v(0)), ", ", fixed2(v(1)), ", ", fixed2(v(2)), ")");
}

std::string general(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

constexpr const char* axis_name[3] = {"x", "y", "z"};

// What to add so that a sensor axis is excited (the nominal mounting of METHOD.md §2: x lies in
// the tilt plane at ω = 0°, y needs ω ≠ 0°, z is excited most on the bare table).
const char* advice_for(Eigen::Index axis) {
    switch (axis) {
    case 0:
        return "add an inclined plane with ω = 0°";
    case 1:
        return "add a position with a rotation ω ≠ 0°, e.g. 45° or 90° on an inclined plane";
    default:
        return "add the bare table (α = 0°) or a low-tilt plane";
    }
}

// Largest component positive, so that a direction reads the same whatever the solver's sign.
Eigen::Vector3d canonical(Eigen::Vector3d v) {
    Eigen::Index i = 0;
    v.cwiseAbs().maxCoeff(&i);
    return v(i) < 0.0 ? Eigen::Vector3d(-v) : v;
}

struct Geometry {
    double condition = 0.0;
    Eigen::Vector3d sigma;   ///< singular values of the direction matrix, ascending
    Eigen::Matrix3d vectors; ///< right singular vectors, columns in the same order
};

// Rows d_p = Re(e^{-iψ_p}·A_p)/‖·‖ with ψ_p the phase of A_p's largest component: the direction
// in which the position pushes the sensor. The singular values come from the 3×3 Gram matrix.
Geometry excitation_geometry(std::span<const PositionObservation> positions) {
    Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
    for (const PositionObservation& p : positions) {
        Eigen::Index k = 0;
        p.A.cwiseAbs2().maxCoeff(&k);
        // Re(A_p·conj(A_pk)): the direction scaled by |A_pk|, a scale the normalisation removes.
        const Eigen::Vector3d d = p.A.real() * p.A(k).real() + p.A.imag() * p.A(k).imag();
        const double n2 = d.squaredNorm();
        if (n2 > 0.0) {
            gram.noalias() += d * d.transpose() / n2;
        }
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(gram);
    Geometry g;
    g.vectors = eig.eigenvectors();
    g.sigma = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    const double big = g.sigma(2), small = g.sigma(0);
    g.condition =
        (big > 0.0 && small > big * 1e-15) ? big / small : std::numeric_limits<double>::infinity();
    return g;
}

std::string degenerate_message(std::size_t count, const Geometry& g, double max_condition) {
    std::string msg =
        concat("the ", std::to_string(count), " positions are degenerate (condition number ",
               general(g.condition), ", limit ", general(max_condition), "): ");
    const bool two_missing = g.sigma(1) * max_condition < g.sigma(2);
    if (!two_missing) {
        const Eigen::Vector3d v = canonical(g.vectors.col(0));
        Eigen::Index axis = 0;
        v.cwiseAbs().maxCoeff(&axis);
        if (std::abs(v(axis)) >= 0.9) {
            return concat(msg, "the positions do not excite the sensor's ", axis_name[axis],
                          " axis (direction ", direction_text(v), "): ", advice_for(axis));
        }
        return concat(msg, "the positions do not excite the direction ", direction_text(v),
                      " in the sensor frame (mostly its ", axis_name[axis],
                      " axis): ", advice_for(axis));
    }
    // Only one direction is excited; the missing ones are the plane orthogonal to it.
    const Eigen::Vector3d e = canonical(g.vectors.col(2));
    Eigen::Index axis = 0;
    e.cwiseAbs().maxCoeff(&axis);
    msg += concat("the positions excite only the direction ", direction_text(e),
                  " in the sensor frame");
    if (std::abs(e(axis)) < 0.9) {
        return msg + ": add positions on planes of other tilts and rotations";
    }
    const Eigen::Index a = (axis + 1) % 3, b = (axis + 2) % 3;
    const Eigen::Index first = std::min(a, b), second = std::max(a, b);
    return concat(msg, ", not the sensor's ", axis_name[first], " and ", axis_name[second],
                  " axes: ", advice_for(first), ", and ", advice_for(second));
}

Result<double> validate(std::span<const PositionObservation> positions, double max_condition) {
    if (positions.size() < 3) {
        return make_error(concat("need at least 3 positions, got ",
                                 std::to_string(positions.size()),
                                 ": the 3×3 sensitivity matrix needs three independent "
                                 "excitation directions"));
    }
    for (const PositionObservation& p : positions) {
        const bool finite = p.A.allFinite() && p.outputs.allFinite() && p.u_outputs.allFinite();
        if (!finite || (p.u_outputs.array() <= 0.0).any()) {
            return make_error(concat("position \"", p.label,
                                     "\" has a non-finite acceleration or output, or an output "
                                     "uncertainty that is not positive: re-evaluate that "
                                     "position"));
        }
    }
    const Geometry g = excitation_geometry(positions);
    if (!(g.condition <= max_condition)) {
        return make_error(degenerate_message(positions.size(), g, max_condition));
    }
    return g.condition;
}

// One position as the iteration reads it: real and imaginary parts apart, weights 1/u², and the
// two cross matrices through which both half-steps of the alternation see the position:
//   C = Re(A)·(w∘Re o)ᵀ + Im(A)·(w∘Im o)ᵀ,  D = Re(A)·(w∘Im o)ᵀ − Im(A)·(w∘Re o)ᵀ.
// With e^{iθ} = r_re + i·r_im, the right-hand sides of the S rows are the columns of
// Σ_p (r_re·C_p + r_im·D_p), and Σ_k w_k·conj((S·A)_k)·o_k = ⟨Sᵀ, C⟩ + i·⟨Sᵀ, D⟩.
struct Slot {
    Eigen::Vector3d a_re, a_im; ///< A_p
    Eigen::Vector3d o_re, o_im; ///< o_p
    Eigen::Vector3d w;          ///< 1/u(o_pk)²
    Eigen::Matrix3d C, D;
    double r_re = 1.0, r_im = 0.0; ///< e^{iθ_p}
};

// o_p = e^{iθ_p}·S·A_p. The unknowns are kept as S and unit phasors e^{iθ_p}, so that the
// iteration needs no trigonometry, and in real arithmetic.
class Solver {
public:
    Solver(std::span<const PositionObservation> positions, Slot* slots)
        : slots_(slots), n_(positions.size()) {
        for (std::size_t i = 0; i < n_; ++i) {
            const PositionObservation& p = positions[i];
            Slot& s = slots_[i];
            s.a_re = p.A.real();
            s.a_im = p.A.imag();
            s.o_re = p.outputs.real();
            s.o_im = p.outputs.imag();
            s.w = p.u_outputs.cwiseAbs2().cwiseInverse();
            const Eigen::Vector3d wo_re = s.w.cwiseProduct(s.o_re);
            const Eigen::Vector3d wo_im = s.w.cwiseProduct(s.o_im);
            s.C.noalias() = s.a_re * wo_re.transpose() + s.a_im * wo_im.transpose();
            s.D.noalias() = s.a_re * wo_im.transpose() - s.a_im * wo_re.transpose();
        }
    }

    // The Gram matrices of the per-row least squares do not depend on θ: factor them once.
    bool factor() {
        Eigen::Matrix3d g[3] = {Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(),
                                Eigen::Matrix3d::Zero()};
        for (std::size_t i = 0; i < n_; ++i) {
            const Slot& s = slots_[i];
            const Eigen::Matrix3d outer = s.a_re * s.a_re.transpose() + s.a_im * s.a_im.transpose();
            for (int k = 0; k < 3; ++k) {
                g[k].noalias() += s.w(k) * outer;
            }
        }
        for (int k = 0; k < 3; ++k) {
            // Positive definite by Sylvester's criterion (leading minors), then the closed form.
            const Eigen::Matrix3d& m = g[k];
            const double minor2 = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
            if (!(m(0, 0) > 0.0 && minor2 > 0.0 && m.determinant() > 0.0)) {
                return false;
            }
            gram_[k] = m;
            gram_inv_[k] = m.inverse();
        }
        return true;
    }

    // θ_p from the axis with the largest output, as if S were diagonal with positive main
    // sensitivities (METHOD.md §5). A_p's components share one phase up to the spurious motion, so
    // this is right up to a sign per position. A sensor with an inverted axis would get some of
    // those signs wrong; when the start explains the outputs poorly, the other sign patterns of
    // the main sensitivities are tried and the best kept.
    void cold_start() {
        constexpr double patterns[4][3] = {{1, 1, 1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}};
        start_with(patterns[0]);
        solve_s();
        double best = relative_cost();
        if (best <= 1e-2) {
            return;
        }
        int best_pattern = 0;
        for (int i = 1; i < 4; ++i) {
            start_with(patterns[i]);
            solve_s();
            const double cost = relative_cost();
            if (cost < best) {
                best = cost;
                best_pattern = i;
            }
        }
        start_with(patterns[best_pattern]);
    }

    void warm_start(std::span<const double> theta) {
        for (std::size_t i = 0; i < n_; ++i) {
            slots_[i].r_re = std::cos(theta[i]);
            slots_[i].r_im = std::sin(theta[i]);
        }
    }

    // Row k of S: real least squares on the stacked Re/Im parts of e^{-iθ_p}·o_pk ≈ s_k·A_p.
    void solve_s() {
        Eigen::Matrix3d b = Eigen::Matrix3d::Zero(); // column k: right-hand side of row k
        for (std::size_t i = 0; i < n_; ++i) {
            const Slot& s = slots_[i];
            b.noalias() += s.r_re * s.C + s.r_im * s.D;
        }
        for (int k = 0; k < 3; ++k) {
            S_.row(k) = (gram_inv_[k] * b.col(k)).transpose();
        }
    }

    // θ_p = arg Σ_k w_pk·conj((S·A_p)_k)·o_pk; returns the largest change (chord ≈ angle).
    double solve_theta() {
        const Eigen::Matrix3d st = S_.transpose();
        double largest = 0.0;
        for (std::size_t i = 0; i < n_; ++i) {
            Slot& s = slots_[i];
            const double c_re = st.cwiseProduct(s.C).sum();
            const double c_im = st.cwiseProduct(s.D).sum();
            const double norm = c_re * c_re + c_im * c_im;
            if (!(norm > 0.0)) {
                continue;
            }
            const double inv = 1.0 / std::sqrt(norm);
            const double n_re = c_re * inv, n_im = c_im * inv;
            const double d_re = n_re - s.r_re, d_im = n_im - s.r_im;
            largest = std::max(largest, d_re * d_re + d_im * d_im);
            s.r_re = n_re;
            s.r_im = n_im;
        }
        return std::sqrt(largest);
    }

    // One Gauss-Newton step on the joint problem in (S, θ). The θ block of the normal equations
    // is diagonal, so it is eliminated (Schur complement) and a 9×9 system remains. Returns the
    // largest θ change, or a negative value when the step could not be computed.
    double gauss_newton_step() {
        Matrix9d m = Matrix9d::Zero();
        Vector9d rhs = Vector9d::Zero();
        for (int k = 0; k < 3; ++k) {
            m.block<3, 3>(3 * k, 3 * k) = gram_[k];
        }
        for (std::size_t i = 0; i < n_; ++i) {
            const Terms t = terms(slots_[i]);
            if (!(t.d > 0.0)) {
                return -1.0;
            }
            m.noalias() -= t.h * t.h.transpose() / t.d;
            rhs.noalias() += t.g_s - t.h * (t.g_theta / t.d);
        }
        const Eigen::LDLT<Matrix9d> ldlt(m);
        if (ldlt.info() != Eigen::Success) {
            return -1.0;
        }
        const Vector9d ds = ldlt.solve(rhs);
        if (!ds.allFinite()) {
            return -1.0;
        }
        double largest = 0.0;
        for (std::size_t i = 0; i < n_; ++i) {
            Slot& s = slots_[i];
            const Terms t = terms(s);
            const double dtheta = (t.g_theta - t.h.dot(ds)) / t.d;
            largest = std::max(largest, std::abs(dtheta));
            const double c = std::cos(dtheta), sn = std::sin(dtheta);
            const double re = s.r_re * c - s.r_im * sn, im = s.r_re * sn + s.r_im * c;
            s.r_re = re;
            s.r_im = im;
        }
        for (int k = 0; k < 3; ++k) {
            S_.row(k) += ds.segment<3>(3 * k).transpose();
        }
        return largest;
    }

    double residual_rms() const {
        return std::sqrt(weighted_residual() / (3.0 * static_cast<double>(n_)));
    }

    double theta(std::size_t i, bool flip) const {
        const Slot& s = slots_[i];
        return flip ? std::atan2(-s.r_im, -s.r_re) : std::atan2(s.r_im, s.r_re);
    }

    const Eigen::Matrix3d& S() const { return S_; }

private:
    // Per position, for Gauss-Newton: the coupling column H_sθ, the diagonal H_θθ and the
    // gradients, with the residual r = e^{-iθ}·o − S·A and q = e^{-iθ}·o.
    struct Terms {
        Vector9d h;
        Vector9d g_s;
        double d = 0.0;
        double g_theta = 0.0;
    };

    Terms terms(const Slot& s) const {
        const Eigen::Vector3d q_re = s.o_re * s.r_re + s.o_im * s.r_im;
        const Eigen::Vector3d q_im = s.o_im * s.r_re - s.o_re * s.r_im;
        const Eigen::Vector3d e_re = q_re - S_ * s.a_re, e_im = q_im - S_ * s.a_im;
        Terms t;
        for (int k = 0; k < 3; ++k) {
            const double w = s.w(k);
            t.h.segment<3>(3 * k) = -w * (s.a_re * q_im(k) - s.a_im * q_re(k));
            t.g_s.segment<3>(3 * k) = w * (s.a_re * e_re(k) + s.a_im * e_im(k));
        }
        t.d = s.w.dot(q_re.cwiseAbs2() + q_im.cwiseAbs2());
        t.g_theta = s.w.dot(q_re.cwiseProduct(e_im) - q_im.cwiseProduct(e_re));
        return t;
    }

    void start_with(const double (&signs)[3]) {
        for (std::size_t i = 0; i < n_; ++i) {
            Slot& s = slots_[i];
            Eigen::Index k = 0;
            (s.o_re.cwiseAbs2() + s.o_im.cwiseAbs2()).maxCoeff(&k);
            // o_k·conj(A_k), signed, normalised.
            const double c_re = signs[k] * (s.o_re(k) * s.a_re(k) + s.o_im(k) * s.a_im(k));
            const double c_im = signs[k] * (s.o_im(k) * s.a_re(k) - s.o_re(k) * s.a_im(k));
            const double norm = c_re * c_re + c_im * c_im;
            const double inv = norm > 0.0 ? 1.0 / std::sqrt(norm) : 0.0;
            s.r_re = norm > 0.0 ? c_re * inv : 1.0;
            s.r_im = norm > 0.0 ? c_im * inv : 0.0;
        }
    }

    double weighted_residual() const {
        double sum = 0.0;
        for (std::size_t i = 0; i < n_; ++i) {
            const Slot& s = slots_[i];
            const Eigen::Vector3d e_re = s.o_re * s.r_re + s.o_im * s.r_im - S_ * s.a_re;
            const Eigen::Vector3d e_im = s.o_im * s.r_re - s.o_re * s.r_im - S_ * s.a_im;
            sum += s.w.dot(e_re.cwiseAbs2() + e_im.cwiseAbs2());
        }
        return sum;
    }

    // Weighted residual power over weighted output power.
    double relative_cost() const {
        double power = 0.0;
        for (std::size_t i = 0; i < n_; ++i) {
            const Slot& s = slots_[i];
            power += s.w.dot(s.o_re.cwiseAbs2() + s.o_im.cwiseAbs2());
        }
        return power > 0.0 ? weighted_residual() / power : 0.0;
    }

    Slot* slots_;
    std::size_t n_;
    Eigen::Matrix3d gram_[3];
    Eigen::Matrix3d gram_inv_[3];
    Eigen::Matrix3d S_ = Eigen::Matrix3d::Zero();
};

Result<SensitivitySolution> solve(std::span<const PositionObservation> positions,
                                  std::span<const double> theta_start,
                                  const SolveOptions& options) {
    Result<double> check = validate(positions, options.max_condition);
    if (!check) {
        return check.error();
    }
    const std::size_t n = positions.size();
    if (!theta_start.empty() && theta_start.size() != n) {
        return make_error(concat("warm start has ", std::to_string(theta_start.size()),
                                 " phases for ", std::to_string(n), " positions"));
    }

    std::array<Slot, stack_positions> stack_slots;
    std::vector<Slot> heap_slots;
    Slot* slots = stack_slots.data();
    if (n > stack_positions) {
        heap_slots.resize(n);
        slots = heap_slots.data();
    }
    Solver solver(positions, slots);
    if (!solver.factor()) {
        return make_error("the output uncertainties make the least squares singular: check "
                          "u_outputs of the positions");
    }
    if (theta_start.empty()) {
        solver.cold_start();
    } else {
        solver.warm_start(theta_start);
    }

    // Alternating least squares (METHOD.md §5). Its convergence is linear; when it is slow (S and
    // θ strongly coupled, e.g. large spurious motion) the last digits come from Gauss-Newton steps
    // on the same objective, which converge quadratically from there. Should Gauss-Newton fail
    // or diverge, the alternation takes over again from where it is.
    int iterations = 0;
    int newton_steps = 0;
    bool newton = false, newton_allowed = true, settled = false;
    double previous = std::numeric_limits<double>::infinity();
    double last_change = previous;
    while (iterations < options.max_iterations) {
        solver.solve_s();
        const double change = newton ? solver.gauss_newton_step() : solver.solve_theta();
        if (newton &&
            (change < 0.0 || (change >= previous && change >= 1e-10) || ++newton_steps > 20)) {
            newton = newton_allowed = false;
            previous = std::numeric_limits<double>::infinity();
            continue;
        }
        ++iterations;
        last_change = change;
        const bool has_ratio = std::isfinite(previous); // not on a first iteration
        const double ratio = change / previous;
        if (change < options.tolerance || (has_ratio && change < 1e-10 && ratio >= 1.0)) {
            settled = true; // converged, or at the rounding floor where changes stop decreasing
            break;
        }
        // Linear convergence with ratio ρ leaves the phases ρ/(1 − ρ)·change from their limit.
        if (!newton && has_ratio && ratio < 0.5 &&
            change * ratio / (1.0 - ratio) < options.tolerance) {
            settled = true;
            break;
        }
        previous = change;
        if (!newton && newton_allowed && has_ratio && iterations >= 3 && ratio > 0.2 &&
            change < 1e-3) {
            newton = true;
            // Its first step covers the whole remaining distance, which may exceed the last
            // alternating change; only later steps must shrink.
            previous = std::numeric_limits<double>::infinity();
        }
    }
    if (!settled && !(last_change < 1e-8)) {
        return make_error(concat("the sensitivity solve did not settle in ",
                                 std::to_string(iterations),
                                 iterations == 1 ? " iteration" : " iterations",
                                 " (a phase still changes by ", general(last_change),
                                 " rad): the outputs do not fit one sensitivity matrix; check "
                                 "the positions' outputs and their accelerations"));
    }
    solver.solve_s();

    SensitivitySolution out;
    out.iterations = iterations;
    out.condition_number = *check;
    out.residual_rms = solver.residual_rms();
    const bool flip = solver.S().trace() < 0.0;
    out.S = flip ? Eigen::Matrix3d(-solver.S()) : solver.S();
    out.theta_rad.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        out.theta_rad[i] = solver.theta(i, flip);
    }
    return out;
}

} // namespace

Result<SensitivitySolution> solve_sensitivity(std::span<const PositionObservation> positions,
                                              const SolveOptions& options) {
    return solve(positions, {}, options);
}

Result<SensitivitySolution> solve_sensitivity(std::span<const PositionObservation> positions,
                                              std::span<const double> theta_start,
                                              const SolveOptions& options) {
    return solve(positions, theta_start, options);
}

Result<double> check_positions(std::span<const PositionObservation> positions,
                               double max_condition) {
    return validate(positions, max_condition);
}

Eigen::Vector3d apparent_sensitivity(const PositionObservation& position) {
    Eigen::Vector3d s;
    for (int k = 0; k < 3; ++k) {
        const double a = std::abs(position.A(k));
        s(k) =
            a > 0.0 ? std::abs(position.outputs(k)) / a : std::numeric_limits<double>::quiet_NaN();
    }
    return s;
}

TransverseFigures transverse_figures(const Eigen::Matrix3d& S) {
    TransverseFigures t;
    for (int k = 0; k < 3; ++k) {
        const int j = k == 0 ? 1 : 0;
        const int l = k == 2 ? 1 : 2;
        const double main = S(k, k);
        const auto kk = static_cast<std::size_t>(k);
        t.ratio_percent[kk] = {S(k, j) / main * 100.0, S(k, l) / main * 100.0};
        t.max_percent[kk] = std::hypot(S(k, j), S(k, l)) / main * 100.0;
        t.direction_deg[kk] = rad_to_deg(std::atan2(S(k, l), S(k, j)));
    }
    return t;
}

NominalDeviation deviation_from_nominal(const Eigen::Matrix3d& S, double nominal_lsb_per_ms2) {
    NominalDeviation d;
    for (int k = 0; k < 3; ++k) {
        const double ratio = S(k, k) / nominal_lsb_per_ms2;
        d.percent(k) = (ratio - 1.0) * 100.0;
        d.db(k) = 20.0 * std::log10(ratio);
    }
    return d;
}

} // namespace triaxcal::engine
