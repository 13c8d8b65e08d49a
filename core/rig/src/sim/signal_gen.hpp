// Time-domain signal generation of the simulated rig (internal). Every sample is built from the
// world's segments at its own time: the armature's harmonics as complex values u_h(t), their
// responses (reference sensitivity, vibrometer, table-frame acceleration vector), and for the
// MEMS the acceleration vector rotated into the sensor frame sample by sample, filtered,
// quantised and clipped. Nothing here uses the engine's correction formulas.
#pragma once

#include "world.hpp"

#include <triaxcal/engine/distributions.hpp>
#include <triaxcal/rig/sim/physics.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace triaxcal::rig::sim::detail {

using Harmonics = std::array<Complex, harmonics>;

/// Walks t_j = t_start + j·dt (j < count) through `segs` (which must hold the segment in force
/// at t_start and every later one up to the last time) and calls f(j, t_j, segment, u) with
/// u[h] the complex value of harmonic h + 1 of the armature acceleration: the signal of a
/// response r is √2·Re(Σ u[h]·r[h]). The carrier turns by a complex step, re-anchored every
/// 256 samples so that rounding cannot accumulate.
template <class F>
void for_each_time(const std::vector<Segment>& segs, double t_start, double dt, std::size_t count,
                   F&& f) {
    if (segs.empty() || count == 0) {
        return;
    }
    std::size_t s = 0;
    while (s + 1 < segs.size() && segs[s + 1].t0 <= t_start) {
        ++s;
    }
    std::size_t j = 0;
    while (j < count) {
        const Segment& seg = segs[s];
        std::size_t j_end = count;
        if (s + 1 < segs.size()) {
            const double t_next = segs[s + 1].t0;
            const double guess = std::ceil((t_next - t_start) / dt);
            j_end = guess <= static_cast<double>(j)       ? j
                    : guess >= static_cast<double>(count) ? count
                                                          : static_cast<std::size_t>(guess);
            while (j_end > j && t_start + static_cast<double>(j_end - 1) * dt >= t_next) {
                --j_end;
            }
            while (j_end < count && t_start + static_cast<double>(j_end) * dt < t_next) {
                ++j_end;
            }
        }
        const Complex step = std::polar(1.0, seg.omega * dt);
        const bool modulated = seg.modulation != 0.0;
        const double settle_end = seg.t0 + 40.0 * seg.tau;
        // Settled (the usual case): the envelope is constant, its modulus and direction too.
        const double settled_mag = std::abs(seg.env_target);
        const Complex settled_dir =
            settled_mag > 0.0 ? seg.env_target / settled_mag : Complex(1.0, 0.0);
        const double modulation_w = 2.0 * std::numbers::pi / seg.modulation_period_s;
        Complex carrier;
        for (std::size_t i = j; i < j_end; ++i) {
            const double t = t_start + static_cast<double>(i) * dt;
            if ((i - j) % 256 == 0) {
                carrier = std::polar(1.0, phase_at(seg, t));
            } else {
                carrier *= step;
            }
            double m = settled_mag;
            Complex dir = settled_dir;
            if (t < settle_end) {
                const Complex env = envelope_at(seg, t);
                m = std::abs(env);
                dir = m > 0.0 ? env / m : Complex(1.0, 0.0);
            }
            if (modulated) {
                m *= 1.0 + seg.modulation * std::sin(modulation_w * t); // depth < 1: m stays ≥ 0
            }
            Harmonics u{};
            if (m > 0.0) {
                const Complex unit = carrier * dir;
                const Complex unit2 = unit * unit;
                u[0] = m * unit;
                u[1] = seg.distortion[1] * m * unit2;
                u[2] = seg.distortion[2] * m * unit2 * unit;
            }
            f(i, t, seg, u);
        }
        j = j_end;
        if (s + 1 < segs.size()) {
            ++s;
        }
    }
}

/// √2·Re(Σ u[h]·r[h])
inline double real_signal(const Harmonics& u, const std::array<Complex, harmonics>& r) {
    double v = 0.0;
    for (std::size_t h = 0; h < harmonics; ++h) {
        v += u[h].real() * r[h].real() - u[h].imag() * r[h].imag();
    }
    return std::numbers::sqrt2 * v;
}

/// An ADC of `bits` over ±range: the quantised value; `overload` is set when the input reaches
/// the range (the value is then held at the end of the range).
struct Adc {
    Adc(double range_v, int bits)
        : range(range_v), half(std::ldexp(1.0, bits - 1)), q(range_v / half), inv_q(1.0 / q) {}
    double operator()(double v, bool& overload) const {
        double code = std::round(v * inv_q);
        if (!(std::abs(v) < range)) {
            overload = true;
            code = v < 0.0 || std::isnan(v) ? -half : half - 1.0;
        } else if (code > half - 1.0) {
            code = half - 1.0;
        }
        return code * q;
    }
    double range, half, q, inv_q;
};

struct DaqChannelsOut {
    std::vector<double> reference;
    std::vector<double> vibrometer;
    bool overload_reference = false;
    bool overload_vibrometer = false;
};

/// Appends `count` samples of both DAQ channels from t_start at the settings' rate: the
/// reference channel (reference sensitivity × armature) and the vibrometer channel (the
/// decoder's output, i.e. the beam velocity τ ago), with noise, 24-bit quantisation, overload.
void generate_daq(const SimConfig& config, const std::vector<Segment>& segs,
                  const DaqSettings& settings, double t_start, std::size_t count,
                  engine::Rng& noise, DaqChannelsOut& out);

/// The sensor's sample grid: sample k is taken at epoch + k/odr_true.
struct MemsGrid {
    double epoch_s = 0.0;
    double odr_true_hz = 0.0;
    double lsb_per_g = 0.0;
};

/// The MEMS sensor: its internal oversampled signal chain (rotation into the sensor frame,
/// Γ, bias, low-pass), decimated to the ODR, noise, int16 quantisation and clipping.
class MemsGenerator {
public:
    explicit MemsGenerator(const MemsModel& mems);
    /// Appends samples k0 … k0 + n − 1 (x, y, z each). Continuing from the previous call's last
    /// sample keeps the filter state; otherwise the filter is warmed up on the world first.
    void generate(const std::vector<Segment>& segs, const MemsGrid& grid, std::int64_t k0,
                  std::size_t n, engine::Rng& noise, std::vector<std::int16_t>& xyz);
    void reset() { warm_ = false; }
    /// World time needed before sample k0 for the warm-up.
    double warmup_s(const MemsGrid& grid) const;

private:
    Eigen::Matrix3d gain_;
    Eigen::Vector3d bias_;
    Biquad biquad_;
    int oversampling_;
    double noise_ug_per_rthz_;
    std::int64_t warmup_ = 0; ///< internal samples before the first output of a fresh start
    std::array<std::array<double, 2>, 3> z_{}; ///< transposed direct form II state per axis
    bool warm_ = false;
    std::int64_t next_k_ = 0;
};

} // namespace triaxcal::rig::sim::detail
