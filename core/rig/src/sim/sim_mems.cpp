// The simulated MEMS board and the sensor's sample stream (sim_instruments.hpp): records made of
// frames with sequence numbers and board ticks, and the faults of a serial board (dropped and
// corrupted frames, a stall, a disconnect) as a TXB/1 reader would report them.
#include "signal_gen.hpp"
#include "sim_instruments.hpp"

#include <triaxcal/rig/sim/physics.hpp>

#include <algorithm>
#include <cmath>

namespace triaxcal::rig::sim::detail {

std::uint32_t board_tick_us(const MemsModel& mems, double t) {
    const double us = t * 1e6 * (1.0 + mems.mcu_clock_ppm * 1e-6);
    const auto ticks = static_cast<std::uint64_t>(std::max(0.0, std::floor(us)));
    return static_cast<std::uint32_t>((ticks + mems.tick_offset_us) & 0xFFFFFFFFull);
}

namespace {

/// The sensor's current grid.
MemsGrid grid_of(const MemsModel& model, const MemsState& s) {
    return MemsGrid{s.epoch_s, mems_true_odr(model, s.odr_nominal_hz), mems_lsb_per_g(s.range_g)};
}

/// First sample of the grid at or after t.
std::int64_t first_sample_at(const MemsGrid& g, double t) {
    return std::max<std::int64_t>(
        0, static_cast<std::int64_t>(std::ceil((t - g.epoch_s) * g.odr_true_hz - 1e-9)));
}

double sample_time(const MemsGrid& g, std::int64_t k) {
    return g.epoch_s + static_cast<double>(k) / g.odr_true_hz;
}

/// Smallest listed value at or above `wanted` (what a device does with a rate or range it does
/// not have), or nothing above its largest.
std::optional<double> at_or_above(std::vector<double> list, double wanted) {
    std::sort(list.begin(), list.end());
    for (double v : list) {
        if (v >= wanted * (1.0 - 1e-9)) {
            return v;
        }
    }
    return std::nullopt;
}

class SimMemsBoard final : public MemsBoard {
public:
    explicit SimMemsBoard(std::shared_ptr<World> world)
        : world_(std::move(world)), cursor_(world_->add_cursor()), noise_(*world_),
          frame_faults_(*world_) {}

    Result<MemsIdentity> identity() override {
        if (auto gone = disconnected(); !gone) {
            return gone.error();
        }
        return world_->config().mems.identity;
    }
    MemsCapabilities capabilities() const override {
        const MemsModel& m = world_->config().mems;
        return MemsCapabilities{m.ranges_g, m.odrs_hz};
    }
    Result<MemsSettings> settings() override {
        if (auto gone = disconnected(); !gone) {
            return gone.error();
        }
        const MemsState s = world_->mems();
        return MemsSettings{s.range_g, s.odr_nominal_hz, mems_lsb_per_g(s.range_g)};
    }
    Result<double> set_range(double range_g) override {
        if (auto gone = disconnected(); !gone) {
            return gone.error();
        }
        const auto r = at_or_above(world_->config().mems.ranges_g, range_g);
        if (!r || !(range_g > 0.0)) {
            return make_error("MEMS board: no full scale of ±" + number(range_g) +
                              " g or more: choose one of its ranges");
        }
        world_->set_mems(*r, world_->mems().odr_nominal_hz);
        return *r;
    }
    Result<double> set_odr(double odr_hz) override {
        if (auto gone = disconnected(); !gone) {
            return gone.error();
        }
        const auto o = at_or_above(world_->config().mems.odrs_hz, odr_hz);
        if (!o || !(odr_hz > 0.0)) {
            return make_error("MEMS board: no ODR of " + number(odr_hz) +
                              " Hz or more: choose one of its rates");
        }
        world_->set_mems(world_->mems().range_g, *o);
        return *o;
    }

    Result<MemsRecord> record(double seconds, std::stop_token stop) override;

private:
    Result<bool> disconnected() const {
        const auto& at = world_->state().faults.disconnect_at_s;
        if (at && *at <= world_->now()) {
            return make_error("MEMS board: its port disappeared at t = " + number(*at) +
                              " s (simulated disconnect): reconnect the board and try again");
        }
        return true;
    }

