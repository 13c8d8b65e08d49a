// triaxcal: the desktop application. Opens the laboratory's database (--db, or triaxcal.sqlite
// in the user's application data folder), uses the rig configuration stored in it (the
// simulated rig when there is none) and shows the main window. On the simulated bench it also
// gives the laboratory its certificate signing key on first start (lab_identity.hpp).
#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/ui/app_context.hpp>
#include <triaxcal/ui/language.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QLoggingCategory>
#include <QMessageBox>
#include <QStandardPaths>

#include <memory>

namespace {

Q_LOGGING_CATEGORY(lc_gui, "triaxcal.gui")

/// On the simulated bench the laboratory's signing key (self-signed) is made on first start, once
/// the laboratory is named (its certificate names it): true when there is a key now or nothing
/// is to be done. A failure is logged and does not stop the start; issuing a certificate says
/// what is missing then.
bool ensure_simulated_laboratory_key(triaxcal::ui::AppContext& context) {
    namespace session = triaxcal::session;
    if (!context.rig_config().fully_simulated()) {
        return true;
    }
    auto lab = triaxcal::store::get_laboratory(context.db());
    if (!lab || !*lab) {
        return false; // the first start's form names it first
    }
    auto certificate = session::laboratory_certificate(context.db());
    if (certificate && *certificate) {
        return true;
    }
    auto key = session::ensure_laboratory_key(
        context.db(), triaxcal::store::system_actor("first start on the simulated bench"));
    if (!key) {
        qCWarning(lc_gui, "The laboratory's signing key cannot be made: %s",
                  key.error().message.c_str());
    } else {
        qCInfo(lc_gui, "The laboratory's signing key was made (self-signed, simulated bench)");
    }
    return true; // tried once
}

} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("TriaxCal"));
    QApplication::setOrganizationName(QStringLiteral("TriaxCal"));
    QApplication::setApplicationVersion(QStringLiteral(TRIAXCAL_VERSION));

    // The language chosen in Settings (or the system's), before any window is made.
    triaxcal::ui::use_language(triaxcal::ui::chosen_language());

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate(
        "main", "Calibration of 3-axis accelerometers on a vibration exciter."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption({QStringLiteral("db"), QApplication::translate("main", "The database file."),
                      QStringLiteral("FILE")});
    parser.addOption(
        {QStringLiteral("short-sweep"),
         QApplication::translate("main", "Offer the short sweep (4 frequencies) first.")});
    parser.process(app);

    QString path = parser.value(QStringLiteral("db"));
    if (path.isEmpty()) {
        const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
        QDir().mkpath(folder);
        path = folder + QStringLiteral("/triaxcal.sqlite");
    }
    auto db = triaxcal::store::Database::open(path);
    if (!db) {
        QMessageBox::critical(
            nullptr, QApplication::translate("main", "TriaxCal"),
            QApplication::translate("main", "The database %1 cannot be opened:\n%2")
                .arg(path, QString::fromStdString(db.error().message)));
        return 1;
    }
    // The bench saved under Settings; every instrument simulated when none was saved.
    auto rig = triaxcal::ui::stored_rig_config(*db);
    if (!rig) {
        QMessageBox::warning(
            nullptr, QApplication::translate("main", "TriaxCal"),
            QApplication::translate("main", "The saved bench cannot be used, so the simulated "
                                            "rig is used instead; correct it under Settings.\n%1")
                .arg(QString::fromStdString(rig.error().message)));
    }
    triaxcal::ui::AppContext context(*db, path, rig ? *rig : triaxcal::rig::RigConfig{});
    context.set_fast_sweep(parser.isSet(QStringLiteral("short-sweep")));
    if (!ensure_simulated_laboratory_key(context)) {
        // A new database: the key follows once the first start has saved the laboratory.
        auto connection = std::make_shared<QMetaObject::Connection>();
        *connection = QObject::connect(&context, &triaxcal::ui::AppContext::databaseChanged,
                                       &context, [&context, connection] {
                                           if (ensure_simulated_laboratory_key(context)) {
                                               QObject::disconnect(*connection);
                                           }
                                       });
    }
    triaxcal::ui::MainWindow window(context);
    window.show();
    return QApplication::exec();
}
