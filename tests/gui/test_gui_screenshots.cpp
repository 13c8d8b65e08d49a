// Screenshots of every main screen (issue 5), in English and in Italian, taken under Xvfb by the
// test suite (CTest runs this program through xvfb-run with the xcb platform): sign-in, home,
// the calibration wizard's setup and its sweep (a mounting prompt, progress and the live plots
// fed with recorded points), the results (sensitivities, matrix, budget), reference sensors,
// devices, users and settings, the uncertainty workbench (its example model and its results,
// and the calibration budget defaults), and the review of the demo calibration (its certificate
// draft in the PDF view, signed by its operator, awaiting a metrologist's review); and the first
// run: Home of a new laboratory with its Getting started checklist, and the guides' window (Help)
// on docs/operator-guide.md (any docs/*.md while that is not written). Italian ones end in _it.
// They are written to TRIAXCAL_SCREENSHOT_DIR (default: screenshots/ in the working directory);
// scripts/update-screenshots.sh copies them to docs/screenshots. Each must be a real picture:
// the window's size and more than a few hundred colours (text, plots), not an empty frame.
#include "calibrate_page.hpp"
#include "calibration_runner.hpp"
#include "guide_viewer.hpp"
#include "planes_page.hpp"
#include "results_page.hpp"
#include "review_certificate.hpp"
#include "review_page.hpp"
#include "workbench_page.hpp"

#include <triaxcal/session/auth.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/review.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/ui/guides.hpp>
#include <triaxcal/ui/language.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPalette>
#include <QPushButton>
#include <QScopeGuard>
#include <QSet>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <qcustomplot.h>

using namespace triaxcal;

namespace {

QString shot_dir() {
    const QString d =
        qEnvironmentVariable("TRIAXCAL_SCREENSHOT_DIR", QStringLiteral("screenshots"));
    QDir().mkpath(d);
    return d;
}

QString suffix; ///< "" for English, "_it" for Italian, "_dark" with the dark palette

/// Saves the window and checks it is a picture, not an empty frame.
void shoot(QWidget& window, const QString& base_name) {
    const QString name = base_name + suffix;
    QApplication::processEvents();
    const QImage image = window.grab().toImage();
    const QString path = QDir(shot_dir()).filePath(name + QStringLiteral(".png"));
    QVERIFY2(image.save(path), qPrintable(path));
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3) {
        for (int x = 0; x < image.width(); x += 3) {
            colours.insert(image.pixel(x, y));
        }
    }
    QVERIFY2(colours.size() > 100,
             qPrintable(QStringLiteral("%1: only %2 colours").arg(name).arg(colours.size())));
}

/// How many colours a widget shows in `area` (sampled), to wait for something drawn.
int colour_count(QWidget& widget, const QRect& area) {
    const QImage image = widget.grab(area).toImage();
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3) {
        for (int x = 0; x < image.width(); x += 3) {
            colours.insert(image.pixel(x, y));
        }
    }
    return static_cast<int>(colours.size());
}

/// A dark palette like a dark desktop theme's.
QPalette dark_palette() {
    QPalette p;
    const QColor window(0x2b, 0x2b, 0x2b), base(0x1e, 0x1e, 0x1e), text(0xe6, 0xe6, 0xe6);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, window);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, window);
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::Mid, QColor(0x60, 0x60, 0x60));
    p.setColor(QPalette::Highlight, QColor(0x3d, 0x8e, 0xe0));
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::Link, QColor(0x6c, 0xb4, 0xff)); // the guides' links
    p.setColor(QPalette::ToolTipBase, window);
    p.setColor(QPalette::ToolTipText, text);
    return p;
}

} // namespace

class TestGuiScreenshots : public QObject {
    Q_OBJECT

