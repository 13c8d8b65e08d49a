// The program's list of schema steps (migrations.hpp).
#include "schema.hpp"

#include <triaxcal/store/migrations.hpp>

#include <array>

namespace triaxcal::store {

std::span<const Migration> schema_migrations() {
    static const std::array<Migration, 1> steps{{
        {1,
         "schema v1: laboratory, users, customers, devices, reference sensors, planes, "
         "sessions, points, results, certificates, signatures, settings, audit trail",
         detail::schema_v1_statements()},
    }};
    return steps;
}

int latest_schema_version(std::span<const Migration> migrations) {
    return migrations.empty() ? 0 : migrations.back().version;
}

std::span<const std::string_view> protective_triggers() {
    return detail::schema_v1_triggers();
}

} // namespace triaxcal::store
