// The calibration wizard's choices and the bench settings, offscreen by clicks and keys:
// - the plan editor: built-in sweeps, positions and frequencies of one's own checked at once
//   (a plan that cannot determine S keeps Start disabled and says why), templates saved,
//   offered again after a restart of the screen, and deleted;
// - a calibration of a chosen device for a chosen customer against a chosen reference, with a
//   plan of one frequency: the session in the store has those, the plan measured is the one
//   chosen, and the environmental conditions at the start and the end are recorded with it;
// - Settings: an operator cannot change the bench; a metrologist's serial MEMS board without a
//   port is refused naming the field, with a port it is saved (audited) and read back; the
//   sensitivity unit reaches the context
//   and the results table;
// - a calibration on a configured bench (not the demonstration's) made from the store's
//   records, and refused with what to do when a plane was never characterised;
// - points given up after every attempt was rejected, measured again by a click;
// - the language chosen in Settings applies at once, on screens built anew, still signed in.
#include "calibrate_page.hpp"
#include "plan_editor.hpp"
#include "results_page.hpp"
#include "settings_page.hpp"

#include <triaxcal/engine/sensitivity.hpp>
#include <triaxcal/rig/sim/physics.hpp>
#include <triaxcal/session/auth.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/plan_templates.hpp>
#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/store/results.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/ui/app_context.hpp>
#include <triaxcal/ui/language.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

using namespace triaxcal;
using namespace triaxcal::ui;

namespace {

template <class T> T* child(QWidget& parent, const char* name) {
    T* w = parent.findChild<T*>(QString::fromLatin1(name));
    if (!w) {
        qWarning("no %s named %s", T::staticMetaObject.className(), name);
    }
    return w;
}

void check_only(QListWidget* list, const QStringList& texts) {
    for (int i = 0; i < list->count(); ++i) {
        list->item(i)->setCheckState(texts.contains(list->item(i)->text()) ? Qt::Checked
                                                                           : Qt::Unchecked);
    }
}

/// Clicks "Done" at every operator prompt until the wizard reaches its last step. Returns how
/// many prompts were answered, or -1 when neither a prompt nor the end came within 15 min.
int answer_every_prompt(QWidget& page) {
    auto* steps = child<QStackedWidget>(page, "calibrateSteps");
    auto* done = child<QPushButton>(page, "promptDoneButton");
    int prompts = 0;
    while (steps->currentIndex() != 2) {
        if (!QTest::qWaitFor([&] { return done->isEnabled() || steps->currentIndex() == 2; },
                             900'000)) {
            return -1;
        }
        if (steps->currentIndex() == 2) {
            break;
        }
        ++prompts;
        QTest::mouseClick(done, Qt::LeftButton);
    }
    return prompts;
}

} // namespace

class TestGuiWizard : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    std::optional<store::Database> db_;
    std::unique_ptr<AppContext> context_;
    store::User admin_;

private slots:
    void initTestCase() {
        // A settings file of this test's own: the unit and language choices stay here.
        QCoreApplication::setOrganizationName(QStringLiteral("TriaxCal-test-wizard"));
        QSettings().clear();
        QVERIFY(dir_.isValid());
        const QString path = dir_.filePath(QStringLiteral("lab.sqlite"));
        auto db = store::Database::open(path);
        QVERIFY(db);
        db_.emplace(std::move(*db));
        store::Laboratory lab;
        lab.name = "Vibration laboratory";
        auto admin = session::create_first_administrator(*db_, lab, "ada", "Ada Rossi",
                                                         "correct horse battery");
        QVERIFY2(admin, admin ? "" : admin.error().message.c_str());
        admin_ = *admin;
        context_ = std::make_unique<AppContext>(*db_, path, rig::RigConfig{});
        context_->set_user(admin_);
    }

