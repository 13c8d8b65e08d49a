// triaxcal: the desktop application. Opens the laboratory's database (--db, or triaxcal.sqlite
// in the user's application data folder), uses the rig configuration stored in it (the
// simulated rig when there is none) and shows the main window.
#include <triaxcal/store/database.hpp>
#include <triaxcal/ui/app_context.hpp>
#include <triaxcal/ui/language.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QMessageBox>
#include <QStandardPaths>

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
    triaxcal::ui::MainWindow window(context);
    window.show();
    return QApplication::exec();
}
