// What every screen of the desktop application shares: the database (the GUI thread's own
// connection; the calibration runner opens another on its thread), its path, the rig
// configuration, and who is signed in. Owned by main(); screens get a reference.
#pragma once

#include <triaxcal/rig/rig_config.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/users.hpp>

#include <QObject>
#include <QString>

#include <optional>

namespace triaxcal::ui {

class AppContext : public QObject {
    Q_OBJECT

public:
    AppContext(store::Database& db, QString database_path, rig::RigConfig rig_config,
               QObject* parent = nullptr)
        : QObject(parent), db_(db), database_path_(std::move(database_path)),
          rig_config_(std::move(rig_config)) {}

    store::Database& db() { return db_; }
    const QString& database_path() const { return database_path_; }
    const rig::RigConfig& rig_config() const { return rig_config_; }
    void set_rig_config(rig::RigConfig config) { rig_config_ = std::move(config); }

    /// Who is signed in; nothing before sign-in.
    const std::optional<store::User>& user() const { return user_; }
    void set_user(std::optional<store::User> user) {
        user_ = std::move(user);
        emit userChanged();
    }
    /// The audit trail's actor for something the signed-in user does, with the reason.
    store::Actor actor(std::string reason) const {
        return user_ ? store::Actor{user_->id, user_->username, std::move(reason)}
                     : store::system_actor(std::move(reason));
    }
    /// Settings → simulated rig: the demo's short sweep (4 frequencies) instead of the full one.
    bool fast_sweep() const { return fast_sweep_; }
    void set_fast_sweep(bool fast) { fast_sweep_ = fast; }

    /// Settings → units: how sensitivities are shown (stored results are always LSB/(m/s²)).
    enum class SensitivityUnit { lsb_per_ms2, lsb_per_g };
    SensitivityUnit sensitivity_unit() const { return sensitivity_unit_; }
    void set_sensitivity_unit(SensitivityUnit unit) {
        if (unit != sensitivity_unit_) {
            sensitivity_unit_ = unit;
            emit unitsChanged();
        }
    }
    /// The factor from LSB/(m/s²) to the chosen unit, and the unit's label.
    double sensitivity_factor() const {
        return sensitivity_unit_ == SensitivityUnit::lsb_per_g ? standard_gravity : 1.0;
    }
    QString sensitivity_label() const {
        return sensitivity_unit_ == SensitivityUnit::lsb_per_g ? QStringLiteral("LSB/g")
                                                               : QStringLiteral("LSB/(m/s²)");
    }
    static constexpr double standard_gravity = 9.80665; ///< g_n, m/s² (CGPM 1901)

signals:
    void userChanged();
    void unitsChanged();
    /// Something the other screens show was written (a session, a device, a user …).
    void databaseChanged();

private:
    store::Database& db_;
    QString database_path_;
    rig::RigConfig rig_config_;
    std::optional<store::User> user_;
    bool fast_sweep_ = false;
    SensitivityUnit sensitivity_unit_ = SensitivityUnit::lsb_per_ms2;
};

/// The bench the laboratory configured in Settings (the "rig_config" setting, FORMATS.md's
/// rig configuration JSON); the simulated rig when none was saved. An unreadable setting is an
/// error naming it.
Result<rig::RigConfig> stored_rig_config(store::Database& db);
/// Checks `config` (rig::check_rig_config) and saves it as the laboratory's bench, audited.
Result<bool> save_rig_config(store::Database& db, const store::Actor& actor,
                             const rig::RigConfig& config);

} // namespace triaxcal::ui
