// The instrument interfaces of a calibration bench (METHOD.md §1, STYLE.md "Instruments").
//
// One small abstract interface per kind of instrument: the exciter, the DAQ (reference
// accelerometer and vibrometer channels), the vibrometer's settings and the MEMS board. Each
// reports its capabilities, so the sequencer and the GUI adapt to what is connected instead of
// assuming a model. Every implementation (the simulated rig, the TXB/1 serial board, real DAQ
// drivers) is used from ONE worker thread at a time (see instrument_thread.hpp): calls are
// synchronous and may block for the duration of a record; long calls take a std::stop_token and
// return early, keeping what was recorded, when a stop is requested.
//
// Errors the user can cause (a port that vanished, a frequency out of range) are Result values
// whose message says what to do.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

namespace triaxcal::rig {

/// A table-frame axis (METHOD.md §2): x' in the plane of the tilt, y' along the tilt axis,
/// z' vertical (the excitation axis).
enum class TableAxis { x, y, z };

const char* to_string(TableAxis axis); ///< "x'", "y'", "z'"

// ------------------------------------------------------------------------------------ exciter

struct ExciterLimits {
    double min_frequency_hz = 0.0;
    double max_frequency_hz = 0.0;
    double max_drive = 0.0;                  ///< drive level limit (V RMS at the amplifier input)
    double max_acceleration_rms_ms2 = 0.0;   ///< armature limit
    double max_displacement_pp_m = 0.0;      ///< stroke limit, peak to peak
};

struct ExciterState {
    double frequency_hz = 0.0;
    double drive = 0.0; ///< V RMS at the amplifier input
    bool enabled = false;
};

/// The vibration exciter (shaker and amplifier): a sine at a frequency and a drive level.
class Exciter {
public:
    virtual ~Exciter() = default;
    virtual std::string identity() const = 0;
    virtual ExciterLimits limits() const = 0;
    virtual ExciterState state() const = 0;
    /// Refuses frequencies outside the limits, and drive levels that would exceed them.
    virtual Result<bool> set_frequency(double frequency_hz) = 0;
    virtual Result<bool> set_drive(double drive) = 0;
    virtual Result<bool> set_enabled(bool enabled) = 0;
};

// ---------------------------------------------------------------------------------------- DAQ

enum class DaqChannelRole { reference_accelerometer, vibrometer, other };

struct DaqChannelInfo {
    std::string name;
    DaqChannelRole role = DaqChannelRole::other;
    double range_v = 10.0; ///< input range ±range_v
};

struct DaqCapabilities {
    std::vector<double> sample_rates_hz; ///< supported rates
    std::vector<double> ranges_v;        ///< supported input ranges ±V
    int resolution_bits = 24;
    bool simultaneous = true; ///< all channels sampled at the same instant
};

struct DaqSettings {
    double sample_rate_hz = 50000.0;
    std::vector<double> ranges_v; ///< per channel; empty keeps the current ranges
};

/// One synchronous acquisition of every channel, in volts.
struct DaqRecord {
    double sample_rate_hz = 0.0;
    std::vector<std::string> channel_names;
    std::vector<DaqChannelRole> roles;
    std::vector<std::vector<double>> channels; ///< channels[c][n], volts
    std::vector<bool> overload;                ///< per channel: a sample reached the range
    bool cancelled = false;                    ///< stopped early; channels hold what was taken