    std::shared_ptr<World> world_;
    int cursor_;
    NoiseStream noise_;
    NoiseStream frame_faults_;
};

Result<MemsRecord> SimMemsBoard::record(double seconds, std::stop_token stop) {
    if (auto gone = disconnected(); !gone) {
        return gone.error();
    }
    if (!(std::isfinite(seconds) && seconds > 0.0 && seconds <= 600.0)) {
        return make_error("MEMS board: a record of " + number(seconds) +
                          " s was asked for: give a duration above 0 and at most 600 s");
    }
    const MemsModel& model = world_->config().mems;
    const MemsState state = world_->mems();
    const MemsGrid grid = grid_of(model, state);
    const auto F = static_cast<std::int64_t>(model.frame_samples);
    const std::int64_t frames_wanted = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::floor(seconds * grid.odr_true_hz)) / F);
    const double duration = static_cast<double>(frames_wanted * F) / grid.odr_true_hz;
    const double start = world_->begin(cursor_, duration);
    const std::int64_t k0 = first_sample_at(grid, start);
    const auto frame_end_time = [&](std::int64_t frame) { // its last sample's time
        return sample_time(grid, k0 + (frame + 1) * F - 1);
    };

    // Where the record ends: all frames, or the last complete frame before a stall or a
    // disconnect (then the reader waits its 1 s of silence, or finds the port gone).
    const SimFaults faults = world_->state().faults;
    std::int64_t frames = frames_wanted;
    double t_end = sample_time(grid, k0 + frames * F);
    std::optional<Error> fault;
    const auto frames_before = [&](double t) {
        std::int64_t n = 0;
        while (n < frames && frame_end_time(n) < t) {
            ++n;
        }
        return n;
    };
    if (faults.stall_at_s && *faults.stall_at_s + faults.stall_duration_s > start &&
        *faults.stall_at_s < t_end) {
        frames = frames_before(*faults.stall_at_s);
        const double silent_from = std::max(start, *faults.stall_at_s);
        t_end = silent_from + 1.0;
        fault = make_error("MEMS board: the board stopped sending for 1 s (at t = " +
                           number(silent_from) + " s); the " + std::to_string(frames * F) +
                           " samples before are kept: check the board and its cable, then record "
                           "again");
    }
    if (faults.disconnect_at_s && *faults.disconnect_at_s < t_end) {
        frames = std::min(frames, frames_before(*faults.disconnect_at_s));
        t_end = std::max(start, *faults.disconnect_at_s);
        fault = make_error("MEMS board: its port disappeared at t = " + number(t_end) + " s; the " +
                           std::to_string(frames * F) +
                           " samples before are kept: reconnect the board and record again");
    }

    bool cancelled = false;
    const double reached = world_->sleep_until(start, t_end, stop);
    if (reached < t_end || (!world_->config().realtime && stop.stop_requested())) {
        cancelled = true;
        fault.reset();
        frames = world_->config().realtime ? frames_before(reached) : 0;
        t_end = reached;
    }

    std::vector<std::int16_t> xyz;
    if (frames > 0) {
        MemsGenerator sensor(model);
        const double t_first = sample_time(grid, k0);
        const std::vector<Segment> segs =
            world_->segments(t_first - sensor.warmup_s(grid), sample_time(grid, k0 + frames * F));
        sensor.generate(segs, grid, k0, static_cast<std::size_t>(frames * F), noise_.get(), xyz);
    }
    world_->end(cursor_, t_end);

