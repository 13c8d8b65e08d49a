// The application window (main_window.hpp).
#include "calibrate_page.hpp"
#include "devices_page.hpp"
#include "first_start_page.hpp"
#include "home_page.hpp"
#include "references_page.hpp"
#include "results_page.hpp"
#include "settings_page.hpp"
#include "sign_in_page.hpp"
#include "users_page.hpp"

#include <triaxcal/store/users.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QCloseEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QStackedWidget>
#include <QStatusBar>

namespace triaxcal::ui {

namespace {
enum OuterPage { sign_in_index = 0, first_start_index = 1, application_index = 2 };
}

MainWindow::MainWindow(AppContext& context, QWidget* parent)
    : QMainWindow(parent), context_(context) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("TriaxCal"));
    outer_ = new QStackedWidget(this);
    setCentralWidget(outer_);

    auto* sign_in = new SignInPage(context_);
    auto* first_start = new FirstStartPage(context_);
    outer_->addWidget(sign_in);
    outer_->addWidget(first_start);

    auto* application = new QWidget(outer_);
    auto* layout = new QHBoxLayout(application);
    navigation_ = new QListWidget(application);
    navigation_->setObjectName(QStringLiteral("navigation"));
    navigation_->addItems({tr("Home"), tr("Calibrate"), tr("Results"), tr("Reference sensors"),
                           tr("Devices and customers"), tr("Users"), tr("Settings")});
    navigation_->setMaximumWidth(navigation_->sizeHintForColumn(0) + 32);
    screens_ = new QStackedWidget(application);
    home_ = new HomePage(context_, screens_);
    calibrate_ = new CalibratePage(context_, screens_);
    results_ = new ResultsPage(context_, screens_);
    auto* users = new UsersPage(context_);
    screens_->addWidget(home_);
    screens_->addWidget(calibrate_);
    screens_->addWidget(results_);
    screens_->addWidget(new ReferencesPage(context_));
    screens_->addWidget(new DevicesPage(context_));
    screens_->addWidget(users);
    screens_->addWidget(new SettingsPage(context_));
    layout->addWidget(navigation_);
    layout->addWidget(screens_, 1);
    outer_->addWidget(application);

    auto* session_menu = menuBar()->addMenu(tr("&Session"));
    session_menu->addAction(tr("Sign &out"), this, &MainWindow::sign_out);
    session_menu->addAction(tr("&Quit"), this, &QWidget::close);

    connect(navigation_, &QListWidget::currentRowChanged, screens_, [this](int row) {
        screens_->setCurrentIndex(row);
        if (row == 1) {
            calibrate_->refresh();
        } else if (row == 0) {
            home_->refresh();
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

    auto users_list = store::list_users(context_.db());
    outer_->setCurrentIndex(users_list && users_list->empty() ? first_start_index : sign_in_index);
    resize(1280, 860);
}

void MainWindow::show_screen(Screen screen) {
    navigation_->setCurrentRow(static_cast<int>(screen));
}

void MainWindow::signed_in() {
    const auto& user = context_.user();
    if (!user) {
        return;
    }
    statusBar()->showMessage(tr("Signed in as %1 (%2)")
                                 .arg(QString::fromStdString(user->full_name),
                                      QString::fromLatin1(store::to_string(user->role).data())));
    outer_->setCurrentIndex(application_index);
    show_screen(Screen::home);
    home_->refresh();
}

void MainWindow::sign_out() {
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