    /// A new laboratory (only its administrator): Home with Getting started, then the guides'
    /// window from the Help menu.
    void first_run() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("new.sqlite"));
        auto db = store::Database::open(path);
        QVERIFY(db);
        store::Laboratory lab;
        lab.name = "Vibration laboratory";
        auto admin = session::create_first_administrator(*db, lab, "ada", "Ada Rossi",
                                                         "correct horse battery");
        QVERIFY2(admin, admin ? "" : admin.error().message.c_str());
        ui::AppContext context(*db, path, rig::RigConfig{});
        ui::MainWindow window(context);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* user = window.findChild<QLineEdit*>(QStringLiteral("signInUsername"));
        auto* password = window.findChild<QLineEdit*>(QStringLiteral("signInPassword"));
        QVERIFY(user && password);
        QTest::keyClicks(user, QStringLiteral("ada"));
        QTest::keyClicks(password, QStringLiteral("correct horse battery"));
        QTest::keyClick(password, Qt::Key_Return);
        QTRY_VERIFY_WITH_TIMEOUT(context.user().has_value(), 30000);
        auto* getting_started = window.findChild<QWidget*>(QStringLiteral("gettingStartedBox"));
        QVERIFY(getting_started && getting_started->isVisible());
        shoot(window, QStringLiteral("home_first_run"));

        window.show_guide(ui::Guide::operator_guide);
        ui::GuideViewer* viewer = window.guide_viewer();
        QVERIFY(viewer);
        if (viewer->showing_missing()) {
            // docs/operator-guide.md not written yet: another page of the docs folder.
            for (const QString& folder : ui::guide_folders()) {
                const QStringList pages =
                    QDir(folder).entryList({QStringLiteral("*.md")}, QDir::Files, QDir::Name);
                if (!pages.isEmpty()) {
                    viewer->show_file(pages.front());
                    break;
                }
            }
        }
        QVERIFY2(!viewer->showing_missing(), qPrintable(viewer->missing_text()));
        QVERIFY(QTest::qWaitForWindowExposed(viewer));
        shoot(*viewer, QStringLiteral("guide"));
    }

