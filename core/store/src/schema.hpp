// The statements of each schema step (private to core/store; see migrations.hpp).
#pragma once

#include <span>
#include <string_view>

namespace triaxcal::store::detail {

std::span<const std::string_view> schema_v1_statements();
std::span<const std::string_view> schema_v1_triggers();
std::span<const std::string_view> schema_v2_statements();
std::span<const std::string_view> schema_v2_triggers();
std::span<const std::string_view> schema_v3_statements();
std::span<const std::string_view> schema_v3_triggers();

} // namespace triaxcal::store::detail
