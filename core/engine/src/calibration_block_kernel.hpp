// The calibration model over a block of trials, for one instruction set: included twice by
// calibration_block.hpp, once for SSE2 (packs of 2 doubles) and once, on x86-64, under
// `#pragma GCC target("avx2")` (packs of 4), each time into its own namespace. No include
// guard, on purpose; TRIAXCAL_BLOCK_PACK is the pack width. What it computes and why it is
// shaped so: calibration_block.hpp.

// W doubles as W/P packs of P: element-wise arithmetic, comparisons and selections compile to
// packed instructions of the native width (a wider GCC vector would be split by generic
// lowering, and its comparisons and selections scalarised).
constexpr std::size_t P = TRIAXCAL_BLOCK_PACK;
using Pack = double __attribute__((vector_size(P * sizeof(double))));
using PackMask = decltype(Pack{} < Pack{});
// Loads and stores at any address (what _mm_loadu_pd does) are one memcpy per pack, which both
// GCC and Clang compile to one unaligned move. (A memcpy of the whole group was split into
// 16-byte moves, and the wider reads of them stalled on store forwarding; a vector typedef
// with a lowered aligned() attribute is honoured by GCC only: Clang keeps the natural
// alignment and its UBSan reports the load as misaligned.)
constexpr std::size_t H = W / P;

struct Mask {
    PackMask h[H];
    Mask operator&(const Mask& o) const {
        Mask r;
        for (std::size_t i = 0; i < H; ++i) {
            r.h[i] = h[i] & o.h[i];
        }
        return r;
    }
    Mask operator~() const {
        Mask r;
        for (std::size_t i = 0; i < H; ++i) {
            r.h[i] = ~h[i];
        }
        return r;
    }
    bool any() const {
        bool a = false;
        for (std::size_t i = 0; i < H; ++i) {
            for (std::size_t l = 0; l < P; ++l) {
                a = a || h[i][l] != 0;
            }
        }
        return a;
    }
};

struct Lanes {
    Pack h[H];

    static Lanes all(double v) {
        Lanes r;
        for (std::size_t i = 0; i < H; ++i) {
            r.h[i] = Pack{} + v;
        }
        return r;
    }
    static Lanes load(const double* p) {
        Lanes r;
        for (std::size_t i = 0; i < H; ++i) {
            std::memcpy(&r.h[i], p + i * P, sizeof(Pack));
        }
        return r;
    }
    void store(double* p) const {
        for (std::size_t i = 0; i < H; ++i) {
            std::memcpy(p + i * P, &h[i], sizeof(Pack));
        }
    }
    double operator[](std::size_t l) const { return h[l / P][l % P]; }
    void set(std::size_t l, double v) { h[l / P][l % P] = v; }
};

#define TRIAXCAL_LANES_OP(op)                                                                      \
    inline Lanes operator op(const Lanes& a, const Lanes& b) {                                     \
        Lanes r;                                                                                   \
        for (std::size_t i = 0; i < H; ++i) {                                                      \
            r.h[i] = a.h[i] op b.h[i];                                                             \
        }                                                                                          \
        return r;                                                                                  \
    }                                                                                              \
    inline Lanes operator op(const Lanes& a, double b) {                                           \
        Lanes r;                                                                                   \
        for (std::size_t i = 0; i < H; ++i) {                                                      \
            r.h[i] = a.h[i] op b;                                                                  \
        }                                                                                          \
        return r;                                                                                  \
    }                                                                                              \
    inline Lanes operator op(double a, const Lanes& b) {                                           \
        Lanes r;                                                                                   \
        for (std::size_t i = 0; i < H; ++i) {                                                      \
            r.h[i] = a op b.h[i];                                                                  \
        }                                                                                          \
        return r;                                                                                  \
    }
TRIAXCAL_LANES_OP(+)
TRIAXCAL_LANES_OP(-)
TRIAXCAL_LANES_OP(*)
TRIAXCAL_LANES_OP(/)
#undef TRIAXCAL_LANES_OP

