// Talking to the bench for one point (METHOD.md §7): the amplitude loop, and the synchronous
// records of the reference channel with either the MEMS board or the vibrometer. Works through
// the rig's instrument hosts only, so the same code drives the simulated and a real bench. All
// calls block (run them on the sequencer's worker thread, never on the GUI thread) and honour
// the stop token.
#pragma once

#include <triaxcal/rig/rig.hpp>
#include <triaxcal/session/plan.hpp>

#include <stop_token>

namespace triaxcal::session {

/// The level the exciter can give at f: the target, lowered where the stroke or the armature's
/// acceleration limit forbid it (at 5 Hz, 10 m/s² RMS is 28 mm peak to peak).
double reachable_level(const rig::ExciterLimits& limits, double frequency_hz, double target_rms);

struct LevelResult {
    double target_rms = 0.0; ///< after reachable_level
    double a_ref_rms = 0.0;  ///< the last check
    double drive = 0.0;
    int tries = 0;
};

/// Sets the frequency, switches the exciter on and adjusts the drive until a_ref is within
/// ±rules.level_tolerance of the target. Gives up, with a message saying what to check, after
/// rules.max_level_tries adjustments or when the drive limit is reached. `drive_hint` (the
/// drive that worked at a neighbouring frequency) speeds it up; 0 starts low.
Result<LevelResult> settle_level(rig::Rig& rig, double frequency_hz, double s_ref_v_per_ms2,
                                 const MeasurementRules& rules, double drive_hint,
                                 std::stop_token stop);

/// Lets `seconds` pass on the bench: the simulated rig's clock, or real time.
void settle(rig::Rig& rig, double seconds, std::stop_token stop);

/// One point's records, taken at the same time.
struct PointRecords {
    rig::DaqRecord daq;
    std::optional<rig::MemsRecord> mems;
    std::size_t reference_channel = 0;
    std::size_t vibrometer_channel = 0;
    std::optional<double> reference_range_v;
    std::optional<double> vibrometer_range_v;
};

/// Records the DAQ for `seconds` and, when `with_mems`, the MEMS board over the same time
/// (both jobs submitted together, on their own threads).
Result<PointRecords> record_point(rig::Rig& rig, double seconds, bool with_mems,
                                  std::stop_token stop);

} // namespace triaxcal::session
