// The laboratory the workbench's GUI tests work in: a temporary database with its laboratory
// and administrator, the application context over it, and users added by role.
#pragma once

#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QTemporaryDir>
#include <QtGlobal>

#include <cstdint>
#include <memory>
#include <optional>

namespace triaxcal::test {

struct WorkbenchLab {
    QTemporaryDir dir;
    std::optional<store::Database> db;
    std::unique_ptr<ui::AppContext> context; ///< destroyed before the database it refers to
    std::int64_t admin_id = 0;

    /// A fixture that cannot be set up ends the test program (qFatal) with the reason.
    WorkbenchLab() {
        const QString path = dir.filePath(QStringLiteral("lab.db"));
        auto opened = store::Database::open(path);
        if (!opened) {
            qFatal("%s", opened.error().message.c_str());
        }
        db.emplace(std::move(*opened));
        context = std::make_unique<ui::AppContext>(*db, path, rig::RigConfig{});
        store::Laboratory lab;
        lab.name = "Vibration Lab";
        auto admin = session::create_first_administrator(*db, lab, "admin", "Ada Administrator",
                                                         "correct horse battery");
        if (!admin) {
            qFatal("%s", admin.error().message.c_str());
        }
        admin_id = admin->id;
    }

    store::User add(store::Role role, const char* username) {
        auto hash = session::hash_password("a long enough password");
        store::User user;
        user.username = username;
        user.full_name = username;
        user.role = role;
        auto added = session::add_user(*db, admin_id, user, *hash);
        if (!added) {
            qFatal("%s", added.error().message.c_str());
        }
        return *added;
    }
};

} // namespace triaxcal::test