inline Lanes operator-(const Lanes& a) {
    Lanes r;
    for (std::size_t i = 0; i < H; ++i) {
        r.h[i] = -a.h[i];
    }
    return r;
}
inline Lanes& operator+=(Lanes& a, const Lanes& b) {
    for (std::size_t i = 0; i < H; ++i) {
        a.h[i] += b.h[i];
    }
    return a;
}
inline Mask operator<(const Lanes& a, const Lanes& b) {
    Mask r;
    for (std::size_t i = 0; i < H; ++i) {
        r.h[i] = a.h[i] < b.h[i];
    }
    return r;
}
inline Mask operator<(const Lanes& a, double b) {
    return a < Lanes::all(b);
}
inline Mask operator>(const Lanes& a, double b) {
    return Lanes::all(b) < a;
}
/// m ? a : b, lane by lane.
inline Lanes select(const Mask& m, const Lanes& a, const Lanes& b) {
    Lanes r;
    for (std::size_t i = 0; i < H; ++i) {
        r.h[i] = m.h[i] ? a.h[i] : b.h[i];
    }
    return r;
}

// √x lane by lane (x ≥ 0) with the packed instruction, where std::sqrt would not vectorise
// (it keeps errno).
inline Lanes sqrt(const Lanes& x) {
    Lanes r;
    for (std::size_t i = 0; i < H; ++i) {
#if TRIAXCAL_BLOCK_PACK == 4
        r.h[i] = _mm256_sqrt_pd(x.h[i]);
#elif TRIAXCAL_BLOCK_PACK == 2 && defined(__SSE2__)
        r.h[i] = _mm_sqrt_pd(x.h[i]);
#else
        for (std::size_t l = 0; l < P; ++l) {
            r.h[i][l] = std::sqrt(x.h[i][l]);
        }
#endif
    }
    return r;
}

// Scratch of one call, never zero-filled (everything is written before it is read). The
// angles stay plain doubles (W per angle), which the series of calibration_impl.hpp run over.
struct Workspace {
    std::unique_ptr<double[]> angle_mem;
    std::unique_ptr<Lanes[]> mem;
    double *dev, *sn, *cs;
    Lanes *plane_b, *re_a, *im_a, *o_re, *o_im, *g, *rot_re, *rot_im;
    Lanes inv_ref, gram[3][6], inv[3][9], S[9], S_new[9], rhs[9];

    Workspace(std::size_t angles, std::size_t planes, std::size_t positions)
        : angle_mem(new double[3 * W * angles]), mem(new Lanes[6 * planes + 32 * positions]) {
        dev = angle_mem.get();
        sn = dev + W * angles;
        cs = sn + W * angles;
        Lanes* p = mem.get();
        const auto take = [&p](std::size_t count) {
            Lanes* r = p;
            p += count;
            return r;
        };
        plane_b = take(6 * planes); // per plane: re of the three components, then im
        re_a = take(3 * positions);
        im_a = take(3 * positions);
        o_re = take(3 * positions);
        o_im = take(3 * positions);
        g = take(18 * positions); // per position: 9 real parts, 9 imaginary parts
        rot_re = take(positions);
        rot_im = take(positions);
    }
};

inline void solve_group(const CalibrationPlan& m, Workspace& ws, double tol);

