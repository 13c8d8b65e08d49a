// Time-domain signals of the simulated DAQ channels and the MEMS sensor (signal_gen.hpp).
#include "signal_gen.hpp"

#include <algorithm>

namespace triaxcal::rig::sim::detail {

namespace {

double channel_noise_v(const DaqModel& daq, double range_v) {
    return daq.noise_floor_v + daq.noise_range_fraction * range_v;
}

} // namespace

void generate_daq(const SimConfig& config, const std::vector<Segment>& segs,
                  const DaqSettings& settings, double t_start, std::size_t count,
                  engine::Rng& noise, DaqChannelsOut& out) {
    const double dt = 1.0 / settings.sample_rate_hz;
    const Adc adc_ref(settings.ranges_v[0], config.daq.resolution_bits);
    const Adc adc_vib(settings.ranges_v[1], config.daq.resolution_bits);
    const double noise_ref = channel_noise_v(config.daq, adc_ref.range);
    const double noise_daq_vib = channel_noise_v(config.daq, adc_vib.range);

    // Samples come in order: appended, not written into a zero-filled vector.
    out.reference.reserve(out.reference.size() + count);
    for_each_time(segs, t_start, dt, count,
                  [&](std::size_t, double, const Segment& seg, const Harmonics& u) {
                      const double v = real_signal(u, seg.reference) + noise_ref * noise.normal();
                      out.reference.push_back(adc_ref(v, out.overload_reference));
                  });

    // The decoder delivers the velocity it measured τ earlier; its output saturates. Its noise
    // and the DAQ's add in quadrature (per segment: the range may change).
    const double tau = config.vibrometer.decoder_delay_s;
    out.vibrometer.reserve(out.vibrometer.size() + count);
    const Segment* last = nullptr;
    double noise_vib = 0.0;
    for_each_time(segs, t_start - tau, dt, count,
                  [&](std::size_t, double, const Segment& seg, const Harmonics& u) {
                      if (&seg != last) {
                          last = &seg;
                          noise_vib = std::hypot(seg.ldv_noise_v, noise_daq_vib);
                      }
                      double v = real_signal(u, seg.ldv) + noise_vib * noise.normal();
                      v = std::clamp(v, -seg.ldv_limit_v, seg.ldv_limit_v);
                      out.vibrometer.push_back(adc_vib(v, out.overload_vibrometer));
                  });
}

MemsGenerator::MemsGenerator(const MemsModel& mems)
    : gain_(mems.gain), bias_(mems.bias_g), biquad_(mems_lowpass(mems)),
      oversampling_(mems.oversampling), noise_ug_per_rthz_(mems.noise_ug_per_rthz) {
    // The filter forgets its start within a few hundred time constants of its poles: enough
    // internal samples for e^{-40}.
    const double ratio = mems.lowpass_fraction > 0.0
                             ? mems.lowpass_fraction / static_cast<double>(oversampling_)
                             : 1.0;
    warmup_ = static_cast<std::int64_t>(std::ceil(40.0 / (2.0 * std::numbers::pi * ratio * 0.7))) +
              oversampling_;
}

double MemsGenerator::warmup_s(const MemsGrid& grid) const {
    return static_cast<double>(warmup_ + oversampling_) /
           (static_cast<double>(oversampling_) * grid.odr_true_hz);
}

void MemsGenerator::generate(const std::vector<Segment>& segs, const MemsGrid& grid,
                             std::int64_t k0, std::size_t n, engine::Rng& noise,
                             std::vector<std::int16_t>& xyz) {
    if (n == 0) {
        return;
    }
    const std::int64_t L = oversampling_;
    const double fs = static_cast<double>(L) * grid.odr_true_hz;
    const double dt = 1.0 / fs;
    const bool fresh = !warm_ || k0 != next_k_;
    const std::int64_t j_first = fresh ? L * k0 - warmup_ : L * (k0 - 1) + 1;
    const std::int64_t j_out = L * k0; // first output sample's internal index
    const std::int64_t j_last = L * (k0 + static_cast<std::int64_t>(n) - 1);
    const auto count = static_cast<std::size_t>(j_last - j_first + 1);
    const double t_first = grid.epoch_s + static_cast<double>(j_first) * dt;
    const double noise_g = noise_ug_per_rthz_ * 1e-6 * std::sqrt(grid.odr_true_hz / 2.0);
    const Biquad b = biquad_;
    bool init = fresh;
    xyz.reserve(xyz.size() + 3 * n);

    for_each_time(
        segs, t_first, dt, count,
        [&](std::size_t i, double, const Segment& seg, const Harmonics& u) {
            // The proper acceleration the sensing element feels, in the table frame: the motion
            // at the MEMS position plus +g along z' (an accelerometer at rest reads +1 g up).
            Eigen::Vector3d a(0.0, 0.0, standard_gravity);
            Eigen::Matrix3d frame = Eigen::Matrix3d::Identity(); // lying level on the bench
            if (seg.mems_mounted) {
                for (int k = 0; k < 3; ++k) {
                    const auto kk = static_cast<Eigen::Index>(k);
                    a(kk) += real_signal(u, {seg.table[0](kk), seg.table[1](kk), seg.table[2](kk)});
                }
                frame = seg.frame;
            }
            // Rotated into the sensor frame sample by sample, then the sensor's own gain matrix.
            const Eigen::Vector3d sensor = frame.transpose() * a;
            const Eigen::Vector3d x = gain_ * sensor / standard_gravity + bias_;
            if (init) {
                for (std::size_t k = 0; k < 3; ++k) {
                    const double xk = x(static_cast<Eigen::Index>(k));
                    z_[k][1] = (b.b2 - b.a2) * xk;
                    z_[k][0] = (b.b1 - b.a1) * xk + z_[k][1];
                }
                init = false;
            }
            std::array<double, 3> y{};
            for (std::size_t k = 0; k < 3; ++k) {
                const double xk = x(static_cast<Eigen::Index>(k));
                y[k] = b.b0 * xk + z_[k][0];
                z_[k][0] = b.b1 * xk - b.a1 * y[k] + z_[k][1];
                z_[k][1] = b.b2 * xk - b.a2 * y[k];
            }
            const std::int64_t j = j_first + static_cast<std::int64_t>(i);
            if (j >= j_out && (j - j_out) % L == 0) {
                for (std::size_t k = 0; k < 3; ++k) {
                    const double lsb =
                        std::round((y[k] + noise_g * noise.normal()) * grid.lsb_per_g);
                    xyz.push_back(static_cast<std::int16_t>(std::clamp(lsb, -32768.0, 32767.0)));
                }
            }
        });
    warm_ = true;
    next_k_ = k0 + static_cast<std::int64_t>(n);
}

} // namespace triaxcal::rig::sim::detail
