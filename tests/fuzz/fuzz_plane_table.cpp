// libFuzzer target: plane characterisation tables (FORMATS.md §8). Any bytes either give an
// error that names the file, or a table whose values are in range, which the writer accepts,
// which reads back the same, and which the engine can interpolate.
#include "fuzz_check.hpp"

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/rig/plane_table.hpp>

#include <cmath>
#include <cstdint>
#include <string_view>

using namespace triaxcal;

namespace {

bool close(const Complex& a, const Complex& b) {
    return std::abs(a - b) <= 1e-13 * std::abs(a) + 1e-300;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const QString source = QStringLiteral("fuzz/P35.csv");
    const auto t = rig::parse_plane_table(text, source);
    if (!t) {
        FUZZ_CHECK(t.error().message.rfind("fuzz/P35.csv: ", 0) == 0,
                   "the error does not start with the file name");
        return 0;
    }
    const engine::PlaneCharacterisation& plane = t->plane;
    FUZZ_CHECK(!plane.id.empty(), "empty plane id");
    FUZZ_CHECK(plane.tilt_deg >= 0.0 && plane.tilt_deg <= 90.0, "tilt out of range");
    FUZZ_CHECK(std::isfinite(plane.a_ref_rms) && plane.a_ref_rms > 0.0, "a_ref_rms not > 0");
    FUZZ_CHECK(!plane.points.empty(), "a table without points");
    for (std::size_t i = 0; i < plane.points.size(); ++i) {
        const engine::PlanePoint& p = plane.points[i];
        FUZZ_CHECK(std::isfinite(p.frequency_hz) && p.frequency_hz > 0.0, "frequency not > 0");
        FUZZ_CHECK(i == 0 || p.frequency_hz > plane.points[i - 1].frequency_hz, "not increasing");
        for (const Complex& z : {p.phasors.x, p.phasors.y, p.phasors.z}) {
            FUZZ_CHECK(std::isfinite(z.real()) && std::isfinite(z.imag()), "phasor not finite");
        }
        FUZZ_CHECK(std::isfinite(p.u_amplitude_ms2) && p.u_amplitude_ms2 >= 0.0, "u_amp < 0");
        FUZZ_CHECK(std::isfinite(p.u_phase_deg) && p.u_phase_deg >= 0.0, "u_phase < 0");
    }
    FUZZ_CHECK(!t->measured || t->measured->isValid(), "invalid measured date");

    const auto written = rig::format_plane_table(*t);
    FUZZ_CHECK(written.ok(), "the writer refuses a table the reader accepted");
    const auto back = rig::parse_plane_table(*written, source);
    FUZZ_CHECK(back.ok(), "the writer's output does not read back");
    FUZZ_CHECK(back->plane.id == plane.id && back->plane.tilt_deg == plane.tilt_deg &&
                   back->plane.a_ref_rms == plane.a_ref_rms && back->measured == t->measured &&
                   back->other_keys == t->other_keys,
               "the format line does not read back identically");
    FUZZ_CHECK(back->plane.points.size() == plane.points.size(), "points lost in the round trip");
    for (std::size_t i = 0; i < plane.points.size(); ++i) {
        const engine::PlanePoint& a = plane.points[i];
        const engine::PlanePoint& b = back->plane.points[i];
        FUZZ_CHECK(a.frequency_hz == b.frequency_hz && a.u_amplitude_ms2 == b.u_amplitude_ms2 &&
                       a.u_phase_deg == b.u_phase_deg,
                   "a point's numbers do not read back identically");
        FUZZ_CHECK(close(a.phasors.x, b.phasors.x) && close(a.phasors.y, b.phasors.y) &&
                       close(a.phasors.z, b.phasors.z),
                   "a phasor does not read back within 1e-13");
    }

    // Whatever the reader accepts, the engine interpolates inside the range.
    const double lo = plane.points.front().frequency_hz, hi = plane.points.back().frequency_hz;
    const auto mid = engine::interpolate_plane(plane, lo + (hi - lo) / 2.0);
    FUZZ_CHECK(mid.ok(), "the engine refuses to interpolate an accepted table");
    for (const Complex& z : {mid->phasors.x, mid->phasors.y, mid->phasors.z}) {
        FUZZ_CHECK(std::isfinite(z.real()) && std::isfinite(z.imag()), "interpolated NaN");
    }
    return 0;
}
