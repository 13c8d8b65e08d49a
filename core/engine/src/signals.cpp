// From fitted signals to phasors (METHOD.md §4): LDV velocity → acceleration, and the MEMS
// axis phasors in the MEMS's own clock.
#include <triaxcal/engine/signals.hpp>
#include "text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace triaxcal::engine {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

std::string fmt(const char* format, double value) {
    return detail::format_printf(format, value);
}

/// Variance about the mean (two passes, no cancellation): which axis carries the sine.
double ac_power(std::span<const double> v) {
    double sum = 0.0;
    for (double x : v) {
        sum += x;
    }
    const double mean = sum / static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v) {
        ss += (x - mean) * (x - mean);
    }
    return ss;
}

} // namespace

Complex velocity_to_acceleration(Complex velocity, double frequency_hz, double decoder_delay_s) {
    // d/dt of √2·Re(V·e^{iωt}) is √2·Re(iω·V·e^{iωt}); the decoder delivered v(t − τ), whose
    // phasor carries e^{−iωτ}, so e^{+iωτ} removes it.
    const double omega = two_pi * frequency_hz;
    return velocity * Complex(0.0, omega) * std::polar(1.0, omega * decoder_delay_s);
}

Result<MemsPhasors> mems_axis_phasors(std::span<const double> x, std::span<const double> y,
                                      std::span<const double> z, double odr_nominal_hz,
                                      double excitation_hz, const FitOptions& options) {
    if (x.size() != y.size() || x.size() != z.size()) {
        return make_error("MEMS axis phasors: the axes have different sample counts (x " +
                          std::to_string(x.size()) + ", y " + std::to_string(y.size()) + ", z " +
                          std::to_string(z.size()) + ")");
    }
    if (!(odr_nominal_hz > 0.0) || !std::isfinite(odr_nominal_hz)) {
        return make_error("MEMS axis phasors: the nominal ODR " + fmt("%g", odr_nominal_hz) +
                          " Hz is not a positive number");
    }
    if (!(excitation_hz > 0.0 && excitation_hz < odr_nominal_hz / 2.0)) {
        return make_error("MEMS axis phasors: the excitation frequency " +
                          fmt("%g", excitation_hz) + " Hz is not below half the ODR (" +
                          fmt("%g", odr_nominal_hz / 2.0) + " Hz)");
    }
    if (x.size() < 8) {
        return make_error("MEMS axis phasors: the record has " + std::to_string(x.size()) +
                          " samples, at least 8 are needed");
    }
    const std::array<std::span<const double>, 3> axes{x, y, z};
    const std::array<double, 3> power{ac_power(x), ac_power(y), ac_power(z)};
    for (std::size_t k = 0; k < 3; ++k) {
        if (!std::isfinite(power[k])) {
            return make_error(std::string("MEMS axis phasors: axis ") + "xyz"[k] +
                              " has samples that are not finite numbers (NaN or infinity)");
        }
    }
    const auto main = static_cast<std::size_t>(
        std::distance(power.begin(), std::max_element(power.begin(), power.end())));
    const char axis_name = "xyz"[main];

    // The MEMS clock differs from nominal by up to a few %: look for the peak within ±10 %.
    const double band = 0.1 * excitation_hz;
    const auto start = estimate_frequency(axes[main], odr_nominal_hz, excitation_hz - band,
                                          std::min(excitation_hz + band, odr_nominal_hz / 2.0));
    if (!start) {
        return make_error(std::string("MEMS axis ") + axis_name + ": " + start.error().message);
    }
    const auto four = fit_sine4(axes[main], odr_nominal_hz, *start, options);
    if (!four) {
        return make_error(std::string("MEMS axis ") + axis_name + ": " + four.error().message);
    }
    MemsPhasors out;
    out.frequency_axis = static_cast<int>(main);
    out.frequency_fit = *four;
    out.frequency_in_mems_clock_hz = four->frequency_hz;
    // f_exc in true time is f_fit in the nominal time base, so the true ODR is nominal·f_exc/f_fit.
    out.odr_measured_hz = odr_nominal_hz * excitation_hz / four->frequency_hz;
    out.u_odr_measured_hz = out.odr_measured_hz * four->u_frequency_hz / four->frequency_hz;
    for (std::size_t k = 0; k < 3; ++k) {
        const auto fit = fit_sine3(axes[k], odr_nominal_hz, four->frequency_hz, options);
        if (!fit) {
            return make_error(std::string("MEMS axis ") + "xyz"[k] + ": " + fit.error().message);
        }
        const auto i = static_cast<Eigen::Index>(k);
        out.fits[k] = *fit;
        out.outputs_rms(i) = fit->phasor_rms();
        out.u_outputs_rms(i) = fit->u_amplitude_peak / std::numbers::sqrt2;
        out.u_phase_rad(i) = fit->u_phase_rad;
        out.offsets(i) = fit->offset;
    }
    return out;
}

} // namespace triaxcal::engine