    void plans_are_checked_and_saved_as_templates() {
        PlanEditor editor(*context_);
        auto* preset = child<QComboBox>(editor, "planCombo");
        auto* customise = child<QToolButton>(editor, "customisePlanButton");
        auto* positions = child<QListWidget>(editor, "planPositionsList");
        auto* frequencies = child<QListWidget>(editor, "planFrequenciesList");
        auto* name = child<QLineEdit>(editor, "templateNameEdit");
        auto* save = child<QPushButton>(editor, "saveTemplateButton");
        auto* verdict = child<QLabel>(editor, "planVerdict");
        QVERIFY(preset && customise && positions && frequencies && name && save && verdict);
        QCOMPARE(preset->count(), 2);
        QCOMPARE(editor.plan().point_count(), std::size_t(10 * 29));
        QVERIFY(editor.valid());
        editor.choose(1);
        QCOMPARE(editor.plan().frequencies_hz, (std::vector<double>{10, 80, 630, 2500}));

        QTest::mouseClick(customise, Qt::LeftButton);
        QVERIFY(positions->isVisibleTo(&editor));
        // The table alone cannot determine S: refused, saying why, and not savable.
        check_only(positions, {tr_position("P00", 0, 0)});
        QVERIFY(!editor.valid());
        QVERIFY2(verdict->text().contains(QStringLiteral("cannot")), qPrintable(verdict->text()));
        QVERIFY(!save->isEnabled());
        // The default positions, ω = 90° on P35 besides, at 8 and 160 Hz.
        check_only(positions, {tr_position("P00", 0, 0), tr_position("P35", 35, 0),
                               tr_position("P35", 35, 45), tr_position("P35", 35, 90),
                               tr_position("P55", 55, 0), tr_position("P90", 90, 0)});
        check_only(frequencies, {QStringLiteral("8"), QStringLiteral("160")});
        QVERIFY2(editor.valid(), qPrintable(verdict->text()));
        QVERIFY(verdict->text().contains(QStringLiteral("12")));
        QTest::keyClicks(name, QStringLiteral("Two frequencies"));
        QTest::mouseClick(save, Qt::LeftButton);
        auto templates = session::list_plan_templates(*db_);
        QVERIFY(templates);
        QCOMPARE(templates->size(), std::size_t(1));
        const session::CalibrationPlan& saved = templates->front().plan;
        QCOMPARE(saved.frequencies_hz, (std::vector<double>{8, 160}));
        QCOMPARE(saved.positions.size(), std::size_t(6));
        QCOMPARE(saved.positions[3].rotation_deg, 90.0);
        QCOMPARE(preset->currentText(), QStringLiteral("Two frequencies"));

        // A new editor (another screen, the next start) offers it and shows its plan.
        PlanEditor again(*context_);
        auto* preset2 = child<QComboBox>(again, "planCombo");
        QCOMPARE(preset2->count(), 3);
        again.choose(2);
        QCOMPARE(again.plan().frequencies_hz, saved.frequencies_hz);
        QCOMPARE(again.plan().positions.size(), saved.positions.size());
        auto* remove = child<QPushButton>(again, "deleteTemplateButton");
        QVERIFY(remove->isEnabled());
        QTest::mouseClick(remove, Qt::LeftButton);
        QVERIFY(session::list_plan_templates(*db_)->empty());
        QCOMPARE(preset2->count(), 2);
    }

