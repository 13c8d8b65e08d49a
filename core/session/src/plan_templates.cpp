// Saved calibration plans (plan_templates.hpp).
#include <triaxcal/session/plan_templates.hpp>
#include <triaxcal/store/settings.hpp>

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>

namespace triaxcal::session {

namespace {

Result<QJsonArray> stored(store::Database& db) {
    auto text = store::get_setting(db, plan_templates_key);
    if (!text) {
        return text.error();
    }
    if (!*text) {
        return QJsonArray();
    }
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(**text));
    if (!doc.isArray()) {
        return make_error("the setting plan_templates is not a JSON array of templates");
    }
    return doc.array();
}

Result<bool> store_all(store::Database& db, const store::Actor& actor, const QJsonArray& all) {
    return store::set_setting(
        db, actor, plan_templates_key,
        QJsonDocument(all).toJson(QJsonDocument::Compact).toStdString());
}

} // namespace

Result<std::vector<PlanTemplate>> list_plan_templates(store::Database& db) {
    auto all = stored(db);
    if (!all) {
        return all.error();
    }
    std::vector<PlanTemplate> out;
    for (const QJsonValue& v : *all) {
        const QJsonObject o = v.toObject();
        const QString name = o.value(QStringLiteral("name")).toString();
        auto plan = calibration_plan_from_json(
            o.value(QStringLiteral("plan")).toObject(),
            QStringLiteral("plan template '%1'").arg(name));
        if (!plan) {
            return plan.error();
        }
        out.push_back({name.toStdString(), std::move(*plan)});
    }
    std::sort(out.begin(), out.end(),
              [](const PlanTemplate& a, const PlanTemplate& b) { return a.name < b.name; });
    return out;
}

Result<bool> save_plan_template(store::Database& db, const store::Actor& actor,
                                const PlanTemplate& t) {
    if (t.name.find_first_not_of(" \t") == std::string::npos) {
        return make_error("a plan template needs a name");
    }
    if (auto ok = check_plan(t.plan); !ok) {
        return make_error("plan template '" + t.name + "': " + ok.error().message);
    }
    auto all = stored(db);
    if (!all) {
        return all.error();
    }
    const QString name = QString::fromStdString(t.name);
    QJsonArray next;
    for (const QJsonValue& v : *all) {
        if (v.toObject().value(QStringLiteral("name")).toString() != name) {
            next.append(v);
        }
    }
    next.append(QJsonObject{{QStringLiteral("name"), name},
                            {QStringLiteral("plan"), to_json(t.plan)}});
    return store_all(db, actor, next);
}

Result<bool> delete_plan_template(store::Database& db, const store::Actor& actor,
                                  std::string_view name) {
    auto all = stored(db);
    if (!all) {
        return all.error();
    }
    const QString wanted = QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
    QJsonArray next;
    for (const QJsonValue& v : *all) {
        if (v.toObject().value(QStringLiteral("name")).toString() != wanted) {
            next.append(v);
        }
    }
    if (next.size() == all->size()) {
        return false;
    }
    auto ok = store_all(db, actor, next);
    return ok ? Result<bool>(true) : Result<bool>(ok.error());
}

} // namespace triaxcal::session
