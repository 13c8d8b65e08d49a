// Small helpers of the instrument interfaces.
#include <triaxcal/rig/instruments.hpp>

namespace triaxcal::rig {

const char* to_string(TableAxis axis) {
    switch (axis) {
    case TableAxis::x:
        return "x'";
    case TableAxis::y:
        return "y'";
    case TableAxis::z:
        return "z'";
    }
    return "?";
}

std::size_t MemsRecord::missing_samples() const {
    std::size_t n = 0;
    for (const Gap& g : gaps) {
        n += g.missing_samples;
    }
    return n;
}

std::optional<std::size_t> DaqRecord::channel_index(DaqChannelRole role) const {
    for (std::size_t c = 0; c < roles.size(); ++c) {
        if (roles[c] == role) {
            return c;
        }
    }
    return std::nullopt;
}

} // namespace triaxcal::rig