    void a_calibration_records_what_was_chosen() {
        store::Customer customer;
        customer.name = "Officine Meccaniche";
        auto customer_id = store::insert_customer(*db_, context_->actor("test"), customer);
        QVERIFY(customer_id);
        store::Device device;
        device.customer_id = *customer_id;
        device.manufacturer = "Acme";
        device.model = "XL-3";
        device.serial = "0042";
        // On the simulated bench the signals are the simulated sensor's: a device of other
        // nominal ODR or scale would see every point rejected by the quality gates.
        const rig::sim::SimConfig sim = session::demo_sim_config(1, db_->today());
        device.lsb_per_g = rig::sim::mems_lsb_per_g(sim.mems.range_g);
        device.range_g = sim.mems.range_g;
        device.odr_hz = sim.mems.odr_hz;
        auto device_id = store::insert_device(*db_, context_->actor("test"), device);
        QVERIFY(device_id);

        CalibratePage page(*context_);
        page.show();
        auto* device_combo = child<QComboBox>(page, "deviceCombo");
        auto* customer_combo = child<QComboBox>(page, "customerCombo");
        auto* temperature = child<QDoubleSpinBox>(page, "temperatureSpin");
        auto* humidity = child<QDoubleSpinBox>(page, "humiditySpin");
        auto* positions = child<QListWidget>(page, "planPositionsList");
        auto* frequencies = child<QListWidget>(page, "planFrequenciesList");
        auto* start = child<QPushButton>(page, "startButton");
        QVERIFY(device_combo && customer_combo && temperature && humidity && start);
        device_combo->setCurrentIndex(device_combo->findData(QVariant::fromValue(*device_id)));
        QVERIFY(device_combo->currentIndex() >= 0);
        customer_combo->setCurrentIndex(
            customer_combo->findData(QVariant::fromValue(*customer_id)));
        QVERIFY(customer_combo->currentIndex() >= 0);
        temperature->setValue(22.4);
        humidity->setValue(38);
        // One frequency on four planes: the smallest plan that determines S.
        check_only(positions, {tr_position("P00", 0, 0), tr_position("P35", 35, 0),
                               tr_position("P35", 35, 90), tr_position("P90", 90, 0)});
        check_only(frequencies, {QStringLiteral("80")});
        QVERIFY(start->isEnabled());
        QTest::mouseClick(start, Qt::LeftButton);

        // Only the planes the plan mounts are characterised (P35 once) and mounted.
        QCOMPARE(answer_every_prompt(page), 3 * 3 + 4);
        auto* outcome = child<QLabel>(page, "outcomeLabel");
        QVERIFY2(outcome->text().contains(QStringLiteral("complete")), qPrintable(outcome->text()));

        auto sessions = store::list_sessions(*db_, {});
        QVERIFY(sessions);
        QCOMPARE(sessions->size(), std::size_t(1));
        const store::Session& s = sessions->front().session;
        QCOMPARE(s.device_id, *device_id);
        QCOMPARE(s.customer_id, std::optional<std::int64_t>(*customer_id));
        QVERIFY(s.reference_calibration_id.has_value());
        QCOMPARE(s.operator_id, admin_.id);
        QCOMPARE(s.state, store::SessionState::completed);
        auto plan = session::calibration_plan_from_json(
            QJsonDocument::fromJson(QByteArray::fromStdString(s.plan_json)).object());
        QVERIFY(plan);
        QCOMPARE(plan->frequencies_hz, std::vector<double>{80.0});
        QCOMPARE(plan->positions.size(), std::size_t(4));
        QCOMPARE(plan->positions[2].rotation_deg, 90.0);

        // Conditions at the start came from the first step; those at the end are recorded now.
        auto* end_t = child<QDoubleSpinBox>(page, "endTemperatureSpin");
        auto* record = child<QPushButton>(page, "recordEndConditionsButton");
        QVERIFY(end_t && record && record->isVisible());
        QCOMPARE(end_t->value(), 22.4);
        end_t->setValue(23.1);
        QTest::mouseClick(record, Qt::LeftButton);
        QVERIFY(!record->isEnabled());
        auto readings = store::list_conditions(*db_, s.id);
        QVERIFY(readings);
        QCOMPARE(readings->size(), std::size_t(2));
        QCOMPARE((*readings)[0].stage, store::ConditionsStage::start);
        QCOMPARE((*readings)[0].temperature_c, 22.4);
        QCOMPARE((*readings)[0].relative_humidity_percent, std::optional<double>(38.0));
        QCOMPARE((*readings)[0].recorded_by, std::optional<std::int64_t>(admin_.id));
        QCOMPARE((*readings)[1].stage, store::ConditionsStage::end);
        QCOMPARE((*readings)[1].temperature_c, 23.1);

        // The results of the session, in the unit chosen under Settings.
        ResultsPage results(*context_);
        results.show_session(s.id);
        auto stored = store::get_results(*db_, s.id);
        QVERIFY(stored && stored->size() == 1);
        auto* matrix = child<QTableWidget>(results, "matrixTable");
        QVERIFY(matrix && matrix->rowCount() == 1);
        const double sxx = stored->front().S(0, 0);
        QCOMPARE(matrix->item(0, 1)->data(Qt::UserRole).toDouble(), sxx);
        QVERIFY(matrix->horizontalHeaderItem(1)->text().contains(QStringLiteral("LSB/(m/s²)")));
        context_->set_sensitivity_unit(AppContext::SensitivityUnit::lsb_per_g);
        QCOMPARE(matrix->item(0, 1)->data(Qt::UserRole).toDouble(), 9.80665 * sxx);
        QCOMPARE(matrix->item(0, 2)->data(Qt::UserRole).toDouble(),
                 9.80665 * stored->front().U_S(0, 0));
        QVERIFY(matrix->horizontalHeaderItem(1)->text().contains(QStringLiteral("LSB/g")));
        // Transverse figures are ratios: the same in any unit.
        QCOMPARE(matrix->item(0, 8)->data(Qt::UserRole).toDouble(),
                 engine::transverse_figures(stored->front().S).max_percent[0]);
        context_->set_sensitivity_unit(AppContext::SensitivityUnit::lsb_per_ms2);
        QCOMPARE(matrix->item(0, 1)->data(Qt::UserRole).toDouble(), sxx);
    }

