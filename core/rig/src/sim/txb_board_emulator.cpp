// The TXB/1 board emulator, its sine stream and its in-process transport
// (sim/txb_board_emulator.hpp).
#include <triaxcal/rig/sim/txb_board_emulator.hpp>
#include <triaxcal/rig/txb_protocol.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace triaxcal::rig::sim {

namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

std::string no_commas(std::string s) {
    std::replace(s.begin(), s.end(), ',', ';');
    return s;
}

} // namespace

TxbBoardEmulator::TxbBoardEmulator(std::unique_ptr<MemsSampleStream> stream,
                                   TxbEmulatorOptions options)
    : stream_(std::move(stream)), options_(std::move(options)), info_(stream_->info()),
      seq_(options_.first_seq), rng_(options_.seed) {
    options_.frame_samples =
        std::clamp<std::size_t>(options_.frame_samples, 1, txb::max_samples_per_frame);
    odr_true_hz_ = info_.odr_true_hz > 0.0 ? info_.odr_true_hz : info_.settings.odr_hz;
}

double TxbBoardEmulator::frame_due(std::uint64_t index) const {
    return start_s_ + static_cast<double>((index + 1) * options_.frame_samples) / odr_true_hz_;
}

bool TxbBoardEmulator::is_fault(const std::vector<std::uint64_t>& list, std::uint64_t every,
                                std::uint64_t index) const {
    return (every > 0 && (index + 1) % every == 0) ||
           std::find(list.begin(), list.end(), index) != list.end();
}

std::optional<double> TxbBoardEmulator::next_event_time() const {
    if (gone_ || stalled_ || !streaming_) {
        return std::nullopt;
    }
    double t = frame_due(session_frames_);
    if (options_.faults.stall_at_s) {
        t = std::min(t, start_s_ + *options_.faults.stall_at_s);
    }
    if (options_.faults.disconnect_at_s) {
        t = std::min(t, start_s_ + *options_.faults.disconnect_at_s);
    }
    return t;
}

void TxbBoardEmulator::advance(double now_s) {
    while (streaming_ && !stalled_ && !gone_) {
        const double due = frame_due(session_frames_);
        const TxbFaults& f = options_.faults;
        if (f.disconnect_at_s && start_s_ + *f.disconnect_at_s < due &&
            start_s_ + *f.disconnect_at_s <= now_s) {
            gone_ = true;
            log_.disconnected = true;
            streaming_ = false;
            break;
        }
        if (f.stall_at_s && start_s_ + *f.stall_at_s < due && start_s_ + *f.stall_at_s <= now_s) {
            stalled_ = true;
            log_.stalled = true;
            break;
        }
        if (due > now_s) {
            break;
        }
        make_frame();
    }
}

void TxbBoardEmulator::make_frame() {
    const std::uint64_t index = session_frames_++;
    const std::size_t n = options_.frame_samples;
    const auto tick = static_cast<std::uint32_t>(stream_->next_tick_us() & 0xFFFFFFFFULL);
    samples_.clear();
    stream_->next(n, samples_);
    samples_.resize(3 * n); // a stream that delivered less still makes a whole frame
    const std::uint16_t seq = seq_++;
    ++log_.frames_generated;
    log_.samples_generated += n;

    const TxbFaults& f = options_.faults;
    if (is_fault(f.garbage_before, f.garbage_every, index) && f.garbage_bytes > 0) {
        for (std::size_t i = 0; i < f.garbage_bytes; ++i) {
            auto b = static_cast<std::uint8_t>(splitmix64(rng_) & 0xFFU);
            output_.push_back(b == txb::sync_0 ? std::uint8_t{0x00} : b);
        }
        ++log_.garbage_insertions;
        log_.garbage_bytes += f.garbage_bytes;
    }
    FrameFate fate = FrameFate::intact;
    if (is_fault(f.drop, f.drop_every, index)) {
        fate = FrameFate::dropped;
        ++log_.frames_dropped;
    } else {
        txb::append_frame(seq, tick, samples_, output_);
        if (is_fault(f.corrupt, f.corrupt_every, index)) {
            fate = FrameFate::corrupted;
            output_[output_.size() - 1] ^= 0xFFU;
            output_[output_.size() - 2] ^= 0xFFU;
            ++log_.frames_corrupted;
        } else {
            ++log_.frames_intact;
        }
    }
    if (fate == FrameFate::intact) {
        log_.samples_intact += n;
        last_lost_ = false;
    } else {
        log_.samples_lost += n;
        if (!last_lost_) {
            ++log_.lost_runs;
        }
        last_lost_ = true;
    }
    if (sink_) {
        sink_(fate, seq, tick, samples_);
    }
}

