// The application's languages: English (the source) and Italian (translations/triaxcal_it.ts,
// built into triaxcal_ui's resources by qt_add_translations, and installed by the package as
// share/triaxcal/translations/triaxcal_it.qm, which is used first when it is there). The choice is
// kept in QSettings
// ("language": "en" or "it"; empty: the system's language when it is one of them). The
// application has one translator, installed by use_language(); switching languages while the
// program runs is MainWindow's (it builds its screens again in the new language).
#pragma once

#include <QString>
#include <QStringList>

namespace triaxcal::ui {

/// The language codes the application has ("en", "it").
QStringList available_languages();
/// The saved choice, or the system's language when it is available, else "en".
QString chosen_language();
void save_language(const QString& code);
/// Translates the running application into `code` (English: no translator), TriaxCal's strings
/// and Qt's own (qtbase_<code>.qm from Qt's translations folder, when installed). Returns false
/// when TriaxCal's translation is missing (the interface then stays English). Call on the GUI
/// thread after the QCoreApplication exists.
bool use_language(const QString& code);
/// The compiled translation use_language() loads for `code`: the installed file
/// (installed_translations_folder()/triaxcal_<code>.qm) when there is one, else the one built
/// into the program (:/i18n/…); empty when neither exists.
QString translation_file(const QString& code);
/// `<folder of the program>/../share/triaxcal/translations`: /usr/share/triaxcal/translations for
/// /usr/bin/triaxcal.
QString installed_translations_folder();
/// The language use_language() last installed ("en" before any call).
QString language_in_use();

} // namespace triaxcal::ui
