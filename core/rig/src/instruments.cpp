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

} // namespace triaxcal::rig
