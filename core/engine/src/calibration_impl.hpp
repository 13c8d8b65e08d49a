// Private to calibration.cpp: the lean evaluation of the calibration model (the layout of its
// input vector, the perturbed sines and cosines, the warm-started alternating solve). It runs
// once per Monte Carlo trial (10⁵-10⁶ times per frequency): inputs sit at fixed offsets
// (2 shared, 7 per plane, 13 per position), nominal sines and cosines are precomputed and
// turned by the small deviations with short series in vectorisable loops, the solve starts from
// the nominal phases and works in scratch owned by the model; nothing is allocated. The Monte
// Carlo runs the same arithmetic over blocks of trials (calibration_block.hpp) on the
// immutable part, CalibrationPlan.
#pragma once

#include <triaxcal/engine/calibration.hpp>
#include <triaxcal/engine/frames.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::engine {

namespace detail {

// What both evaluations read: the layout of the input vector, the angles with their nominal
// sines and cosines and the series that turn them, the planes and positions. Immutable once the
// model is built. A plain struct (the model's Impl derives from it) so that the block kernels of
// calibration_block.hpp, compiled once per instruction set, can take it.
struct CalibrationPlan {
    // Offsets in the full input vector: S_ref, daq_gain; per plane alpha, X_amp, X_phase, Y_amp,
    // Y_phase, Z_amp, Z_phase; per position these, then 3 × (fit, phase, quant).
    static constexpr std::size_t pos_omega = 0, pos_aref = 1, pos_thd = 2, pos_mount = 3,
                                 pos_axis = 4;

    // Beyond this the series below are no longer exact to double precision.
    static constexpr double taylor_limit = 0.2;
    static constexpr double medium_limit = 0.05;
    static constexpr double short_limit = 1e-3;
    static constexpr double rad_per_deg = std::numbers::pi / 180.0;

