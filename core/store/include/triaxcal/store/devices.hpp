// Devices under test: the identity of a MEMS accelerometer (FORMATS.md §2 "dut").
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::store {

struct Device {
    std::int64_t id = 0;                     ///< set by the store
    std::optional<std::int64_t> customer_id; ///< the owner, when known
    std::string manufacturer;
    std::string model;      ///< required
    std::string serial;     ///< required; (manufacturer, model, serial) is unique
    double lsb_per_g = 0.0; ///< > 0, nominal scale
    double range_g = 0.0;   ///< > 0, full scale ±g
    double odr_hz = 0.0;    ///< > 0, nominal output data rate
    std::string notes;
    std::string created_at; ///< set by the store
};

Result<std::int64_t> insert_device(Database& db, const Actor& actor, const Device& device);
Result<bool> update_device(Database& db, const Actor& actor, const Device& device);
Result<Device> get_device(Database& db, std::int64_t id);
Result<std::optional<Device>> find_device(Database& db, std::string_view manufacturer,
                                          std::string_view model, std::string_view serial);
Result<std::vector<Device>> list_devices(Database& db);

} // namespace triaxcal::store
