// The first run of the desktop application, driven offscreen: Home's Getting started checklist
// on a new laboratory (every step to do, each turned done by what the database holds: the
// bench, a reference sensor with a valid certificate, an operator and a metrologist, a device
// with its customer), its buttons going to their screens, an operator told whom to ask instead
// of a Users button, and the checklist gone once a calibration is completed. The Help menu:
// each guide opened from TRIAXCAL_DOCS_DIR (guides this test writes, with an image and links),
// a link to another guide followed in the same window, Back and Forward, a web link handed to
// the desktop, F1 on the guide of the signed-in role, the folders named when a guide is
// nowhere; the About box; the window icon built into triaxcal_ui.
#include "guide_viewer.hpp"
#include "home_page.hpp"
#include "sign_in_page.hpp"
#include "workbench_lab.hpp"

#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/settings.hpp>
#include <triaxcal/ui/guides.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QDate>
#include <QDesktopServices>
#include <QDir>
#include <QFile>
#include <QGroupBox>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QToolButton>

#include <memory>

using namespace triaxcal;
using namespace triaxcal::ui;

namespace {

template <class T> T* child(QObject& parent, const char* name) {
    T* found = parent.findChild<T*>(QString::fromLatin1(name));
    if (!found) {
        qWarning("no child %s", name);
    }
    return found;
}

void write_file(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly | QIODevice::Truncate), qPrintable(path));
    QCOMPARE(f.write(text), text.size());
}

/// A step of the checklist: whether it is done, as its state label says.
bool step_done(QWidget& home, const char* key) {
    auto* state = home.findChild<QLabel*>(QString::fromLatin1(key) + QStringLiteral("StepState"));
    if (!state) {
        qWarning("no step %s", key);
        return false;
    }
    const bool done = state->property("done").toBool();
    // The state is in words, not only in a property.
    if (done != state->text().contains(QStringLiteral("Done"))) {
        qWarning("step %s: property %d, text %s", key, done, qPrintable(state->text()));
        return !done;
    }
    return done;
}

QString step_detail(QWidget& home, const char* key) {
    auto* detail = home.findChild<QLabel*>(QString::fromLatin1(key) + QStringLiteral("StepDetail"));
    return detail ? detail->text() : QString();
}

QString iso(const QDate& date) {
    return date.toString(Qt::ISODate);
}

/// Receives the links the guide viewer hands to the desktop (QDesktopServices::setUrlHandler).
class UrlCatcher : public QObject {
    Q_OBJECT

public:
    QList<QUrl> urls;

public slots:
    void open(const QUrl& url) { urls << url; }
};

} // namespace

class TestGuiFirstRun : public QObject {
    Q_OBJECT

    std::unique_ptr<test::WorkbenchLab> lab_;
    std::unique_ptr<MainWindow> window_;
    std::optional<QTemporaryDir> docs_;

    store::Database& db() { return *lab_->db; }
    AppContext& context() { return *lab_->context; }

    /// The window over the laboratory, shown, at its sign-in page.
    void open_window() {
        window_ = std::make_unique<MainWindow>(context());
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    }

    /// Signs `user` in as the sign-in page does once the password is checked (the password
    /// itself is test_gui_sign_in's).
    void sign_in(const store::User& user) {
        context().set_user(user);
        auto* page = window_->findChild<SignInPage*>();
        QVERIFY(page);
        emit page->signedIn();
        QCOMPARE(window_->findChild<QListWidget*>(QStringLiteral("navigation"))->currentRow(),
                 static_cast<int>(MainWindow::Screen::home));
    }

    store::User admin() { return *store::get_user(db(), lab_->admin_id); }

    int current_screen() {
        return window_->findChild<QListWidget*>(QStringLiteral("navigation"))->currentRow();
    }

    std::int64_t add_reference(const char* serial, const QDate& calibrated, const QDate& due,
                               const char* certificate) {
        const store::Actor actor = store::system_actor("test reference");
        store::ReferenceSensor sensor;
        sensor.manufacturer = "PCB";
        sensor.model = "080A199";
        sensor.serial = serial;
        auto id = store::insert_reference_sensor(db(), actor, sensor);
        if (!id) {
            qWarning("%s", id.error().message.c_str());
            return 0;
        }
        add_certificate(*id, calibrated, due, certificate);
        return *id;
    }

