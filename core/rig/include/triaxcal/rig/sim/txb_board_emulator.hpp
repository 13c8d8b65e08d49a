// A TXB/1 MEMS board in software (FORMATS.md §5): the firmware's behaviour as a library class,
// so the same board serves the triaxcal-txb-emulator program (real time, on one end of a pty
// pair) and in-process tests (virtual time, through EmulatedTransport below).
//
// TxbBoardEmulator consumes command bytes and produces reply bytes and, while started, frames
// of samples from a MemsSampleStream at the stream's true rate: frame i of a session is due
// when its last sample is taken, (i + 1)·n / odr_true after START. It can commit the faults a
// reader must survive, each at exact frame indices so the expected counts are known: frames
// lost on the link (dropped: seq advances, nothing written), frames with a wrong CRC, garbage
// between frames (random bytes that never contain 0xA5, so they hold no false sync word), a
// stall (silent for good) and a disconnect at a given time after START. Every frame it makes
// is reported to a FrameSink with its fate, and the log counts what it did.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/byte_transport.hpp>
#include <triaxcal/rig/sim/mems_stream.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace triaxcal::rig::sim {

/// Faults by frame index: 0 is the first frame after each START.
struct TxbFaults {
    std::vector<std::uint64_t> drop;    ///< lost on the link: seq advances, nothing is written
    std::uint64_t drop_every = 0;       ///< also every k-th frame (indices k-1, 2k-1, …)
    std::vector<std::uint64_t> corrupt; ///< written with a wrong CRC (dropped wins over corrupt)
    std::uint64_t corrupt_every = 0;
    std::vector<std::uint64_t> garbage_before; ///< garbage written just before these frames
    std::uint64_t garbage_every = 0;
    std::size_t garbage_bytes = 16;
    std::optional<double> stall_at_s;      ///< s after START: silent for good (no frame, no reply)
    std::optional<double> disconnect_at_s; ///< s after START: the board vanishes
    bool refuse_start = false;             ///< START gets "ERR 3 sensor not ready"
    bool mute = false;                     ///< answers nothing at all (wrong port or baud rate)
};

struct TxbEmulatorOptions {
    std::size_t frame_samples = 32; ///< n of every frame, 1..64
    std::uint16_t first_seq = 0;    ///< seq of the first frame (then +1 per frame, for good)
    std::uint64_t seed = 1;         ///< garbage bytes
    TxbFaults faults;
    /// RANGE <g> and ODR <hz> go to these (e.g. the simulated rig's MEMS board, which the
    /// stream follows); each returns the value actually set. Without them the board has one
    /// setting, the stream's, and replies with it.
    std::function<Result<double>(double)> set_range;
    std::function<Result<double>(double)> set_odr;
};

enum class FrameFate { intact, corrupted, dropped };

/// What the board did, over its whole life (every START to STOP session).
struct TxbEmulatorLog {
    std::uint64_t frames_generated = 0; ///< frames made (the STOP reply counts these)
    std::uint64_t frames_intact = 0;    ///< written with a good CRC
    std::uint64_t frames_corrupted = 0; ///< written with a wrong CRC
    std::uint64_t frames_dropped = 0;   ///< never written
    std::uint64_t samples_generated = 0;
    std::uint64_t samples_intact = 0;
    std::uint64_t samples_lost = 0; ///< in corrupted and dropped frames
    std::uint64_t lost_runs = 0;    ///< runs of consecutive frames not written intact
    std::uint64_t garbage_insertions = 0;
    std::uint64_t garbage_bytes = 0;
    std::uint64_t starts = 0;
    std::uint64_t stops = 0;
    std::uint64_t commands = 0;         ///< command lines received
    std::uint64_t ignored_commands = 0; ///< received while streaming (only STOP is heard then)
    bool stalled = false;               ///< it stalled (at least once)
    bool disconnected = false;          ///< it disconnected (at least once)
};

class TxbBoardEmulator {
public:
    using FrameSink = std::function<void(FrameFate fate, std::uint16_t seq, std::uint32_t tick_us,
                                         std::span<const std::int16_t> xyz)>;

    explicit TxbBoardEmulator(std::unique_ptr<MemsSampleStream> stream,
                              TxbEmulatorOptions options = {});

    void set_frame_sink(FrameSink sink) { sink_ = std::move(sink); }

    /// Command bytes from the host at time `now_s` (the frames due before are made first).
    void receive(std::span<const std::uint8_t> bytes, double now_s);
    /// Makes every frame due by `now_s`, and applies a stall or disconnect that is due.
    void advance(double now_s);
    /// The bytes to send to the host, in order; the emulator's buffer is emptied.
    std::vector<std::uint8_t> take_output();
    /// When something next happens by itself: the next frame, a stall or a disconnect.
    std::optional<double> next_event_time() const;

