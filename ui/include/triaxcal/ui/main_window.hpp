// The application window: sign-in (or the first start's laboratory setup) first, then a
// navigation list on the left (Home, Calibrate, Results, Review, Uncertainty workbench,
// Reference sensors, Planes, Devices and customers, Users, Settings) over the screens. A
// language chosen in Settings applies at once: the window builds its screens again in it (after
// a running measurement or workbench evaluation has ended; the workbench's model is kept).
// Screens talk to each other only through this window's connections and the shared AppContext.
// Its Help menu opens the operator's, metrologist's and administrator's guides (guides.hpp) in a
// window beside it, F1 the one of the signed-in user's role, and the About box.
#pragma once

#include <triaxcal/ui/app_context.hpp>
#include <triaxcal/ui/guides.hpp>

#include <QIcon>
#include <QMainWindow>
#include <QPointer>

#include <array>

class QAction;
class QListWidget;
class QMessageBox;
class QStackedWidget;

namespace triaxcal::ui {

/// TriaxCal's icon (packaging/org.triaxcal.TriaxCal.svg, built into triaxcal_ui's resources as
/// :/triaxcal/org.triaxcal.TriaxCal.svg), drawn at the usual icon sizes; null if it is missing.
QIcon application_icon();

class CalibratePage;
class GuideViewer;
class HomePage;
class PlanesPage;
class ResultsPage;
class ReviewPage;
class WorkbenchPage;

class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(AppContext& context, QWidget* parent = nullptr);

    /// In the navigation list's order (its row is the screen's value).
    enum class Screen {
        home,
        calibrate,
        results,
        review,
        workbench,
        references,
        planes,
        devices,
        users,
        settings
    };
    void show_screen(Screen screen);

    /// Opens (or raises) the guides' window on `guide`.
    void show_guide(Guide guide);
    /// The guides' window, once a guide has been opened.
    GuideViewer* guide_viewer() const;
    /// Shows the About box (not modal).
    void show_about();

signals:
    /// The screens were built again in another language (Settings → Language).
    void languageChanged(const QString& code);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    /// Builds the screens and the menu in the current language (again after a switch: widgets
    /// made in code do not retranslate themselves, and a screen built anew shows its records
    /// from the database as before).
    void build();
    /// Switches to the language chosen in Settings unless a measurement runs (then when it ends).
    void apply_pending_language();
    void signed_in();
    void show_signed_in_status();
    void sign_out();
    /// Session → Change my password: the signed-in user's own, with the old one.
    void change_password();
    void build_help_menu();
    /// F1 (QKeySequence::HelpContents) on the guide of the signed-in user's role.
    void update_help_shortcut();

    AppContext& context_;
    QStackedWidget* outer_ = nullptr; ///< sign-in | first start | the application
    QListWidget* navigation_ = nullptr;
    QStackedWidget* screens_ = nullptr;
    HomePage* home_ = nullptr;
    CalibratePage* calibrate_ = nullptr;
    ResultsPage* results_ = nullptr;
    ReviewPage* review_ = nullptr;
    WorkbenchPage* workbench_ = nullptr;
    PlanesPage* planes_ = nullptr;
    QString pending_language_;
    std::array<QAction*, 3> guide_actions_{}; ///< by Guide
    QPointer<GuideViewer> guide_viewer_;
    QPointer<QMessageBox> about_;
};

} // namespace triaxcal::ui
