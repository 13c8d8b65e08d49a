// The uncertainty workbench's calibration budget defaults (workbench_budget.hpp) driven
// offscreen by keys and clicks: a metrologist changes the tilt half-width; without a reason the
// change is refused with a message and nothing is stored, with one it is stored (as
// session::budget_defaults reads it), audited under the metrologist with the reason, and the
// fields not touched keep their values exactly; a percentage field stores the fraction it
// shows; an operator sees the defaults read-only with a note naming who changes them, and the
// core refuses the operator too. The workbench page holds the tab.
#include "workbench_budget.hpp"
#include "workbench_lab.hpp"
#include "workbench_page.hpp"

#include <triaxcal/session/auth.hpp>
#include <triaxcal/session/budget_defaults.hpp>
#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <memory>
#include <optional>

using namespace triaxcal;
using namespace triaxcal::ui;

namespace {

template <class T> T* child(QWidget& parent, const char* name) {
    T* found = parent.findChild<T*>(QString::fromLatin1(name));
    if (!found) {
        qWarning("no child %s", name);
    }
    return found;
}

/// Replaces what a field holds by typing, as a user does (select all, then the keys).
void retype(QWidget* field, const QString& text) {
    field->setFocus();
    QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClick(field, Qt::Key_Delete);
    QTest::keyClicks(field, text);
}

void click(QWidget& parent, const char* button) {
    auto* b = child<QPushButton>(parent, button);
    QVERIFY(b);
    QVERIFY2(b->isEnabled(), button);
    QTest::mouseClick(b, Qt::LeftButton);
}

} // namespace

class TestGuiWorkbenchBudget : public QObject {
    Q_OBJECT

    std::optional<test::WorkbenchLab> lab_;
    std::optional<store::User> metrologist_;
    std::optional<store::User> operator_;

    /// The tab shown for whoever is signed in.
    std::unique_ptr<WorkbenchBudgetTab> shown_tab() {
        auto tab = std::make_unique<WorkbenchBudgetTab>(*lab_->context);
        tab->resize(1200, 700);
        tab->show();
        if (!QTest::qWaitForWindowExposed(tab.get())) {
            qWarning("the tab was not shown");
        }
        return tab;
    }

private slots:
    void initTestCase() {
        lab_.emplace();
        metrologist_ = lab_->add(store::Role::metrologist, "mia");
        operator_ = lab_->add(store::Role::operator_, "otto");
    }
    void cleanupTestCase() { lab_.reset(); }

