// Devices under test (devices.hpp).
#include "sql.hpp"

#include <triaxcal/store/devices.hpp>

namespace triaxcal::store {

using namespace detail;

namespace {

const QString columns =
    QStringLiteral("SELECT id, customer_id, manufacturer, model, serial, "
                   "lsb_per_g, range_g, odr_hz, notes, created_at FROM devices");

Device read(const QSqlQuery& q) {
    Device d;
    d.id = q.value(0).toLongLong();
    d.customer_id = opt_int(q.value(1));
    d.manufacturer = str(q.value(2));
    d.model = str(q.value(3));
    d.serial = str(q.value(4));
    d.lsb_per_g = q.value(5).toDouble();
    d.range_g = q.value(6).toDouble();
    d.odr_hz = q.value(7).toDouble();
    d.notes = str(q.value(8));
    d.created_at = str(q.value(9));
    return d;
}

Result<bool> validate(const Device& d, const std::string& what) {
    for (auto r : {require_text(d.model, "model", what), require_text(d.serial, "serial", what),
                   require_positive(d.lsb_per_g, "lsb_per_g", what),
                   require_positive(d.range_g, "range_g", what),
                   require_positive(d.odr_hz, "odr_hz", what)}) {
        if (!r) {
            return r;
        }
    }
    return true;
}

} // namespace

Result<std::int64_t> insert_device(Database& db, const Actor& actor, const Device& d) {
    const std::string what = "adding device " + d.manufacturer + " " + d.model + " " + d.serial;
    if (auto ok = validate(d, what); !ok) {
        return ok.error();
    }
    return audited_insert(db, actor, what, "devices",
                          QStringLiteral("INSERT INTO devices (customer_id, manufacturer, model, "
                                         "serial, lsb_per_g, range_g, odr_hz, notes, created_at) "
                                         "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"),
                          {var(d.customer_id), var(d.manufacturer), var(d.model), var(d.serial),
                           var(d.lsb_per_g), var(d.range_g), var(d.odr_hz), var(d.notes),
                           var(db.now())});
}

Result<bool> update_device(Database& db, const Actor& actor, const Device& d) {
    const std::string what = "updating device " + std::to_string(d.id);
    if (auto ok = validate(d, what); !ok) {
        return ok.error();
    }
    return audited_update(db, actor, what, "devices", "device", d.id, [&]() -> Result<bool> {
        auto q = run(db, what,
                     QStringLiteral("UPDATE devices SET customer_id = ?, manufacturer = ?, "
                                    "model = ?, serial = ?, lsb_per_g = ?, range_g = ?, "
                                    "odr_hz = ?, notes = ? WHERE id = ?"),
                     {var(d.customer_id), var(d.manufacturer), var(d.model), var(d.serial),
                      var(d.lsb_per_g), var(d.range_g), var(d.odr_hz), var(d.notes), var(d.id)});
        return q ? Result<bool>(true) : Result<bool>(q.error());
    });
}

Result<Device> get_device(Database& db, std::int64_t id) {
    auto q = run(db, "reading device " + std::to_string(id),
                 columns + QStringLiteral(" WHERE id = ?"), {var(id)});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return make_error("there is no device " + std::to_string(id));
    }
    return read(*q);
}

Result<std::optional<Device>> find_device(Database& db, std::string_view manufacturer,
                                          std::string_view model, std::string_view serial) {
    auto q = run(db, "looking up a device",
                 columns + QStringLiteral(" WHERE manufacturer = ? AND model = ? AND serial = ?"),
                 {var(manufacturer), var(model), var(serial)});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return std::optional<Device>{};
    }
    return std::optional<Device>{read(*q)};
}

Result<std::vector<Device>> list_devices(Database& db) {
    auto q = run(db, "listing devices",
                 columns + QStringLiteral(" ORDER BY manufacturer, model, serial"));
    if (!q) {
        return q.error();
    }
    std::vector<Device> out;
    while (q->next()) {
        out.push_back(read(*q));
    }
    return out;
}

} // namespace triaxcal::store