// in[f]: the W values of full-layout input f for the lanes of this group. Leaves S in ws.S.
inline void evaluate_group(const CalibrationPlan& m, const double* const* in, Workspace& ws,
                           double tol) {
    const auto& angles = m.angles;
    const auto& planes = m.planes;
    const auto& positions = m.positions;
    const auto load = [in](std::size_t f, Lanes& v) {
        v = Lanes::load(in[f]);
    };
    const auto sin_cos = [&ws](std::size_t a, Lanes& s, Lanes& c) {
        s = Lanes::load(ws.sn + a * W);
        c = Lanes::load(ws.cs + a * W);
    };

    // --- the angles: sines and cosines turned from the nominal ones (evaluate_angles) ---
    const std::size_t n_ang = angles.input.size();
    for (std::size_t a = 0; a < n_ang; ++a) {
        Lanes x;
        load(angles.input[a], x);
        ((x - angles.nominal_deg[a]) * Plan::rad_per_deg).store(ws.dev + a * W);
    }
    const std::size_t bounds[4] = {0, angles.phases, angles.outputs, n_ang};
    bool exact = false;
    for (int gi = 0; gi < 3; ++gi) {
        const std::size_t b = bounds[gi], count = (bounds[gi + 1] - b) * W;
        const double* d = ws.dev + b * W;
        const double* s0 = m.lane_s0.data() + b * W;
        const double* c0 = m.lane_c0.data() + b * W;
        double* s = ws.sn + b * W;
        double* c = ws.cs + b * W;
        const double largest = Plan::largest_abs(d, count);
        if (largest <= Plan::short_limit) {
            Plan::rotate_short(d, s0, c0, s, c, count);
        } else if (largest <= Plan::medium_limit) {
            Plan::rotate_medium(d, s0, c0, s, c, count);
        } else {
            Plan::rotate_full(d, s0, c0, s, c, count);
            exact = exact || largest > Plan::taylor_limit;
        }
    }
    if (exact) {
        for (std::size_t a = 0; a < n_ang; ++a) {
            for (std::size_t l = 0; l < W; ++l) {
                const double d = ws.dev[a * W + l];
                if (std::abs(d) > Plan::taylor_limit) {
                    ws.sn[a * W + l] = std::sin(angles.nominal_rad[a] + d);
                    ws.cs[a * W + l] = std::cos(angles.nominal_rad[a] + d);
                }
            }
        }
    }

    // --- the accelerations and outputs (build_accelerations) ---
    {
        Lanes s_ref, gain;
        load(0, s_ref);
        load(1, gain);
        ws.inv_ref = 1.0 / ((s_ref / m.s_ref_cert) * gain);
    }
    const bool rotation = m.correction == CorrectionModel::rotation;
    for (std::size_t i = 0; i < planes.size(); ++i) {
        const Plan::Plane& pl = planes[i];
        const std::size_t ai = angles.phases + 3 * i;
        Lanes ph_re[3], ph_im[3];
        for (std::size_t j = 0; j < 3; ++j) {
            Lanes amp;
            load(pl.base + 1 + 2 * j, amp);
            amp = amp * pl.inv_a_char;
            Lanes sj, cj;
            sin_cos(ai + j, sj, cj);
            ph_re[j] = amp * cj;
            ph_im[j] = amp * sj;
        }
        Lanes* b = ws.plane_b + 6 * i;
        const Lanes wr = 1.0 + ph_re[2], wi = ph_im[2];
        if (rotation) {
            Lanes sa, ca;
            sin_cos(i, sa, ca);
            b[0] = ca * ph_re[0] - sa * wr;
            b[3] = ca * ph_im[0] - sa * wi;
            b[2] = sa * ph_re[0] + ca * wr;
            b[5] = sa * ph_im[0] + ca * wi;
        } else {
            b[0] = ph_re[0];
            b[3] = ph_im[0];
            b[2] = wr;
            b[5] = wi;
        }
        b[1] = ph_re[1];
        b[4] = ph_im[1];
    }
    const std::size_t omega0 = planes.size();
    const std::size_t phase0 = angles.outputs;
    for (std::size_t p = 0; p < positions.size(); ++p) {
        const Plan::Position& po = positions[p];
        const Lanes* b = ws.plane_b + 6 * po.plane;
        Lanes a_re[3], a_im[3];
        if (rotation) {
            Lanes so, co;
            sin_cos(omega0 + p, so, co);
            a_re[0] = co * b[0] + so * b[1];
            a_im[0] = co * b[3] + so * b[4];
            a_re[1] = -so * b[0] + co * b[1];
            a_im[1] = -so * b[3] + co * b[4];
            a_re[2] = b[2];
            a_im[2] = b[5];
            if (!po.identity_axes) {
                Lanes t_re[3], t_im[3];
                for (Eigen::Index k = 0; k < 3; ++k) {
                    const double m0 = po.axes_t(k, 0), m1 = po.axes_t(k, 1);
                    const double m2 = po.axes_t(k, 2);
                    t_re[k] = m0 * a_re[0] + m1 * a_re[1] + m2 * a_re[2];
                    t_im[k] = m0 * a_im[0] + m1 * a_im[1] + m2 * a_im[2];
                }
                for (std::size_t k = 0; k < 3; ++k) {
                    a_re[k] = t_re[k];
                    a_im[k] = t_im[k];
                }
            }
        } else {
            // The printed equations of the paper: rare, and evaluated lane by lane.
            for (std::size_t l = 0; l < W; ++l) {
                const Mounting mounting{in[planes[po.plane].base][l],
                                        in[po.base + Plan::pos_omega][l], po.axes};
                const PlanePhasors ph{Complex(b[0][l], b[3][l]), Complex(b[1][l], b[4][l]),
                                      Complex(b[2][l], b[5][l])};
                const Vector3c a = corrected_axis_accelerations(mounting, ph, m.correction);
                for (Eigen::Index k = 0; k < 3; ++k) {
                    a_re[k].set(l, a(k).real());
                    a_im[k].set(l, a(k).imag());
                }
            }
        }
        Lanes aref, thd, mount;
        load(po.base + Plan::pos_aref, aref);
        load(po.base + Plan::pos_thd, thd);
        load(po.base + Plan::pos_mount, mount);
        aref = aref * (1.0 + thd) * (1.0 + mount) * ws.inv_ref;
        for (std::size_t k = 0; k < 3; ++k) {
            ws.re_a[3 * p + k] = aref * a_re[k];
            ws.im_a[3 * p + k] = aref * a_im[k];
            Lanes fit, quant;
            load(po.base + Plan::pos_axis + 3 * k, fit);
            load(po.base + Plan::pos_axis + 3 * k + 2, quant);
            const Lanes amp = fit + quant;
            const std::size_t j = phase0 + 3 * p + k;
            Lanes sj, cj;
            sin_cos(j, sj, cj);
            ws.o_re[3 * p + k] = amp * cj;
            ws.o_im[3 * p + k] = amp * sj;
        }
    }
    solve_group(m, ws, tol);
}