    void a_metrologist_changes_the_budget_defaults() {
        lab_->context->set_user(metrologist_);
        auto p = shown_tab();
        auto* tilt = child<QDoubleSpinBox>(*p, "budgetTilt");
        auto* reason = child<QLineEdit>(*p, "budgetReason");
        auto* error = child<QLabel>(*p, "budgetError");
        auto* message = child<QLabel>(*p, "budgetMessage");
        QVERIFY(tilt && reason && error && message);
        QVERIFY(!child<QLabel>(*p, "budgetReadOnly")->isVisible());
        QVERIFY(!tilt->isReadOnly());
        QCOMPARE(tilt->value(), 0.1);
        const engine::BudgetDefaults before = *session::budget_defaults(*lab_->db);

        // Without a reason: refused, nothing stored.
        retype(tilt, QStringLiteral("0.2"));
        QCOMPARE(tilt->value(), 0.2);
        click(*p, "saveBudgetButton");
        QVERIFY(error->isVisible());
        QVERIFY2(error->text().contains(QStringLiteral("reason")), qPrintable(error->text()));
        QCOMPARE(session::budget_defaults(*lab_->db)->tilt_halfwidth_deg,
                 before.tilt_halfwidth_deg);

        // With one: stored, audited, and the note says for which calibrations.
        const QString why = QStringLiteral("new tilt gauge, ±0.2° per its certificate");
        QTest::keyClicks(reason, why);
        click(*p, "saveBudgetButton");
        QVERIFY2(!error->isVisible(), qPrintable(error->text()));
        QVERIFY2(message->text().contains(QStringLiteral("from now on")),
                 qPrintable(message->text()));
        const engine::BudgetDefaults after = *session::budget_defaults(*lab_->db);
        QCOMPARE(after.tilt_halfwidth_deg, 0.2);
        // The fields not touched keep their values exactly.
        QCOMPARE(after.daq_gain_halfwidth_rel, before.daq_gain_halfwidth_rel);
        QCOMPARE(after.spurious_amplitude_halfwidth_ms2, before.spurious_amplitude_halfwidth_ms2);
        QCOMPARE(after.thd_model, before.thd_model);
        auto audit = store::list_audit(*lab_->db);
        QVERIFY(audit);
        bool audited = false;
        for (const store::AuditEntry& entry : *audit) {
            audited = audited || (entry.reason.find(why.toStdString()) != std::string::npos &&
                                  entry.user_id == metrologist_->id);
        }
        QVERIFY(audited);
        QVERIFY(reason->text().isEmpty());
        QCOMPARE(tilt->value(), 0.2); // read back

        // A percentage field is stored as the fraction it shows.
        retype(child<QDoubleSpinBox>(*p, "budgetDaqGain"), QStringLiteral("0.1"));
        QTest::keyClicks(reason, QStringLiteral("DAQ recalibrated"));
        QTest::keyClick(reason, Qt::Key_Return);
        QVERIFY2(!error->isVisible(), qPrintable(error->text()));
        QVERIFY(std::abs(session::budget_defaults(*lab_->db)->daq_gain_halfwidth_rel - 0.001) <
                1e-15);
    }

    void an_operator_sees_the_budget_read_only() {
        lab_->context->set_user(operator_);
        auto tab = shown_tab();
        WorkbenchBudgetTab& p = *tab;
        auto* note = child<QLabel>(p, "budgetReadOnly");
        QVERIFY(note->isVisible());
        QVERIFY2(note->text().contains(QStringLiteral("metrologist")), qPrintable(note->text()));
        auto* tilt = child<QDoubleSpinBox>(p, "budgetTilt");
        QVERIFY(tilt->isReadOnly());
        QCOMPARE(tilt->value(), session::budget_defaults(*lab_->db)->tilt_halfwidth_deg);
        QVERIFY(!child<QPushButton>(p, "saveBudgetButton")->isEnabled());
        QVERIFY(!child<QLineEdit>(p, "budgetReason")->isEnabled());
        QVERIFY(!child<QComboBox>(p, "budgetThdModel")->isEnabled());
        const double stored = session::budget_defaults(*lab_->db)->tilt_halfwidth_deg;
        QTest::keyClicks(tilt, QStringLiteral("9"));
        QCOMPARE(tilt->value(), stored);
        // The core refuses too.
        QVERIFY(!p.save());
        // Signed in as the metrologist, the same screen becomes editable.
        lab_->context->set_user(metrologist_);
        QVERIFY(!note->isVisible());
        QVERIFY(!tilt->isReadOnly());
    }

    void the_workbench_holds_the_tab() {
        lab_->context->set_user(metrologist_);
        WorkbenchPage page(*lab_->context);
        auto* tab = page.findChild<WorkbenchBudgetTab*>();
        QCOMPARE(tab, &page.budget());
        page.show_tab(WorkbenchPage::BudgetTab);
        auto* tabs = page.findChild<QTabWidget*>(QStringLiteral("workbenchTabs"));
        QVERIFY(tabs);
        QCOMPARE(tabs->currentWidget(), static_cast<QWidget*>(tab));
        QCOMPARE(tabs->tabText(WorkbenchPage::BudgetTab), QStringLiteral("Calibration budget"));
    }
};

QTEST_MAIN(TestGuiWorkbenchBudget)
#include "test_gui_workbench_budget.moc"
