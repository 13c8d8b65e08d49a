// The TXB/1 MEMS board driver (serial_mems_board.hpp).
#include <triaxcal/rig/serial_mems_board.hpp>
#include <triaxcal/rig/txb_protocol.hpp>

#include <QLoggingCategory>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <utility>

namespace triaxcal::rig {

namespace {

Q_LOGGING_CATEGORY(lc_serial_board, "triaxcal.rig.serial")

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

std::string seconds_text(Clock::duration d) {
    std::array<char, 32> buf{};
    const double s = std::chrono::duration<double>(d).count();
    const auto [ptr, ec] =
        std::to_chars(buf.data(), buf.data() + buf.size(), s, std::chars_format::fixed, 2);
    return ec == std::errc() ? std::string(buf.data(), ptr) + " s" : std::string("? s");
}

std::span<const std::uint8_t> as_bytes(std::string_view s) {
    return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

milliseconds left_until(Clock::time_point deadline, Clock::time_point now, milliseconds cap) {
    // Rounded up: a wait of 0 ms before the deadline would never reach it on a virtual clock.
    const auto left = std::chrono::ceil<milliseconds>(deadline - now);
    return std::clamp(left, milliseconds(0), cap);
}

/// Appends decoded frames to the record, keeping the running count of samples accounted for
/// (received, plus lost by the seq jumps × the previous frame's n) that ends the record.
struct RecordBuilder {
    MemsRecord& record;
    std::size_t accounted = 0;
    std::vector<txb::Frame> pending;

    void take() {
        for (const txb::Frame& f : pending) {
            if (!record.frames.empty()) {
                const MemsRecord::Frame& prev = record.frames.back();
                const auto lost = static_cast<std::uint16_t>(f.seq - prev.seq - 1U);
                accounted += std::size_t{lost} * prev.count;
            }
            record.frames.push_back(
                {record.sample_count(), f.seq, f.tick_us, static_cast<std::uint8_t>(f.count())});
            record.samples.insert(record.samples.end(), f.xyz.begin(), f.xyz.end());
            accounted += f.count();
        }
        pending.clear();
    }
};

} // namespace

SerialMemsBoard::SerialMemsBoard(std::unique_ptr<ByteTransport> transport,
                                 SerialBoardTimeouts timeouts)
    : transport_(std::move(transport)), timeouts_(timeouts) {}

SerialMemsBoard::~SerialMemsBoard() = default;

bool SerialMemsBoard::is_open() const {
    return transport_->is_open();
}

std::string SerialMemsBoard::where() const {
    return "MEMS board on " + transport_->name();
}

Error SerialMemsBoard::port_gone(const std::string& doing, const std::string& why) {
    transport_->close();
    synced_ = false;
    identity_.reset();
    settings_.reset();
    return make_error(where() + ": the port disappeared " + doing + " (" + why +
                      "); reconnect the board and try again");
}

Result<bool> SerialMemsBoard::ensure_open() {
    if (!transport_->is_open()) {
        synced_ = false;
        identity_.reset();
        settings_.reset();
        input_.clear();
        if (auto opened = transport_->open(); !opened) {
            return opened.error();
        }
    }
    if (!synced_) {
        // The board may still be streaming (a host that died mid-record): STOP, and read through
        // its frames to the reply, which says it listens to commands again.
        return stop_stream(timeouts_.reply);
    }
    return true;
}

Result<bool> SerialMemsBoard::stop_stream(milliseconds timeout) {
    input_.clear();
    if (const IoResult w = transport_->write(as_bytes("STOP\n"), timeout);
        w.status != IoStatus::ok) {
        if (w.status == IoStatus::gone) {
            return port_gone("while sending STOP", w.message);
        }
        return make_error(where() + ": cannot send STOP (" + w.message + ")");
    }
    txb::FrameDecoder decoder;
    decoder.expect_reply(true);
    std::vector<txb::Frame> discarded;
    std::vector<std::uint8_t> bytes;
    const auto deadline = transport_->now() + timeout;
    while (true) {
        bytes.clear();
        const IoResult r =
            transport_->read(bytes, left_until(deadline, transport_->now(), timeouts_.poll));
        decoder.feed(bytes, discarded);
        discarded.clear();
        while (const auto line = decoder.take_reply()) {
            // Only "OK <frames>" (or an ERR) answers STOP; a stale "OK" is the reply to a START
            // whose host went away before reading it. Look on for the real one.
            const auto reply = txb::parse_reply(*line);
            if (reply && (!reply->ok || txb::parse_number(reply->text, "STOP").ok())) {
                synced_ = true;
                return true;
            }
            decoder.expect_reply(true);
            decoder.feed({}, discarded);
            discarded.clear();
        }
        if (r.status == IoStatus::gone) {
            return port_gone("while waiting for the reply to STOP", r.message);
        }
        if (r.status == IoStatus::error) {
            return make_error(where() + ": " + r.message);
        }
        if (transport_->now() >= deadline) {
            return make_error(where() + ": no reply to STOP within " +
                              std::to_string(timeout.count()) +
                              " ms; is the board connected and powered, and is the baud rate "
                              "right?");
        }
    }
}

Result<std::string> SerialMemsBoard::wait_reply(std::string_view what) {
    const auto deadline = transport_->now() + timeouts_.reply;
    while (true) {
        if (auto line = txb::take_line(input_)) {
            auto reply = txb::parse_reply(*line);
            if (!reply) {
                synced_ = false;
                return make_error(where() + ", " + std::string(what) + ": " +
                                  reply.error().message);
            }
            if (!reply->ok) {
                return make_error(where() + " refused " + std::string(what) + ": ERR " +
                                  std::to_string(reply->code) + " " + reply->text);
            }
            return reply->text;
        }
        if (input_.size() > txb::max_reply_line) {
            synced_ = false;
            return make_error(where() + ": " + std::to_string(input_.size()) +
                              " bytes without a line end in reply to " + std::string(what) +
                              "; is the baud rate right?");
        }
        const auto now = transport_->now();
        if (now >= deadline) {
            synced_ = false;
            return make_error(where() + ": no reply to " + std::string(what) + " within " +
                              std::to_string(timeouts_.reply.count()) + " ms");
        }
        const IoResult r = transport_->read(input_, left_until(deadline, now, timeouts_.poll));
        if (r.status == IoStatus::gone) {
            return port_gone("while waiting for the reply to " + std::string(what), r.message);
        }
        if (r.status == IoStatus::error) {
            return make_error(where() + ": " + r.message);
        }
    }
}

Result<std::string> SerialMemsBoard::command(std::string_view line) {
    if (auto open = ensure_open(); !open) {
        return open.error();
    }
    input_.clear();
    const std::string text = std::string(line) + "\n";
    if (const IoResult w = transport_->write(as_bytes(text), timeouts_.reply);
        w.status != IoStatus::ok) {
        if (w.status == IoStatus::gone) {
            return port_gone("while sending " + std::string(line), w.message);
        }
        return make_error(where() + ": cannot send " + std::string(line) + " (" + w.message + ")");
    }
    return wait_reply(line);
}

Result<MemsIdentity> SerialMemsBoard::identity() {
    auto text = command("*IDN?");
    if (!text) {
        return text.error();
    }
    auto id = txb::parse_identity(*text);
    if (!id) {
        return make_error(where() + ": " + id.error().message);
    }
    identity_ = *id;
    return *id;
}

MemsCapabilities SerialMemsBoard::capabilities() const {
    MemsCapabilities c;
    if (settings_) {
        c.ranges_g = {settings_->range_g};
        c.odrs_hz = {settings_->odr_hz};
    }
    return c;
}

Result<MemsSettings> SerialMemsBoard::query_settings() {
    MemsSettings s;
    const std::pair<const char*, double*> queries[] = {
        {"RANGE?", &s.range_g}, {"ODR?", &s.odr_hz}, {"SCALE?", &s.lsb_per_g}};
    for (const auto& [query, field] : queries) {
        auto text = command(query);
        if (!text) {
            return text.error();
        }
        auto v = txb::parse_number(*text, query);
        if (!v) {
            return make_error(where() + ", " + v.error().message);
        }
        *field = *v;
    }
    if (!(s.odr_hz > 0.0) || !(s.lsb_per_g > 0.0) || !(s.range_g > 0.0)) {
        return make_error(where() + " reports range " + txb::format_number(s.range_g) + " g, ODR " +
                          txb::format_number(s.odr_hz) + " Hz, scale " +
                          txb::format_number(s.lsb_per_g) +
                          " LSB/g; all must be positive to record");
    }
    settings_ = s;
    return s;
}

Result<MemsSettings> SerialMemsBoard::settings() {
    return query_settings();
}

Result<double> SerialMemsBoard::set_range(double range_g) {
    if (!std::isfinite(range_g) || range_g <= 0.0) {
        return make_error(where() + ": range " + txb::format_number(range_g) +
                          " g is not a full scale; give a positive number of g");
    }
    auto text = command("RANGE " + txb::format_number(range_g));
    settings_.reset(); // the scale follows the range
    if (!text) {
        return text.error();
    }
    auto v = txb::parse_number(*text, "RANGE");
    if (!v) {
        return make_error(where() + ", " + v.error().message);
    }
    return *v;
}

Result<double> SerialMemsBoard::set_odr(double odr_hz) {
    if (!std::isfinite(odr_hz) || odr_hz <= 0.0) {
        return make_error(where() + ": ODR " + txb::format_number(odr_hz) +
                          " Hz is not a data rate; give a positive number of Hz");
    }
    auto text = command("ODR " + txb::format_number(odr_hz));
    settings_.reset();
    if (!text) {
        return text.error();
    }
    auto v = txb::parse_number(*text, "ODR");
    if (!v) {
        return make_error(where() + ", " + v.error().message);
    }
    return *v;
}

Result<MemsIdentity> SerialMemsBoard::reconnect() {
    transport_->close();
    synced_ = false;
    auto id = identity();
    if (!id) {
        return id.error();
    }
    if (auto s = query_settings(); !s) {
        return s.error();
    }
    return id;
}

Result<MemsRecord> SerialMemsBoard::record(double seconds, std::stop_token stop) {
    if (!std::isfinite(seconds) || seconds <= 0.0) {
        return make_error(where() + ": a record of " + txb::format_number(seconds) +
                          " s is not possible; give a positive duration");
    }
    if (!identity_) {
        if (auto id = identity(); !id) {
            return id.error();
        }
    }
    const auto settings = settings_ ? Result<MemsSettings>(*settings_) : query_settings();
    if (!settings) {
        return settings.error();
    }
    MemsRecord rec;
    rec.identity = *identity_;
    rec.settings = *settings;
    if (stop.stop_requested()) {
        rec.cancelled = true;
        return rec;
    }
    const auto target = static_cast<std::size_t>(std::ceil(seconds * settings->odr_hz));

    auto started = command("START");
    if (!started) {
        return started.error();
    }
    synced_ = false; // streaming now

    txb::FrameDecoder decoder;
    RecordBuilder builder{rec, 0, {}};
    decoder.feed(input_, builder.pending);
    input_.clear();
    builder.take();

    const auto start = transport_->now();
    auto last_frame = start;
    bool open = true;
    std::vector<std::uint8_t> bytes;
    while (true) {
        if (stop.stop_requested()) {
            rec.cancelled = true;
            break;
        }
        if (builder.accounted >= target) {
            break;
        }
        bytes.clear();
        const IoResult r = transport_->read(bytes, timeouts_.poll);
        decoder.feed(bytes, builder.pending);
        if (!builder.pending.empty()) {
            last_frame = transport_->now();
        }
        builder.take();
        const auto now = transport_->now();
        if (r.status == IoStatus::gone) {
            rec.fault =
                port_gone("after " + seconds_text(now - start) + " of recording", r.message);
            rec.fault->message +=
                "; the " + std::to_string(rec.sample_count()) + " samples received before are kept";
            open = false;
            break;
        }
        if (r.status == IoStatus::error) {
            rec.fault =
                make_error(where() + ": " + r.message + " after " + seconds_text(now - start) +
                           " of recording; the " + std::to_string(rec.sample_count()) +
                           " samples received before are kept");
            break;
        }
        if (now - last_frame >= timeouts_.silence) {
            const std::string silent = seconds_text(now - last_frame);
            rec.fault = make_error(
                where() + ": " +
                (rec.frames.empty() ? "no frame at all in the " + silent + " after START"
                                    : "no frame for " + silent + " after " +
                                          seconds_text(last_frame - start) + " of recording") +
                " (is the board still connected and powered?); the " +
                std::to_string(rec.sample_count()) + " samples received before are kept");
            break;
        }
    }

    // STOP, and keep the frames that were on their way.
    std::optional<std::uint64_t> frames_sent;
    if (open) {
        const milliseconds wait =
            (rec.cancelled || rec.fault) ? timeouts_.cancel_reply : timeouts_.reply;
        const IoResult w = transport_->write(as_bytes("STOP\n"), wait);
        if (w.status == IoStatus::gone && !rec.fault) {
            rec.fault = port_gone("while sending STOP", w.message);
            open = false;
        }
        decoder.expect_reply(true);
        const auto deadline = transport_->now() + wait;
        while (open && w.status == IoStatus::ok) {
            bytes.clear();
            const IoResult r =
                transport_->read(bytes, left_until(deadline, transport_->now(), timeouts_.poll));
            decoder.feed(bytes, builder.pending);
            builder.take();
            if (const auto line = decoder.take_reply()) {
                synced_ = true;
                if (const auto reply = txb::parse_reply(*line); reply && reply->ok) {
                    if (const auto n = txb::parse_number(reply->text, "STOP");
                        n && *n >= 0.0 && std::floor(*n) == *n) {
                        frames_sent = static_cast<std::uint64_t>(*n);
                    }
                }
                break;
            }
            if (r.status == IoStatus::gone) {
                if (!rec.fault) {
                    rec.fault = port_gone("while waiting for the reply to STOP", r.message);
                }
                break;
            }
            if (r.status != IoStatus::ok && r.status != IoStatus::timeout) {
                break;
            }
            if (transport_->now() >= deadline) {
                if (rec.fault) {
                    break; // a silent board does not answer STOP either
                }
                qCWarning(lc_serial_board, "%s: no reply to STOP within %lld ms", where().c_str(),
                          static_cast<long long>(wait.count()));
                break;
            }
        }
    }
    decoder.finish(builder.pending);
    builder.take();

    rec.crc_errors = decoder.stats().crc_errors;
    rec.resyncs = decoder.stats().resyncs;
    std::size_t accounted_frames = rec.frames.size();
    for (const txb::GapEstimate& g : txb::estimate_gaps(rec.frames, settings->odr_hz)) {
        rec.gaps.push_back({rec.frames[g.before_frame].first_sample, g.missing_samples});
        accounted_frames += g.lost_frames;
    }
    // Frames the board sent after the last one that arrived (or before the first) leave no seq
    // jump; the STOP reply's count reveals them.
    if (frames_sent && *frames_sent > accounted_frames && !rec.frames.empty()) {
        const std::uint64_t lost = *frames_sent - accounted_frames;
        rec.gaps.push_back(
            {rec.sample_count(), static_cast<std::size_t>(lost) * rec.frames.back().count});
    }
    return rec;
}

std::unique_ptr<MemsBoard> make_serial_mems_board(const SerialBoardSettings& settings) {
    return std::make_unique<SerialMemsBoard>(
        make_serial_transport(SerialPortSettings{settings.port, settings.baud}), settings.timeouts);
}

std::unique_ptr<MemsBoard> make_serial_mems_board(std::unique_ptr<ByteTransport> transport,
                                                  SerialBoardTimeouts timeouts) {
    return std::make_unique<SerialMemsBoard>(std::move(transport), timeouts);
}

} // namespace triaxcal::rig
