// The planes screen driven offscreen by clicks and keys: a metrologist characterises a plane on
// the simulated rig with the short sweep, answering the three aiming prompts (x′, y′, z′) by
// clicking Done; the store then holds a new current characterisation whose |X|, |Y|, |Z − 1|
// in % of a_ref and phases are exactly what the plots draw (log frequency axis); the library
// shows its date; a second plane overlays the first; a withdrawal with a reason shows in the
// history and in the audit trail; the plots export to PNG, SVG and PDF. An abort mid-sweep
// stores nothing and leaves the wizard ready to start again. An operator cannot withdraw. The
// window's navigation reaches the screen.
#include "audit_view.hpp"
#include "characterisation_wizard.hpp"
#include "aim_view.hpp"
#include "devices_page.hpp"
#include "drawing.hpp"
#include "plane_plots.hpp"
#include "planes_page.hpp"

#include <triaxcal/engine/frames.hpp>
#include <triaxcal/session/auth.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/ui/app_context.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QComboBox>
#include <QDateTime>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStackedWidget>
#include <QStandardItemModel>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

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

QString cell(QTableView* table, int row, int column) {
    return table->model()->index(row, column).data().toString();
}

int row_of(QTableView* table, const QString& code) {
    for (int r = 0; r < table->model()->rowCount(); ++r) {
        if (cell(table, r, PlanesPage::PlaneCode) == code) {
            return r;
        }
    }
    return -1;
}

bool has_line(const AuditView& view, const QString& what, const QString& reason) {
    const QStandardItemModel& m = view.model();
    for (int r = 0; r < m.rowCount(); ++r) {
        if (m.index(r, AuditView::What).data().toString() == what &&
            m.index(r, AuditView::Reason).data().toString() == reason) {
            return true;
        }
    }
    return false;
}

/// Whether graphs first..first+2 of the amplitude and phase plots are the characterisation's
/// X, Y and Z = z − 1, computed here from the store's phasors (in % of a_ref and degrees).
QString mismatch(const PlanePlots& plots, int first, const engine::PlaneCharacterisation& c) {
    QCustomPlot& amplitude = plots.plot(PlanePlots::Amplitude);
    QCustomPlot& phase = plots.plot(PlanePlots::Phase);
    if (amplitude.graphCount() < first + 3 || phase.graphCount() < first + 3) {
        return QStringLiteral("too few graphs: %1").arg(amplitude.graphCount());
    }
    for (int k = 0; k < 3; ++k) {
        auto a = amplitude.graph(first + k)->data();
        auto p = phase.graph(first + k)->data();
        if (a->size() != static_cast<int>(c.points.size()) || p->size() != a->size()) {
            return QStringLiteral("graph %1 has %2 points").arg(first + k).arg(a->size());
        }
        for (std::size_t i = 0; i < c.points.size(); ++i) {
            const auto& point = c.points[i]; // the store gives them by increasing frequency
            const Complex v = k == 0   ? point.phasors.x
                                      : k == 1 ? point.phasors.y
                                               : point.phasors.z - 1.0;
            const double percent = 100.0 * std::abs(v);
            const double degrees = std::arg(v) * 180.0 / std::numbers::pi;
            const auto ai = a->at(static_cast<int>(i));
            const auto pi = p->at(static_cast<int>(i));
            if (ai->key != point.frequency_hz || pi->key != point.frequency_hz ||
                std::abs(ai->value - percent) > 1e-9 || std::abs(pi->value - degrees) > 1e-9) {
                return QStringLiteral("component %1 at %2 Hz: plotted %3 Hz %4 % %5°, stored "
                                      "%6 % %7°")
                    .arg(k)
                    .arg(point.frequency_hz)
                    .arg(ai->key)
                    .arg(ai->value, 0, 'g', 12)
                    .arg(pi->value, 0, 'g', 12)
                    .arg(percent, 0, 'g', 12)
                    .arg(degrees, 0, 'g', 12);
            }
        }
    }
    return {};
}

} // namespace

class TestGuiPlanes : public QObject {
    Q_OBJECT

    std::optional<QTemporaryDir> dir_;
    std::optional<store::Database> db_;
    std::unique_ptr<AppContext> context_;
    std::int64_t admin_id_ = 0;

    store::Database& db() { return *db_; }

