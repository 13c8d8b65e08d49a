// TXB/1 frames and lines (FORMATS.md §5): pure code, see txb_protocol.hpp.
#include <triaxcal/rig/txb_protocol.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <utility>

namespace triaxcal::rig::txb {

namespace {

constexpr std::array<std::uint16_t, 256> make_crc_table() {
    std::array<std::uint16_t, 256> table{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t crc = i << 8;
        for (int b = 0; b < 8; ++b) {
            crc = (crc & 0x8000U) != 0 ? (crc << 1) ^ 0x1021U : crc << 1;
        }
        table[i] = static_cast<std::uint16_t>(crc & 0xFFFFU);
    }
    return table;
}

constexpr std::array<std::uint16_t, 256> crc_table = make_crc_table();

std::uint16_t read_u16(const std::uint8_t* p) {
    return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

std::uint32_t read_u32(const std::uint8_t* p) {
    return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
           (std::uint32_t{p[3]} << 24);
}

bool valid_header(const std::uint8_t* p) {
    return p[0] == sync_0 && p[1] == sync_1 && p[2] == type_samples && p[9] >= 1 &&
           p[9] <= max_samples_per_frame;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
        s.remove_suffix(1);
    }
    return s;
}

/// A line as it can be shown in a message: printable, at most 60 characters.
std::string quote(std::string_view line) {
    std::string q;
    for (char c : line.substr(0, 60)) {
        const auto u = static_cast<unsigned char>(c);
        q += (u >= 0x20 && u < 0x7F) ? c : '?';
    }
    if (line.size() > 60) {
        q += "…";
    }
    return "'" + q + "'";
}

} // namespace

std::uint16_t crc16_ccitt_false(std::span<const std::uint8_t> bytes) {
    std::uint16_t crc = 0xFFFF;
    for (std::uint8_t b : bytes) {
        crc = static_cast<std::uint16_t>((crc << 8) ^ crc_table[((crc >> 8) ^ b) & 0xFFU]);
    }
    return crc;
}

void append_frame(std::uint16_t seq, std::uint32_t tick_us, std::span<const std::int16_t> xyz,
                  std::vector<std::uint8_t>& out) {
    const std::size_t n = xyz.size() / 3;
    if (xyz.size() % 3 != 0 || n == 0 || n > max_samples_per_frame) {
        return;
    }
    const std::size_t start = out.size();
    out.push_back(sync_0);
    out.push_back(sync_1);
    out.push_back(type_samples);
    out.push_back(static_cast<std::uint8_t>(seq & 0xFFU));
    out.push_back(static_cast<std::uint8_t>(seq >> 8));
    for (int b = 0; b < 4; ++b) {
        out.push_back(static_cast<std::uint8_t>((tick_us >> (8 * b)) & 0xFFU));
    }
    out.push_back(static_cast<std::uint8_t>(n));
    for (std::int16_t v : xyz) {
        const auto u = static_cast<std::uint16_t>(v);
        out.push_back(static_cast<std::uint8_t>(u & 0xFFU));
        out.push_back(static_cast<std::uint8_t>(u >> 8));
    }
    const std::uint16_t crc =
        crc16_ccitt_false(std::span(out).subspan(start + 2, out.size() - start - 2));
    out.push_back(static_cast<std::uint8_t>(crc & 0xFFU));
    out.push_back(static_cast<std::uint8_t>(crc >> 8));
}

// ------------------------------------------------------------------------------- decoder

void FrameDecoder::feed(std::span<const std::uint8_t> bytes, std::vector<Frame>& out) {
    compact();
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
    process(out, false);
}

void FrameDecoder::finish(std::vector<Frame>& out) {
    process(out, true);
}

std::optional<std::string> FrameDecoder::take_reply() {
    return std::exchange(reply_, std::nullopt);
}

void FrameDecoder::reset() {
    *this = FrameDecoder();
}

void FrameDecoder::compact() {
    if (pos_ > 0) {
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos_));
        pos_ = 0;
    }
}

void FrameDecoder::skip(std::size_t count) {
    if (!hunting_) {
        hunting_ = true;
        ++stats_.resyncs;
    }
    stats_.skipped_bytes += count;
    pos_ += count;
}

