// Spurious-motion correction (METHOD.md §3) and interpolation of plane characterisations.
#include <triaxcal/engine/correction.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace triaxcal::engine {

namespace {

// Joins the parts by appending (GCC 12 at -O3 reports a false -Wrestrict on "literal" + string).
template <class... Parts> std::string concat(const Parts&... parts) {
    std::string s;
    (s.append(parts), ...);
    return s;
}

} // namespace

std::string_view to_string(CorrectionModel model) {
    switch (model) {
    case CorrectionModel::rotation:
        return "rotation";
    case CorrectionModel::imeko2020:
        return "imeko2020";
    }
    return "rotation";
}

Result<CorrectionModel> parse_correction_model(std::string_view text) {
    if (text == "rotation") {
        return CorrectionModel::rotation;
    }
    if (text == "imeko2020") {
        return CorrectionModel::imeko2020;
    }
    return make_error(concat("unknown correction model \"", text,
                             "\": expected \"rotation\" (signed projection, the default) or "
                             "\"imeko2020\" (the paper's eq. 8-10 as printed)"));
}

namespace {

// The paper's eq. (8)-(10) as printed, per unit a_ref, in the nominal MEMS frame: each spurious
// component enters with the *magnitude* of its projection, |a_syst·c|·e^{iφ} = |c|·(a_syst e^{iφ}),
// on top of the magnitudes of eq. (1)-(3). The square roots of the paper are the moduli of these.
Vector3c imeko2020_nominal(double alpha, double omega, const PlanePhasors& plane) {
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    const double cw = std::cos(omega), sw = std::sin(omega);
    const Complex X = plane.x, Y = plane.y, Z = plane.z - 1.0;
    Vector3c a;
    a(0) = std::abs(sa * cw) + std::abs(ca * cw) * X + std::abs(sw) * Y + std::abs(sa * cw) * Z;
    a(1) = std::abs(sa * sw) + std::abs(ca * sw) * X + std::abs(cw) * Y + std::abs(sa * sw) * Z;
    a(2) = std::abs(ca) + std::abs(sa) * X + std::abs(ca) * Z; // eq. (10) has no y' term
    return a;
}

} // namespace

Vector3c corrected_axis_accelerations(const Mounting& mounting, const PlanePhasors& plane,
                                      CorrectionModel model) {
    if (model == CorrectionModel::imeko2020) {
        const Vector3c nominal = imeko2020_nominal(deg_to_rad(mounting.tilt_deg),
                                                   deg_to_rad(mounting.rotation_deg), plane);
        // Column j of P is sensor axis j in the nominal frame, so sensor components are Pᵀ·a.
        return mounting.axes.transpose().cast<Complex>() * nominal;
    }
    const Vector3c table(plane.x, plane.y, plane.z);
    return mounting_matrix(mounting).transpose().cast<Complex>() * table;
}

namespace {

constexpr double same_frequency_rel = 1e-9;

bool same_frequency(double a, double b) {
    return std::abs(a - b) <= same_frequency_rel * std::max(std::abs(a), std::abs(b));
}

std::string hz(double f) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g Hz", f);
    return buf;
}

// Linear in magnitude and in phase, the phase taking the short way round (the unwrapped phase
// between two neighbours).
Complex interpolate_phasor(Complex a, Complex b, double t) {
    const double mag = (1.0 - t) * std::abs(a) + t * std::abs(b);
    const double pa = std::arg(a);
    const double step = std::remainder(std::arg(b) - pa, 2.0 * std::numbers::pi);
    return std::polar(mag, pa + t * step);
}

} // namespace

Result<PlanePoint> interpolate_plane(const PlaneCharacterisation& plane, double frequency_hz) {
    const std::string name =
        concat("plane ", plane.id.empty() ? std::string("(unnamed)") : plane.id);
    if (plane.points.empty()) {
        return make_error(name + " has no characterised frequencies: characterise it (LDV along "
                                 "x', y', z') before using it");
    }
    if (!std::isfinite(frequency_hz) || frequency_hz <= 0.0) {
        return make_error(concat(name, ": cannot interpolate at ", hz(frequency_hz),
                                 ": the frequency must be positive"));
    }
    std::vector<PlanePoint> points = plane.points;
    for (const PlanePoint& p : points) {
        if (!std::isfinite(p.frequency_hz) || p.frequency_hz <= 0.0) {
            return make_error(concat(name, " has a characterised frequency of ", hz(p.frequency_hz),
                                     ": frequencies must be positive"));
        }
    }
    std::sort(points.begin(), points.end(), [](const PlanePoint& a, const PlanePoint& b) {
        return a.frequency_hz < b.frequency_hz;
    });
    for (std::size_t i = 1; i < points.size(); ++i) {
        if (same_frequency(points[i - 1].frequency_hz, points[i].frequency_hz)) {
            return make_error(concat(name, " is characterised twice at ",
                                     hz(points[i].frequency_hz),
                                     ": keep one measurement per frequency"));
        }
    }

    const double f_lo = points.front().frequency_hz, f_hi = points.back().frequency_hz;
    for (const PlanePoint& p : points) {
        if (same_frequency(p.frequency_hz, frequency_hz)) {
            PlanePoint exact = p;
            exact.frequency_hz = frequency_hz;
            return exact;
        }
    }
    if (frequency_hz < f_lo || frequency_hz > f_hi) {
        return make_error(concat(name, " is characterised from ", hz(f_lo), " to ", hz(f_hi),
                                 " only; ", hz(frequency_hz),
                                 " is outside that range and is not extrapolated: characterise "
                                 "the plane at that frequency or calibrate within the range"));
    }
    const auto upper =
        std::upper_bound(points.begin(), points.end(), frequency_hz,
                         [](double f, const PlanePoint& p) { return f < p.frequency_hz; });
    const PlanePoint& hi = *upper;
    const PlanePoint& lo = *(upper - 1);
    const double t = (frequency_hz - lo.frequency_hz) / (hi.frequency_hz - lo.frequency_hz);

    PlanePoint out;
    out.frequency_hz = frequency_hz;
    out.phasors.x = interpolate_phasor(lo.phasors.x, hi.phasors.x, t);
    out.phasors.y = interpolate_phasor(lo.phasors.y, hi.phasors.y, t);
    out.phasors.z = interpolate_phasor(lo.phasors.z, hi.phasors.z, t);
    out.u_amplitude_ms2 = (1.0 - t) * lo.u_amplitude_ms2 + t * hi.u_amplitude_ms2;
    out.u_phase_deg = (1.0 - t) * lo.u_phase_deg + t * hi.u_phase_deg;
    return out;
}

} // namespace triaxcal::engine
