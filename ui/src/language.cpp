// The application's languages (language.hpp).
#include <triaxcal/ui/language.hpp>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QSettings>
#include <QTranslator>

namespace triaxcal::ui {

namespace {

// The two translators (TriaxCal's own and Qt's, for the standard dialogs and buttons), owned by
// the application object (so they go with it) and watched by QPointers (so a test that makes a
// new application gets new translators).
QPointer<QTranslator>& translator() {
    static QPointer<QTranslator> instance;
    return instance;
}
QPointer<QTranslator>& qt_translator() {
    static QPointer<QTranslator> instance;
    return instance;
}

QTranslator* fresh(QPointer<QTranslator>& t, QCoreApplication* app) {
    if (!t) {
        t = new QTranslator(app);
    }
    QCoreApplication::removeTranslator(t);
    return t;
}

QString& in_use() {
    static QString code = QStringLiteral("en");
    return code;
}

} // namespace

QStringList available_languages() {
    return {QStringLiteral("en"), QStringLiteral("it")};
}

QString chosen_language() {
    const QString saved = QSettings().value(QStringLiteral("language")).toString();
    if (available_languages().contains(saved)) {
        return saved;
    }
    const QString system = QLocale::system().name().left(2);
    return available_languages().contains(system) ? system : QStringLiteral("en");
}

void save_language(const QString& code) {
    QSettings().setValue(QStringLiteral("language"), code);
}

QString installed_translations_folder() {
    return QDir::cleanPath(QCoreApplication::applicationDirPath() +
                           QStringLiteral("/../share/triaxcal/translations"));
}

QString translation_file(const QString& code) {
    const QString installed =
        installed_translations_folder() + QStringLiteral("/triaxcal_%1.qm").arg(code);
    if (QFileInfo(installed).isFile()) {
        return installed;
    }
    const QString embedded = QStringLiteral(":/i18n/triaxcal_%1.qm").arg(code);
    return QFileInfo::exists(embedded) ? embedded : QString();
}

bool use_language(const QString& code) {
    QCoreApplication* app = QCoreApplication::instance();
    if (!app) {
        return false;
    }
    QTranslator* own = fresh(translator(), app);
    QTranslator* qt = fresh(qt_translator(), app);
    in_use() = QStringLiteral("en");
    if (code == QLatin1String("en")) {
        return true;
    }
    const QString file = translation_file(code);
    if (file.isEmpty() || !own->load(file) || !QCoreApplication::installTranslator(own)) {
        return false;
    }
    // Qt's own strings (Cancel, Open, the file dialog): Debian's qt6-translations-l10n, which
    // the package recommends. Without it those stay English; TriaxCal's own are translated.
    if (qt->load(QLocale(code), QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt);
    }
    in_use() = code;
    return true;
}

QString language_in_use() {
    return in_use();
}

} // namespace triaxcal::ui