    MemsRecord rec;
    rec.identity = model.identity;
    rec.settings = MemsSettings{state.range_g, state.odr_nominal_hz, grid.lsb_per_g};
    rec.fault = fault;
    rec.cancelled = cancelled;
    rec.samples.reserve(xyz.size());
    std::size_t lost = 0; // frames lost since the last good one: the next good one reveals them
    for (std::int64_t f = 0; f < frames; ++f) {
        // Two draws per frame whatever the outcome, so the faults of a frame never depend on
        // the ones before it.
        const bool dropped = frame_faults_.get().uniform() < faults.frame_drop_probability;
        const bool corrupt = frame_faults_.get().uniform() < faults.frame_corrupt_probability;
        if (dropped || corrupt) {
            rec.crc_errors += (!dropped && corrupt) ? 1 : 0;
            ++lost;
            continue;
        }
        const std::size_t at = rec.sample_count();
        if (lost > 0) {
            rec.gaps.push_back({at, lost * static_cast<std::size_t>(F)});
            lost = 0;
        }
        const std::int64_t k = k0 + f * F;
        rec.frames.push_back({at, static_cast<std::uint16_t>(f & 0xFFFF),
                              board_tick_us(model, sample_time(grid, k)),
                              static_cast<std::uint8_t>(F)});
        const auto first = static_cast<std::size_t>(f * F * 3);
        rec.samples.insert(
            rec.samples.end(), xyz.begin() + static_cast<std::ptrdiff_t>(first),
            xyz.begin() + static_cast<std::ptrdiff_t>(first + static_cast<std::size_t>(F) * 3));
    }
    // Frames lost at the very end are not revealed by a later sequence number, as with a real
    // reader: the record is simply shorter (a corrupted one still counted as a CRC error).
    return rec;
}

// --------------------------------------------------------------------------------- stream

class SimMemsStream final : public MemsSampleStream {
public:
    explicit SimMemsStream(std::shared_ptr<World> world)
        : world_(std::move(world)), noise_(*world_), sensor_(world_->config().mems),
          cursor_(world_->add_cursor()) {
        sync(true);
    }

    /// Like an acquisition of the simulated instruments: it begins at the later of this
    /// stream's previous end and the last command, and a command issued while it streams lands
    /// after what was sent.
    void start() override {
        const double t = world_->begin(cursor_, 0.0);
        sync(true);
        k_ = first_sample_at(grid_, t);
    }

    MemsStreamInfo info() const override {
        const MemsModel& model = world_->config().mems;
        const MemsState s = world_->mems();
        return MemsStreamInfo{model.identity,
                              MemsSettings{s.range_g, s.odr_nominal_hz, mems_lsb_per_g(s.range_g)},
                              mems_true_odr(model, s.odr_nominal_hz)};
    }

    void next(std::size_t n, std::vector<std::int16_t>& xyz) override {
        sync(false);
        if (n == 0) {
            return;
        }
        const double t_a = sample_time(grid_, k_) - sensor_.warmup_s(grid_);
        const double t_b = sample_time(grid_, k_ + static_cast<std::int64_t>(n));
        sensor_.generate(world_->segments(t_a, t_b), grid_, k_, n, noise_.get(), xyz);
        k_ += static_cast<std::int64_t>(n);
        world_->end(cursor_, t_b);
    }

    std::uint64_t next_tick_us() const override {
        const MemsModel& model = world_->config().mems;
        const double us = sample_time(grid_, k_) * 1e6 * (1.0 + model.mcu_clock_ppm * 1e-6);
        return static_cast<std::uint64_t>(std::max(0.0, std::floor(us))) + model.tick_offset_us;
    }

private:
    /// Follows the board's settings: a new ODR restarts the grid (and the filter) from now.
    void sync(bool first) {
        const MemsState s = world_->mems();
        const MemsGrid g = grid_of(world_->config().mems, s);
        if (first || g.epoch_s != grid_.epoch_s || g.odr_true_hz != grid_.odr_true_hz) {
            grid_ = g;
            k_ = first_sample_at(grid_, world_->now());
            sensor_.reset();
        }
        grid_.lsb_per_g = g.lsb_per_g;
    }

    std::shared_ptr<World> world_;
    NoiseStream noise_;
    MemsGenerator sensor_;
    MemsGrid grid_;
    std::int64_t k_ = 0;
    int cursor_ = 0;
};

} // namespace

std::unique_ptr<MemsBoard> make_sim_mems_board(std::shared_ptr<World> world) {
    return std::make_unique<SimMemsBoard>(std::move(world));
}

std::unique_ptr<MemsSampleStream> make_sim_mems_stream(std::shared_ptr<World> world) {
    return std::make_unique<SimMemsStream>(std::move(world));
}

} // namespace triaxcal::rig::sim::detail
