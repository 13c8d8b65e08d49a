// The emulator's signal (emulator_signal.hpp).
#include "emulator_signal.hpp"

#include <triaxcal/rig/sim/simulated_rig.hpp>
#include <triaxcal/rig/sim/txb_board_emulator.hpp>

#include <cmath>

namespace triaxcal::emulator {

namespace {

using rig::sim::MemsSampleStream;
using rig::sim::MemsStreamInfo;

constexpr double standard_gravity = 9.80665;

/// The simulated rig and the instruments that set it up, kept alive as long as the stream.
struct RigHolder {
    rig::sim::SimulatedRig rig;
    std::unique_ptr<rig::Exciter> exciter;
    std::unique_ptr<rig::Fixture> fixture;
    std::unique_ptr<rig::MemsBoard> board;
};

class RigStream final : public MemsSampleStream {
public:
    RigStream(std::shared_ptr<RigHolder> holder, std::unique_ptr<MemsSampleStream> stream)
        : holder_(std::move(holder)), stream_(std::move(stream)) {}
    MemsStreamInfo info() const override { return stream_->info(); }
    void next(std::size_t n, std::vector<std::int16_t>& xyz) override { stream_->next(n, xyz); }
    std::uint64_t next_tick_us() const override { return stream_->next_tick_us(); }

private:
    std::shared_ptr<RigHolder> holder_;
    std::unique_ptr<MemsSampleStream> stream_;
};

Result<Signal> make_sim_stream(const SignalOptions& o) {
    rig::sim::SimConfig config = rig::sim::default_sim_config(o.seed);
    config.realtime = true; // the emulator paces the stream by the wall clock
    const rig::sim::PlaneModel* plane = rig::sim::find_plane(config, o.plane);
    if (plane == nullptr) {
        std::string known;
        for (const auto& p : config.planes) {
            known += (known.empty() ? "" : ", ") + p.id;
        }
        return make_error("--plane " + o.plane + ": no such plane on the simulated rig (it has " +
                          known + ")");
    }
    auto created = rig::sim::SimulatedRig::create(config);
    if (!created) {
        return created.error();
    }
    auto holder = std::make_shared<RigHolder>(RigHolder{std::move(created).value(), {}, {}, {}});
    holder->exciter = holder->rig.make_exciter();
    holder->fixture = holder->rig.make_fixture();
    holder->board = holder->rig.make_mems_board();

    rig::MountingState mounting;
    mounting.plane_id = plane->id;
    mounting.tilt_deg = plane->tilt_deg;
    mounting.rotation_deg = o.rotation_deg;
    if (auto r = holder->fixture->set_mounting(mounting); !r) {
        return make_error("--plane/--rotation: " + r.error().message);
    }
    if (auto r = holder->exciter->set_frequency(o.frequency_hz); !r) {
        return make_error("--freq: " + r.error().message);
    }
    const double drive = o.acceleration_ms2 / config.exciter.gain_ms2_per_v;
    if (auto r = holder->exciter->set_drive(drive); !r) {
        return make_error("--accel: " + r.error().message);
    }
    if (auto r = holder->exciter->set_enabled(true); !r) {
        return r.error();
    }
    if (o.range_g) {
        if (auto r = holder->board->set_range(*o.range_g); !r) {
            return make_error("--range: " + r.error().message);
        }
    }
    if (o.odr_hz) {
        if (auto r = holder->board->set_odr(*o.odr_hz); !r) {
            return make_error("--odr: " + r.error().message);
        }
    }
    Signal s;
    s.stream = std::make_unique<RigStream>(holder, holder->rig.open_mems_stream());
    s.set_range = [holder](double g) {
        return holder->board->set_range(g);
    };
    s.set_odr = [holder](double hz) {
        return holder->board->set_odr(hz);
    };
    return s;
}

Result<Signal> make_sine_stream(const SignalOptions& o) {
    rig::sim::SineStreamOptions sine;
    sine.settings.range_g = o.range_g.value_or(2.0);
    sine.settings.odr_hz = o.odr_hz.value_or(6660.0);
    if (!(sine.settings.range_g > 0.0) || !(sine.settings.odr_hz > 0.0)) {
        return make_error("--range and --odr must be positive");
    }
    sine.settings.lsb_per_g = 32768.0 / sine.settings.range_g;
    sine.odr_true_hz = sine.settings.odr_hz * 1.0087; // a board's clock is never on nominal
    sine.frequency_hz = o.frequency_hz;
    const double z_peak =
        o.acceleration_ms2 * std::sqrt(2.0) / standard_gravity * sine.settings.lsb_per_g;
    sine.amplitude_lsb = {0.25 * z_peak, 0.1 * z_peak, z_peak};
    Signal s;
    s.stream = std::make_unique<rig::sim::SineMemsStream>(sine);
    return s;
}

} // namespace

Result<Signal> make_stream(const SignalOptions& options) {
    if (!std::isfinite(options.frequency_hz) || options.frequency_hz <= 0.0) {
        return make_error("--freq: give a positive frequency in Hz");
    }
    if (!std::isfinite(options.acceleration_ms2) || options.acceleration_ms2 < 0.0) {
        return make_error("--accel: give a non-negative RMS acceleration in m/s²");
    }
    if (options.signal == "sim") {
        return make_sim_stream(options);
    }
    if (options.signal == "sine") {
        return make_sine_stream(options);
    }
    return make_error("--signal " + options.signal + ": expected 'sim' or 'sine'");
}

} // namespace triaxcal::emulator