    // sin and cos of θ0 + δ = s0·cos δ + c0·sin δ, c0·cos δ − s0·sin δ, with sin δ and cos δ from
    // their series cut where the first omitted term is below 10⁻¹⁷: δ¹³/13! and δ¹⁴/14! up to
    // |δ| = 0.2 (full), δ⁹/9! and δ¹⁰/10! up to 0.05 (medium), δ⁵/5! and δ⁶/6! up to 10⁻³ (short).
    [[gnu::always_inline]] static void rotate_full(const double* d, const double* s0,
                                                   const double* c0, double* s, double* c,
                                                   std::size_t n) {
#pragma omp simd
        for (std::size_t j = 0; j < n; ++j) {
            const double x = d[j], x2 = x * x;
            const double sd =
                x * (1.0 +
                     x2 * (-1.0 / 6 +
                           x2 * (1.0 / 120 + x2 * (-1.0 / 5040 +
                                                   x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800))))));
            const double cd =
                1.0 + x2 * (-0.5 + x2 * (1.0 / 24 +
                                         x2 * (-1.0 / 720 + x2 * (1.0 / 40320 +
                                                                  x2 * (-1.0 / 3628800 +
                                                                        x2 * (1.0 / 479001600))))));
            s[j] = s0[j] * cd + c0[j] * sd;
            c[j] = c0[j] * cd - s0[j] * sd;
        }
    }

    [[gnu::always_inline]] static void rotate_medium(const double* d, const double* s0,
                                                     const double* c0, double* s, double* c,
                                                     std::size_t n) {
#pragma omp simd
        for (std::size_t j = 0; j < n; ++j) {
            const double x = d[j], x2 = x * x;
            const double sd = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040))));
            const double cd =
                1.0 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320))));
            s[j] = s0[j] * cd + c0[j] * sd;
            c[j] = c0[j] * cd - s0[j] * sd;
        }
    }

    [[gnu::always_inline]] static void rotate_short(const double* d, const double* s0,
                                                    const double* c0, double* s, double* c,
                                                    std::size_t n) {
#pragma omp simd
        for (std::size_t j = 0; j < n; ++j) {
            const double x = d[j], x2 = x * x;
            const double sd = x * (1.0 - x2 * (1.0 / 6));
            const double cd = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24));
            s[j] = s0[j] * cd + c0[j] * sd;
            c[j] = c0[j] * cd - s0[j] * sd;
        }
    }

    [[gnu::always_inline]] static double largest_abs(const double* d, std::size_t n) {
        double m = 0.0;
#pragma omp simd reduction(max : m)
        for (std::size_t j = 0; j < n; ++j) {
            m = std::max(m, std::abs(d[j]));
        }
        return m;
    }

    struct Plane {
        std::size_t base = 0;
        double inv_a_char = 1.0;
    };
    struct Position {
        std::size_t base = 0;
        std::size_t plane = 0;
        Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
        Eigen::Matrix3d axes_t = Eigen::Matrix3d::Identity();
        bool identity_axes = true;
        Eigen::Vector3d w2 = Eigen::Vector3d::Ones(); // least-squares weights 1/u²
        Complex rot0{1.0, 0.0};                       // nominal e^{iθ_p}
    };
    // Every angle of the model (inputs in degrees) with its nominal sine and cosine, in three
    // groups of similar deviations, each evaluated in one vectorisable loop with the shortest
    // series its largest deviation allows: α of plane i at i and ω of position p at planes + p
    // (tenths of a degree); the spurious phases, 3 per plane, from `phases` (degrees); the
    // output phases, 3 per position, from `outputs` (~10⁻⁴ rad).
    struct Angles {
        std::vector<std::size_t> input;
        std::vector<double> nominal_deg, nominal_rad, s0, c0;
        std::size_t phases = 0, outputs = 0;
        void add(std::size_t index, double deg) {
            input.push_back(index);
            nominal_deg.push_back(deg);
            nominal_rad.push_back(deg_to_rad(deg));
            s0.push_back(std::sin(deg_to_rad(deg)));
            c0.push_back(std::cos(deg_to_rad(deg)));
        }
    };

    CorrectionModel correction = CorrectionModel::rotation;
    double s_ref_cert = 1.0;
    std::vector<Plane> planes;
    std::vector<Position> positions;
    Angles angles;
    int max_iterations = 200;

    // The block evaluation: trials in groups of `lanes`, with every input's nominal value and
    // every angle's nominal sine and cosine repeated `lanes` times.
    static constexpr std::size_t lanes = 8;
    std::vector<double> lane_nominal, lane_s0, lane_c0;
};

/// The block evaluation (calibration_block.hpp): `count` trials in the BlockModelFunction
/// layout, inputs mapped to the full layout by `map`.
using BlockKernel = void (*)(const CalibrationPlan& plan, std::size_t count,
                             std::span<const double> x, std::span<double> y, double tol,
                             const std::vector<std::size_t>& map);

} // namespace detail

struct CalibrationModel::Impl : detail::CalibrationPlan {
    static inline const std::array<std::string, 9> element_names = {
        "Sxx", "Sxy", "Sxz", "Syx", "Syy", "Syz", "Szx", "Szy", "Szz"};
    static constexpr const char* axis_letter[3] = {"x", "y", "z"};
    static constexpr const char* component_letter[3] = {"X", "Y", "Z"};

    std::vector<ModelInput> all;     // the full layout, constants included
    std::vector<std::size_t> active; // indices into `all` of the exposed inputs
    std::vector<ModelInput> exposed;
    std::vector<std::size_t> mc_active; // the Monte Carlo's inputs, see mc_inputs()
    std::vector<McInput> mc_exposed;
    std::vector<std::string> names; // per position
    std::vector<PositionObservation> observations;
    SensitivitySolution nominal;
    double tolerance = 1e-13;
    double mc_tolerance = 1e-5;
    detail::BlockKernel block_kernel = nullptr; // for the instruction set the CPU has