    /// The first channel with that role (e.g. the reference accelerometer's), or nothing when
    /// the DAQ has none: which channel is which is configuration, never a fixed index.
    std::optional<std::size_t> channel_index(DaqChannelRole role) const;
};

class Daq {
public:
    virtual ~Daq() = default;
    virtual std::string identity() const = 0;
    virtual DaqCapabilities capabilities() const = 0;
    virtual std::vector<DaqChannelInfo> channels() const = 0;
    virtual Result<bool> configure(const DaqSettings& settings) = 0;
    virtual DaqSettings settings() const = 0;
    /// Acquires `seconds` of every channel. Blocks; honours `stop`.
    virtual Result<DaqRecord> acquire(double seconds, std::stop_token stop) = 0;
};

// --------------------------------------------------------------------------------- vibrometer

struct VibrometerRange {
    double scale_mps_per_v = 0.0;  ///< velocity per output volt
    double max_velocity_mps = 0.0; ///< peak velocity the decoder accepts
};

struct VibrometerSettings {
    std::size_t range_index = 0;
    double scale_mps_per_v = 0.0;
    double decoder_delay_s = 0.0; ///< the decoder's own time delay, removed in METHOD.md §4
    TableAxis aim = TableAxis::z; ///< the table axis the beam is aimed along
};

/// The laser-Doppler vibrometer's settings; its velocity output is a DAQ channel.
class Vibrometer {
public:
    virtual ~Vibrometer() = default;
    virtual std::string identity() const = 0;
    virtual std::vector<VibrometerRange> ranges() const = 0;
    virtual VibrometerSettings settings() const = 0;
    virtual Result<bool> set_range(std::size_t range_index) = 0;
    /// Declares where the beam points. On a real bench the operator aims it (the sequencer asks
    /// first); the simulated rig moves its beam.
    virtual Result<bool> set_aim(TableAxis axis) = 0;
};

// --------------------------------------------------------------------------------- MEMS board

struct MemsIdentity {
    std::string vendor;
    std::string part;
    std::string serial;
    std::string firmware;
};

struct MemsCapabilities {
    std::vector<double> ranges_g; ///< full scales ±g the board offers
    std::vector<double> odrs_hz;  ///< nominal output data rates
};

struct MemsSettings {
    double range_g = 0.0;
    double odr_hz = 0.0; ///< nominal; the true rate differs (METHOD.md §4, 4-parameter fit)
    double lsb_per_g = 0.0;
};

/// A MEMS record: interleaved x, y, z samples as the board sent them, the board tick of each
/// frame, and every gap. Samples lost in gaps are NOT in `samples`; `gaps` says where they were,
/// so no one can use a record with gaps as if it were whole (FORMATS.md §5).
struct MemsRecord {
    MemsIdentity identity;
    MemsSettings settings;
    std::vector<std::int32_t> samples; ///< x0, y0, z0, x1, ... in LSB

    struct Frame {
        std::size_t first_sample = 0; ///< index (per axis) of its first sample in `samples`
        std::uint16_t seq = 0;
        std::uint32_t tick_us = 0; ///< board microsecond counter at its first sample
        std::uint8_t count = 0;
    };
    struct Gap {
        std::size_t at_sample = 0;       ///< the missing samples belong before this index
        std::size_t missing_samples = 0; ///< per axis
    };
    std::vector<Frame> frames;
    std::vector<Gap> gaps;
    std::size_t crc_errors = 0;
    std::size_t resyncs = 0; ///< times the reader skipped garbage to find a sync word

    /// Set when the record ended early (silent board, port gone, stop requested): what was
    /// recorded before it is kept above.
    std::optional<Error> fault;
    bool cancelled = false;

    std::size_t sample_count() const { return samples.size() / 3; }
    std::size_t missing_samples() const;
    bool complete() const { return gaps.empty() && !fault && !cancelled; }
};

class MemsBoard {
public:
    virtual ~MemsBoard() = default;
    virtual Result<MemsIdentity> identity() = 0;
    virtual MemsCapabilities capabilities() const = 0;
    virtual Result<MemsSettings> settings() = 0;
    /// Sets the full scale; returns the one actually set.
    virtual Result<double> set_range(double range_g) = 0;
    /// Sets the nominal ODR; returns the one actually set.
    virtual Result<double> set_odr(double odr_hz) = 0;
    /// Records `seconds` of samples. An error means nothing could be recorded (no board,
    /// refused START); faults after the start are in MemsRecord::fault with the data kept.
    virtual Result<MemsRecord> record(double seconds, std::stop_token stop) = 0;
};

// ------------------------------------------------------------------------------------ fixture

/// What is mounted on the table: a plane (by id and tilt), the MEMS on it at a rotation ω about
/// the plane normal, with an optional signed axis permutation (METHOD.md §2).
struct MountingState {
    std::string plane_id;       ///< e.g. "P35"; "table" for the bare table
    double tilt_deg = 0.0;      ///< α
    double rotation_deg = 0.0;  ///< ω
    std::string axes = "x,y,z"; ///< signed permutation, engine::parse_axis_permutation syntax
    bool mems_mounted = true;   ///< false while a plane is characterised with the vibrometer
};

/// The mechanical set-up. On a real bench the operator mounts and the sequencer only records
/// the declaration after the operator confirms; the simulated rig really moves its parts.
class Fixture {
public:
    virtual ~Fixture() = default;
    virtual MountingState mounting() const = 0;
    virtual Result<bool> set_mounting(const MountingState& mounting) = 0;
};

} // namespace triaxcal::rig
