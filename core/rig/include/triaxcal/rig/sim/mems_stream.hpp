// A continuing stream of MEMS board samples from the simulated rig, in the board's own clock:
// what a board's firmware would read from its sensor, sample after sample. The TXB/1 board
// emulator (app/emulator) frames these; the simulated MEMS board records from the same source.
#pragma once

#include <triaxcal/rig/instruments.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace triaxcal::rig::sim {

struct MemsStreamInfo {
    MemsIdentity identity;
    MemsSettings settings;     ///< range, nominal ODR, lsb_per_g as the board reports them
    double odr_true_hz = 0.0;  ///< the board's real rate (off nominal by up to ±2 %)
};

class MemsSampleStream {
public:
    virtual ~MemsSampleStream() = default;
    virtual MemsStreamInfo info() const = 0;
    /// Appends the next n samples (3·n values x, y, z, int16 LSB, clipped at full scale).
    virtual void next(std::size_t n, std::vector<std::int16_t>& xyz) = 0;
    /// The host sent START: what is sent from now on is sampled from now on. A stream of the
    /// simulated rig moves on to the world's present (where a DAQ record started after the same
    /// command begins); a stand-in signal may simply continue.
    virtual void start() {}
    /// Board time of the next sample, in microseconds of the board's own clock (wraps at 2^32
    /// when cast to uint32 for a frame tick).
    virtual std::uint64_t next_tick_us() const = 0;
};

} // namespace triaxcal::rig::sim