    // Scratch of evaluate(); sized once.
    mutable std::vector<double> full;
    mutable std::vector<double> dev, sn, cs; // per angle: deviation (rad), sine, cosine
    mutable std::vector<Vector3c> plane_b;   // R_y(α)ᵀ·(X, Y, 1 + Z) per plane
    mutable std::vector<Eigen::Vector3d> re_a, im_a;
    mutable std::vector<Vector3c> out;
    mutable std::vector<Complex> rot;
    mutable std::vector<std::array<double, 20>> g_all; // G_p of solve(), padded
    mutable int last_iterations = 0;
    mutable const std::vector<std::size_t>* full_layout = nullptr; // the map `full` was filled by

    void evaluate_angles(const double* x) const;
    void build_accelerations(const double* x) const;
    void solve(Eigen::Matrix3d& S, double tol) const;

    void run(std::span<const double> x, std::span<double> y, double tol,
             const std::vector<std::size_t>& map) const {
        if (x.size() != map.size() || y.size() < 9) {
            // Inputs of the other layout (mc_inputs() with function(), or the reverse).
            std::fill(y.begin(), y.end(), std::numeric_limits<double>::quiet_NaN());
            return;
        }
        if (full_layout != &map) {
            // The other layout left its own inputs in `full` (the GUM layout's quantisation
            // inputs, which the Monte Carlo layout folds into the fits): back to the nominal
            // values, so that a result does not depend on the calls before it.
            for (std::size_t i = 0; i < all.size(); ++i) {
                full[i] = all[i].value;
            }
            full_layout = &map;
        }
        for (std::size_t i = 0; i < map.size(); ++i) {
            full[map[i]] = x[i];
        }
        build_accelerations(full.data());
        Eigen::Matrix3d S;
        solve(S, tol);
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) {
                y[static_cast<std::size_t>(3 * r + c)] = S(r, c);
            }
        }
    }
};

inline void CalibrationModel::Impl::evaluate_angles(const double* x) const {
    const std::size_t n = angles.input.size();
    for (std::size_t j = 0; j < n; ++j) {
        dev[j] = (x[angles.input[j]] - angles.nominal_deg[j]) * rad_per_deg; // no division
    }
    const std::size_t bounds[4] = {0, angles.phases, angles.outputs, n};
    bool exact = false;
    for (int g = 0; g < 3; ++g) {
        const std::size_t b = bounds[g], count = bounds[g + 1] - b;
        const double* d = dev.data() + b;
        const double* s0 = angles.s0.data() + b;
        const double* c0 = angles.c0.data() + b;
        const double largest = largest_abs(d, count);
        if (largest <= short_limit) {
            rotate_short(d, s0, c0, sn.data() + b, cs.data() + b, count);
        } else if (largest <= medium_limit) {
            rotate_medium(d, s0, c0, sn.data() + b, cs.data() + b, count);
        } else {
            rotate_full(d, s0, c0, sn.data() + b, cs.data() + b, count);
            exact = exact || largest > taylor_limit;
        }
    }
    if (exact) {
        for (std::size_t j = 0; j < n; ++j) {
            if (std::abs(dev[j]) > taylor_limit) {
                sn[j] = std::sin(angles.nominal_rad[j] + dev[j]);
                cs[j] = std::cos(angles.nominal_rad[j] + dev[j]);
            }
        }
    }
}