FrameDecoder::Start FrameDecoder::reply_at(std::size_t at, std::size_t* line_end,
                                           bool final) const {
    const std::size_t avail = buffer_.size() - at;
    const std::uint8_t* p = buffer_.data() + at;
    // "OK" then end of line or a space, or "ERR ".
    std::size_t i = 0;
    if (avail >= 1 && p[0] == 'O') {
        if (avail < 3) {
            return (avail == 2 && p[1] != 'K') ? Start::no : (final ? Start::no : Start::need_more);
        }
        if (p[1] != 'K' || (p[2] != ' ' && p[2] != '\r' && p[2] != '\n')) {
            return Start::no;
        }
        i = 2;
    } else if (avail >= 1 && p[0] == 'E') {
        static constexpr std::string_view err = "ERR ";
        for (std::size_t k = 1; k < err.size(); ++k) {
            if (k >= avail) {
                return final ? Start::no : Start::need_more;
            }
            if (p[k] != err[k]) {
                return Start::no;
            }
        }
        i = err.size();
    } else {
        return Start::no;
    }
    for (; i < avail && i < max_reply_line; ++i) {
        const std::uint8_t c = p[i];
        if (c == '\n') {
            if (line_end != nullptr) {
                *line_end = at + i;
            }
            return Start::yes;
        }
        if (c == '\r') {
            if (i + 1 < avail && p[i + 1] != '\n') {
                return Start::no;
            }
            continue;
        }
        if (c < 0x20 || c >= 0x7F) {
            return Start::no;
        }
    }
    if (i >= max_reply_line) {
        return Start::no;
    }
    return final ? Start::no : Start::need_more;
}

FrameDecoder::Start FrameDecoder::starts_frame_or_reply(std::size_t at, bool final) const {
    if (at >= buffer_.size()) {
        return final ? Start::yes : Start::need_more; // nothing follows: the length stands
    }
    const std::size_t avail = buffer_.size() - at;
    if (buffer_[at] == sync_0) {
        if (avail < header_size) {
            if (avail >= 2 && buffer_[at + 1] != sync_1) {
                return Start::no;
            }
            return final ? Start::no : Start::need_more;
        }
        return valid_header(buffer_.data() + at) ? Start::yes : Start::no;
    }
    if (expect_reply_) {
        return reply_at(at, nullptr, final);
    }
    return Start::no;
}

void FrameDecoder::process(std::vector<Frame>& out, bool final) {
    while (pos_ < buffer_.size()) {
        const std::size_t avail = buffer_.size() - pos_;
        const std::uint8_t* p = buffer_.data() + pos_;
        if (expect_reply_ && (p[0] == 'O' || p[0] == 'E')) {
            std::size_t line_end = 0;
            const Start r = reply_at(pos_, &line_end, final);
            if (r == Start::need_more) {
                return;
            }
            if (r == Start::yes) {
                reply_ = std::string(reinterpret_cast<const char*>(p), line_end - pos_);
                if (!reply_->empty() && reply_->back() == '\r') {
                    reply_->pop_back();
                }
                stats_.reply_bytes += line_end + 1 - pos_;
                pos_ = line_end + 1;
                hunting_ = false;
                expect_reply_ = false;
                continue;
            }
        }
        if (p[0] != sync_0) {
            // Hunt: skip to the next byte that could start a frame (or a reply).
            std::size_t next = pos_ + 1;
            while (next < buffer_.size() && buffer_[next] != sync_0 &&
                   !(expect_reply_ && (buffer_[next] == 'O' || buffer_[next] == 'E'))) {
                ++next;
            }
            skip(next - pos_);
            continue;
        }
        if (avail < 2) {
            return;
        }
        if (p[1] != sync_1) {
            skip(1);
            continue;
        }
        if (avail < header_size) {
            return;
        }
        if (!valid_header(p)) {
            ++stats_.bad_headers;
            skip(1);
            continue;
        }
        const std::size_t n = p[9];
        const std::size_t size = frame_size(n);
        if (avail < size) {
            return;
        }
        const std::uint16_t crc = crc16_ccitt_false(std::span(p + 2, size - 2 - crc_size));
        if (crc == read_u16(p + size - crc_size)) {
            Frame frame;
            frame.seq = read_u16(p + 3);
            frame.tick_us = read_u32(p + 5);
            frame.xyz.resize(3 * n);
            for (std::size_t i = 0; i < 3 * n; ++i) {
                frame.xyz[i] = static_cast<std::int16_t>(read_u16(p + header_size + 2 * i));
            }
            out.push_back(std::move(frame));
            ++stats_.frames;
            stats_.frame_bytes += size;
            pos_ += size;
            hunting_ = false;
            continue;
        }
        const Start next = starts_frame_or_reply(pos_ + size, final);
        if (next == Start::need_more) {
            return; // decided when the bytes after this frame arrive
        }
        ++stats_.crc_errors;
        if (next == Start::yes) {
            stats_.rejected_bytes += size;
            pos_ += size;
            hunting_ = false;
        } else {
            skip(1);
        }
    }
}

// ------------------------------------------------------------------------------------ gaps

namespace {

bool consecutive(const MemsRecord::Frame& a, const MemsRecord::Frame& b) {
    return static_cast<std::uint16_t>(b.seq - a.seq) == 1;
}

} // namespace