void TxbBoardEmulator::receive(std::span<const std::uint8_t> bytes, double now_s) {
    advance(now_s);
    if (gone_) {
        return;
    }
    for (std::uint8_t b : bytes) {
        if (b == '\n') {
            handle_line(std::string(line_.begin(), line_.end()), now_s);
            line_.clear();
        } else if (line_.size() < txb::max_reply_line) {
            line_.push_back(b);
        }
    }
}

void TxbBoardEmulator::reply(const std::string& text) {
    output_.insert(output_.end(), text.begin(), text.end());
    output_.push_back('\n');
}

void TxbBoardEmulator::handle_line(const std::string& line, double now_s) {
    if (stalled_) {
        return;
    }
    const txb::Command cmd = txb::parse_command(line);
    if (cmd.name.empty()) {
        return;
    }
    ++log_.commands;
    if (streaming_) {
        if (cmd.name == "STOP") {
            streaming_ = false;
            ++log_.stops;
            reply("OK " + std::to_string(session_frames_));
        } else {
            ++log_.ignored_commands; // FORMATS.md §5: only binary frames until STOP
        }
        return;
    }
    if (options_.faults.mute) {
        return;
    }
    const auto set_or_query = [&](const char* name, const double& value, const char* unit,
                                  const std::function<Result<double>(double)>& set) {
        if (cmd.name == std::string(name) + "?") {
            reply("OK " + txb::format_number(value));
            return true;
        }
        if (cmd.name != name) {
            return false;
        }
        const auto v = txb::parse_number(cmd.argument, name);
        if (!v || *v <= 0.0) {
            reply(std::string("ERR 2 ") + name + " needs a positive number of " + unit + ", got '" +
                  cmd.argument + "'");
            return true;
        }
        if (!set) {
            reply("OK " + txb::format_number(value)); // the one setting this board has
            return true;
        }
        const Result<double> actual = set(*v);
        if (!actual) {
            reply("ERR 2 " + actual.error().message);
            return true;
        }
        info_ = stream_->info(); // the stream follows the sensor's new setting
        odr_true_hz_ = info_.odr_true_hz > 0.0 ? info_.odr_true_hz : info_.settings.odr_hz;
        reply("OK " + txb::format_number(*actual));
        return true;
    };
    const MemsIdentity& id = info_.identity;
    if (cmd.name == "*IDN?") {
        reply("OK TXB/1," + no_commas(id.vendor) + "," + no_commas(id.part) + "," +
              no_commas(id.serial) + "," + no_commas(id.firmware));
    } else if (set_or_query("RANGE", info_.settings.range_g, "g", options_.set_range) ||
               set_or_query("ODR", info_.settings.odr_hz, "Hz", options_.set_odr)) {
    } else if (cmd.name == "SCALE?") {
        reply("OK " + txb::format_number(info_.settings.lsb_per_g));
    } else if (cmd.name == "START") {
        if (options_.faults.refuse_start) {
            reply("ERR 3 sensor not ready");
            return;
        }
        reply("OK");
        stream_->start();
        streaming_ = true;
        start_s_ = now_s;
        session_frames_ = 0;
        last_lost_ = false;
        ++log_.starts;
    } else if (cmd.name == "STOP") {
        reply("OK 0");
    } else {
        reply("ERR 1 unknown command '" + cmd.name + "'");
    }
}

std::vector<std::uint8_t> TxbBoardEmulator::take_output() {
    return std::exchange(output_, {});
}

