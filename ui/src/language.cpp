// The application's languages (language.hpp).
#include <triaxcal/ui/language.hpp>

#include <QCoreApplication>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace triaxcal::ui {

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

bool apply_language(QCoreApplication& app, QTranslator& translator, const QString& code) {
    QCoreApplication::removeTranslator(&translator);
    if (code == QLatin1String("en")) {
        return true;
    }
    if (!translator.load(QStringLiteral(":/i18n/triaxcal_%1.qm").arg(code))) {
        return false;
    }
    return app.installTranslator(&translator);
}

} // namespace triaxcal::ui
