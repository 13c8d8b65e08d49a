// The frequency-domain model of the simulated rig (physics.hpp, docs/simulator.md).
#include <triaxcal/rig/sim/physics.hpp>

#include <cmath>
#include <numbers>
#include <string>

namespace triaxcal::rig::sim {

namespace {

constexpr double pi = std::numbers::pi;

/// Base-excitation response of a mode: the point's motion relative to the base per unit base
/// acceleration, f²/(f_n² − f² + i·f·f_n/Q). Zero at rest, −i·Q at f_n, −1 far above.
Complex relative_mode(double f, double fn, double q) {
    return Complex(f * f, 0.0) / Complex(fn * fn - f * f, f * fn / q);
}

} // namespace

Complex exciter_response(const ExciterModel& e, double f) {
    // Suspension: 2nd-order high-pass (i f/f_s)²/(1 + i f/(f_s Q) − (f/f_s)²); coil: 1st-order.
    const Complex r(0.0, f / e.suspension_hz);
    const Complex high_pass = (r * r) / (1.0 + r / e.suspension_q + r * r);
    const Complex low_pass = 1.0 / Complex(1.0, f / e.coil_rolloff_hz);
    return e.gain_ms2_per_v * high_pass * low_pass;
}

double lateral_mode_hz(const ExciterModel& e, double plane_mass_kg) {
    return e.lateral_mode_hz * std::sqrt(e.armature_mass_kg / (e.armature_mass_kg + plane_mass_kg));
}

Vector3c table_response(const ExciterModel& e, const PlaneModel& plane, double f) {
    // The shaker's horizontal motion in its own frame: the guidance error, constant, and the
    // lateral mode, driven by the vertical motion through the armature's asymmetry (inertial
    // coupling, hence the base-excitation form: ∝ f² below the mode, −coupling above it).
    const Complex lateral =
        e.lateral_coupling * relative_mode(f, lateral_mode_hz(e, plane.mass_kg), e.lateral_q);
    const double dir = e.lateral_direction_deg * pi / 180.0;
    const Complex hx = e.cross_axis_x + lateral * std::cos(dir);
    const Complex hy = e.cross_axis_y + lateral * std::sin(dir);
    // Into the plane's x' (tilt direction) and y' (tilt axis): x' is at `azimuth` from x_s.
    const double az = plane.azimuth_deg * pi / 180.0;
    Vector3c a;
    a(0) = std::cos(az) * hx + std::sin(az) * hy;
    a(1) = -std::sin(az) * hx + std::cos(az) * hy;
    a(2) =
        Complex(1.0, 0.0) + e.armature_participation * relative_mode(f, e.armature_mode_hz, 50.0);
    for (const PlaneMode& m : plane.modes) {
        const Complex r = relative_mode(f, m.frequency_hz, m.q);
        for (int k = 0; k < 3; ++k) {
            a(k) += m.participation(k) * r;
        }
    }
    return a;
}

Complex reference_sensitivity(const ReferenceModel& ref, double f) {
    // Conditioner coupling: 1st-order high-pass; piezo element: the mounted resonance
    // f_r²/(f_r² − f² + i f f_r/Q), a rise of (f/f_r)² below it.
    const Complex high_pass = Complex(0.0, f / ref.highpass_hz) / Complex(1.0, f / ref.highpass_hz);
    const double fr = ref.resonance_hz;
    const Complex resonance =
        Complex(fr * fr, 0.0) / Complex(fr * fr - f * f, f * fr / ref.resonance_q);
    return ref.sensitivity_v_per_ms2 * high_pass * resonance;
}

Biquad mems_lowpass(const MemsModel& mems) {
    if (!(mems.lowpass_fraction > 0.0)) {
        return {};
    }
    // Bilinear transform with pre-warping: the cut-off lands exactly at fc.
    const double ratio = mems.lowpass_fraction / static_cast<double>(mems.oversampling);
    const double k = std::tan(pi * ratio);
    const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
    Biquad b;
    b.b0 = k * k * norm;
    b.b1 = 2.0 * b.b0;
    b.b2 = b.b0;
    b.a1 = 2.0 * (k * k - 1.0) * norm;
    b.a2 = (1.0 - std::numbers::sqrt2 * k + k * k) * norm;
    return b;
}

Complex mems_lowpass_response(const MemsModel& mems, double f, double odr_true_hz) {
    const Biquad b = mems_lowpass(mems);
    const double w = 2.0 * pi * f / (static_cast<double>(mems.oversampling) * odr_true_hz);
    const Complex z1 = std::polar(1.0, -w);
    const Complex z2 = z1 * z1;
    return (b.b0 + b.b1 * z1 + b.b2 * z2) / (1.0 + b.a1 * z1 + b.a2 * z2);
}

double mems_true_odr(const MemsModel& mems, double odr_nominal_hz) {
    return odr_nominal_hz * (1.0 + mems.odr_error);
}

double mems_lsb_per_g(double range_g) {
    return 32768.0 / range_g;
}

Eigen::Matrix3d mems_sensitivity(const MemsModel& mems, double lsb_per_g) {
    return mems.gain * (lsb_per_g / standard_gravity);
}

Eigen::Matrix3d mems_sensitivity_at(const MemsModel& mems, double lsb_per_g, double f,
                                    double odr_true_hz) {
    return mems_sensitivity(mems, lsb_per_g) *
           std::abs(mems_lowpass_response(mems, f, odr_true_hz));
}

Eigen::Matrix3d sensor_frame(double tilt_deg, double rotation_deg, const Eigen::Matrix3d& axes) {
    const double a = tilt_deg * pi / 180.0;
    const double w = rotation_deg * pi / 180.0;
    Eigen::Matrix3d tilt;                  // about y': carries z' towards x'
    tilt << std::cos(a), 0.0, std::sin(a), //
        0.0, 1.0, 0.0,                     //
        -std::sin(a), 0.0, std::cos(a);
    Eigen::Matrix3d turn;                   // about the plane's normal
    turn << std::cos(w), -std::sin(w), 0.0, //
        std::sin(w), std::cos(w), 0.0,      //
        0.0, 0.0, 1.0;
    return tilt * turn * axes;
}

std::optional<Eigen::Matrix3d> parse_axes(std::string_view spec) {
    Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
    std::array<bool, 3> used{false, false, false};
    int column = 0;
    std::size_t i = 0;
    const auto skip_space = [&] {
        while (i < spec.size() && spec[i] == ' ') {
            ++i;
        }
    };
    while (column < 3) {
        skip_space();
        double sign = 1.0;
        if (i < spec.size() && (spec[i] == '-' || spec[i] == '+')) {
            sign = spec[i] == '-' ? -1.0 : 1.0;
            ++i;
        }
        if (i >= spec.size()) {
            return std::nullopt;
        }
        const char c = static_cast<char>(spec[i] | 0x20); // lower case
        if (c < 'x' || c > 'z') {
            return std::nullopt;
        }
        const int row = c - 'x';
        if (used[static_cast<std::size_t>(row)]) {
            return std::nullopt;
        }
        used[static_cast<std::size_t>(row)] = true;
        p(row, column) = sign;
        ++i;
        skip_space();
        ++column;
        if (column < 3) {
            if (i >= spec.size() || spec[i] != ',') {
                return std::nullopt;
            }
            ++i;
        }
    }
    if (i != spec.size()) {
        return std::nullopt;
    }
    return p;
}

} // namespace triaxcal::rig::sim
