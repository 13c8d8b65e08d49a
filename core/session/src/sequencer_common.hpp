// What the calibration loop (sequencer.cpp) and the plane characterisation
// (characterisation.cpp) share: the reference sensor's table, hook helpers, the time estimate.
#pragma once

#include <triaxcal/session/sequencer.hpp>

#include <optional>
#include <string>

namespace triaxcal::session::detail {

struct ReferenceContext {
    std::string label; ///< "model serial"
    store::ReferenceCalibration calibration;
    rig::ReferenceTable table;
};

Result<ReferenceContext> load_reference(store::Database& db, std::int64_t calibration_id);
Result<ReferenceAtFrequency> reference_at(const rig::ReferenceTable& table, double frequency_hz);

std::string hz(double f); ///< "80 Hz"
void report(const SequencerHooks& hooks, const std::string& line);
bool confirm(const SequencerHooks& hooks, const Prompt& prompt);

/// Time remaining from the mean wall time of the points measured so far.
class Eta {
public:
    void add(double seconds);
    std::optional<double> remaining(int points_left) const;

private:
    double seconds_ = 0.0;
    int points_ = 0;
};

} // namespace triaxcal::session::detail
