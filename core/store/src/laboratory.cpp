// The laboratory row (laboratory.hpp).
#include "sql.hpp"

#include <triaxcal/store/laboratory.hpp>

namespace triaxcal::store {

using namespace detail;

Result<std::optional<Laboratory>> get_laboratory(Database& db) {
    auto q = run(db, "reading the laboratory",
                 QStringLiteral("SELECT name, address, accreditation, contact, updated_at "
                                "FROM laboratory WHERE id = 1"));
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return std::optional<Laboratory>{};
    }
    return std::optional<Laboratory>{Laboratory{
        str(q->value(0)), str(q->value(1)), str(q->value(2)), str(q->value(3)), str(q->value(4))}};
}

Result<bool> save_laboratory(Database& db, const Actor& actor, const Laboratory& lab) {
    const std::string what = "saving the laboratory '" + lab.name + "'";
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    if (auto ok = require_text(lab.name, "name", what); !ok) {
        return ok.error();
    }
    return db.transaction([&]() -> Result<bool> {
        auto before = row_json(db, "laboratory", "id", var(1));
        if (!before) {
            return before.error();
        }
        auto q = run(db, what,
                     QStringLiteral("INSERT INTO laboratory (id, name, address, accreditation, "
                                    "contact, updated_at) VALUES (1, ?, ?, ?, ?, ?) "
                                    "ON CONFLICT (id) DO UPDATE SET name = excluded.name, "
                                    "address = excluded.address, accreditation = "
                                    "excluded.accreditation, contact = excluded.contact, "
                                    "updated_at = excluded.updated_at"),
                     {var(lab.name), var(lab.address), var(lab.accreditation), var(lab.contact),
                      var(db.now())});
        if (!q) {
            return q.error();
        }
        return audit_row(db, actor, *before ? "update" : "insert", "laboratory", 1, *before);
    });
}

} // namespace triaxcal::store