    void the_bench_is_the_laboratorys_and_checked() {
        SettingsPage page(*context_);
        auto* mems = child<QComboBox>(page, "driverCombo_mems_board");
        auto* fixture = child<QComboBox>(page, "driverCombo_fixture");
        auto* port = child<QComboBox>(page, "serialPortCombo");
        auto* save = child<QPushButton>(page, "saveBenchButton");
        auto* message = child<QLabel>(page, "benchMessage");
        auto* unit = child<QComboBox>(page, "unitCombo");
        QVERIFY(mems && fixture && port && save && message && unit);

        // An operator sees the bench but cannot change it.
        store::User op = admin_;
        op.role = store::Role::operator_;
        context_->set_user(op);
        QVERIFY(!save->isEnabled());
        QVERIFY(!mems->isEnabled());
        context_->set_user(admin_);
        QVERIFY(save->isEnabled());

        mems->setCurrentIndex(mems->findText(QStringLiteral("txb-serial")));
        QVERIFY(port->isEnabled());
        port->setEditText(QString());
        QTest::mouseClick(save, Qt::LeftButton);
        QVERIFY2(message->text().contains(QStringLiteral("mems_board.options.port")),
                 qPrintable(message->text()));
        QVERIFY(stored_rig_config(*db_)->uses_simulation());

        port->setEditText(QStringLiteral("/dev/ttyTRIAXCAL-test"));
        QTest::mouseClick(save, Qt::LeftButton);
        QVERIFY2(message->text().startsWith(QStringLiteral("Saved")), qPrintable(message->text()));
        auto stored = stored_rig_config(*db_);
        QVERIFY(stored);
        QCOMPARE(stored->mems_board.driver, std::string("txb-serial"));
        QCOMPARE(stored->mems_board.options.value(QStringLiteral("port")).toString(),
                 QStringLiteral("/dev/ttyTRIAXCAL-test"));
        QCOMPARE(stored->mems_board.options.value(QStringLiteral("baud")).toInt(), 921600);
        QCOMPARE(context_->rig_config().mems_board.driver, std::string("txb-serial"));
        store::AuditFilter filter;
        filter.table_name = "settings";
        auto audit = store::list_audit(*db_, filter);
        QVERIFY(audit && !audit->empty());
        QCOMPARE(audit->back().reason, std::string("bench changed in Settings"));

        // The wizard starts on this bench from the records in the store (a device and a
        // reference certificate are there: a_calibration_on_a_configured_bench runs one).
        {
            CalibratePage wizard(*context_);
            QVERIFY(child<QPushButton>(wizard, "startButton")->isEnabled());
        }

        // A manual fixture with the simulated DAQ is refused, naming the fixture.
        mems->setCurrentIndex(mems->findText(QStringLiteral("simulated")));
        fixture->setCurrentIndex(fixture->findText(QStringLiteral("manual")));
        QTest::mouseClick(save, Qt::LeftButton);
        QVERIFY2(message->text().contains(QStringLiteral("fixture")), qPrintable(message->text()));
        QCOMPARE(stored_rig_config(*db_)->mems_board.driver, std::string("txb-serial"));
        fixture->setCurrentIndex(fixture->findText(QStringLiteral("simulated")));
        QTest::mouseClick(save, Qt::LeftButton);
        QVERIFY(stored_rig_config(*db_)->uses_simulation());

        unit->setCurrentIndex(1);
        QCOMPARE(context_->sensitivity_unit(), AppContext::SensitivityUnit::lsb_per_g);
        QCOMPARE(context_->sensitivity_factor(), 9.80665);
        unit->setCurrentIndex(0);
        QCOMPARE(context_->sensitivity_factor(), 1.0);
    }