    void add_certificate(std::int64_t sensor_id, const QDate& calibrated, const QDate& due,
                         const char* certificate) {
        store::ReferenceCalibration c;
        c.sensor_id = sensor_id;
        c.certificate_number = certificate;
        c.calibrated_by = "INRiM";
        c.calibrated_on = iso(calibrated).toStdString();
        c.due_on = iso(due).toStdString();
        c.points.push_back({80.0, 0.0102, 0.1, 0.5, 2.0});
        auto added = store::add_reference_calibration(db(), store::system_actor("test"), c);
        QVERIFY2(added, added ? "" : added.error().message.c_str());
    }

    /// Three small guides, an image beside them and links between them.
    void write_guides() {
        docs_.emplace();
        const QDir dir(docs_->path());
        QVERIFY(dir.mkpath(QStringLiteral("screenshots")));
        QImage picture(2000, 500, QImage::Format_RGB32);
        picture.fill(QColor(0x1c, 0x64, 0xc8));
        QVERIFY(picture.save(dir.filePath(QStringLiteral("screenshots/home.png"))));
        QByteArray filler;
        for (int i = 0; i < 80; ++i) {
            filler += "A paragraph that makes the page longer than its window.\n\n";
        }
        write_file(dir.filePath(QStringLiteral("operator-guide.md")),
                   QByteArray("# Operator's guide\n\n"
                              "How an operator calibrates a MEMS accelerometer.\n\n"
                              "![Home](screenshots/home.png)\n\n"
                              "Read [the metrologist's guide](metrologist-guide.md) too, the "
                              "[project's page](https://example.org/triaxcal) or "
                              "[a page that is not there](missing-page.md). See also "
                              "[the characterisation](#the-plane-characterisation) and "
                              "[the review](metrologist-guide.md#review-and-approval).\n\n") +
                       filler + "## The plane characterisation\n\nIts section.\n\n" + filler);
        write_file(dir.filePath(QStringLiteral("metrologist-guide.md")),
                   QByteArray("# Metrologist's guide\n\n"
                              "How a metrologist reviews. Back to "
                              "[the operator's guide](operator-guide.md).\n\n") +
                       filler + "## Review and approval\n\nIts section.\n\n" + filler);
        write_file(dir.filePath(QStringLiteral("administrator-guide.md")),
                   "# Administrator's guide\n\nHow an administrator sets the laboratory up.\n");
        qputenv("TRIAXCAL_DOCS_DIR", QFile::encodeName(docs_->path()));
    }

    QString docs_file(const char* name) {
        return QFileInfo(QDir(docs_->path()).filePath(QString::fromLatin1(name)))
            .absoluteFilePath();
    }

    /// Clicks the link whose text is `text` in the viewer's page, as a user does.
    void click_link(GuideViewer& viewer, const QString& text, const QString& href) {
        QTextBrowser& browser = viewer.browser();
        QTextCursor found = browser.document()->find(text);
        QVERIFY2(!found.isNull(), qPrintable(text));
        QTextCursor inside(browser.document());
        inside.setPosition(found.selectionStart() + 2);
        browser.ensureCursorVisible();
        browser.setTextCursor(inside);
        browser.ensureCursorVisible();
        const QPoint at = browser.cursorRect(inside).center();
        QCOMPARE(browser.anchorAt(at), href);
        QTest::mouseClick(browser.viewport(), Qt::LeftButton, {}, at);
    }

    QAction* help_action(const char* name) {
        auto* action = window_->findChild<QAction*>(QString::fromLatin1(name));
        if (!action) {
            qWarning("no action %s", name);
        }
        return action;
    }

    /// F1 pressed in the main window opens `expected` in the guides' window.
    void press_f1_expecting(const char* expected) {
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));
        QTest::keyClick(window_.get(), Qt::Key_F1);
        GuideViewer* viewer = window_->guide_viewer();
        QVERIFY(viewer);
        QTRY_VERIFY(viewer->isVisible());
        QCOMPARE(viewer->shown_file(), docs_file(expected));
    }