double measured_rate_hz(const std::vector<MemsRecord::Frame>& frames, double nominal_odr_hz) {
    double samples = 0.0;
    double micros = 0.0;
    for (std::size_t i = 1; i < frames.size(); ++i) {
        const std::uint32_t dt = frames[i].tick_us - frames[i - 1].tick_us;
        if (consecutive(frames[i - 1], frames[i]) && dt > 0 && dt < (1U << 31)) {
            samples += frames[i - 1].count;
            micros += dt;
        }
    }
    return micros > 0.0 ? samples * 1e6 / micros : nominal_odr_hz;
}

std::vector<GapEstimate> estimate_gaps(const std::vector<MemsRecord::Frame>& frames,
                                       double nominal_odr_hz) {
    std::vector<GapEstimate> gaps;
    const double rate = measured_rate_hz(frames, nominal_odr_hz);
    for (std::size_t i = 1; i < frames.size(); ++i) {
        const MemsRecord::Frame& a = frames[i - 1];
        const MemsRecord::Frame& b = frames[i];
        if (consecutive(a, b)) {
            continue;
        }
        GapEstimate g;
        g.before_frame = i;
        g.lost_frames = static_cast<std::uint16_t>(b.seq - a.seq - 1U);
        const std::uint32_t dt = b.tick_us - a.tick_us;
        const double by_ticks = std::round(static_cast<double>(dt) * rate / 1e6) - a.count;
        if (dt < (1U << 31) && std::isfinite(by_ticks) &&
            by_ticks >= static_cast<double>(g.lost_frames)) {
            g.missing_samples = static_cast<std::size_t>(by_ticks);
            g.from_ticks = true;
        } else {
            const std::size_t n = (std::size_t{a.count} + b.count + 1) / 2;
            g.missing_samples = g.lost_frames * n;
        }
        gaps.push_back(g);
    }
    return gaps;
}

// ------------------------------------------------------------------------------- text lines

std::optional<std::string> take_line(std::vector<std::uint8_t>& buffer) {
    const auto nl = std::find(buffer.begin(), buffer.end(), std::uint8_t{'\n'});
    if (nl == buffer.end()) {
        return std::nullopt;
    }
    std::string line(buffer.begin(), nl);
    buffer.erase(buffer.begin(), nl + 1);
    if (!line.empty() && line.back() == '\r') {
        line.pop_back();
    }
    return line;
}

Result<Reply> parse_reply(std::string_view line) {
    if (!line.empty() && line.back() == '\r') {
        line.remove_suffix(1);
    }
    Reply reply;
    if (line == "OK") {
        reply.ok = true;
        return reply;
    }
    if (line.starts_with("OK ")) {
        reply.ok = true;
        reply.text = std::string(trim(line.substr(3)));
        return reply;
    }
    if (line.starts_with("ERR ")) {
        std::string_view rest = trim(line.substr(4));
        const auto* begin = rest.data();
        const auto* end = rest.data() + rest.size();
        const auto [ptr, ec] = std::from_chars(begin, end, reply.code);
        if (ec == std::errc() && (ptr == end || *ptr == ' ')) {
            reply.text = std::string(trim(std::string_view(ptr, end)));
            return reply;
        }
    }
    return make_error("the board replied " + quote(line) +
                      ", which is neither 'OK …' nor 'ERR <code> <text>' (FORMATS.md §5); "
                      "check the baud rate and that the port is a TXB/1 board");
}

Result<MemsIdentity> parse_identity(std::string_view ok_text) {
    std::vector<std::string_view> fields;
    std::string_view rest = ok_text;
    while (true) {
        const auto comma = rest.find(',');
        fields.push_back(trim(rest.substr(0, comma)));
        if (comma == std::string_view::npos) {
            break;
        }
        rest.remove_prefix(comma + 1);
    }
    if (fields.size() != 5 || fields[0] != "TXB/1") {
        return make_error("*IDN? reply " + quote(ok_text) +
                          " is not 'TXB/1,<vendor>,<sensor part>,<serial>,<firmware>'; the device "
                          "does not speak TXB/1 (FORMATS.md §5)");
    }
    return MemsIdentity{std::string(fields[1]), std::string(fields[2]), std::string(fields[3]),
                        std::string(fields[4])};
}

Result<double> parse_number(std::string_view text, std::string_view what) {
    const std::string_view t = trim(text);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) {
        return make_error(std::string(what) + ": the board replied 'OK " + std::string(t) +
                          "', expected 'OK <number>'");
    }
    return v;
}

std::string format_number(double value) {
    std::array<char, 64> buf{};
    const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
    return ec == std::errc() ? std::string(buf.data(), ptr) : std::string("nan");
}

Command parse_command(std::string_view line) {
    const std::string_view t = trim(line);
    const auto space = t.find(' ');
    Command c;
    c.name = std::string(t.substr(0, space));
    for (char& ch : c.name) {
        ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    }
    if (space != std::string_view::npos) {
        c.argument = std::string(trim(t.substr(space + 1)));
    }
    return c;
}

} // namespace triaxcal::rig::txb
