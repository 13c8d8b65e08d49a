// The application window (main_window.hpp).
#include "calibrate_page.hpp"
#include "characterisation_wizard.hpp"
#include "devices_page.hpp"
#include "first_start_page.hpp"
#include "guide_viewer.hpp"
#include "home_page.hpp"
#include "password_dialog.hpp"
#include "planes_page.hpp"
#include "references_page.hpp"
#include "results_page.hpp"
#include "review_page.hpp"
#include "settings_page.hpp"
#include "sign_in_page.hpp"
#include "users_page.hpp"
#include "workbench_page.hpp"

#include <triaxcal/store/users.hpp>
#include <triaxcal/ui/language.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QAction>
#include <QCloseEvent>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QStackedWidget>
#include <QStatusBar>
#include <QSvgRenderer>
#include <QTimer>

namespace triaxcal::ui {

namespace {
enum OuterPage { sign_in_index = 0, first_start_index = 1, application_index = 2 };
constexpr std::array<Guide, 3> guides{Guide::operator_guide, Guide::metrologist_guide,
                                      Guide::administrator_guide};
} // namespace

QIcon application_icon() {
    // Drawn here rather than by Qt's SVG icon engine, a plugin a system may lack.
    QSvgRenderer svg(QStringLiteral(":/triaxcal/org.triaxcal.TriaxCal.svg"));
    QIcon icon;
    if (!svg.isValid()) {
        return icon;
    }
    for (int size : {16, 22, 24, 32, 48, 64, 128, 256}) {
        QPixmap pixmap(size, size);
        pixmap.fill(Qt::transparent);
        QPainter painter(&pixmap);
        painter.setRenderHint(QPainter::Antialiasing);
        svg.render(&painter);
        painter.end();
        icon.addPixmap(pixmap);
    }
    return icon;
}

MainWindow::MainWindow(AppContext& context, QWidget* parent)
    : QMainWindow(parent), context_(context) {
    setObjectName(QStringLiteral("mainWindow"));
    // The icon of every window of the application (dialogs and the guides too), drawn once.
    if (QGuiApplication::windowIcon().isNull()) {
        QGuiApplication::setWindowIcon(application_icon());
    }
    build();
    connect(&context_, &AppContext::userChanged, this, &MainWindow::update_help_shortcut);
    auto users_list = store::list_users(context_.db());
    outer_->setCurrentIndex(users_list && users_list->empty() ? first_start_index : sign_in_index);
    resize(1280, 860);
}

void MainWindow::build() {
    setWindowTitle(tr("TriaxCal"));
    outer_ = new QStackedWidget(this);
    setCentralWidget(outer_); // deletes the screens of the language before, if any

    auto* sign_in = new SignInPage(context_);
    auto* first_start = new FirstStartPage(context_);
    outer_->addWidget(sign_in);
    outer_->addWidget(first_start);

    auto* application = new QWidget(outer_);
    auto* layout = new QHBoxLayout(application);
    navigation_ = new QListWidget(application);
    navigation_->setObjectName(QStringLiteral("navigation"));
    navigation_->addItems({tr("Home"), tr("Calibrate"), tr("Results"), tr("Review"),
                           tr("Uncertainty workbench"), tr("Reference sensors"), tr("Planes"),
                           tr("Devices and customers"), tr("Users"), tr("Settings")});
    navigation_->setMaximumWidth(navigation_->sizeHintForColumn(0) + 32);
    screens_ = new QStackedWidget(application);
    home_ = new HomePage(context_, screens_);
    calibrate_ = new CalibratePage(context_, screens_);
    results_ = new ResultsPage(context_, screens_);
    review_ = new ReviewPage(context_, screens_);
    workbench_ = new WorkbenchPage(context_, screens_);
    planes_ = new PlanesPage(context_, screens_);
    auto* users = new UsersPage(context_);
    auto* settings = new SettingsPage(context_);
    screens_->addWidget(home_);
    screens_->addWidget(calibrate_);
    screens_->addWidget(results_);
    screens_->addWidget(review_);
    screens_->addWidget(workbench_);
    screens_->addWidget(new ReferencesPage(context_));
    screens_->addWidget(planes_);
    screens_->addWidget(new DevicesPage(context_));
    screens_->addWidget(users);
    screens_->addWidget(settings);
    layout->addWidget(navigation_);
    layout->addWidget(screens_, 1);
    outer_->addWidget(application);

    // The menus of the language before go with their actions (and their shortcuts, F1).
    qDeleteAll(menuBar()->findChildren<QMenu*>(QString(), Qt::FindDirectChildrenOnly));
    menuBar()->clear();
    auto* session_menu = menuBar()->addMenu(tr("&Session"));
    auto* password =
        session_menu->addAction(tr("Change my &password…"), this, &MainWindow::change_password);
    password->setObjectName(QStringLiteral("changePasswordAction"));
    session_menu->addAction(tr("Sign &out"), this, &MainWindow::sign_out)
        ->setObjectName(QStringLiteral("signOutAction"));
    session_menu->addAction(tr("&Quit"), this, &QWidget::close);
    build_help_menu();

    connect(navigation_, &QListWidget::currentRowChanged, screens_, [this](int row) {
        screens_->setCurrentIndex(row);
        if (row == static_cast<int>(Screen::calibrate)) {
            calibrate_->refresh();
        } else if (row == static_cast<int>(Screen::home)) {
            home_->refresh();
        } else if (row == static_cast<int>(Screen::review)) {
            review_->refresh();
        } else if (row == static_cast<int>(Screen::planes)) {
            planes_->refresh();
        } else if (row == static_cast<int>(Screen::workbench)) {
            workbench_->refresh();
        }
    });
    connect(sign_in, &SignInPage::signedIn, this, &MainWindow::signed_in);
    connect(first_start, &FirstStartPage::laboratoryCreated, this, &MainWindow::signed_in);
    connect(home_, &HomePage::newCalibrationRequested, this,
            [this] { show_screen(Screen::calibrate); });
    connect(home_, &HomePage::settingsRequested, this, [this] { show_screen(Screen::settings); });
    connect(home_, &HomePage::referencesRequested, this,
            [this] { show_screen(Screen::references); });
    connect(home_, &HomePage::usersRequested, this, [this] { show_screen(Screen::users); });
    connect(home_, &HomePage::devicesRequested, this, [this] { show_screen(Screen::devices); });
    connect(home_, &HomePage::continueRequested, this, [this](std::int64_t id) {
        show_screen(Screen::calibrate);
        calibrate_->resume(id);
    });
    connect(home_, &HomePage::resultsRequested, this, [this](std::int64_t id) {
        results_->show_session(id);
        show_screen(Screen::results);
    });
    connect(calibrate_, &CalibratePage::resultsReady, this,
            [this](std::shared_ptr<const session::SessionEvaluation> evaluation) {
                results_->show_evaluation(std::move(evaluation));
                show_screen(Screen::results);
            });
    // The chosen language applies at once; the pages are built again after the combo's signal
    // has returned (it is one of the widgets replaced).
    connect(settings, &SettingsPage::languageChosen, this, [this](const QString& code) {
        pending_language_ = code;
        QTimer::singleShot(0, this, &MainWindow::apply_pending_language);
    });
    for (CalibrationRunner* runner : {&calibrate_->runner(), &planes_->wizard().runner()}) {
        connect(runner, &CalibrationRunner::finished, this,
                [this] { QTimer::singleShot(0, this, &MainWindow::apply_pending_language); });
    }
    connect(workbench_, &WorkbenchPage::runFinished, this,
            [this] { QTimer::singleShot(0, this, &MainWindow::apply_pending_language); });
}

void MainWindow::apply_pending_language() {
    if (pending_language_.isEmpty()) {
        return;
    }
    if (calibrate_->running() || planes_->wizard().running()) {
        // The measurement's screens stay as they are until it ends (finished() comes back here).
        statusBar()->showMessage(
            tr("The language changes when the measurement running now has ended."));
        return;
    }
    if (workbench_->running()) {
        statusBar()->showMessage(
            tr("The language changes when the workbench's evaluation has ended."));
        return;
    }
    const QString code = pending_language_;
    pending_language_.clear();
    if (code == language_in_use()) {
        return;
    }
    use_language(code);
    const int outer = outer_->currentIndex();
    const int screen = navigation_->currentRow();
    // The workbench's model lives only on its screen: it is shown again in the new one.
    const std::optional<engine::UncertaintyModel> model = workbench_->model_to_keep();
    build();
    if (model) {
        workbench_->show_model(*model);
    }
    outer_->setCurrentIndex(outer);
    if (outer == application_index) {
        show_signed_in_status();
        show_screen(static_cast<Screen>(std::max(0, screen)));
    } else {
        statusBar()->clearMessage();
    }
    emit languageChanged(code);
}

void MainWindow::build_help_menu() {
    auto* help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("helpMenu"));
    const std::array<QString, 3> texts{tr("&Operator's guide"), tr("&Metrologist's guide"),
                                       tr("&Administrator's guide")};
    const std::array<const char*, 3> names{"operatorGuideAction", "metrologistGuideAction",
                                           "administratorGuideAction"};
    for (std::size_t i = 0; i < guides.size(); ++i) {
        QAction* action = help->addAction(texts[i]);
        action->setObjectName(QString::fromLatin1(names[i]));
        action->setShortcutContext(Qt::ApplicationShortcut); // F1 in the guides' window too
        const Guide guide = guides[i];
        connect(action, &QAction::triggered, this, [this, guide] { show_guide(guide); });
        guide_actions_[i] = action;
    }
    help->addSeparator();
    QAction* about = help->addAction(tr("A&bout TriaxCal"), this, &MainWindow::show_about);
    about->setObjectName(QStringLiteral("aboutAction"));
    about->setMenuRole(QAction::AboutRole);
    update_help_shortcut();
}