// The alternating solve of solve(), lane by lane; see there.
inline void solve_group(const CalibrationPlan& m, Workspace& ws, double tol) {
    const auto& positions = m.positions;
    const std::size_t n = positions.size();
    const Lanes zero = Lanes::all(0.0);
    for (auto& row : ws.gram) {
        for (Lanes& e : row) {
            e = zero;
        }
    }
    for (std::size_t p = 0; p < n; ++p) {
        const Lanes* re = ws.re_a + 3 * p;
        const Lanes* im = ws.im_a + 3 * p;
        const Lanes o[6] = {re[0] * re[0] + im[0] * im[0], re[0] * re[1] + im[0] * im[1],
                            re[0] * re[2] + im[0] * im[2], re[1] * re[1] + im[1] * im[1],
                            re[1] * re[2] + im[1] * im[2], re[2] * re[2] + im[2] * im[2]};
        Lanes* g = ws.g + 18 * p;
        for (Eigen::Index k = 0; k < 3; ++k) {
            const double w = positions[p].w2(k);
            const auto ku = static_cast<std::size_t>(k);
            for (std::size_t e = 0; e < 6; ++e) {
                ws.gram[ku][e] += w * o[e];
            }
            const Lanes ocr = w * ws.o_re[3 * p + ku], oci = w * ws.o_im[3 * p + ku];
            for (std::size_t j = 0; j < 3; ++j) {
                g[3 * ku + j] = re[j] * ocr + im[j] * oci;
                g[9 + 3 * ku + j] = re[j] * oci - im[j] * ocr;
            }
        }
    }
    for (std::size_t k = 0; k < 3; ++k) {
        const Lanes* gk = ws.gram[k];
        const Lanes a = gk[0], b = gk[1], c = gk[2], d = gk[3], e = gk[4], f = gk[5];
        const Lanes A = d * f - e * e, B = c * e - b * f, C = b * e - c * d;
        const Lanes D = a * f - c * c, E = b * c - a * e, F = a * d - b * b;
        const Lanes r = 1.0 / (a * A + b * B + c * C);
        Lanes* v = ws.inv[k];
        v[0] = A * r;
        v[1] = B * r;
        v[2] = C * r;
        v[3] = B * r;
        v[4] = D * r;
        v[5] = E * r;
        v[6] = C * r;
        v[7] = E * r;
        v[8] = F * r;
    }
    const auto solve_rows = [&ws](Lanes* S) {
        for (std::size_t k = 0; k < 3; ++k) {
            const Lanes* ik = ws.inv[k];
            const Lanes* v = ws.rhs + 3 * k;
            for (std::size_t j = 0; j < 3; ++j) {
                S[3 * k + j] = ik[3 * j] * v[0] + ik[3 * j + 1] * v[1] + ik[3 * j + 2] * v[2];
            }
        }
    };
    for (Lanes& r : ws.rhs) {
        r = zero;
    }
    for (std::size_t p = 0; p < n; ++p) {
        const double cr = positions[p].rot0.real(), ci = positions[p].rot0.imag();
        ws.rot_re[p] = zero + cr;
        ws.rot_im[p] = zero + ci;
        const Lanes* g = ws.g + 18 * p;
        for (std::size_t i = 0; i < 9; ++i) {
            ws.rhs[i] += cr * g[i] + ci * g[9 + i];
        }
    }
    solve_rows(ws.S);
    const Mask every = zero < 1.0;
    Mask live = every;
    const double tol2 = tol * tol;
    int it = 0;
    while (true) {
        Lanes change = zero;
        for (Lanes& r : ws.rhs) {
            r = zero;
        }
        for (std::size_t p = 0; p < n; ++p) {
            const Lanes* g = ws.g + 18 * p;
            Lanes cr = zero, ci = zero;
            for (std::size_t i = 0; i < 9; ++i) {
                cr += ws.S[i] * g[i];
                ci += ws.S[i] * g[9 + i];
            }
            Lanes& rr = ws.rot_re[p];
            Lanes& ri = ws.rot_im[p];
            const Lanes m2 = cr * cr + ci * ci;
            const Mask ok = m2 > 0.0;
            const Lanes r = 1.0 / sqrt(select(ok, m2, Lanes::all(1.0)));
            cr = select(ok, cr * r, rr); // a zero product keeps the phase, as in solve()
            ci = select(ok, ci * r, ri);
            const Lanes dr = cr - rr, di = ci - ri;
            const Lanes d2 = dr * dr + di * di;
            change = select(change < d2, d2, change);
            rr = select(live, cr, rr);
            ri = select(live, ci, ri);
            for (std::size_t i = 0; i < 9; ++i) {
                ws.rhs[i] += cr * g[i] + ci * g[9 + i];
            }
        }
        ++it;
        solve_rows(ws.S_new);
        for (std::size_t i = 0; i < 9; ++i) {
            ws.S[i] = select(live, ws.S_new[i], ws.S[i]);
        }
        // As solve() stops: once the change is below the tolerance (not once it is not above
        // it, which differs for NaN), or at the iteration limit.
        live = it >= m.max_iterations ? (live & ~every) : (live & ~(change < tol2));
        if (!live.any()) {
            break;
        }
    }
    const Mask flip = ws.S[0] + ws.S[4] + ws.S[8] < 0.0;
    for (Lanes& s : ws.S) {
        s = select(flip, -s, s); // the common sign: positive main sensitivities
    }
}