    void sign_in_as(store::Role role, const char* username) {
        auto hash = session::hash_password("a long enough password");
        QVERIFY2(hash.ok(), hash ? "" : hash.error().message.c_str());
        store::User user;
        user.username = username;
        user.full_name = username;
        user.role = role;
        auto added = session::add_user(db(), admin_id_, user, *hash);
        QVERIFY2(added.ok(), added ? "" : added.error().message.c_str());
        context_->set_user(*added);
    }

    std::int64_t plane_id(const char* code) {
        auto found = store::find_plane(db(), code);
        return found && *found ? (*found)->id : 0;
    }

    /// Starts a characterisation of `code` on the wizard and answers every aiming prompt by
    /// clicking Done, until the wizard shows how it ended. The prompts' axes go to `aims`.
    void characterise_by_clicks(PlanesPage& page, const QString& code,
                                QList<rig::TableAxis>& aims) {
        page.show_tab(PlanesPage::CharacteriseTab);
        auto* plane = child<QComboBox>(page, "characterisePlaneCombo");
        auto* frequencies = child<QComboBox>(page, "characteriseFrequenciesCombo");
        auto* start = child<QPushButton>(page, "characteriseStartButton");
        auto* steps = child<QStackedWidget>(page, "characteriseSteps");
        auto* done = child<QPushButton>(page, "aimDoneButton");
        auto* instruction = child<QLabel>(page, "aimInstruction");
        auto* aim = page.findChild<AimView*>();
        QVERIFY(plane && frequencies && start && steps && done && instruction && aim);
        if (steps->currentIndex() == CharacterisationWizard::EndStep) {
            QTest::mouseClick(child<QPushButton>(page, "characteriseAgainButton"), Qt::LeftButton);
        }
        QTRY_VERIFY(start->isVisible());
        QCOMPARE(frequencies->currentIndex(), 1); // fast_sweep(): the short list
        const int index = plane->findData(code);
        QVERIFY2(index >= 0, qPrintable(code));
        plane->setCurrentIndex(index);
        QVERIFY(start->isEnabled());
        QTest::mouseClick(start, Qt::LeftButton);
        QCOMPARE(steps->currentIndex(), int(CharacterisationWizard::RunStep));
        while (steps->currentIndex() != CharacterisationWizard::EndStep) {
            QTRY_VERIFY_WITH_TIMEOUT(
                done->isEnabled() || steps->currentIndex() == CharacterisationWizard::EndStep,
                600'000);
            if (steps->currentIndex() == CharacterisationWizard::EndStep) {
                break;
            }
            aims << aim->aim();
            QVERIFY2(instruction->text().contains(code), qPrintable(instruction->text()));
            QTest::mouseClick(done, Qt::LeftButton);
            QVERIFY(!done->isEnabled());
        }
    }

private slots:
    // The mounting and aiming drawings orient the plane as the engine's frames do (METHOD.md §2):
    // the normal the operator sees is z_M and down the slope is x_M at ω = 0, both taken from
    // engine::rotation_matrix, not from the drawing code. A plane drawn rising towards +x′ had
    // the operator mount it the other way round from the model.
    void the_drawings_orient_the_plane_as_the_engine_does() {
        for (double tilt : {15.0, 35.0, 55.0, 75.0}) {
            const double a = tilt * std::numbers::pi / 180.0;
            const QPointF base(200.0, 300.0);
            const WedgeSide side = wedge_side(base, 100.0, a);
            const Eigen::Matrix3d r = engine::rotation_matrix(a, 0.0);
            // Screen (x right, y down) to the table's (x′, z′): (x, −y).
            QVERIFY(std::abs(side.normal.x() - r(0, 2)) < 1e-12);
            QVERIFY(std::abs(-side.normal.y() - r(2, 2)) < 1e-12);
            QVERIFY(std::abs(side.down.x() - r(0, 0)) < 1e-12);
            QVERIFY(std::abs(-side.down.y() - r(2, 0)) < 1e-12);
            // The surface runs from the crest down to the foot, which stands on the table.
            const QPointF surface = side.foot - side.crest;
            QVERIFY(std::abs(surface.x() - 200.0 * side.down.x()) < 1e-9);
            QVERIFY(std::abs(surface.y() - 200.0 * side.down.y()) < 1e-9);
            QVERIFY(side.crest.y() < base.y());
            QCOMPARE(side.foot.y(), base.y());
            QCOMPARE(side.corner, QPointF(side.crest.x(), base.y()));
        }
    }

    void init() {
        dir_.emplace();
        const QString path = dir_->filePath(QStringLiteral("lab.db"));
        auto opened = store::Database::open(path);
        QVERIFY2(opened.ok(), opened ? "" : opened.error().message.c_str());
        db_.emplace(std::move(*opened));
        context_ = std::make_unique<AppContext>(*db_, path, rig::RigConfig{});
        context_->set_fast_sweep(true);
        store::Laboratory lab;
        lab.name = "Vibration Lab";
        auto admin = session::create_first_administrator(db(), lab, "admin", "Ada Administrator",
                                                         "correct horse battery");
        QVERIFY2(admin.ok(), admin ? "" : admin.error().message.c_str());
        admin_id_ = admin->id;
    }
    void cleanup() {
        context_.reset();
        db_.reset();
        dir_.reset();
    }

    void characterise_overlay_withdraw_and_export() {
        sign_in_as(store::Role::metrologist, "mia");
        PlanesPage page(*context_);
        page.resize(1500, 1000);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        auto* planes = child<QTableView>(page, "planesTable");
        QVERIFY(planes);
        QCOMPARE(planes->model()->rowCount(), 0);
        QVERIFY(child<QLabel>(page, "planesEmpty")->isVisible());

        // P35 by clicks: three prompts, x′ then y′ then z′, then the sweep to its end.
        QList<rig::TableAxis> aims;
        characterise_by_clicks(page, QStringLiteral("P35"), aims);
        QVERIFY(!QTest::currentTestFailed());
        auto* outcome = child<QLabel>(page, "characterisationOutcome");
        QVERIFY2(aims == (QList<rig::TableAxis>{rig::TableAxis::x, rig::TableAxis::y,
                                                rig::TableAxis::z}),
                 qPrintable(QStringLiteral("%1 prompts; %2").arg(aims.size()).arg(outcome->text())));
        QVERIFY2(outcome->text().contains(QStringLiteral("is characterised")),
                 qPrintable(outcome->text()));
        QCOMPARE(page.wizard().points_measured(), 3 * 4);
        auto* progress = child<QProgressBar>(page, "characteriseProgress");
        QCOMPARE(progress->value(), progress->maximum());
        QVERIFY(!page.wizard().running());

        // The store: a new current characterisation of P35 at the four short-sweep frequencies.
        const std::int64_t p35 = plane_id("P35");
        QVERIFY(p35 > 0);
        auto current = store::current_plane_characterisation(db(), p35);
        QVERIFY(current && *current);
        const store::PlaneCharacterisationRecord first = **current;
        QCOMPARE(static_cast<int>(first.characterisation.points.size()), 4);
        const auto fast = session::fast_demo_frequencies();
        for (std::size_t i = 0; i < fast.size(); ++i) {
            QCOMPARE(first.characterisation.points[i].frequency_hz, fast[i]);
        }
        QVERIFY(first.operator_id == context_->user()->id);
        // The plane moves sideways: something to see (not a plot of zeros).
        QVERIFY(std::abs(first.characterisation.points[1].phasors.x) > 1e-4);

        // What the end step plots is what was stored, on log frequency axes.
        auto* result = page.findChild<PlanePlots*>(QStringLiteral("characterisationResult"));
        QVERIFY(result && result->isVisible());
        QCOMPARE(result->planes_shown(), 1);
        const QString wrong = mismatch(*result, 0, first.characterisation);
        QVERIFY2(wrong.isEmpty(), qPrintable(wrong));

        // The library: P35 with its date and age, ticked in the overlay list, plotted.
        page.show_tab(PlanesPage::LibraryTab);
        QCOMPARE(planes->model()->rowCount(), 6); // the simulated bench's planes, entered at start
        const int row = row_of(planes, QStringLiteral("P35"));
        QVERIFY(row >= 0);
        const QString measured = QDateTime::fromString(QString::fromStdString(first.measured_at),
                                                       Qt::ISODateWithMs)
                                     .toLocalTime()
                                     .toString(QStringLiteral("yyyy-MM-dd HH:mm"));
        QCOMPARE(cell(planes, row, PlanesPage::Current), measured);
        QCOMPARE(cell(planes, row, PlanesPage::Age), QStringLiteral("Today"));
        QCOMPARE(cell(planes, row, PlanesPage::Tilt), QStringLiteral("35°"));
        QCOMPARE(cell(planes, row_of(planes, QStringLiteral("P15")), PlanesPage::Current),
                 QStringLiteral("Never characterised"));
        PlanePlots& plots = page.plots();
        QCOMPARE(plots.planes_shown(), 1);
        QString library_wrong = mismatch(plots, 0, first.characterisation);
        QVERIFY2(library_wrong.isEmpty(), qPrintable(library_wrong));
        for (auto which : {PlanePlots::Amplitude, PlanePlots::Phase}) {
            QVERIFY(plots.plot(which).xAxis->scaleType() == QCPAxis::stLogarithmic);
        }

        // A second plane, overlaid: both planes' graphs, P15 first (the bench's order).
        aims.clear();
        characterise_by_clicks(page, QStringLiteral("P15"), aims);
        QVERIFY(!QTest::currentTestFailed());
        QCOMPARE(aims.size(), 3);
        page.show_tab(PlanesPage::LibraryTab);
        auto* overlay = child<QListWidget>(page, "planeOverlayList");
        QCOMPARE(overlay->count(), 2);
        for (int r = 0; r < overlay->count(); ++r) {
            overlay->item(r)->setCheckState(Qt::Checked); // what a click on its box does
        }
        QCOMPARE(plots.planes_shown(), 2);
        QCustomPlot& amplitude = plots.plot(PlanePlots::Amplitude);
        QCOMPARE(amplitude.graphCount(), 6);
        QCOMPARE(amplitude.graph(0)->name(), QStringLiteral("P15 X"));
        QCOMPARE(amplitude.graph(5)->name(), QStringLiteral("P35 Z"));
        auto p15 = store::current_plane_characterisation(db(), plane_id("P15"));
        QVERIFY(p15 && *p15);
        library_wrong = mismatch(plots, 0, (*p15)->characterisation);
        QVERIFY2(library_wrong.isEmpty(), qPrintable(library_wrong));
        library_wrong = mismatch(plots, 3, first.characterisation);
        QVERIFY2(library_wrong.isEmpty(), qPrintable(library_wrong));
        QVERIFY(amplitude.graph(0)->pen().color() != amplitude.graph(3)->pen().color());
        QCOMPARE(amplitude.graph(0)->pen().color(), amplitude.graph(2)->pen().color());
        QCOMPARE(amplitude.graph(0)->pen().style(), Qt::SolidLine);
        QCOMPARE(amplitude.graph(1)->pen().style(), Qt::DashLine);
        QCOMPARE(amplitude.graph(2)->pen().style(), Qt::DotLine);

        // Exports: directly, and once through the non-modal file chooser.
        for (const char* ext : {"png", "svg", "pdf"}) {
            const QString path = dir_->filePath(QStringLiteral("amplitude.") + QLatin1String(ext));
            auto ok = plots.export_plot(PlanePlots::Amplitude, path);
            QVERIFY2(ok.ok(), ok ? "" : ok.error().message.c_str());
            QVERIFY2(QFile(path).size() > 1000, ext);
        }
        QVERIFY(!plots.export_plot(PlanePlots::Phase, dir_->filePath(QStringLiteral("p.txt"))));
        QTest::mouseClick(child<QPushButton>(page, "planeLibraryPlotsExportPhase"),
                          Qt::LeftButton);
        auto* dialog = child<QFileDialog>(page, "planeLibraryPlotsExportDialog");
        QVERIFY(dialog);
        QTRY_VERIFY(dialog->isVisible());
        const QString chosen = dir_->filePath(QStringLiteral("phase.svg"));
        dialog->selectFile(chosen);
        static_cast<QDialog*>(dialog)->accept();
        QTRY_VERIFY(QFile(chosen).size() > 1000);

        // Withdraw P35's characterisation: a reason is required, then the history shows it.
        page.select_plane(p35);
        auto* history = child<QTableView>(page, "characterisationsTable");
        QCOMPARE(history->model()->rowCount(), 1);
        QCOMPARE(cell(history, 0, PlanesPage::Status), QStringLiteral("Valid"));
        QVERIFY(page.selected_characterisation_id() == first.id);
        auto* withdraw = child<QPushButton>(page, "withdrawCharacterisationButton");
        QVERIFY(withdraw->isEnabled());
        QTest::mouseClick(withdraw, Qt::LeftButton);
        QVERIFY(child<QLabel>(page, "withdrawCharacterisationError")->isVisible());
        QVERIFY(store::current_plane_characterisation(db(), p35)->has_value());
        QTest::keyClicks(child<QLineEdit>(page, "withdrawCharacterisationReason"),
                         QStringLiteral("laser aimed at the bracket"));
        QTest::mouseClick(withdraw, Qt::LeftButton);
        QTRY_COMPARE(cell(history, 0, PlanesPage::Status), QStringLiteral("Withdrawn"));
        QCOMPARE(cell(history, 0, PlanesPage::Reason), QStringLiteral("laser aimed at the bracket"));
        QVERIFY(!withdraw->isEnabled());
        QVERIFY(!store::current_plane_characterisation(db(), p35)->has_value());
        QCOMPARE(cell(planes, row_of(planes, QStringLiteral("P35")), PlanesPage::Current),
                 QStringLiteral("Never characterised"));
        QCOMPARE(overlay->count(), 1); // only P15 is left to show
        QCOMPARE(plots.planes_shown(), 1);
        auto* audit = child<AuditView>(page, "characterisationAudit");
        QTRY_VERIFY(has_line(*audit, QStringLiteral("Update"),
                             QStringLiteral("laser aimed at the bracket")));
    }

    void abort_mid_sweep_stores_nothing() {
        sign_in_as(store::Role::operator_, "otto");
        PlanesPage page(*context_);
        page.resize(1500, 1000);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        page.show_tab(PlanesPage::CharacteriseTab);
        auto* plane = child<QComboBox>(page, "characterisePlaneCombo");
        auto* start = child<QPushButton>(page, "characteriseStartButton");
        auto* steps = child<QStackedWidget>(page, "characteriseSteps");
        auto* done = child<QPushButton>(page, "aimDoneButton");
        auto* abort = child<QPushButton>(page, "characteriseAbortButton");
        auto* progress = child<QProgressBar>(page, "characteriseProgress");
        auto* outcome = child<QLabel>(page, "characterisationOutcome");
        QVERIFY(plane && start && steps && done && abort && progress && outcome);
        plane->setCurrentIndex(plane->findData(QStringLiteral("P55")));
        QTest::mouseClick(start, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(done->isEnabled(), 120'000);
        auto* pause = child<QPushButton>(page, "characterisePauseButton");
        QVERIFY(pause);
        // Pause asked for while the laser is being aimed: the sweep is held before its first
        // point, and stays so.
        QVERIFY(pause->isEnabled());
        QTest::mouseClick(pause, Qt::LeftButton);
        QTest::mouseClick(done, Qt::LeftButton);
        QVERIFY(!pause->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(pause->isEnabled(), 120'000);
        QCOMPARE(pause->text(), QStringLiteral("&Resume"));
        QTest::qWait(300);
        QCOMPARE(page.wizard().points_measured(), 0);
        QVERIFY(page.wizard().running());
        // Resume and pause again at once: held after exactly one point, then abort mid-sweep.
        QTest::mouseClick(pause, Qt::LeftButton);
        QTest::mouseClick(pause, Qt::LeftButton);
        QVERIFY(!pause->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(pause->isEnabled(), 120'000);
        QCOMPARE(page.wizard().points_measured(), 1);
        QCOMPARE(progress->value(), 1);
        QVERIFY(abort->isEnabled());
        QTest::mouseClick(abort, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(steps->currentIndex(), int(CharacterisationWizard::EndStep),
                                  120'000);
        QVERIFY2(outcome->text().contains(QStringLiteral("aborted")), qPrintable(outcome->text()));
        QCOMPARE(page.wizard().points_measured(), 1);
        QVERIFY(!page.wizard().running());
        const std::int64_t p55 = plane_id("P55");
        QVERIFY(p55 > 0); // the bench was entered …
        auto list = store::list_plane_characterisations(db(), p55);
        QVERIFY(list);
        QVERIFY(list->empty()); // … but nothing of the characterisation
        page.show_tab(PlanesPage::LibraryTab);
        auto* planes = child<QTableView>(page, "planesTable");
        QCOMPARE(cell(planes, row_of(planes, QStringLiteral("P55")), PlanesPage::Current),
                 QStringLiteral("Never characterised"));

        // Ready again: back to step 1, start, a prompt; "Not now" stops without storing.
        page.show_tab(PlanesPage::CharacteriseTab);
        QTest::mouseClick(child<QPushButton>(page, "characteriseAgainButton"), Qt::LeftButton);
        QCOMPARE(steps->currentIndex(), int(CharacterisationWizard::SetupStep));
        QVERIFY(start->isEnabled());
        QCOMPARE(plane->currentData().toString(), QStringLiteral("P55"));
        QTest::mouseClick(start, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(done->isEnabled(), 120'000);
        QCOMPARE(progress->value(), 0);
        QCOMPARE(page.wizard().points_measured(), 0);
        QTest::mouseClick(child<QPushButton>(page, "aimLaterButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(steps->currentIndex(), int(CharacterisationWizard::EndStep),
                                  120'000);
        QVERIFY2(outcome->text().contains(QStringLiteral("stopped")), qPrintable(outcome->text()));
        QVERIFY(store::list_plane_characterisations(db(), p55)->empty());
    }

    void operator_cannot_withdraw_and_plots_match_known_phasors() {
        sign_in_as(store::Role::operator_, "otto");
        const auto actor = context_->actor("test");
        auto id = store::insert_plane(db(), actor, {0, "P20", 20.0, "test plane", true, {}});
        QVERIFY(id);
        store::PlaneCharacterisationRecord r;
        r.plane_id = *id;
        r.measured_at = db().now();
        r.characterisation.a_ref_rms = 10.0;
        const double rad = std::numbers::pi / 180.0;
        engine::PlanePoint a{100.0, {std::polar(0.05, 30 * rad), std::polar(0.02, -60 * rad),
                                     1.0 + std::polar(0.01, 90 * rad)},
                             0.01, 2.0};
        engine::PlanePoint b = a;
        b.frequency_hz = 1000.0;
        r.characterisation.points = {b, a}; // any order: plotted by frequency
        QVERIFY(store::add_plane_characterisation(db(), actor, r));
        PlanesPage page(*context_);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        QVERIFY(!page.can_withdraw());
        QVERIFY(child<QLabel>(page, "withdrawCharacterisationAccess")->isVisible());
        QVERIFY(!child<QPushButton>(page, "withdrawCharacterisationButton")->isEnabled());
        QCustomPlot& amplitude = page.plots().plot(PlanePlots::Amplitude);
        QCustomPlot& phase = page.plots().plot(PlanePlots::Phase);
        QCOMPARE(amplitude.graphCount(), 3);
        QCOMPARE(amplitude.graph(0)->data()->at(0)->key, 100.0);
        QCOMPARE(amplitude.graph(0)->data()->at(1)->key, 1000.0);
        QVERIFY(std::abs(amplitude.graph(0)->data()->at(0)->value - 5.0) < 1e-12);
        QVERIFY(std::abs(amplitude.graph(1)->data()->at(0)->value - 2.0) < 1e-12);
        QVERIFY(std::abs(amplitude.graph(2)->data()->at(0)->value - 1.0) < 1e-12);
        QVERIFY(std::abs(phase.graph(0)->data()->at(0)->value - 30.0) < 1e-9);
        QVERIFY(std::abs(phase.graph(1)->data()->at(0)->value + 60.0) < 1e-9);
        QVERIFY(std::abs(phase.graph(2)->data()->at(0)->value - 90.0) < 1e-9);
        // The error bars: u = 0.01 m/s² at a_ref = 10 m/s² is 0.1 %.
        auto* bars = qobject_cast<QCPErrorBars*>(amplitude.plottable(1));
        QVERIFY(bars);
        QVERIFY(std::abs(bars->data()->at(0).errorPlus - 0.1) < 1e-12);
    }

    void the_window_navigates_to_the_planes_screen() {
        MainWindow window(*context_);
        auto* navigation = window.findChild<QListWidget*>(QStringLiteral("navigation"));
        auto* planes = window.findChild<PlanesPage*>();
        auto* devices = window.findChild<DevicesPage*>();
        QVERIFY(navigation && planes && devices);
        const int row = static_cast<int>(MainWindow::Screen::planes);
        QCOMPARE(navigation->item(row)->text(), QStringLiteral("Planes"));
        QCOMPARE(navigation->item(row - 1)->text(), QStringLiteral("Reference sensors"));
        auto* screens = qobject_cast<QStackedWidget*>(planes->parentWidget());
        QVERIFY(screens);
        window.show_screen(MainWindow::Screen::planes);
        QCOMPARE(screens->currentWidget(), static_cast<QWidget*>(planes));
        window.show_screen(MainWindow::Screen::devices);
        QCOMPARE(screens->currentWidget(), static_cast<QWidget*>(devices));
        QCOMPARE(screens->count(), navigation->count());
    }
};

QTEST_MAIN(TestGuiPlanes)
#include "test_gui_planes.moc"
