// The program's list of schema steps (migrations.hpp).
#include "schema.hpp"

#include <triaxcal/store/migrations.hpp>

#include <array>
#include <vector>

namespace triaxcal::store {

std::span<const Migration> schema_migrations() {
    static const std::array<Migration, 3> steps{{
        {1,
         "schema v1: laboratory, users, customers, devices, reference sensors, planes, "
         "sessions, points, results, certificates, signatures, settings, audit trail",
         detail::schema_v1_statements()},
        {2, "schema v2: environmental conditions of calibration sessions",
         detail::schema_v2_statements()},
        {3, "schema v3: the content and hash of each certificate",
         detail::schema_v3_statements()},
    }};
    return steps;
}

int latest_schema_version(std::span<const Migration> migrations) {
    return migrations.empty() ? 0 : migrations.back().version;
}

std::span<const std::string_view> protective_triggers() {
    static const std::vector<std::string_view> all = [] {
        std::vector<std::string_view> names;
        for (auto step : {detail::schema_v1_triggers(), detail::schema_v2_triggers(),
                          detail::schema_v3_triggers()}) {
            names.insert(names.end(), step.begin(), step.end());
        }
        return names;
    }();
    return all;
}

} // namespace triaxcal::store