private slots:
    void every_main_screen_data() {
        QTest::addColumn<QString>("language");
        QTest::addColumn<bool>("dark");
        QTest::newRow("English") << QStringLiteral("en") << false;
        QTest::newRow("Italian") << QStringLiteral("it") << false;
        // The system palette followed: a dark one (as a dark desktop theme gives).
        QTest::newRow("English, dark") << QStringLiteral("en") << true;
    }
    void every_main_screen() {
        QFETCH(QString, language);
        QFETCH(bool, dark);
        QVERIFY(ui::use_language(language));
        suffix = language == QLatin1String("en") ? QString() : QStringLiteral("_") + language;
        const QPalette light = QApplication::palette();
        if (dark) {
            suffix += QStringLiteral("_dark");
            QApplication::setPalette(dark_palette());
        }
        const auto restore = qScopeGuard([&] { QApplication::setPalette(light); });
        first_run();
        if (QTest::currentTestFailed()) {
            return;
        }
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lab.sqlite"));
        auto db = store::Database::open(path);
        QVERIFY(db);
        store::Laboratory lab;
        lab.name = "Vibration laboratory";
        lab.address = "Strada delle Cacce 91, Torino";
        auto admin = session::create_first_administrator(*db, lab, "ada", "Ada Rossi",
                                                         "correct horse battery");
        QVERIFY2(admin, admin ? "" : admin.error().message.c_str());
        // A completed short calibration to review.
        session::DemoOptions options;
        options.fast = true;
        options.tag = "screenshots";
        session::SequencerControl control;
        auto run = session::run_demo(*db, options, {}, control);
        QVERIFY2(run, run ? "" : run.error().message.c_str());
        session::EvaluationOptions evaluation;
        evaluation.trials = 20'000;
        auto evaluated = session::evaluate_session(*db, store::system_actor("screenshots"),
                                                   run->session_id, evaluation);
        QVERIFY2(evaluated, evaluated ? "" : evaluated.error().message.c_str());

        ui::AppContext context(*db, path, rig::RigConfig{});
        context.set_fast_sweep(true);
        ui::MainWindow window(context);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* navigation = window.findChild<QListWidget*>(QStringLiteral("navigation"));
        QVERIFY(navigation);
        // The Italian screens are in Italian: the translation is loaded and used.
        QCOMPARE(navigation->item(1)->text() == QLatin1String("Calibrate"),
                 language == QLatin1String("en"));

        auto* user = window.findChild<QLineEdit*>(QStringLiteral("signInUsername"));
        auto* password = window.findChild<QLineEdit*>(QStringLiteral("signInPassword"));
        QVERIFY(user && password);
        QTest::keyClicks(user, QStringLiteral("ada"));
        QTest::keyClicks(password, QStringLiteral("correct horse battery"));
        shoot(window, QStringLiteral("sign_in"));
        QTest::keyClick(password, Qt::Key_Return);
        QTRY_VERIFY_WITH_TIMEOUT(context.user().has_value(), 30000);
        shoot(window, QStringLiteral("home"));

        window.show_screen(ui::MainWindow::Screen::calibrate);
        // The plan's positions and frequencies shown, as when making a plan of one's own.
        auto* customise = window.findChild<QToolButton*>(QStringLiteral("customisePlanButton"));
        QVERIFY(customise);
        customise->setChecked(true);
        shoot(window, QStringLiteral("calibrate_setup"));
        customise->setChecked(false);

        // The sweep screen as it looks mid-run: a mounting prompt, progress, live plots.
        auto* page = window.findChild<ui::CalibratePage*>();
        auto* steps = window.findChild<QStackedWidget*>(QStringLiteral("calibrateSteps"));
        QVERIFY(page && steps);
        steps->setCurrentIndex(1);
        ui::CalibrationRunner& runner = page->runner();
        auto points = store::list_points(*db, run->session_id);
        QVERIFY(points && points->size() >= 12);
        for (std::size_t i = 0; i < 12; ++i) {
            const store::Point& p = (*points)[i];
            auto signals_ = session::load_point_signals(*db, p);
            QVERIFY(signals_);
            session::RecordedPoint r;
            r.plane_id = "P35";
            r.frequency_hz = p.frequency_hz;
            r.accepted = p.status == store::PointStatus::accepted;
            r.reference_volts = signals_->reference_volts;
            r.sample_rate_hz = signals_->sample_rate_hz;
            r.mems_samples = signals_->mems_samples;
            r.odr_hz = signals_->odr_nominal_hz;
            r.a_ref_rms = p.measurement.a_ref_rms;
            r.outputs_rms_lsb = p.measurement.outputs_rms.cwiseAbs();
            emit runner.pointRecorded(ui::make_point_view(r));
        }
        session::Progress progress;
        progress.stage = "calibrating";
        progress.done = 12;
        progress.total = 40;
        progress.point = "P35_r45 at 80 Hz, attempt 1";
        progress.remaining_s = 95;
        emit runner.progressed(progress);
        session::Prompt prompt;
        prompt.kind = session::Prompt::Kind::mount_position;
        prompt.plane_id = "P35";
        prompt.tilt_deg = 35;
        prompt.rotation_deg = 45;
        prompt.text = "Mount plane P35 (35°) on the exciter and the MEMS on it at ω = 45°";
        emit runner.prompted(prompt);
        shoot(window, QStringLiteral("calibrate_sweep"));
        steps->setCurrentIndex(0);

        auto* results = window.findChild<ui::ResultsPage*>();
        QVERIFY(results);
        results->show_evaluation(std::make_shared<const session::SessionEvaluation>(*evaluated));
        window.show_screen(ui::MainWindow::Screen::results);
        auto* tabs = window.findChild<QTabWidget*>(QStringLiteral("resultsTabs"));
        QVERIFY(tabs);
        const QStringList names{
            QStringLiteral("results_sensitivities"), QStringLiteral("results_matrix"),
            QStringLiteral("results_budget"),        QStringLiteral("results_positions"),
            QStringLiteral("results_gum_mc"),        QStringLiteral("results_comparison")};
        for (int t = 0; t < tabs->count(); ++t) {
            tabs->setCurrentIndex(t);
            shoot(window, names.value(t, QStringLiteral("results_%1").arg(t)));
        }
        // The plots take the palette's colours: dark background and light text when dark.
        auto* main_plot = window.findChild<QCustomPlot*>(QStringLiteral("mainSensitivityPlot"));
        QVERIFY(main_plot);
        const bool dark_background = main_plot->legend->brush().color().lightness() < 128;
        QCOMPARE(dark_background, dark);
        QCOMPARE(main_plot->xAxis->labelColor().lightness() > 128, dark);
        window.show_screen(ui::MainWindow::Screen::references);
        shoot(window, QStringLiteral("references"));
        // The plane library with every characterised plane overlaid, and the guided
        // characterisation's first step.
        window.show_screen(ui::MainWindow::Screen::planes);
        auto* planes = window.findChild<ui::PlanesPage*>();
        QVERIFY(planes);
        auto plane_list = store::list_planes(*db);
        QVERIFY(plane_list && plane_list->size() == 6);
        for (const auto& plane : *plane_list) {
            if (plane.tilt_deg > 0.0 && plane.tilt_deg < 90.0) {
                QVERIFY(planes->set_plane_overlaid(plane.id, true));
            }
        }
        planes->select_plane(plane_list->at(2).id);
        shoot(window, QStringLiteral("planes_library"));
        planes->show_tab(ui::PlanesPage::CharacteriseTab);
        shoot(window, QStringLiteral("planes_characterise"));
        planes->show_tab(ui::PlanesPage::LibraryTab);
        window.show_screen(ui::MainWindow::Screen::devices);
        shoot(window, QStringLiteral("devices"));
        window.show_screen(ui::MainWindow::Screen::users);
        shoot(window, QStringLiteral("users"));
        window.show_screen(ui::MainWindow::Screen::settings);
        shoot(window, QStringLiteral("settings"));

        // The uncertainty workbench: the example model it starts with, evaluated.
        auto* workbench = window.findChild<ui::WorkbenchPage*>();
        auto* trials = window.findChild<QSpinBox*>(QStringLiteral("mcTrials"));
        QVERIFY(workbench && trials);
        window.show_screen(ui::MainWindow::Screen::workbench);
        trials->setValue(200'000);
        workbench->run();
        QTRY_VERIFY_WITH_TIMEOUT(!workbench->running(), 300000);
        auto* workbench_error = window.findChild<QLabel*>(QStringLiteral("workbenchError"));
        QVERIFY2(workbench_error && !workbench_error->isVisible(),
                 qPrintable(workbench_error->text()));
        shoot(window, QStringLiteral("workbench")); // the results, shown once evaluated
        workbench->show_tab(ui::WorkbenchPage::ModelTab);
        shoot(window, QStringLiteral("workbench_model"));
        workbench->show_tab(ui::WorkbenchPage::BudgetTab);
        shoot(window, QStringLiteral("workbench_budget"));
        workbench->show_tab(ui::WorkbenchPage::ModelTab);

        // The review: the demo calibration's draft (prepared by the administrator), signed by the
        // demo operator, shown to the demo metrologist who reviews it next.
        auto* review = window.findChild<ui::ReviewPage*>();
        QVERIFY(review);
        window.show_screen(ui::MainWindow::Screen::review);
        QCOMPARE(review->selected_session(), std::optional<std::int64_t>(run->session_id));
        auto* condition = window.findChild<QLineEdit*>(QStringLiteral("detailsCondition"));
        QVERIFY(condition);
        QTest::keyClicks(condition, QStringLiteral("No visible damage; connector clean"));
        review->prepare_draft();
        QTRY_VERIFY_WITH_TIMEOUT(!review->busy(), 120000);
        auto* review_error = window.findChild<QLabel*>(QStringLiteral("reviewError"));
        QVERIFY(review_error);
        QVERIFY2(review->status() &&
                     review->status()->stage == session::ReviewStage::awaiting_performed,
                 qPrintable(review_error->text()));
        auto performed = session::sign(
            *db, {run->session_id, store::SignatureMeaning::performed, "demo-operator", ""},
            session::demo_password, QDateTime::currentDateTimeUtc());
        QVERIFY2(performed, performed ? "" : performed.error().message.c_str());
        // Sign out (Session → Sign out) and in again as the demo metrologist.
        auto* sign_out = window.findChild<QAction*>(QStringLiteral("signOutAction"));
        QVERIFY(sign_out);
        sign_out->trigger();
        QVERIFY(!context.user());
        user->clear();
        password->clear();
        QTest::keyClicks(user, QStringLiteral("demo-metrologist"));
        QTest::keyClicks(password, QString::fromLatin1(session::demo_password.data(),
                                                       session::demo_password.size()));
        QTest::keyClick(password, Qt::Key_Return);
        QTRY_VERIFY_WITH_TIMEOUT(context.user().has_value(), 30000);
        window.show_screen(ui::MainWindow::Screen::review);
        QCOMPARE(review->status()->stage, session::ReviewStage::awaiting_review);
        // The PDF view draws its pages on a thread of its own: wait for both pages in sight.
        QWidget& preview = review->preview();
        const QRect top(0, 0, preview.width(), preview.height() / 2);
        const QRect bottom(0, preview.height() * 4 / 5, preview.width(), preview.height() / 5);
        QTRY_VERIFY_WITH_TIMEOUT(!review->rendering() && colour_count(preview, top) > 100 &&
                                     colour_count(preview, bottom) > 30,
                                 60000);
        shoot(window, QStringLiteral("review"));
        QVERIFY(ui::use_language(QStringLiteral("en")));
    }
};

QTEST_MAIN(TestGuiScreenshots)
#include "test_gui_screenshots.moc"
