// The application window (main_window.hpp).
#include "calibrate_page.hpp"
#include "characterisation_wizard.hpp"
#include "devices_page.hpp"
#include "first_start_page.hpp"
#include "home_page.hpp"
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

#include <QCloseEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>

namespace triaxcal::ui {

namespace {
enum OuterPage { sign_in_index = 0, first_start_index = 1, application_index = 2 };
}

MainWindow::MainWindow(AppContext& context, QWidget* parent)
    : QMainWindow(parent), context_(context) {
    setObjectName(QStringLiteral("mainWindow"));
    build();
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

    menuBar()->clear();
    auto* session_menu = menuBar()->addMenu(tr("&Session"));
    session_menu->addAction(tr("Sign &out"), this, &MainWindow::sign_out);
    session_menu->addAction(tr("&Quit"), this, &QWidget::close);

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
        connect(runner, &CalibrationRunner::finished, this, [this] {
            QTimer::singleShot(0, this, &MainWindow::apply_pending_language);
        });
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
