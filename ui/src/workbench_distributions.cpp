// Distribution kinds as the workbench offers them (workbench_distributions.hpp).
#include "workbench_distributions.hpp"

#include "workbench_format.hpp"
#include "workbench_inputs.hpp"

#include <cmath>
#include <numbers>

namespace triaxcal::ui::workbench {

using engine::DistributionKind;

std::vector<double> default_parameters(DistributionKind kind) {
    switch (kind) {
    case DistributionKind::constant:
        return {0.0};
    case DistributionKind::normal:
    case DistributionKind::arcsine:
        return {0.0, 1.0};
    case DistributionKind::rectangular:
    case DistributionKind::triangular:
        return {-1.0, 1.0};
    case DistributionKind::trapezoidal:
        return {-1.0, 1.0, 0.5};
    case DistributionKind::curvilinear_trapezoid:
        return {0.0, 1.0, 0.1};
    case DistributionKind::student_t:
        return {0.0, 1.0, 10.0};
    case DistributionKind::exponential:
        return {1.0};
    case DistributionKind::gamma:
        return {2.0, 1.0};
    }
    return {};
}

std::vector<double> parameters_like(DistributionKind kind, double mean, double u) {
    std::vector<double> p;
    const double s = std::sqrt(3.0) * u;
    switch (kind) {
    case DistributionKind::constant:
        p = {mean};
        break;
    case DistributionKind::normal:
        p = {mean, u};
        break;
    case DistributionKind::rectangular:
        p = {mean - s, mean + s};
        break;
    case DistributionKind::trapezoidal: {
        const double h = u * std::sqrt(6.0 / 1.25);
        p = {mean - h, mean + h, 0.5};
        break;
    }
    case DistributionKind::curvilinear_trapezoid:
        p = {mean, u / std::sqrt(1.0 / 3.0 + 1.0 / 900.0), 0.0};
        p[2] = p[1] / 10.0;
        break;
    case DistributionKind::triangular:
        p = {mean - std::sqrt(6.0) * u, mean + std::sqrt(6.0) * u};
        break;
    case DistributionKind::arcsine:
        p = {mean, std::numbers::sqrt2 * u};
        break;
    case DistributionKind::student_t:
        p = {mean, u * std::sqrt(8.0 / 10.0), 10.0};
        break;
    case DistributionKind::exponential:
        p = {mean};
        break;
    case DistributionKind::gamma:
        if (mean > 0.0 && u > 0.0) {
            p = {(mean / u) * (mean / u), u * u / mean};
        }
        break;
    }
    if (p.empty() || !engine::make_distribution(kind, p)) {
        return default_parameters(kind);
    }
    return p;
}

QString distribution_parameter_label(std::string_view name) {
    if (name == "mean") {
        return WorkbenchInputs::tr("mean");
    }
    if (name == "sd") {
        return WorkbenchInputs::tr("sd");
    }
    if (name == "low") {
        return WorkbenchInputs::tr("low");
    }
    if (name == "high") {
        return WorkbenchInputs::tr("high");
    }
    if (name == "beta") {
        return WorkbenchInputs::tr("β");
    }
    if (name == "halfwidth") {
        return WorkbenchInputs::tr("half-width");
    }
    if (name == "d") {
        return WorkbenchInputs::tr("d");
    }
    if (name == "scale") {
        return WorkbenchInputs::tr("scale");
    }
    if (name == "dof") {
        return WorkbenchInputs::tr("ν");
    }
    if (name == "shape") {
        return WorkbenchInputs::tr("shape");
    }
    if (name == "value") {
        return WorkbenchInputs::tr("value");
    }
    return qs(name);
}

QString distribution_description(DistributionKind kind) {
    switch (kind) {
    case DistributionKind::constant:
        return WorkbenchInputs::tr("Known exactly: a value without uncertainty");
    case DistributionKind::normal:
        return WorkbenchInputs::tr("Gaussian: mean and standard deviation (JCGM 101 §6.4.7)");
    case DistributionKind::rectangular:
        return WorkbenchInputs::tr("Uniform between its limits (JCGM 101 §6.4.2)");
    case DistributionKind::trapezoidal:
        return WorkbenchInputs::tr(
            "Trapezoid between its limits, β the ratio of its top to its base (JCGM 101 §6.4.4)");
    case DistributionKind::curvilinear_trapezoid:
        return WorkbenchInputs::tr("Rectangular whose half-width is itself known within ±d "
                                   "(JCGM 101 §6.4.3)");
    case DistributionKind::triangular:
        return WorkbenchInputs::tr("Symmetric triangle between its limits (JCGM 101 §6.4.5)");
    case DistributionKind::arcsine:
        return WorkbenchInputs::tr("U-shaped, e.g. a sinusoidal quantity (JCGM 101 §6.4.6)");
    case DistributionKind::student_t:
        return WorkbenchInputs::tr(
            "Scaled and shifted t: a mean of repeated readings (JCGM 101 §6.4.9)");
    case DistributionKind::exponential:
        return WorkbenchInputs::tr("Exponential of the given mean (JCGM 101 §6.4.10)");
    case DistributionKind::gamma:
        return WorkbenchInputs::tr("Gamma of the given shape and scale (JCGM 101 §6.4.11)");
    }
    return {};
}

} // namespace triaxcal::ui::workbench
