// Customers (customers.hpp).
#include "sql.hpp"

#include <triaxcal/store/customers.hpp>

namespace triaxcal::store {

using namespace detail;

namespace {

const QString columns =
    QStringLiteral("SELECT id, name, address, contact, created_at FROM customers");

Customer read(const QSqlQuery& q) {
    return Customer{q.value(0).toLongLong(), str(q.value(1)), str(q.value(2)), str(q.value(3)),
                    str(q.value(4))};
}

} // namespace

Result<std::int64_t> insert_customer(Database& db, const Actor& actor, const Customer& c) {
    const std::string what = "adding customer '" + c.name + "'";
    if (auto ok = require_text(c.name, "name", what); !ok) {
        return ok.error();
    }
    return audited_insert(db, actor, what, "customers",
                          QStringLiteral("INSERT INTO customers (name, address, contact, "
                                         "created_at) VALUES (?, ?, ?, ?)"),
                          {var(c.name), var(c.address), var(c.contact), var(db.now())});
}

Result<bool> update_customer(Database& db, const Actor& actor, const Customer& c) {
    const std::string what = "updating customer " + std::to_string(c.id);
    if (auto ok = require_text(c.name, "name", what); !ok) {
        return ok.error();
    }
    return audited_update(db, actor, what, "customers", "customer", c.id, [&]() -> Result<bool> {
        auto q = run(db, what,
                     QStringLiteral("UPDATE customers SET name = ?, address = ?, contact = ? "
                                    "WHERE id = ?"),
                     {var(c.name), var(c.address), var(c.contact), var(c.id)});
        return q ? Result<bool>(true) : Result<bool>(q.error());
    });
}

Result<Customer> get_customer(Database& db, std::int64_t id) {
    auto q = run(db, "reading customer " + std::to_string(id),
                 columns + QStringLiteral(" WHERE id = ?"), {var(id)});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return make_error("there is no customer " + std::to_string(id));
    }
    return read(*q);
}

Result<std::vector<Customer>> list_customers(Database& db) {
    auto q = run(db, "listing customers", columns + QStringLiteral(" ORDER BY name, id"));
    if (!q) {
        return q.error();
    }
    std::vector<Customer> out;
    while (q->next()) {
        out.push_back(read(*q));
    }
    return out;
}

} // namespace triaxcal::store