void TxbBoardEmulator::replug() {
    gone_ = false;
    stalled_ = false;
    streaming_ = false;
    line_.clear();
    output_.clear();
}

// ------------------------------------------------------------------------- sine stream

SineMemsStream::SineMemsStream(SineStreamOptions options)
    : options_(std::move(options)),
      rate_hz_(options_.odr_true_hz > 0.0 ? options_.odr_true_hz : options_.settings.odr_hz) {}

MemsStreamInfo SineMemsStream::info() const {
    return {options_.identity, options_.settings, rate_hz_};
}

void SineMemsStream::next(std::size_t n, std::vector<std::int16_t>& xyz) {
    for (std::size_t k = 0; k < n; ++k, ++index_) {
        const double t = static_cast<double>(index_) / rate_hz_;
        for (std::size_t a = 0; a < 3; ++a) {
            const double v = options_.offset_lsb[a] +
                             options_.amplitude_lsb[a] *
                                 std::sin(2.0 * std::numbers::pi * options_.frequency_hz * t +
                                          options_.phase_rad[a]);
            xyz.push_back(static_cast<std::int16_t>(std::clamp(std::round(v), -32768.0, 32767.0)));
        }
    }
}

std::uint64_t SineMemsStream::next_tick_us() const {
    return options_.first_tick_us +
           static_cast<std::uint64_t>(std::llround(static_cast<double>(index_) * 1e6 / rate_hz_));
}

// -------------------------------------------------------------------- emulated transport

EmulatedTransport::EmulatedTransport(std::shared_ptr<TxbBoardEmulator> emulator,
                                     EmulatedTransportOptions options)
    : emulator_(std::move(emulator)), options_(std::move(options)) {
    options_.max_read = std::max<std::size_t>(options_.max_read, 1);
}

Result<bool> EmulatedTransport::open() {
    if (emulator_->disconnected()) {
        if (!options_.replug_on_open) {
            return make_error("cannot open " + options_.name + ": the board is unplugged");
        }
        emulator_->replug();
    }
    open_ = true;
    pending_.clear();
    return true;
}

void EmulatedTransport::close() {
    open_ = false;
    pending_.clear();
}

IoResult EmulatedTransport::write(std::span<const std::uint8_t> bytes, std::chrono::milliseconds) {
    if (!open_) {
        return {IoStatus::error, options_.name + " is not open"};
    }
    emulator_->advance(now_s_);
    if (emulator_->disconnected()) {
        open_ = false;
        return {IoStatus::gone, "the board was unplugged"};
    }
    emulator_->receive(bytes, now_s_);
    return {};
}

IoResult EmulatedTransport::read(std::vector<std::uint8_t>& out,
                                 std::chrono::milliseconds timeout) {
    if (!open_) {
        return {IoStatus::error, options_.name + " is not open"};
    }
    const auto refill = [this] {
        std::vector<std::uint8_t> more = emulator_->take_output();
        pending_.insert(pending_.end(), more.begin(), more.end());
    };
    refill();
    if (pending_.empty()) {
        const double deadline = now_s_ + std::chrono::duration<double>(timeout).count();
        const std::optional<double> next = emulator_->next_event_time();
        if (next && *next <= deadline) {
            now_s_ = std::max(now_s_, *next);
        } else {
            now_s_ = deadline;
        }
        emulator_->advance(now_s_);
        refill();
        if (pending_.empty()) {
            if (emulator_->disconnected()) {
                open_ = false;
                return {IoStatus::gone, "the board was unplugged"};
            }
            return {IoStatus::timeout, {}};
        }
    }
    const std::size_t n = std::min(options_.max_read, pending_.size());
    out.insert(out.end(), pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    return {};
}

std::chrono::steady_clock::time_point EmulatedTransport::now() const {
    return std::chrono::steady_clock::time_point{} +
           std::chrono::duration_cast<std::chrono::steady_clock::duration>(
               std::chrono::duration<double>(now_s_));
}

} // namespace triaxcal::rig::sim
