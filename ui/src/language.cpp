// The application's languages (language.hpp).
#include <triaxcal/ui/language.hpp>

#include <QCoreApplication>
#include <QLocale>
#include <QPointer>
#include <QSettings>
#include <QTranslator>

namespace triaxcal::ui {

namespace {

// The one translator, owned by the application object (so it goes with it) and watched by a
// QPointer (so a test that makes a new application gets a new translator).
QPointer<QTranslator>& translator() {
    static QPointer<QTranslator> instance;
    return instance;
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

bool use_language(const QString& code) {
    QCoreApplication* app = QCoreApplication::instance();
    if (!app) {
        return false;
    }
    QPointer<QTranslator>& t = translator();
    if (!t) {
        t = new QTranslator(app);
    }
    QCoreApplication::removeTranslator(t);
    in_use() = QStringLiteral("en");
    if (code == QLatin1String("en")) {
        return true;
    }
    if (!t->load(QStringLiteral(":/i18n/triaxcal_%1.qm").arg(code)) ||
        !QCoreApplication::installTranslator(t)) {
        return false;
    }
    in_use() = code;
    return true;
}

QString language_in_use() {
    return in_use();
}

} // namespace triaxcal::ui
