// The application's languages: English (the source) and Italian (translations/triaxcal_it.ts,
// built into triaxcal_ui's resources by qt_add_translations). The choice is kept in QSettings
// ("language": "en" or "it"; empty: the system's language when it is one of them).
#pragma once

#include <QString>
#include <QStringList>

class QCoreApplication;
class QTranslator;

namespace triaxcal::ui {

/// The language codes the application has ("en", "it").
QStringList available_languages();
/// The saved choice, or the system's language when it is available, else "en".
QString chosen_language();
void save_language(const QString& code);
/// Installs `translator` with `code`'s translation into `app` (English: removes it). Returns
/// false when the translation is missing (the interface then stays English).
bool apply_language(QCoreApplication& app, QTranslator& translator, const QString& code);

} // namespace triaxcal::ui
