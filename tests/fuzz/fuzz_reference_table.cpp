// libFuzzer target: reference accelerometer tables (FORMATS.md §8). Any bytes either give an
// error that names the file, or a table that the writer writes back exactly and that
// interpolates to finite, positive sensitivities inside its range and refuses outside it.
#include "fuzz_check.hpp"

#include <triaxcal/rig/reference_table.hpp>

#include <cmath>
#include <cstdint>
#include <string_view>

using namespace triaxcal;

namespace {

void check_point(const rig::ReferencePoint& p) {
    FUZZ_CHECK(std::isfinite(p.sensitivity_v_per_ms2) && p.sensitivity_v_per_ms2 > 0.0,
               "sensitivity not > 0");
    FUZZ_CHECK(std::isfinite(p.phase_deg), "phase not finite");
    FUZZ_CHECK(std::isfinite(p.U_rel_percent) && p.U_rel_percent >= 0.0, "U < 0");
    FUZZ_CHECK(std::isfinite(p.k) && p.k > 0.0, "k not > 0");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const QString source = QStringLiteral("fuzz/reference.csv");
    const auto t = rig::parse_reference_table(text, source);
    if (!t) {
        FUZZ_CHECK(t.error().message.rfind("fuzz/reference.csv: ", 0) == 0,
                   "the error does not start with the file name");
        return 0;
    }
    FUZZ_CHECK(!t->model.empty() && !t->serial.empty(), "empty model or serial");
    FUZZ_CHECK(t->calibrated.isValid() && t->due.isValid() && t->calibrated <= t->due, "dates");
    FUZZ_CHECK(!t->points.empty(), "a table without points");
    for (std::size_t i = 0; i < t->points.size(); ++i) {
        check_point(t->points[i]);
        FUZZ_CHECK(i == 0 || t->points[i].frequency_hz > t->points[i - 1].frequency_hz,
                   "not increasing");
    }

    const auto written = rig::format_reference_table(*t);
    FUZZ_CHECK(written.ok(), "the writer refuses a table the reader accepted");
    const auto back = rig::parse_reference_table(*written, source);
    FUZZ_CHECK(back.ok(), "the writer's output does not read back");
    FUZZ_CHECK(back->model == t->model && back->serial == t->serial &&
                   back->calibrated == t->calibrated && back->due == t->due &&
                   back->other_keys == t->other_keys && back->points.size() == t->points.size(),
               "the table does not read back identically");
    for (std::size_t i = 0; i < t->points.size(); ++i) {
        const rig::ReferencePoint& a = t->points[i];
        const rig::ReferencePoint& b = back->points[i];
        FUZZ_CHECK(a.frequency_hz == b.frequency_hz &&
                       a.sensitivity_v_per_ms2 == b.sensitivity_v_per_ms2 &&
                       a.phase_deg == b.phase_deg && a.U_rel_percent == b.U_rel_percent &&
                       a.k == b.k,
                   "a point does not read back identically");
    }
    const auto again = rig::format_reference_table(*back);
    FUZZ_CHECK(again.ok() && *again == *written, "writing is not a fixed point");

    // Interpolation at every row, between rows, and refusal outside the range.
    const auto& pts = t->points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const auto at = rig::interpolate_reference(*t, pts[i].frequency_hz);
        FUZZ_CHECK(at.ok(), "no value at a tabulated frequency");
        check_point(*at);
        if (i + 1 < pts.size()) {
            const double f = std::sqrt(pts[i].frequency_hz) * std::sqrt(pts[i + 1].frequency_hz);
            const auto between = rig::interpolate_reference(*t, f);
            FUZZ_CHECK(between.ok(), "no value between two rows");
            check_point(*between);
        }
    }
    const double below = pts.front().frequency_hz / 2.0;
    if (below > 0.0) {
        FUZZ_CHECK(!rig::interpolate_reference(*t, below).ok(), "extrapolated below the range");
    }
    FUZZ_CHECK(!rig::interpolate_reference(*t, pts.back().frequency_hz * 2.0).ok(),
               "extrapolated above the range");
    (void)rig::is_due(*t, QDate(2026, 1, 1));
    return 0;
}