void MainWindow::update_help_shortcut() {
    // The shortcut sits on the role's guide, so the menu shows which one F1 opens.
    const auto& user = context_.user();
    const Guide mine = guide_for_role(user ? std::optional(user->role) : std::nullopt);
    for (std::size_t i = 0; i < guides.size(); ++i) {
        if (guide_actions_[i]) {
            guide_actions_[i]->setShortcut(
                guides[i] == mine ? QKeySequence(QKeySequence::HelpContents) : QKeySequence());
        }
    }
}

void MainWindow::show_guide(Guide guide) {
    if (!guide_viewer_) {
        guide_viewer_ = new GuideViewer(this);
    }
    guide_viewer_->show_guide(guide);
    guide_viewer_->show();
    guide_viewer_->raise();
    guide_viewer_->activateWindow();
}

GuideViewer* MainWindow::guide_viewer() const {
    return guide_viewer_.data();
}

void MainWindow::show_about() {
    if (!about_) {
        about_ = new QMessageBox(this);
        about_->setObjectName(QStringLiteral("aboutBox"));
        about_->setAttribute(Qt::WA_DeleteOnClose);
        about_->setStandardButtons(QMessageBox::Close);
        about_->setTextFormat(Qt::RichText);
    }
    about_->setWindowTitle(tr("About TriaxCal"));
    about_->setIconPixmap(windowIcon().pixmap(96, 96));
    about_->setText(tr("<h3>TriaxCal %1</h3>"
                       "<p>Calibration of 3-axis accelerometers, above all low-cost digital "
                       "MEMS, on a single-axis vibration exciter: inclined planes turn one "
                       "vertical vibration into excitation of all three axes at once, and the "
                       "main and transverse sensitivities are found with their GUM and Monte "
                       "Carlo uncertainties.</p>"
                       "<p>The method is INRiM's (Istituto Nazionale di Ricerca Metrologica): "
                       "Prato, Mazzoleni, Schiavi, ACTA IMEKO 9(5) 2020; Metrologia 57 (2020) "
                       "035013.</p>")
                        .arg(QStringLiteral(TRIAXCAL_VERSION)));
    about_->setModal(false); // STYLE.md: no blocking dialogs
    about_->show();
    about_->raise();
}

