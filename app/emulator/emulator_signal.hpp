// The signal the TXB/1 board emulator frames: the simulated rig's MEMS (the default: a sensor on
// a plane of the simulated exciter, with its noise, filter, ODR error and transverse terms) or a
// clean sine for quick checks. The one place the emulator program meets the simulated rig.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/sim/mems_stream.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace triaxcal::emulator {

struct SignalOptions {
    std::string signal = "sim";     ///< "sim" (the simulated rig) or "sine"
    std::uint64_t seed = 1;         ///< the simulated rig's seed
    double frequency_hz = 80.0;     ///< exciter (or sine) frequency
    double acceleration_ms2 = 10.0; ///< RMS armature acceleration (sine: RMS along z)
    std::string plane = "P35";      ///< the plane the sensor is mounted on
    double rotation_deg = 0.0;      ///< its rotation ω on the plane
    std::optional<double> range_g;  ///< full scale at power on (the rig's default otherwise)
    std::optional<double> odr_hz;   ///< nominal ODR at power on
};

/// A stream and the means to change the sensor's range and ODR (for RANGE and ODR commands).
struct Signal {
    std::unique_ptr<rig::sim::MemsSampleStream> stream;
    std::function<Result<double>(double)> set_range; ///< empty: the stream has one setting
    std::function<Result<double>(double)> set_odr;
};

/// Builds the signal; the error names the option to fix.
Result<Signal> make_stream(const SignalOptions& options);

} // namespace triaxcal::emulator