// Per plane: the spurious phasors from perturbed amplitudes and phases and the tilt rotation
// applied once; per position: the rotation about the normal, the permutation, a_ref and the
// perturbed outputs.
inline void CalibrationModel::Impl::build_accelerations(const double* x) const {
    evaluate_angles(x);
    const double inv_ref = 1.0 / ((x[0] / s_ref_cert) * x[1]);
    for (std::size_t i = 0; i < planes.size(); ++i) {
        const Plane& pl = planes[i];
        const double* px = x + pl.base;
        const std::size_t ai = angles.phases + 3 * i;
        Complex ph[3];
        for (std::size_t j = 0; j < 3; ++j) {
            const double amp = px[1 + 2 * j] * pl.inv_a_char;
            ph[j] = Complex(amp * cs[ai + j], amp * sn[ai + j]);
        }
        const Complex w = 1.0 + ph[2];
        if (correction == CorrectionModel::rotation) {
            const double sa = sn[i], ca = cs[i];
            plane_b[i] = Vector3c(ca * ph[0] - sa * w, ph[1], sa * ph[0] + ca * w);
        } else {
            plane_b[i] = Vector3c(ph[0], ph[1], w); // the table phasors; projected per position
        }
    }
    const std::size_t omega0 = planes.size();
    const std::size_t phase0 = angles.outputs;
    for (std::size_t p = 0; p < positions.size(); ++p) {
        const Position& po = positions[p];
        const double* qx = x + po.base;
        const Vector3c& b = plane_b[po.plane];
        Vector3c a;
        if (correction == CorrectionModel::rotation) {
            const double so = sn[omega0 + p], co = cs[omega0 + p];
            a = Vector3c(co * b(0) + so * b(1), -so * b(0) + co * b(1), b(2));
            if (!po.identity_axes) {
                a = po.axes_t.cast<Complex>() * a;
            }
        } else {
            const Mounting m{x[planes[po.plane].base], qx[pos_omega], po.axes};
            a = corrected_axis_accelerations(m, PlanePhasors{b(0), b(1), b(2)}, correction);
        }
        const double aref = qx[pos_aref] * (1.0 + qx[pos_thd]) * (1.0 + qx[pos_mount]) * inv_ref;
        re_a[p] = aref * a.real();
        im_a[p] = aref * a.imag();
        for (std::size_t k = 0; k < 3; ++k) {
            const double* kx = qx + pos_axis + 3 * k;
            const double amp = kx[0] + kx[2];
            const std::size_t j = phase0 + 3 * p + k;
            out[p](static_cast<Eigen::Index>(k)) = Complex(amp * cs[j], amp * sn[j]);
        }
    }
}

