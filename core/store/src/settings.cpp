// Settings and the laboratory's budget defaults (settings.hpp).
#include "json_codec.hpp"
#include "sql.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/settings.hpp>

#include <QJsonObject>

#include <cmath>

namespace triaxcal::store {

using namespace detail;

namespace {

struct BudgetField {
    const char* key;
    double engine::BudgetDefaults::*member;
    bool positive; ///< must be > 0 (otherwise >= 0)
};

constexpr BudgetField budget_fields[] = {
    {"reference_sensitivity", &engine::BudgetDefaults::reference_sensitivity, true},
    {"reference_U_rel_percent", &engine::BudgetDefaults::reference_U_rel_percent, false},
    {"reference_k", &engine::BudgetDefaults::reference_k, true},
    {"daq_gain_halfwidth_rel", &engine::BudgetDefaults::daq_gain_halfwidth_rel, false},
    {"tilt_halfwidth_deg", &engine::BudgetDefaults::tilt_halfwidth_deg, false},
    {"rotation_halfwidth_deg", &engine::BudgetDefaults::rotation_halfwidth_deg, false},
    {"spurious_amplitude_halfwidth_ms2", &engine::BudgetDefaults::spurious_amplitude_halfwidth_ms2,
     false},
    {"spurious_phase_u_deg", &engine::BudgetDefaults::spurious_phase_u_deg, false},
    {"spurious_phase_dof", &engine::BudgetDefaults::spurious_phase_dof, true},
};

std::string_view to_string(engine::ThdModel m) {
    return m == engine::ThdModel::rms_difference ? "rms_difference" : "fundamental_bound";
}

} // namespace

Result<std::optional<std::string>> get_setting(Database& db, std::string_view key) {
    auto q = run(db, "reading setting '" + std::string(key) + "'",
                 QStringLiteral("SELECT value_json FROM settings WHERE key = ?"), {var(key)});
    if (!q) {
        return q.error();
    }
    if (!q->next()) {
        return std::optional<std::string>{};
    }
    return std::optional<std::string>{str(q->value(0))};
}

Result<bool> set_setting(Database& db, const Actor& actor, std::string_view key,
                         std::string_view value_json) {
    const std::string what = "setting '" + std::string(key) + "'";
    if (auto ok = check_actor(actor, what); !ok) {
        return ok.error();
    }
    if (auto ok = require_text(key, "key", what); !ok) {
        return ok.error();
    }
    auto value = parse_json(value_json, what);
    if (!value) {
        return value.error();
    }
    const std::string canonical = compact_json(*value);
    return db.transaction([&]() -> Result<bool> {
        auto before = row_json(db, "settings", "key", var(key));
        if (!before) {
            return before.error();
        }
        auto q = run(db, what,
                     QStringLiteral("INSERT INTO settings (key, value_json, updated_at) VALUES "
                                    "(?, ?, ?) ON CONFLICT (key) DO UPDATE SET value_json = "
                                    "excluded.value_json, updated_at = excluded.updated_at"),
                     {var(key), var(canonical), var(db.now())});
        if (!q) {
            return q.error();
        }
        auto after = row_json(db, "settings", "key", var(key));
        if (!after) {
            return after.error();
        }
        auto audited = append_audit(
            db, actor, *before ? "update" : "insert", "settings", std::nullopt,
            *before ? std::optional<std::string>(compact_json(**before)) : std::nullopt,
            *after ? std::optional<std::string>(compact_json(**after)) : std::nullopt);
        return audited ? Result<bool>(true) : Result<bool>(audited.error());
    });
}

std::string budget_defaults_to_json(const engine::BudgetDefaults& defaults) {
    QJsonObject o;
    for (const BudgetField& f : budget_fields) {
        o.insert(QLatin1String(f.key), defaults.*(f.member));
    }
    o.insert(QStringLiteral("thd_model"), qs(to_string(defaults.thd_model)));
    return compact_json(o);
}

Result<engine::BudgetDefaults> budget_defaults_from_json(std::string_view json,
                                                         std::string_view source) {
    const std::string where = "budget defaults (" + std::string(source) + ")";
    auto o = parse_json_object(json, where);
    if (!o) {
        return o.error();
    }
    engine::BudgetDefaults d;
    for (const BudgetField& f : budget_fields) {
        const QJsonValue v = o->value(QLatin1String(f.key));
        if (v.isUndefined()) {
            continue;
        }
        const double x = v.toDouble(std::nan(""));
        if (!v.isDouble() || !std::isfinite(x) || (f.positive ? x <= 0.0 : x < 0.0)) {
            return make_error(where + ": " + f.key + " must be a number " +
                              (f.positive ? "> 0" : ">= 0"));
        }
        d.*(f.member) = x;
    }
    const QJsonValue thd = o->value(QStringLiteral("thd_model"));
    if (!thd.isUndefined()) {
        if (thd.toString() == QLatin1String("rms_difference")) {
            d.thd_model = engine::ThdModel::rms_difference;
        } else if (thd.toString() == QLatin1String("fundamental_bound")) {
            d.thd_model = engine::ThdModel::fundamental_bound;
        } else {
            return make_error(where + ": thd_model must be \"rms_difference\" or "
                                      "\"fundamental_bound\"");
        }
    }
    return d;
}

Result<engine::BudgetDefaults> get_budget_defaults(Database& db) {
    auto text = get_setting(db, budget_defaults_key);
    if (!text) {
        return text.error();
    }
    if (!*text) {
        return engine::BudgetDefaults{};
    }
    return budget_defaults_from_json(**text,
                                     "setting budget_defaults of " + db.path().toStdString());
}

Result<bool> set_budget_defaults(Database& db, const Actor& actor,
                                 const engine::BudgetDefaults& defaults) {
    const std::string json = budget_defaults_to_json(defaults);
    // Refuse what could not be read back (e.g. a negative half-width).
    if (auto ok = budget_defaults_from_json(json, "the new values"); !ok) {
        return ok.error();
    }
    return set_setting(db, actor, budget_defaults_key, json);
}

} // namespace triaxcal::store