    bool streaming() const { return streaming_; }
    bool stalled() const { return stalled_; }
    bool disconnected() const { return gone_; }
    /// Plugged in again after a disconnect: powered up, not streaming, the faults' times
    /// count from the next START again.
    void replug();

    /// New faults from now on (e.g. none, once a test has seen the board vanish). Call it from
    /// the thread that uses the emulator, or while nothing does.
    void set_faults(TxbFaults faults) { options_.faults = std::move(faults); }

    const TxbEmulatorLog& log() const { return log_; }
    MemsStreamInfo info() const { return info_; }

private:
    void handle_line(const std::string& line, double now_s);
    void reply(const std::string& text);
    void make_frame();
    bool is_fault(const std::vector<std::uint64_t>& list, std::uint64_t every,
                  std::uint64_t index) const;
    double frame_due(std::uint64_t index) const;

    std::unique_ptr<MemsSampleStream> stream_;
    TxbEmulatorOptions options_;
    MemsStreamInfo info_;
    double odr_true_hz_ = 0.0;
    FrameSink sink_;
    std::vector<std::uint8_t> line_;
    std::vector<std::uint8_t> output_;
    std::vector<std::int16_t> samples_;
    bool streaming_ = false;
    bool stalled_ = false;
    bool gone_ = false;
    double start_s_ = 0.0;
    std::uint64_t session_frames_ = 0;
    bool last_lost_ = false; ///< the previous frame of this session was not written intact
    std::uint16_t seq_ = 0;
    std::uint64_t rng_ = 0;
    TxbEmulatorLog log_;
};

// ------------------------------------------------------------------------- a clean signal

struct SineStreamOptions {
    MemsIdentity identity{"TriaxCal", "SINE-EMU", "000001", "emu-1"};
    MemsSettings settings{2.0, 6660.0, 16384.0}; ///< ±2 g, 6660 Hz nominal, 16384 LSB/g
    double odr_true_hz = 0.0;                    ///< 0: the nominal rate
    double frequency_hz = 80.0;
    std::array<double, 3> amplitude_lsb{2000.0, 800.0, 8000.0}; ///< peak, x y z
    std::array<double, 3> phase_rad{0.3, -1.1, 0.0};
    std::array<double, 3> offset_lsb{12.0, -30.0, 50.0};
    std::uint64_t first_tick_us = 1000;
};

/// A noiseless sine per axis: the stand-in signal for tests and `--signal sine`.
class SineMemsStream final : public MemsSampleStream {
public:
    explicit SineMemsStream(SineStreamOptions options = {});
    MemsStreamInfo info() const override;
    void next(std::size_t n, std::vector<std::int16_t>& xyz) override;
    std::uint64_t next_tick_us() const override;

private:
    SineStreamOptions options_;
    double rate_hz_ = 0.0;
    std::uint64_t index_ = 0;
};

// ------------------------------------------------------------------ in-process transport

struct EmulatedTransportOptions {
    std::string name = "emulated TXB/1 board";
    std::size_t max_read = 4096; ///< bytes per read at most: small values split frames
    bool replug_on_open = true;  ///< open() after a disconnect plugs the board in again
};

/// A ByteTransport wired to an emulator in virtual time: a read that finds nothing to deliver
/// moves the clock to the emulator's next event (or by its timeout), so a 10 s record takes
/// milliseconds and a watchdog is tested without waiting. now() is that virtual clock.
class EmulatedTransport final : public ByteTransport {
public:
    explicit EmulatedTransport(std::shared_ptr<TxbBoardEmulator> emulator,
                               EmulatedTransportOptions options = {});

    std::string name() const override { return options_.name; }
    Result<bool> open() override;
    void close() override;
    bool is_open() const override { return open_; }
    IoResult write(std::span<const std::uint8_t> bytes, std::chrono::milliseconds timeout) override;
    IoResult read(std::vector<std::uint8_t>& out, std::chrono::milliseconds timeout) override;
    std::chrono::steady_clock::time_point now() const override;

    double now_s() const { return now_s_; } ///< virtual seconds since construction

private:
    std::shared_ptr<TxbBoardEmulator> emulator_;
    EmulatedTransportOptions options_;
    bool open_ = false;
    double now_s_ = 0.0;
    std::vector<std::uint8_t> pending_;
};

} // namespace triaxcal::rig::sim
