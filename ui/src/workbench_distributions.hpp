// The distribution kinds as the uncertainty workbench offers them (workbench_inputs.hpp):
// their parameters' labels, what each kind is, parameters that work when nothing better is
// known, and the parameters of a kind that give an input the expectation and standard
// uncertainty it had under another kind.
#pragma once

#include <triaxcal/engine/distributions.hpp>

#include <QString>

#include <string_view>
#include <vector>

namespace triaxcal::ui::workbench {

/// A parameter's name as the inputs table labels it ("low", "sd", "β", …, translated).
QString distribution_parameter_label(std::string_view name);
/// What a distribution kind is, for the picker's tooltips.
QString distribution_description(engine::DistributionKind kind);
/// Parameters of `kind` (in the order of engine::distribution_parameters) that make a valid
/// distribution when nothing better is known.
std::vector<double> default_parameters(engine::DistributionKind kind);
/// The parameters of `kind` with expectation `mean` and standard deviation `u` (a trapezoid with
/// β = 0.5, a curvilinear trapezoid with d a tenth of its half-width, t with 10 degrees of
/// freedom), or default_parameters when that kind cannot have them (an exponential's u is its
/// mean, a gamma needs a positive mean).
std::vector<double> parameters_like(engine::DistributionKind kind, double mean, double u);

} // namespace triaxcal::ui::workbench