private slots:
    void init() {
        lab_ = std::make_unique<test::WorkbenchLab>();
        qunsetenv("TRIAXCAL_DOCS_DIR");
    }
    void cleanup() {
        window_.reset();
        lab_.reset();
        docs_.reset();
        qunsetenv("TRIAXCAL_DOCS_DIR");
    }

    void getting_started_on_a_new_laboratory() {
        open_window();
        sign_in(admin());
        auto* home = window_->findChild<HomePage*>();
        QVERIFY(home);
        auto* box = child<QGroupBox>(*home, "gettingStartedBox");
        QVERIFY(box);
        QVERIFY(box->isVisible());
        for (const char* key : {"bench", "reference", "users", "device", "calibration"}) {
            QVERIFY2(!step_done(*home, key), key);
            QVERIFY2(!step_detail(*home, key).isEmpty(), key);
        }
        QVERIFY2(step_detail(*home, "bench").contains(QStringLiteral("simulated rig is in use")),
                 qPrintable(step_detail(*home, "bench")));
        QVERIFY(
            step_detail(*home, "calibration").contains(QStringLiteral("planes are characterised")));
        // The box sits above the lists.
        auto* resumable = home->findChild<QListWidget*>(QStringLiteral("resumableList"));
        QVERIFY(resumable);
        QVERIFY(box->mapTo(home, QPoint(0, 0)).y() < resumable->mapTo(home, QPoint(0, 0)).y());

        // Each button goes to the screen where its step is done.
        const struct {
            const char* button;
            MainWindow::Screen screen;
        } buttons[] = {{"benchStepButton", MainWindow::Screen::settings},
                       {"referenceStepButton", MainWindow::Screen::references},
                       {"usersStepButton", MainWindow::Screen::users},
                       {"deviceStepButton", MainWindow::Screen::devices},
                       {"calibrationStepButton", MainWindow::Screen::calibrate}};
        for (const auto& b : buttons) {
            window_->show_screen(MainWindow::Screen::home);
            auto* button = child<QPushButton>(*home, b.button);
            QVERIFY(button);
            QVERIFY2(button->isVisible(), b.button);
            QTest::mouseClick(button, Qt::LeftButton);
            QCOMPARE(current_screen(), static_cast<int>(b.screen));
        }
        window_->show_screen(MainWindow::Screen::home);

        // A reference past its due date is not enough; a valid certificate is.
        const QDate today = QDate::fromString(QString::fromStdString(db().today()), Qt::ISODate);
        const std::int64_t sensor =
            add_reference("R-1", today.addDays(-400), today.addDays(-35), "LAT-2025-077");
        QVERIFY(sensor != 0);
        emit context().databaseChanged();
        QVERIFY(!step_done(*home, "reference"));
        QVERIFY2(step_detail(*home, "reference").contains(QStringLiteral("valid calibration")),
                 qPrintable(step_detail(*home, "reference")));
        add_certificate(sensor, today.addDays(-20), today.addDays(345), "LAT-2026-101");
        emit context().databaseChanged();
        QVERIFY(step_done(*home, "reference"));
        QVERIFY2(step_detail(*home, "reference").contains(QStringLiteral("LAT-2026-101")),
                 qPrintable(step_detail(*home, "reference")));

        // An operator alone is not enough; with a metrologist the users are there.
        const store::User op = lab_->add(store::Role::operator_, "olga");
        emit context().databaseChanged();
        QVERIFY(!step_done(*home, "users"));
        QVERIFY2(step_detail(*home, "users").contains(QStringLiteral("metrologist is missing")),
                 qPrintable(step_detail(*home, "users")));
        lab_->add(store::Role::metrologist, "mario");
        emit context().databaseChanged();
        QVERIFY(step_done(*home, "users"));

        // The device and its customer.
        const store::Actor actor = context().actor("test device");
        store::Customer customer;
        customer.name = "Acme Sensors";
        auto customer_id = store::insert_customer(db(), actor, customer);
        QVERIFY(customer_id);
        store::Device device;
        device.customer_id = *customer_id;
        device.manufacturer = "ST";
        device.model = "LSM6DSO";
        device.serial = "SN-0001";
        device.lsb_per_g = 16384;
        device.range_g = 2;
        device.odr_hz = 6660;
        auto device_id = store::insert_device(db(), actor, device);
        QVERIFY(device_id);
        emit context().databaseChanged();
        QVERIFY(step_done(*home, "device"));
        QVERIFY2(step_detail(*home, "device").contains(QStringLiteral("Acme Sensors")),
                 qPrintable(step_detail(*home, "device")));

        // A bench with a real MEMS board, as Settings saves it.
        auto saved = store::set_setting(
            db(), actor, "rig_config",
            "{\"mems_board\":{\"driver\":\"txb-serial\",\"options\":{\"port\":\"/dev/ttyACM0\"}}}");
        QVERIFY(saved);
        emit context().databaseChanged();
        QVERIFY(step_done(*home, "bench"));
        QVERIFY2(step_detail(*home, "bench").contains(QStringLiteral("txb-serial")),
                 qPrintable(step_detail(*home, "bench")));
        QVERIFY(!step_done(*home, "calibration"));
        // A real bench does not characterise planes during a calibration: Planes comes first.
        QVERIFY2(step_detail(*home, "calibration").contains(QStringLiteral("under Planes")),
                 qPrintable(step_detail(*home, "calibration")));
        QVERIFY(box->isVisible());

        // A calibration started but not finished keeps the list.
        store::Plane plane;
        plane.code = "P0";
        plane.tilt_deg = 0.0;
        auto plane_id = store::insert_plane(db(), actor, plane);
        QVERIFY(plane_id);
        store::NewSession n;
        n.device_id = *device_id;
        n.operator_id = op.id;
        n.frequencies_hz = {80.0};
        store::PositionPlan position;
        position.plane_id = *plane_id;
        n.positions = {position};
        auto session = store::create_session(db(), actor, n);
        QVERIFY2(session, session ? "" : session.error().message.c_str());
        QVERIFY(store::set_session_state(db(), actor, *session, store::SessionState::running));
        emit context().databaseChanged();
        QVERIFY(box->isVisible());
        QVERIFY(step_detail(*home, "calibration").contains(QStringLiteral("continue it")));

        // Completed: the list is gone, from Home and when Home is shown again.
        QVERIFY(store::set_session_state(db(), actor, *session, store::SessionState::completed));
        emit context().databaseChanged();
        QVERIFY(!box->isVisible());
        window_->show_screen(MainWindow::Screen::devices);
        window_->show_screen(MainWindow::Screen::home);
        QVERIFY(!box->isVisible());
        QVERIFY(home->findChild<QListWidget*>(QStringLiteral("recentList"))->count() == 1);
    }

    // Due today is due, as the sequencer refuses it: not a valid reference, and a warning.
    void a_reference_due_today_is_not_valid() {
        open_window();
        sign_in(admin());
        auto* home = window_->findChild<HomePage*>();
        QVERIFY(home);
        const QDate today = QDate::fromString(QString::fromStdString(db().today()), Qt::ISODate);
        QVERIFY(add_reference("R-7", today.addDays(-365), today, "LAT-2025-900") != 0);
        emit context().databaseChanged();
        QVERIFY(!step_done(*home, "reference"));
        auto* warnings = home->findChild<QListWidget*>(QStringLiteral("warningsList"));
        QVERIFY(warnings);
        bool due = false;
        for (int i = 0; i < warnings->count(); ++i) {
            due = due || warnings->item(i)->text().contains(QStringLiteral("cannot be used"));
        }
        QVERIFY(due);
    }

    void an_operator_is_told_whom_to_ask() {
        const store::User op = lab_->add(store::Role::operator_, "olga");
        open_window();
        sign_in(op);
        auto* home = window_->findChild<HomePage*>();
        QVERIFY(home);
        QVERIFY(child<QGroupBox>(*home, "gettingStartedBox")->isVisible());
        auto* users = child<QPushButton>(*home, "usersStepButton");
        QVERIFY(users);
        QVERIFY(!users->isVisible()); // Users is the administrator's
        QVERIFY(!step_done(*home, "users"));
        QVERIFY2(step_detail(*home, "users")
                     .contains(QStringLiteral("Ask the administrator (Ada Administrator)")),
                 qPrintable(step_detail(*home, "users")));
        QVERIFY2(step_detail(*home, "reference")
                     .contains(QStringLiteral("A metrologist or an "
                                              "administrator")),
                 qPrintable(step_detail(*home, "reference")));
        for (const char* button : {"benchStepButton", "referenceStepButton", "deviceStepButton",
                                   "calibrationStepButton"}) {
            QVERIFY2(child<QPushButton>(*home, button)->isVisible(), button);
        }
        // Signed out and in as the administrator, the button is there.
        context().set_user(std::nullopt);
        sign_in(admin());
        QVERIFY(users->isVisible());
    }

    void help_menu_opens_each_guide() {
        write_guides();
        open_window();
        const struct {
            const char* action;
            const char* file;
            const char* title;
        } guides[] = {
            {"operatorGuideAction", "operator-guide.md", "Operator's guide"},
            {"metrologistGuideAction", "metrologist-guide.md", "Metrologist's guide"},
            {"administratorGuideAction", "administrator-guide.md", "Administrator's guide"}};
        for (const auto& g : guides) {
            QAction* action = help_action(g.action);
            QVERIFY(action);
            action->trigger();
            GuideViewer* viewer = window_->guide_viewer();
            QVERIFY(viewer);
            QVERIFY(viewer->isVisible());
            QVERIFY(viewer->isWindow());
            QCOMPARE(viewer->windowModality(), Qt::NonModal);
            QVERIFY(!viewer->showing_missing());
            QCOMPARE(viewer->shown_file(), docs_file(g.file));
            QVERIFY2(viewer->windowTitle().startsWith(QString::fromUtf8(g.title)),
                     qPrintable(viewer->windowTitle()));
            QVERIFY(viewer->browser().toPlainText().contains(QStringLiteral("How a")));
        }
        // One window for the guides, whichever opened it.
        QCOMPARE(window_->findChildren<GuideViewer*>().size(), 1);
        // The main window stays usable beside it.
        QVERIFY(!QApplication::activeModalWidget());
    }

    void guide_images_links_back_and_forward() {
        write_guides();
        open_window();
        help_action("operatorGuideAction")->trigger();
        GuideViewer* viewer = window_->guide_viewer();
        QVERIFY(viewer);
        QVERIFY(QTest::qWaitForWindowExposed(viewer));
        QTextBrowser& browser = viewer->browser();
        QCOMPARE(viewer->shown_file(), docs_file("operator-guide.md"));

        // The image, by its relative path, loaded and scaled to fit the window.
        bool has_image = false;
        for (QTextBlock b = browser.document()->begin(); b.isValid(); b = b.next()) {
            for (auto it = b.begin(); !it.atEnd(); ++it) {
                if (it.fragment().charFormat().isImageFormat()) {
                    QCOMPARE(it.fragment().charFormat().toImageFormat().name(),
                             QStringLiteral("screenshots/home.png"));
                    has_image = true;
                }
            }
        }
        QVERIFY(has_image);
        const QVariant image = browser.document()->resource(
            QTextDocument::ImageResource, QUrl(QStringLiteral("screenshots/home.png")));
        QCOMPARE(image.userType(), QMetaType::QImage);
        const QImage shown = image.value<QImage>();
        QVERIFY(!shown.isNull());
        QVERIFY2(shown.width() < viewer->width() && shown.width() > 300,
                 qPrintable(QString::number(shown.width())));
        QCOMPARE(shown.pixelColor(10, 10), QColor(0x1c, 0x64, 0xc8));

        auto* back = child<QToolButton>(*viewer, "guideBack");
        auto* forward = child<QToolButton>(*viewer, "guideForward");
        QVERIFY(back && forward);
        QVERIFY(!back->isEnabled());
        QVERIFY(!forward->isEnabled());

        // A link to another guide opens it in the same window.
        click_link(*viewer, QStringLiteral("the metrologist's guide"),
                   QStringLiteral("metrologist-guide.md"));
        QCOMPARE(viewer->shown_file(), docs_file("metrologist-guide.md"));
        QVERIFY(viewer->windowTitle().startsWith(QStringLiteral("Metrologist's guide")));
        QCOMPARE(window_->findChildren<GuideViewer*>().size(), 1);
        QVERIFY(back->isEnabled());
        QTest::mouseClick(back, Qt::LeftButton);
        QCOMPARE(viewer->shown_file(), docs_file("operator-guide.md"));
        QVERIFY(browser.toPlainText().contains(QStringLiteral("How an operator")));
        QVERIFY(forward->isEnabled());
        QTest::mouseClick(forward, Qt::LeftButton);
        QCOMPARE(viewer->shown_file(), docs_file("metrologist-guide.md"));
        QTest::mouseClick(back, Qt::LeftButton);
        QCOMPARE(viewer->shown_file(), docs_file("operator-guide.md"));

        // A web link goes to the desktop's browser; the guide stays.
        UrlCatcher catcher;
        QDesktopServices::setUrlHandler(QStringLiteral("https"), &catcher, "open");
        click_link(*viewer, QStringLiteral("project's page"),
                   QStringLiteral("https://example.org/triaxcal"));
        QDesktopServices::unsetUrlHandler(QStringLiteral("https"));
        QCOMPARE(catcher.urls, QList<QUrl>{QUrl(QStringLiteral("https://example.org/triaxcal"))});
        QCOMPARE(viewer->shown_file(), docs_file("operator-guide.md"));

        // A section of the page, by its heading's anchor; Back returns to the top.
        QScrollBar* scroll = browser.verticalScrollBar();
        QCOMPARE(scroll->value(), 0);
        click_link(*viewer, QStringLiteral("the characterisation"),
                   QStringLiteral("#the-plane-characterisation"));
        QCOMPARE(viewer->shown_file(), docs_file("operator-guide.md"));
        QVERIFY(scroll->value() > 0);
        QCOMPARE(browser.cursorForPosition(QPoint(20, 10)).block().text(),
                 QStringLiteral("The plane characterisation"));
        QTest::mouseClick(back, Qt::LeftButton);
        QCOMPARE(scroll->value(), 0);
        // A section of another guide.
        click_link(*viewer, QStringLiteral("the review"),
                   QStringLiteral("metrologist-guide.md#review-and-approval"));
        QCOMPARE(viewer->shown_file(), docs_file("metrologist-guide.md"));
        QCOMPARE(browser.cursorForPosition(QPoint(20, 10)).block().text(),
                 QStringLiteral("Review and approval"));
        QTest::mouseClick(back, Qt::LeftButton);
        QCOMPARE(viewer->shown_file(), docs_file("operator-guide.md"));
        QCOMPARE(scroll->value(), 0);

        // A link to a file that is not there says so and stays.
        click_link(*viewer, QStringLiteral("a page that is not there"),
                   QStringLiteral("missing-page.md"));
        QCOMPARE(viewer->shown_file(), docs_file("operator-guide.md"));
        auto* status = child<QLabel>(*viewer, "guideStatus");
        QVERIFY(status);
        QVERIFY2(status->text().contains(QStringLiteral("missing-page.md")),
                 qPrintable(status->text()));
    }

    void f1_opens_the_guide_of_the_role() {
        write_guides();
        open_window();
        // Before sign-in: the operator's.
        QCOMPARE(help_action("operatorGuideAction")->shortcut(),
                 QKeySequence(QKeySequence::HelpContents));
        press_f1_expecting("operator-guide.md");
        const struct {
            store::Role role;
            const char* username;
            const char* action;
            const char* file;
        } roles[] = {
            {store::Role::metrologist, "mario", "metrologistGuideAction", "metrologist-guide.md"},
            {store::Role::administrator, "", "administratorGuideAction", "administrator-guide.md"},
            {store::Role::operator_, "olga", "operatorGuideAction", "operator-guide.md"}};
        for (const auto& r : roles) {
            const store::User user =
                r.role == store::Role::administrator ? admin() : lab_->add(r.role, r.username);
            context().set_user(std::nullopt);
            sign_in(user);
            // The role's guide carries F1 in the menu, the others nothing.
            for (const char* name :
                 {"operatorGuideAction", "metrologistGuideAction", "administratorGuideAction"}) {
                const bool mine = QByteArray(name) == r.action;
                QCOMPARE(help_action(name)->shortcut().isEmpty(), !mine);
            }
            press_f1_expecting(r.file);
        }

        // Settings → Language builds the menus again: F1 still opens the role's guide (the
        // menus of the language before are gone with their shortcut), and the guides' window
        // speaks the new language.
        window_->show_screen(MainWindow::Screen::settings);
        QSignalSpy changed(window_.get(), &MainWindow::languageChanged);
        auto* language = child<QComboBox>(*window_, "languageCombo");
        QVERIFY(language);
        language->setCurrentIndex(language->findData(QStringLiteral("it")));
        QTRY_COMPARE(changed.count(), 1);
        const auto restore = qScopeGuard([this, &changed] {
            auto* combo = child<QComboBox>(*window_, "languageCombo");
            combo->setCurrentIndex(combo->findData(QStringLiteral("en")));
            QTRY_COMPARE(changed.count(), 2);
        });
        QCOMPARE(window_->menuBar()->actions().last()->text(), QStringLiteral("&Aiuto"));
        QCOMPARE(window_->findChildren<QMenu*>(QStringLiteral("helpMenu")).size(), 1);
        QTRY_COMPARE(child<QToolButton>(*window_->guide_viewer(), "guideBack")->text(),
                     QStringLiteral("Indietro"));
        // From another guide (the window stays open), F1 goes to the operator's.
        help_action("metrologistGuideAction")->trigger();
        QCOMPARE(window_->guide_viewer()->shown_file(), docs_file("metrologist-guide.md"));
        press_f1_expecting("operator-guide.md");
        // F1 in the guides' window itself.
        help_action("administratorGuideAction")->trigger();
        GuideViewer* viewer = window_->guide_viewer();
        viewer->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(viewer));
        QTest::keyClick(&viewer->browser(), Qt::Key_F1);
        QCOMPARE(viewer->shown_file(), docs_file("operator-guide.md"));
    }

    void a_guide_nowhere_names_the_folders() {
        QTemporaryDir scratch;
        const QString missing = QDir(scratch.path()).filePath(QStringLiteral("no-guides-here"));
        qputenv("TRIAXCAL_DOCS_DIR", QFile::encodeName(missing));
        const QStringList folders = guide_folders();
        QVERIFY(folders.size() >= 2);
        QCOMPARE(folders.front(), QDir::cleanPath(missing));
        QVERIFY(folders.contains(QDir::cleanPath(QCoreApplication::applicationDirPath() +
                                                 QStringLiteral("/../share/triaxcal/docs"))));

        open_window();
        help_action("administratorGuideAction")->trigger();
        GuideViewer* viewer = window_->guide_viewer();
        QVERIFY(viewer && viewer->isVisible());
        // The source tree's guide when it exists (a build tree), else the message.
        const GuideLookup lookup = find_guide(QStringLiteral("administrator-guide.md"));
        QCOMPARE(viewer->showing_missing(), lookup.path.isEmpty());
        QCOMPARE(viewer->shown_file(), lookup.path);

        // A guide no folder has: the window says where it looked, never blank.
        viewer->show_file(QStringLiteral("triaxcal-no-such-guide.md"));
        QVERIFY(viewer->showing_missing());
        QVERIFY(viewer->shown_file().isEmpty());
        auto* message = child<QLabel>(*viewer, "guideMissing");
        QVERIFY(message && message->isVisible());
        const QString text = viewer->missing_text();
        QVERIFY(text.contains(QStringLiteral("triaxcal-no-such-guide.md")));
        for (const QString& folder : folders) {
            QVERIFY2(text.contains(folder.toHtmlEscaped()), qPrintable(folder));
        }
        QVERIFY(viewer->windowTitle().contains(QStringLiteral("not found")));

        // Once the guides are there, the same window shows them.
        write_guides();
        help_action("metrologistGuideAction")->trigger();
        QVERIFY(!viewer->showing_missing());
        QCOMPARE(viewer->shown_file(), docs_file("metrologist-guide.md"));
    }

    void window_icon_and_about_box() {
        QVERIFY(QFile::exists(QStringLiteral(":/triaxcal/org.triaxcal.TriaxCal.svg")));
        const QIcon icon = application_icon();
        QVERIFY(!icon.isNull());
        open_window();
        QVERIFY(!window_->windowIcon().isNull());
        const QImage image = window_->windowIcon().pixmap(64, 64).toImage();
        QVERIFY(!image.isNull());
        int drawn = 0;
        for (int y = 0; y < image.height(); ++y) {
            for (int x = 0; x < image.width(); ++x) {
                drawn += qAlpha(image.pixel(x, y)) > 0 ? 1 : 0;
            }
        }
        QVERIFY2(drawn > 64 * 64 / 4, qPrintable(QString::number(drawn)));

        QAction* about = help_action("aboutAction");
        QVERIFY(about);
        about->trigger();
        auto* box = window_->findChild<QMessageBox*>(QStringLiteral("aboutBox"));
        QVERIFY(box);
        QVERIFY(box->isVisible());
        QVERIFY(!box->isModal());
        QVERIFY(!box->iconPixmap().isNull());
        QVERIFY2(box->text().contains(QStringLiteral("TriaxCal ")), qPrintable(box->text()));
        QVERIFY(box->text().contains(QRegularExpression(QStringLiteral("TriaxCal \\d+\\.\\d+"))));
        QVERIFY(box->text().contains(QStringLiteral("INRiM")));
        QVERIFY(box->text().contains(QStringLiteral("Prato")));
        QVERIFY(box->text().contains(QStringLiteral("ACTA IMEKO 9(5) 2020")));
        box->close();
    }
};

QTEST_MAIN(TestGuiFirstRun)
#include "test_gui_first_run.moc"