void MainWindow::show_screen(Screen screen) {
    navigation_->setCurrentRow(static_cast<int>(screen));
}

void MainWindow::signed_in() {
    const auto& user = context_.user();
    if (!user) {
        return;
    }
    show_signed_in_status();
    outer_->setCurrentIndex(application_index);
    show_screen(Screen::home);
    home_->refresh();
}

void MainWindow::show_signed_in_status() {
    if (const auto& user = context_.user()) {
        statusBar()->showMessage(
            tr("Signed in as %1 (%2)")
                .arg(QString::fromStdString(user->full_name), role_name(user->role).toLower()));
    }
}

void MainWindow::change_password() {
    if (!context_.user()) {
        statusBar()->showMessage(tr("Sign in first: you change your own password."));
        return;
    }
    auto* dialog = new PasswordDialog(context_, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &PasswordDialog::changed, this,
            [this] { statusBar()->showMessage(tr("Your password was changed.")); });
    dialog->open();
}

void MainWindow::sign_out() {
    if (planes_->wizard().running()) {
        statusBar()->showMessage(
            tr("A plane characterisation is running: abort it before signing out."));
        return;
    }
    if (calibrate_->running()) {
        statusBar()->showMessage(
            tr("A calibration is running: pause or abort it before signing out."));
        return;
    }
    context_.set_user(std::nullopt);
    statusBar()->clearMessage();
    outer_->setCurrentIndex(sign_in_index);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (planes_->wizard().running()) {
        // A characterisation cannot be continued later (it is stored whole or not at all):
        // closing aborts it, and the window closes once the instruments have stopped.
        planes_->wizard().runner().request_abort();
        connect(&planes_->wizard().runner(), &CalibrationRunner::finished, this, &QWidget::close,
                Qt::UniqueConnection);
        statusBar()->showMessage(tr("Aborting the plane characterisation; the window closes "
                                    "when the instruments have stopped."));
        event->ignore();
        return;
    }
    if (calibrate_->running()) {
        // Closing pauses (abort would end the session for good): the window closes once the
        // point being measured is committed, and the calibration can be continued later.
        calibrate_->runner().request_pause();
        connect(&calibrate_->runner(), &CalibrationRunner::finished, this, &QWidget::close,
                Qt::UniqueConnection);
        statusBar()->showMessage(tr("Pausing the calibration; the window closes when the point "
                                    "being measured is stored."));
        event->ignore();
        return;
    }
    event->accept();
}

} // namespace triaxcal::ui
