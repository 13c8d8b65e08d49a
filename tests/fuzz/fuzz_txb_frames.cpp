// libFuzzer target for the TXB/1 frame decoder (FORMATS.md §5, txb_protocol.hpp).
//
// Input: byte 0 chooses whether a reply line is expected, byte 1 seeds the chunk sizes; the
// rest is the stream. The decoder is fed in chunks of 1..64 bytes and, separately, whole; the
// invariants:
//  - chunking never changes the result (frames, counters, reply, what stays buffered);
//  - every byte is accounted for exactly once (frame, rejected frame, skipped, reply, buffered);
//  - every frame it returns is well formed (1..64 samples), re-encodes to bytes whose CRC is
//    valid, and those bytes occur in the input in the order the frames came, without overlap
//    (no frame with a bad CRC is ever accepted, none is invented);
//  - a reply line, if one is taken, is "OK…"/"ERR …" text that occurs in the input.
#include "fuzz_check.hpp"

#include <triaxcal/rig/txb_protocol.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using triaxcal::rig::txb::DecoderStats;
using triaxcal::rig::txb::Frame;
using triaxcal::rig::txb::FrameDecoder;

bool same_stats(const DecoderStats& a, const DecoderStats& b) {
    return a.frames == b.frames && a.crc_errors == b.crc_errors && a.bad_headers == b.bad_headers &&
           a.resyncs == b.resyncs && a.frame_bytes == b.frame_bytes &&
           a.rejected_bytes == b.rejected_bytes && a.skipped_bytes == b.skipped_bytes &&
           a.reply_bytes == b.reply_bytes;
}

struct Run {
    std::vector<Frame> frames;
    DecoderStats stats;
    std::size_t buffered = 0;
    std::vector<std::string> replies;
};

Run decode(const std::uint8_t* data, std::size_t size, bool reply, std::uint32_t seed) {
    FrameDecoder d;
    d.expect_reply(reply);
    Run r;
    std::size_t i = 0;
    while (i < size) {
        std::size_t chunk = size - i;
        if (seed != 0) {
            seed = seed * 1103515245U + 12345U;
            chunk = std::min<std::size_t>(chunk, 1 + (seed >> 16) % 64);
        }
        d.feed({data + i, chunk}, r.frames);
        i += chunk;
        if (auto line = d.take_reply()) {
            r.replies.push_back(*line);
        }
    }
    d.finish(r.frames);
    if (auto line = d.take_reply()) {
        r.replies.push_back(*line);
    }
    r.stats = d.stats();
    r.buffered = d.buffered();
    return r;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2) {
        return 0;
    }
    const bool reply = (data[0] & 1) != 0;
    const std::uint32_t seed = data[1] | 0x100U;
    const std::uint8_t* stream = data + 2;
    const std::size_t n = size - 2;

    const Run whole = decode(stream, n, reply, 0);
    const Run chunked = decode(stream, n, reply, seed);

    FUZZ_CHECK(same_stats(whole.stats, chunked.stats), "stats depend on chunking");
    FUZZ_CHECK(whole.buffered == chunked.buffered, "buffered bytes depend on chunking");
    FUZZ_CHECK(whole.replies == chunked.replies, "replies depend on chunking");
    FUZZ_CHECK(whole.frames.size() == chunked.frames.size(), "frame count depends on chunking");
    for (std::size_t k = 0; k < whole.frames.size(); ++k) {
        FUZZ_CHECK(whole.frames[k].seq == chunked.frames[k].seq &&
                       whole.frames[k].tick_us == chunked.frames[k].tick_us &&
                       whole.frames[k].xyz == chunked.frames[k].xyz,
                   "frames depend on chunking");
    }

    const DecoderStats& s = whole.stats;
    FUZZ_CHECK(s.frames == whole.frames.size(), "frames counter");
    FUZZ_CHECK(
        s.frame_bytes + s.rejected_bytes + s.skipped_bytes + s.reply_bytes + whole.buffered == n,
        "bytes not accounted for exactly once");
    FUZZ_CHECK(whole.replies.size() <= 1 && (reply || whole.replies.empty()), "unexpected reply");

    // Each frame re-encodes to bytes found in the input, in order, not overlapping.
    std::size_t from = 0;
    std::size_t frame_bytes = 0;
    for (const Frame& f : whole.frames) {
        FUZZ_CHECK(f.count() >= 1 && f.count() <= 64 && f.xyz.size() == 3 * f.count(),
                   "frame size");
        std::vector<std::uint8_t> enc;
        triaxcal::rig::txb::append_frame(f.seq, f.tick_us, f.xyz, enc);
        FUZZ_CHECK(enc.size() == triaxcal::rig::txb::frame_size(f.count()), "encoding");
        // The encoding carries a valid CRC: finding it verbatim proves the input's CRC was.
        const auto* at = std::search(stream + from, stream + n, enc.begin(), enc.end());
        FUZZ_CHECK(at != stream + n, "a frame that is not in the input");
        from = static_cast<std::size_t>(at - stream) + enc.size();
        frame_bytes += enc.size();
    }
    FUZZ_CHECK(frame_bytes == s.frame_bytes, "frame bytes");
    for (const std::string& line : whole.replies) {
        FUZZ_CHECK(line.rfind("OK", 0) == 0 || line.rfind("ERR ", 0) == 0, "reply text");
        const auto* at = std::search(stream, stream + n, line.begin(), line.end());
        FUZZ_CHECK(at != stream + n, "a reply that is not in the input");
    }
    return 0;
}