// Alternating weighted least squares of METHOD.md §5 (the same objective as solve_sensitivity),
// started from the nominal phases r_p = e^{iθ_p}. With G_p(k, j) = w_pk·conj(A_pj)·o_pk, built
// once, both half-steps are linear in r_p: row k of S solves N_k·s_k = Σ_p Re(G_p(k, ·)·conj r_p)
// with the θ-independent Gram matrices N_k = Σ_p w_pk·(Re A_p Re A_pᵀ + Im A_p Im A_pᵀ) inverted
// once, and r_p = c_p/|c_p| with c_p = Σ_kj S_kj·G_p(k, j). Until no r_p moves by more than the
// tolerance; S comes from the last phases. Plain arrays: Eigen's 3-vector temporaries cost
// store-forwarding stalls here.
inline void CalibrationModel::Impl::solve(Eigen::Matrix3d& S_out, double tol) const {
    const std::size_t n = positions.size();
    alignas(16) double gram[3][6] = {}; // symmetric: 00, 01, 02, 11, 12, 22
    for (std::size_t p = 0; p < n; ++p) {
        const double* re = re_a[p].data();
        const double* im = im_a[p].data();
        alignas(16)
            const double o[6] = {re[0] * re[0] + im[0] * im[0], re[0] * re[1] + im[0] * im[1],
                                 re[0] * re[2] + im[0] * im[2], re[1] * re[1] + im[1] * im[1],
                                 re[1] * re[2] + im[1] * im[2], re[2] * re[2] + im[2] * im[2]};
        double* g = g_all[p].data(); // 9 real parts, 0, 9 imaginary parts, 0; row-major (k, j)
        const double* w = positions[p].w2.data();
        const Complex* op = out[p].data();
        for (int k = 0; k < 3; ++k) {
#pragma omp simd
            for (int e = 0; e < 6; ++e) {
                gram[k][e] += w[k] * o[e];
            }
            const double ocr = w[k] * op[k].real(), oci = w[k] * op[k].imag();
            for (int j = 0; j < 3; ++j) {
                g[3 * k + j] = re[j] * ocr + im[j] * oci;
                g[10 + 3 * k + j] = re[j] * oci - im[j] * ocr;
            }
        }
    }
    double inv[3][9];
    for (int k = 0; k < 3; ++k) {
        const double a = gram[k][0], b = gram[k][1], c = gram[k][2], d = gram[k][3], e = gram[k][4],
                     f = gram[k][5];
        const double A = d * f - e * e, B = c * e - b * f, C = b * e - c * d;
        const double D = a * f - c * c, E = b * c - a * e, F = a * d - b * b;
        const double r = 1.0 / (a * A + b * B + c * C);
        const double m[9] = {A, B, C, B, D, E, C, E, F};
        for (int i = 0; i < 9; ++i) {
            inv[k][i] = m[i] * r;
        }
    }
    // Padded to 10 entries so that the loops below run on whole SSE2 pairs.
    alignas(16) double S[10] = {};
    alignas(16) double rhs[10] = {};
    const auto solve_rows = [&] {
        for (int k = 0; k < 3; ++k) {
            const double* m = inv[k];
            const double* v = rhs + 3 * k;
            for (int j = 0; j < 3; ++j) {
                S[3 * k + j] = m[3 * j] * v[0] + m[3 * j + 1] * v[1] + m[3 * j + 2] * v[2];
            }
        }
    };
    for (std::size_t p = 0; p < n; ++p) {
        rot[p] = positions[p].rot0;
        const double* g = g_all[p].data();
        const double cr = rot[p].real(), ci = rot[p].imag();
#pragma omp simd
        for (int i = 0; i < 10; ++i) {
            rhs[i] += cr * g[i] + ci * g[10 + i];
        }
    }
    solve_rows();
    const double tol2 = tol * tol;
    int it = 0;
    while (true) {
        // θ-step per position, and the next S-step's right-hand side from the new phase.
        double change = 0.0;
        std::fill(rhs, rhs + 10, 0.0);
        for (std::size_t p = 0; p < n; ++p) {
            const double* g = g_all[p].data();
            double cr = 0.0, ci = 0.0;
#pragma omp simd reduction(+ : cr, ci)
            for (int i = 0; i < 10; ++i) {
                cr += S[i] * g[i];
                ci += S[i] * g[10 + i];
            }
            const double m2 = cr * cr + ci * ci;
            if (m2 > 0.0) {
                const double r = 1.0 / std::sqrt(m2);
                cr *= r;
                ci *= r;
                const double dr = cr - rot[p].real(), di = ci - rot[p].imag();
                change = std::max(change, dr * dr + di * di);
                rot[p] = Complex(cr, ci);
            } else {
                cr = rot[p].real();
                ci = rot[p].imag();
            }
#pragma omp simd
            for (int i = 0; i < 10; ++i) {
                rhs[i] += cr * g[i] + ci * g[10 + i];
            }
        }
        ++it;
        // S from the latest phases: its error is the contraction factor of the alternation
        // (~10⁻³ on typical plans) times the remaining change.
        solve_rows();
        if (change < tol2 || it >= max_iterations) {
            break;
        }
    }
    if (S[0] + S[4] + S[8] < 0.0) {
        for (double& v : S) {
            v = -v; // the common sign: positive main sensitivities
        }
        for (std::size_t p = 0; p < n; ++p) {
            rot[p] = -rot[p];
        }
    }
    for (int i = 0; i < 9; ++i) {
        S_out(i / 3, i % 3) = S[i];
    }
    last_iterations = it;
}

} // namespace triaxcal::engine
