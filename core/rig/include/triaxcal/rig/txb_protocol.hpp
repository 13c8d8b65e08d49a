// The TXB/1 serial protocol of the MEMS board (FORMATS.md §5), as pure functions over bytes:
// the CRC, the frame encoder, an incremental frame decoder, the gap estimate and the parsing of
// command and reply lines. No I/O and no Qt here, so the board driver, the board emulator and
// the fuzz target (tests/fuzz/fuzz_txb_frames.cpp) share exactly one implementation, and the
// decoder can be tested with bytes split at any boundary.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/instruments.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::rig::txb {

inline constexpr std::uint8_t sync_0 = 0xA5;
inline constexpr std::uint8_t sync_1 = 0x5A;
inline constexpr std::uint8_t type_samples = 0x01;
inline constexpr std::size_t max_samples_per_frame = 64;
inline constexpr std::size_t header_size = 10; ///< sync 2, type 1, seq 2, tick 4, n 1
inline constexpr std::size_t crc_size = 2;
inline constexpr std::size_t max_frame_size = header_size + 6 * max_samples_per_frame + crc_size;
inline constexpr std::size_t max_reply_line = 256; ///< longer "lines" are not replies
inline constexpr int default_baud = 921600;

/// Bytes of a frame holding n samples.
constexpr std::size_t frame_size(std::size_t n) {
    return header_size + 6 * n + crc_size;
}

/// CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, no final xor
/// ("123456789" gives 0x29B1).
std::uint16_t crc16_ccitt_false(std::span<const std::uint8_t> bytes);

/// One decoded samples frame.
struct Frame {
    std::uint16_t seq = 0;
    std::uint32_t tick_us = 0;
    std::vector<std::int16_t> xyz; ///< 3·n values x, y, z
    std::size_t count() const { return xyz.size() / 3; }
};

/// Appends the bytes of one frame to `out`. `xyz` holds 3·n values with n in 1..64 (the caller's
/// contract; a frame outside it is not encodable and nothing is appended).
void append_frame(std::uint16_t seq, std::uint32_t tick_us, std::span<const std::int16_t> xyz,
                  std::vector<std::uint8_t>& out);

/// What the decoder did with the bytes it was given. Every byte fed ends up in exactly one of
/// frame_bytes, rejected_bytes, skipped_bytes, reply_bytes or is still buffered.
struct DecoderStats {
    std::size_t frames = 0;         ///< frames accepted
    std::size_t crc_errors = 0;     ///< frames with a valid header whose CRC failed (dropped)
    std::size_t bad_headers = 0;    ///< a sync word followed by an unknown type or n not in 1..64
    std::size_t resyncs = 0;        ///< runs of bytes skipped to find the next sync word
    std::size_t frame_bytes = 0;    ///< bytes of accepted frames
    std::size_t rejected_bytes = 0; ///< bytes of CRC-failed frames passed over whole
    std::size_t skipped_bytes = 0;  ///< bytes skipped while hunting for a sync word
    std::size_t reply_bytes = 0;    ///< bytes of reply lines taken out of the stream
};

/// Incremental decoder of the board's binary stream. State is kept between feeds, so a frame
/// split across reads decodes as if it came whole.
///
/// Resynchronisation: bytes that do not start a frame are skipped up to the next sync word; one
/// run of skipped bytes counts one resync. A frame whose CRC fails is dropped and counted; if a
/// valid frame header (or, when a reply is expected, a reply line) follows exactly where the
/// failed frame ends, its length is trusted and decoding continues there without a resync (a
/// corrupted payload loses that one frame only, and a sync pattern inside its payload cannot
/// start a false frame). Otherwise the search resumes one byte after the failed frame's sync
/// word, so a good frame hidden inside the span of a false or broken one is still found.
class FrameDecoder {
public:
    /// Decodes what it can; appends whole frames to `out`, keeps the rest for the next feed.
    void feed(std::span<const std::uint8_t> bytes, std::vector<Frame>& out);
    /// The stream ended: decides what was waiting for more bytes (a CRC-failed frame waiting to
    /// see what follows it is counted; a partial frame stays buffered, see buffered()).
    void finish(std::vector<Frame>& out);