    // A bench that is not the demonstration's (here: a vibrometer read by hand, the rest
    // simulated; a calibration does not use the vibrometer): the session is made from the
    // store's records (the planes characterised above) and runs on that bench.
    void a_calibration_on_a_configured_bench() {
        rig::RigConfig bench;
        bench.vibrometer.driver = "manual";
        bench.vibrometer.options = QJsonDocument::fromJson(R"({"decoder_delay_s": 7.1e-6,
            "ranges": [{"scale_mps_per_v": 0.005, "max_velocity_mps": 0.05}]})")
                                       .object();
        QVERIFY(save_rig_config(*db_, context_->actor("test bench"), bench));
        context_->set_rig_config(bench);

        CalibratePage page(*context_);
        page.show();
        auto* device_combo = child<QComboBox>(page, "deviceCombo");
        auto* reference = child<QComboBox>(page, "referenceCombo");
        auto* positions = child<QListWidget>(page, "planPositionsList");
        auto* frequencies = child<QListWidget>(page, "planFrequenciesList");
        auto* start = child<QPushButton>(page, "startButton");
        auto* message = child<QLabel>(page, "setupMessage");
        QVERIFY(reference->currentData().isValid()); // the certificate entered by the demo lab
        device_combo->setCurrentIndex(device_combo->findText(QStringLiteral("Acme XL-3 0042")));
        QVERIFY(device_combo->currentIndex() >= 0);
        check_only(positions, {tr_position("P00", 0, 0), tr_position("P35", 35, 0),
                               tr_position("P35", 35, 90), tr_position("P90", 90, 0)});
        check_only(frequencies, {QStringLiteral("80")});
        QVERIFY2(start->isEnabled(), qPrintable(message->text()));
        QTest::mouseClick(start, Qt::LeftButton);
        QCOMPARE(answer_every_prompt(page), 4); // mountings only: the planes are characterised
        auto* steps = child<QStackedWidget>(page, "calibrateSteps");
        auto* outcome = child<QLabel>(page, "outcomeLabel");
        QVERIFY2(outcome->text().contains(QStringLiteral("complete")), qPrintable(outcome->text()));
        auto sessions = store::list_sessions(*db_, {});
        QVERIFY(sessions && sessions->size() == 2);
        const store::Session& s = sessions->front().session; // newest first
        QCOMPARE(s.state, store::SessionState::completed);
        const QJsonObject stored =
            QJsonDocument::fromJson(QByteArray::fromStdString(s.rig_config_json)).object();
        QCOMPARE(stored.value(QStringLiteral("vibrometer"))
                     .toObject()
                     .value(QStringLiteral("driver"))
                     .toString(),
                 QStringLiteral("manual"));
        QVERIFY(store::get_results(*db_, s.id)->size() == 1);
        QCOMPARE(store::list_conditions(*db_, s.id)->size(), std::size_t(1));