inline void run_block(const CalibrationPlan& m, std::size_t count, std::span<const double> x,
                      std::span<double> y, double tol, const std::vector<std::size_t>& map) {
    const auto& angles = m.angles;
    const std::size_t n_in = map.size();
    if (x.size() != n_in * count || y.size() < 9 * count) {
        // Inputs of the other layout (mc_inputs() with block_function(), or the reverse).
        std::fill(y.begin(), y.end(), std::numeric_limits<double>::quiet_NaN());
        return;
    }
    const std::size_t n_full = m.lane_nominal.size() / W;
    // Row of each full-layout input: a row of x (moving with the group) or its nominal value
    // repeated W times (constants, and the quantisation inputs merged into the fits).
    std::vector<const double*> base(n_full), in(n_full);
    std::vector<std::size_t> step(n_full, 0);
    for (std::size_t f = 0; f < n_full; ++f) {
        base[f] = m.lane_nominal.data() + f * W;
    }
    for (std::size_t i = 0; i < n_in; ++i) {
        base[map[i]] = x.data() + i * count;
        step[map[i]] = 1;
    }
    Workspace ws(angles.input.size(), m.planes.size(), m.positions.size());
    std::vector<double> padded; // the last, partial group: its trials, the last one repeated
    for (std::size_t t0 = 0; t0 < count; t0 += W) {
        const std::size_t lanes_here = std::min(W, count - t0);
        if (lanes_here == W) {
            for (std::size_t f = 0; f < n_full; ++f) {
                in[f] = base[f] + step[f] * t0;
            }
        } else {
            padded.resize(n_full * W);
            for (std::size_t f = 0; f < n_full; ++f) {
                double* row = padded.data() + f * W;
                for (std::size_t l = 0; l < W; ++l) {
                    row[l] = base[f][step[f] * std::min(t0 + l, count - 1)];
                }
                in[f] = row;
            }
        }
        evaluate_group(m, in.data(), ws, tol);
        for (std::size_t e = 0; e < 9; ++e) {
            for (std::size_t l = 0; l < lanes_here; ++l) {
                y[e * count + t0 + l] = ws.S[e][l];
            }
        }
    }
}
