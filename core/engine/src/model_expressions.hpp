// muParser set-up shared by the model checks and the compiled model (uncertainty_model.cpp):
// the constants and functions every expression may use, the reserved names, and the
// translation of muParser's errors into ModelProblems.
#pragma once

#include <triaxcal/engine/uncertainty_model.hpp>

#include <muParser.h>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::engine::detail {

/// Defines what every model expression may use beyond muParser's built-ins: `pi`, hypot, pow.
void set_up_parser(mu::Parser& parser);

/// Function and constant names of a set-up parser, which no input or output may take.
const std::set<std::string, std::less<>>& reserved_names();

/// [A-Za-z_][A-Za-z0-9_]*
bool valid_identifier(std::string_view name);

/// Where an expression assigns (`=`, `+=`, … but not `==`, `<=`, `>=`, `!=`): muParser would
/// write into the input; an output must only read them. −1 when it does not.
int assignment_position(std::string_view expression);

/// The problem of one output's expression given the input names, or nothing. `field` is
/// "outputs.NAME".
std::optional<ModelProblem> expression_problem(const std::string& field,
                                               std::string_view expression,
                                               const std::vector<std::string>& inputs);

} // namespace triaxcal::engine::detail