        // A plan on a plane the laboratory never characterised stops with what to do.
        QTest::mouseClick(child<QPushButton>(page, "newCalibrationButton"), Qt::LeftButton);
        device_combo->setCurrentIndex(device_combo->findText(QStringLiteral("Acme XL-3 0042")));
        check_only(positions, {tr_position("P00", 0, 0), tr_position("P15", 15, 0),
                               tr_position("P15", 15, 90), tr_position("P90", 90, 0)});
        check_only(frequencies, {QStringLiteral("80")});
        QTest::mouseClick(start, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(steps->currentIndex(), 2, 60'000);
        QVERIFY2(outcome->text().contains(QStringLiteral("P15")) &&
                     outcome->text().contains(QStringLiteral("characterise it under Planes")),
                 qPrintable(outcome->text()));
        context_->set_rig_config(rig::RigConfig{});
        QVERIFY(save_rig_config(*db_, context_->actor("test bench"), rig::RigConfig{}));
    }

    // Points given up after every attempt was rejected are offered for re-measurement at the
    // end: here a template whose SNR limit no record can meet and one attempt per point, so
    // every point is given up, and again after the re-measure (the cause was not fixed).
    void given_up_points_are_measured_again() {
        session::CalibrationPlan strict;
        strict.positions = {{"P00", 0, 0, "x,y,z"},
                            {"P35", 35, 0, "x,y,z"},
                            {"P35", 35, 90, "x,y,z"},
                            {"P90", 90, 0, "x,y,z"}};
        strict.frequencies_hz = {80.0};
        strict.rules.max_attempts = 1;
        strict.rules.limits.min_snr_db = 400.0;
        QVERIFY(session::save_plan_template(*db_, context_->actor("test"), {"Strict", strict}));

        CalibratePage page(*context_);
        page.show();
        auto* device_combo = child<QComboBox>(page, "deviceCombo");
        device_combo->setCurrentIndex(device_combo->findText(QStringLiteral("Acme XL-3 0042")));
        auto* plan = child<QComboBox>(page, "planCombo");
        plan->setCurrentIndex(plan->findText(QStringLiteral("Strict")));
        QVERIFY(plan->currentIndex() >= 2);
        auto* start = child<QPushButton>(page, "startButton");
        QVERIFY(start->isEnabled());
        auto* steps = child<QStackedWidget>(page, "calibrateSteps");
        QTest::mouseClick(start, Qt::LeftButton);
        QCOMPARE(answer_every_prompt(page), 4);
        auto* remeasure = child<QPushButton>(page, "remeasureButton");
        auto* given_up = child<QLabel>(page, "givenUpLabel");
        QVERIFY(remeasure && given_up);
        QVERIFY(remeasure->isVisible());
        QVERIFY2(given_up->text().startsWith(QStringLiteral("4 point")),
                 qPrintable(given_up->text()));
        auto sessions = store::list_sessions(*db_, {});
        const std::int64_t id = sessions->front().session.id;
        QCOMPARE(sessions->front().session.max_attempts, 1);
        QCOMPARE(store::list_points(*db_, id)->size(), std::size_t(4));

        QTest::mouseClick(remeasure, Qt::LeftButton);
        QCOMPARE(steps->currentIndex(), 1);
        QCOMPARE(answer_every_prompt(page), 4);
        auto points = store::list_points(*db_, id);
        QVERIFY(points);
        QCOMPARE(points->size(), std::size_t(8)); // each point once more, none twice
        int second = 0;
        for (const store::Point& p : *points) {
            QCOMPARE(p.status, store::PointStatus::rejected);
            QVERIFY(!p.reject_reason.empty());
            second += p.attempt == 2 ? 1 : 0;
        }
        QCOMPARE(second, 4);
        auto s = store::get_session(*db_, id);
        QCOMPARE(s->max_attempts, 2);
        QCOMPARE(s->state, store::SessionState::completed);
        QVERIFY(remeasure->isVisible()); // given up again: the SNR limit is still impossible
        QVERIFY(session::delete_plan_template(*db_, context_->actor("test"), "Strict"));
    }

    void the_language_switches_at_once() {
        MainWindow window(*context_);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* user = child<QLineEdit>(window, "signInUsername");
        auto* password = child<QLineEdit>(window, "signInPassword");
        QVERIFY(user && password);
        QTest::keyClicks(user, QStringLiteral("ada"));
        QTest::keyClicks(password, QStringLiteral("correct horse battery"));
        QTest::keyClick(password, Qt::Key_Return);
        auto* navigation = child<QListWidget>(window, "navigation");
        QTRY_VERIFY_WITH_TIMEOUT(navigation->isVisible(), 30000);
        QCOMPARE(navigation->item(1)->text(), QStringLiteral("Calibrate"));
        window.show_screen(MainWindow::Screen::settings);

        QSignalSpy changed(&window, &MainWindow::languageChanged);
        auto* language = child<QComboBox>(window, "languageCombo");
        QVERIFY(language);
        language->setCurrentIndex(language->findData(QStringLiteral("it")));
        QTRY_COMPARE(changed.count(), 1);
        QCOMPARE(language_in_use(), QStringLiteral("it"));
        QCOMPARE(chosen_language(), QStringLiteral("it")); // and at the next start
        // New screens, in Italian, still signed in and on Settings.
        navigation = child<QListWidget>(window, "navigation");
        QTRY_VERIFY(navigation->isVisible()); // shown once the event loop runs
        QCOMPARE(navigation->item(1)->text(), QStringLiteral("Taratura"));
        QCOMPARE(navigation->currentRow(), static_cast<int>(MainWindow::Screen::settings));
        QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("Ada Rossi")),
                 qPrintable(window.statusBar()->currentMessage()));
        QVERIFY(!window.statusBar()->currentMessage().contains(QStringLiteral("administrator")));
        QCOMPARE(window.menuBar()->actions().first()->text(), QStringLiteral("&Sessione"));
        // Qt's own strings too (standard buttons, file dialogs: qt6-translations-l10n).
        QDialogButtonBox buttons(QDialogButtonBox::Cancel | QDialogButtonBox::Open);
        QCOMPARE(buttons.button(QDialogButtonBox::Cancel)->text(), QStringLiteral("Annulla"));

