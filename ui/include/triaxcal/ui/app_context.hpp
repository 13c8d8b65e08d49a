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

signals:
    void userChanged();
    /// Something the other screens show was written (a session, a device, a user …).
    void databaseChanged();

private:
    store::Database& db_;
    QString database_path_;
    rig::RigConfig rig_config_;
    std::optional<store::User> user_;
    bool fast_sweep_ = false;
};

} // namespace triaxcal::ui
