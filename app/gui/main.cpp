// triaxcal: the desktop application. Opens the laboratory's database (--db, or the per-user
// default that triaxcal-cli opens too: store::default_database_path()), uses the rig configuration
// stored in it (the simulated rig when there is none) and shows the main window. On the simulated
// bench it also gives the laboratory its certificate signing key on first start (lab_identity.hpp).
#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/ui/app_context.hpp>
#include <triaxcal/ui/language.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QApplication>
#include <QCommandLineParser>
#include <QLoggingCategory>
#include <QMessageBox>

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

void name_the_application() {
    QCoreApplication::setApplicationName(QStringLiteral("TriaxCal"));
    QCoreApplication::setOrganizationName(QStringLiteral("TriaxCal"));
    QCoreApplication::setApplicationVersion(QStringLiteral(TRIAXCAL_VERSION));
}

void describe_options(QCommandLineParser& parser) {
    parser.setApplicationDescription(QCoreApplication::translate(
        "main", "Calibration of 3-axis accelerometers on a vibration exciter."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption({QStringLiteral("db"),
                      QCoreApplication::translate("main", "The database file."),
                      QStringLiteral("FILE")});
    parser.addOption(
        {QStringLiteral("short-sweep"),
         QCoreApplication::translate("main", "Offer the short sweep (4 frequencies) first.")});
}

/// --help and --version answer without a window system (over ssh, in a script, on a server
/// where only triaxcal-cli is used): a QApplication would need a display first.
bool only_help_or_version(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if (a == "-h" || a == "--help" || a == "-?" || a == "--help-all" || a == "-v" ||
            a == "--version") {
            return true;
        }
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    if (only_help_or_version(argc, argv)) {
        QCoreApplication app(argc, argv);
        name_the_application();
        triaxcal::ui::use_language(triaxcal::ui::chosen_language());
        QCommandLineParser parser;
        describe_options(parser);
        parser.process(app); // prints and exits
        return 0;
    }
    QApplication app(argc, argv);
    name_the_application();
    // The desktop's name for the running program (packaging/org.triaxcal.TriaxCal.desktop), for
    // the taskbar and Wayland's window list; MainWindow gives every window the icon.
    QGuiApplication::setDesktopFileName(QStringLiteral("org.triaxcal.TriaxCal"));

    // The language chosen in Settings (or the system's), before any window is made.
    triaxcal::ui::use_language(triaxcal::ui::chosen_language());

    QCommandLineParser parser;
    describe_options(parser);
    parser.process(app);

    QString path = parser.value(QStringLiteral("db"));
    if (path.isEmpty()) {
        path = triaxcal::store::default_database_path(); // Database::open makes its folder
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