        language = child<QComboBox>(window, "languageCombo");
        QCOMPARE(language->currentData().toString(), QStringLiteral("it"));
        language->setCurrentIndex(language->findData(QStringLiteral("en")));
        QTRY_COMPARE(changed.count(), 2);
        QCOMPARE(child<QListWidget>(window, "navigation")->item(1)->text(),
                 QStringLiteral("Calibrate"));
        QDialogButtonBox english(QDialogButtonBox::Cancel);
        QCOMPARE(english.button(QDialogButtonBox::Cancel)->text(), QStringLiteral("Cancel"));
    }

    // The package installs the compiled translation beside the program
    // (share/triaxcal/translations); that file is used before the one built in.
    void the_installed_translation_is_used_first() {
        const QString folder = installed_translations_folder();
        QVERIFY2(!QFileInfo::exists(folder), qPrintable(folder)); // the build tree has none
        QCOMPARE(translation_file(QStringLiteral("it")), QStringLiteral(":/i18n/triaxcal_it.qm"));
        QVERIFY(translation_file(QStringLiteral("xx")).isEmpty());
        QVERIFY(!use_language(QStringLiteral("xx")));
        QCOMPARE(language_in_use(), QStringLiteral("en"));

        QVERIFY(QDir().mkpath(folder));
        const QString installed = folder + QStringLiteral("/triaxcal_it.qm");
        QVERIFY(QFile::copy(QStringLiteral(":/i18n/triaxcal_it.qm"), installed));
        QCOMPARE(translation_file(QStringLiteral("it")), installed);
        QVERIFY(use_language(QStringLiteral("it")));
        QCOMPARE(QCoreApplication::translate("triaxcal::ui::MainWindow", "&Session"),
                 QStringLiteral("&Sessione"));
        QVERIFY(use_language(QStringLiteral("en")));
        QVERIFY(QFile::remove(installed));
        QVERIFY(QDir(QDir::cleanPath(folder + QStringLiteral("/../.."))).removeRecursively());
    }

private:
    static QString tr_position(const char* plane, double tilt, double rotation) {
        return PlanEditor::tr("%1 (α = %2°), ω = %3°")
            .arg(QLatin1String(plane))
            .arg(tilt)
            .arg(rotation);
    }
};

QTEST_MAIN(TestGuiWizard)
#include "test_gui_wizard.moc"
