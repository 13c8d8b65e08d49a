// The laboratory's bench as a setting (app_context.hpp).
#include <triaxcal/rig/rig.hpp>
#include <triaxcal/store/settings.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QJsonDocument>

namespace triaxcal::ui {

namespace {
constexpr std::string_view rig_config_key = "rig_config";
}

Result<rig::RigConfig> stored_rig_config(store::Database& db) {
    auto text = store::get_setting(db, rig_config_key);
    if (!text) {
        return text.error();
    }
    if (!*text) {
        return rig::RigConfig{};
    }
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(**text));
    return rig::rig_config_from_json(doc.object(),
                                     QStringLiteral("the laboratory's rig configuration (Settings)"));
}

Result<bool> save_rig_config(store::Database& db, const store::Actor& actor,
                             const rig::RigConfig& config) {
    if (auto ok = rig::check_rig_config(config, QStringLiteral("the bench")); !ok) {
        return ok.error();
    }
    return store::set_setting(
        db, actor, rig_config_key,
        QJsonDocument(rig::to_json(config)).toJson(QJsonDocument::Compact).toStdString());
}

} // namespace triaxcal::ui
