// Customers: whose devices are calibrated; named on the certificate.
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/store/database.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace triaxcal::store {

struct Customer {
    std::int64_t id = 0; ///< set by the store
    std::string name;    ///< required
    std::string address;
    std::string contact;
    std::string created_at; ///< set by the store
};

Result<std::int64_t> insert_customer(Database& db, const Actor& actor, const Customer& customer);
Result<bool> update_customer(Database& db, const Actor& actor, const Customer& customer);
Result<Customer> get_customer(Database& db, std::int64_t id);
Result<std::vector<Customer>> list_customers(Database& db);

} // namespace triaxcal::store