    /// While set, a reply line ("OK …" or "ERR …" ending in '\n', printable ASCII) where a frame
    /// could start is taken out of the stream instead of being skipped as garbage: the STOP
    /// reply follows the last frame. One reply is taken, then this is cleared.
    void expect_reply(bool expect) { expect_reply_ = expect; }
    /// The reply line taken (without "\r\n"), once.
    std::optional<std::string> take_reply();

    const DecoderStats& stats() const { return stats_; }
    std::size_t buffered() const { return buffer_.size() - pos_; }
    void reset();

private:
    enum class Start { yes, no, need_more };
    void process(std::vector<Frame>& out, bool final);
    Start starts_frame_or_reply(std::size_t at, bool final) const;
    Start reply_at(std::size_t at, std::size_t* line_end, bool final) const;
    void skip(std::size_t count);
    void compact();

    std::vector<std::uint8_t> buffer_;
    std::size_t pos_ = 0;
    bool hunting_ = false;
    bool expect_reply_ = false;
    std::optional<std::string> reply_;
    DecoderStats stats_;
};

/// A seq jump turned into missing samples.
struct GapEstimate {
    std::size_t before_frame = 0; ///< index in `frames` of the first frame after the gap
    std::size_t lost_frames = 0;  ///< by the sequence numbers (mod 65536)
    std::size_t missing_samples = 0;
    bool from_ticks = false; ///< estimated from the board ticks (else lost_frames × neighbours' n)
};

/// The board's sample rate measured from its ticks: samples over microseconds summed over every
/// pair of consecutive frames (seq +1); `nominal_odr_hz` when there is no such pair.
double measured_rate_hz(const std::vector<MemsRecord::Frame>& frames, double nominal_odr_hz);

/// Every seq jump in `frames` (in arrival order) and how many samples it lost.
///
/// The estimate uses the ticks: samples between the first samples of the frames on either side
/// = Δtick × measured rate, less the earlier frame's n. Ticks stay exact when frames vary in
/// size and when more than 65536 frames were lost (the seq wraps, the tick does not for 71 min).
/// The measured rather than the nominal rate is used because a board's true ODR is off nominal
/// by up to ±2 %, which over a gap of a few 64-sample frames is already samples wrong. If the
/// ticks say fewer samples than frames lost (a board without a usable tick), the estimate falls
/// back to lost frames × the neighbouring frames' n.
std::vector<GapEstimate> estimate_gaps(const std::vector<MemsRecord::Frame>& frames,
                                       double nominal_odr_hz);

// ------------------------------------------------------------------------------- text lines

/// Takes one line (through '\n', which is removed with a '\r' before it) from the front of
/// `buffer`; nothing if there is no complete line yet.
std::optional<std::string> take_line(std::vector<std::uint8_t>& buffer);

struct Reply {
    bool ok = false;
    std::string text; ///< after "OK " or after "ERR <code> "
    int code = 0;     ///< ERR code
};

/// "OK …" or "ERR <code> <text>"; anything else is an error quoting the line.
Result<Reply> parse_reply(std::string_view line);

/// The text of an `OK TXB/1,<vendor>,<part>,<serial>,<firmware>` reply to *IDN?.
Result<MemsIdentity> parse_identity(std::string_view ok_text);

/// A finite number in an OK reply; `what` names the command in the error.
Result<double> parse_number(std::string_view text, std::string_view what);

/// A number as the board writes it: shortest form that reads back exactly ("6660", "0.5").
std::string format_number(double value);

/// A host command line: upper-cased name ("RANGE?", "ODR", "*IDN?") and its argument, if any.
struct Command {
    std::string name;
    std::string argument;
};
Command parse_command(std::string_view line);

} // namespace triaxcal::rig::txb
