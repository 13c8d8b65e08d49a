// The uncertainty workbench (issue 7) driven offscreen by keys and clicks: a syntax error typed
// in an output is listed naming the output and its position and underlined there (a click on
// the problem goes there); an unknown name is reported and "Add missing inputs" adds it; the
// distribution picker changes an input's parameter fields (keeping its u); the JCGM 101 §9.2.3
// model (four rectangular inputs, 10⁵ trials) shows the published GUM and Monte Carlo numbers
// and a histogram normalised to a density; Cancel stops a 10⁸-trial run promptly while the GUI
// thread keeps turning, and the page runs again; a model saved and opened again through the
// file dialogs is the same model, and a bad file is refused naming it; the PDF report's text
// (pdftotext) holds the output and its u. The main window reaches the screen after Review.
// The budget defaults tab has its own test (test_gui_workbench_budget.cpp).
#include "workbench_editor.hpp"
#include "workbench_inputs.hpp"
#include "workbench_lab.hpp"
#include "workbench_page.hpp"
#include "workbench_results.hpp"

#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/ui/app_context.hpp>
#include <triaxcal/ui/language.hpp>
#include <triaxcal/ui/main_window.hpp>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTimer>
#include <qcustomplot.h>

#include <cmath>
#include <memory>
#include <optional>

using namespace triaxcal;
using namespace triaxcal::ui;

namespace {

// A debug build with sanitizers on a shared machine: evaluations take their time.
constexpr int run_timeout_ms = 300000;

template <class T> T* child(QWidget& parent, const char* name) {
    T* found = parent.findChild<T*>(QString::fromLatin1(name));
    if (!found) {
        qWarning("no child %s", name);
    }
    return found;
}

QString label_text(QWidget& page, const char* name) {
    auto* label = child<QLabel>(page, name);
    return label ? label->text() : QString();
}

/// The numbers in a text such as "[-3.88, 3.89] (probabilistically symmetric)".
QList<double> numbers_in(const QString& text) {
    QList<double> out;
    static const QRegularExpression number(QStringLiteral("-?[0-9]+(\\.[0-9]+)?"));
    for (auto it = number.globalMatch(text); it.hasNext();) {
        out << it.next().captured().toDouble();
    }
    return out;
}

/// Replaces what a field holds by typing, as a user does (select all, then the keys).
void retype(QWidget* field, const QString& text) {
    field->setFocus();
    QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClick(field, Qt::Key_Delete);
    const QStringList lines = text.split(QLatin1Char('\n'));
    for (qsizetype i = 0; i < lines.size(); ++i) {
        if (i > 0) {
            QTest::keyClick(field, Qt::Key_Return);
        }
        QTest::keyClicks(field, lines[i]);
    }
}

void click(QWidget& page, const char* button) {
    auto* b = child<QPushButton>(page, button);
    QVERIFY(b);
    QVERIFY2(b->isEnabled(), button);
    QTest::mouseClick(b, Qt::LeftButton);
}

/// Chooses `path` in the non-modal file dialog `name` the page opened, as Open or Save does.
void choose_file(QWidget& page, const char* name, const QString& path) {
    QFileDialog* dialog = nullptr;
    QTRY_VERIFY((dialog = page.findChild<QFileDialog*>(QString::fromLatin1(name))) &&
                dialog->isVisible());
    // As typed in its file name field (selectFile() leaves the field alone while it has the
    // focus).
    auto* name_field = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
    QVERIFY(name_field);
    name_field->setText(path);
    QCOMPARE(dialog->selectedFiles(), QStringList{path});
    static_cast<QDialog*>(dialog)->accept();
}

bool has_problem(const WorkbenchEditor& editor, const std::string& field, const std::string& text) {
    for (const engine::ModelProblem& p : editor.problems()) {
        if (p.field == field && p.message.find(text) != std::string::npos) {
            return true;
        }
    }
    return false;
}

/// The digits of a count however the locale groups them ("100,000", "100 000").
QString digits(QString text) {
    return text.remove(QRegularExpression(QStringLiteral("[^0-9]")));
}

QString read_text(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

} // namespace

class TestGuiWorkbench : public QObject {
    Q_OBJECT

    std::optional<test::WorkbenchLab> lab_;
    std::optional<store::User> metrologist_;

    /// The page shown, signed in as the metrologist.
    std::unique_ptr<WorkbenchPage> page() {
        lab_->context->set_user(metrologist_);
        auto p = std::make_unique<WorkbenchPage>(*lab_->context);
        p->resize(1400, 900);
        p->show();
        if (!QTest::qWaitForWindowExposed(p.get())) {
            qWarning("the page was not shown");
        }
        return p;
    }

    /// Opens `path` through the Open button's dialog.
    static void open_through_dialog(WorkbenchPage& p, const QString& path) {
        click(p, "openModelButton");
        choose_file(p, "openModelDialog", path);
    }

    /// Runs and waits for the end; the status or error says how it went.
    static void run_and_wait(WorkbenchPage& p) {
        click(p, "runButton");
        QVERIFY(p.running());
        QTRY_VERIFY_WITH_TIMEOUT(!p.running(), run_timeout_ms);
        auto* error = child<QLabel>(p, "workbenchError");
        QVERIFY2(!error->isVisible(), qPrintable(error->text()));
    }

    /// Opens the JCGM 101 §9.2.3 model and sets 10⁵ trials, seed 1.
    void open_jcgm101_9_2_3(WorkbenchPage& p) {
        open_through_dialog(
            p, QStringLiteral(TRIAXCAL_TEST_DATA "/jcgm101_9_2_additive_rectangular.model.json"));
        QTRY_VERIFY(label_text(p, "workbenchStatus").contains(QStringLiteral("Opened")));
        retype(child<QSpinBox>(p, "mcTrials"), QStringLiteral("100000"));
        retype(child<QLineEdit>(p, "mcSeed"), QStringLiteral("1"));
        QCOMPARE(child<QSpinBox>(p, "mcTrials")->value(), 100000);
    }

private slots:
    void initTestCase() {
        // A settings file of this test's own (the language switch is saved), in test mode.
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("TriaxCal-test-workbench"));
        QSettings().clear();
        lab_.emplace();
        metrologist_ = lab_->add(store::Role::metrologist, "mia");
    }
    void cleanupTestCase() { lab_.reset(); }

    void the_example_is_loaded_and_runnable() {
        auto p = page();
        WorkbenchEditor& editor = p->editor();
        QVERIFY(!editor.model().outputs.empty());
        QVERIFY2(editor.runnable(), editor.problems().empty()
                                        ? ""
                                        : engine::describe(editor.problems().front()).c_str());
        QVERIFY(child<QPushButton>(*p, "runButton")->isEnabled());
        QVERIFY(!child<QPushButton>(*p, "cancelRunButton")->isEnabled());
        QVERIFY(!child<QPushButton>(*p, "exportPdfButton")->isEnabled()); // nothing run yet
    }

    void a_syntax_error_is_underlined_at_its_position() {
        auto p = page();
        WorkbenchEditor& editor = p->editor();
        QPlainTextEdit& outputs = editor.outputs_editor();
        const QString expression = QStringLiteral("X1 + * X2");
        retype(&outputs, QStringLiteral("Y = ") + expression);
        QVERIFY(editor.check_pending()); // debounced: checked once the typing pauses
        QTRY_VERIFY(!editor.check_pending());
        QVERIFY(!editor.runnable());

        // Listed with its field and position.
        const engine::ModelProblem* problem = nullptr;
        int row = -1;
        for (std::size_t i = 0; i < editor.problems().size(); ++i) {
            if (editor.problems()[i].field == "outputs.Y") {
                problem = &editor.problems()[i];
                row = static_cast<int>(i);
            }
        }
        QVERIFY(problem);
        QCOMPARE(problem->position, static_cast<int>(expression.indexOf(QLatin1Char('*'))));
        QListWidget& list = editor.problem_list();
        const QString shown = list.item(row)->text();
        QVERIFY2(shown.contains(QStringLiteral("outputs.Y")) &&
                     shown.contains(QStringLiteral("position %1").arg(problem->position + 1)),
                 qPrintable(shown));

        // Underlined, wavy, at that character.
        const QList<QTextEdit::ExtraSelection> marks = outputs.extraSelections();
        QCOMPARE(marks.size(), 1);
        const int at = 4 + problem->position; // after "Y = "
        QCOMPARE(marks[0].cursor.selectionStart(), at);
        QCOMPARE(marks[0].cursor.selectedText(), QStringLiteral("*"));
        QCOMPARE(marks[0].format.underlineStyle(), QTextCharFormat::WaveUnderline);

        // A click on the problem puts the cursor there.
        outputs.moveCursor(QTextCursor::End);
        QTest::mouseClick(list.viewport(), Qt::LeftButton, {},
                          list.visualItemRect(list.item(row)).center());
        QCOMPARE(outputs.textCursor().position(), at);

        // It cannot run: Run says why and nothing starts.
        click(*p, "runButton");
        QVERIFY(!p->running());
        auto* error = child<QLabel>(*p, "workbenchError");
        QVERIFY2(error->isVisible() && error->text().contains(QStringLiteral("problem")),
                 qPrintable(error->text()));

        // Corrected: no problem, no mark.
        retype(&outputs, QStringLiteral("Y = X1 + X2 * cos(phi)"));
        QTRY_VERIFY(!editor.check_pending());
        QVERIFY(editor.runnable());
        QVERIFY(outputs.extraSelections().isEmpty());
    }

    void an_unknown_name_is_added_as_an_input() {
        auto p = page();
        WorkbenchEditor& editor = p->editor();
        QTableWidget& inputs = editor.inputs().inputs_table();
        const int rows = inputs.rowCount();
        retype(&editor.outputs_editor(), QStringLiteral("Y = X1 + X2 * cos(phi) + offset"));
        QTRY_VERIFY(!editor.check_pending());
        QVERIFY(has_problem(editor, "outputs.Y", "offset"));
        bool listed = false;
        for (int i = 0; i < editor.problem_list().count(); ++i) {
            listed =
                listed || editor.problem_list().item(i)->text().contains(QStringLiteral("offset"));
        }
        QVERIFY(listed);

        click(*p, "addMissingInputsButton");
        QCOMPARE(inputs.rowCount(), rows + 1);
        QCOMPARE(inputs.item(rows, WorkbenchInputs::NameColumn)->text(), QStringLiteral("offset"));
        QTRY_VERIFY(!editor.check_pending());
        QVERIFY2(editor.runnable(), editor.problems().empty()
                                        ? ""
                                        : engine::describe(editor.problems().front()).c_str());
        // Nothing more is missing.
        click(*p, "addMissingInputsButton");
        QCOMPARE(inputs.rowCount(), rows + 1);
    }

    void the_distribution_changes_the_parameter_fields() {
        auto p = page();
        WorkbenchInputs& inputs = p->editor().inputs();
        QTableWidget& table = inputs.inputs_table();
        QCOMPARE(table.item(0, WorkbenchInputs::NameColumn)->text(), QStringLiteral("X1"));
        QComboBox* combo = inputs.distribution_combo(0);
        QVERIFY(combo);
        // Every kind of the engine, by its file name.
        QCOMPARE(combo->count(), static_cast<int>(engine::all_distribution_kinds().size()));
        QCOMPARE(combo->currentText(), QStringLiteral("normal"));
        QCOMPARE(inputs.parameter_label(0, 0), QStringLiteral("mean"));
        QCOMPARE(inputs.parameter_label(0, 1), QStringLiteral("sd"));
        QCOMPARE(inputs.parameter_label(0, 2), QString());
        const double u = table.item(0, WorkbenchInputs::UColumn)->data(Qt::UserRole).toDouble();
        QCOMPARE(u, 0.1);

        combo->setCurrentIndex(combo->findText(QStringLiteral("trapezoidal")));
        QCOMPARE(inputs.parameter_label(0, 0), QStringLiteral("low"));
        QCOMPARE(inputs.parameter_label(0, 1), QStringLiteral("high"));
        QCOMPARE(inputs.parameter_label(0, 2), QStringLiteral("β"));
        QVERIFY(inputs.parameter_edit(0, 2)->isVisible());
        // The same expectation and u under the new kind.
        const double u_trapezoid =
            table.item(0, WorkbenchInputs::UColumn)->data(Qt::UserRole).toDouble();
        QVERIFY2(std::abs(u_trapezoid - 0.1) < 1e-12, qPrintable(QString::number(u_trapezoid)));

        combo->setCurrentIndex(combo->findText(QStringLiteral("t")));
        QCOMPARE(inputs.parameter_label(0, 1), QStringLiteral("scale"));
        QCOMPARE(inputs.parameter_label(0, 2), QStringLiteral("ν"));

        combo->setCurrentIndex(combo->findText(QStringLiteral("constant")));
        QCOMPARE(inputs.parameter_label(0, 0), QStringLiteral("value"));
        QCOMPARE(inputs.parameter_label(0, 1), QString());
        QVERIFY(!inputs.parameter_edit(0, 1)->isVisible());

        // A parameter that is not a number is a problem of that field.
        combo->setCurrentIndex(combo->findText(QStringLiteral("rectangular")));
        retype(inputs.parameter_edit(0, 1), QStringLiteral("abc"));
        QTRY_VERIFY(!p->editor().check_pending());
        QVERIFY(has_problem(p->editor(), "inputs.X1.high", "not a number"));
        QCOMPARE(table.item(0, WorkbenchInputs::UColumn)->text(), QStringLiteral("—"));
        // A click on that problem goes to the field.
        QListWidget& list = p->editor().problem_list();
        QListWidgetItem* item =
            list.findItems(QStringLiteral("inputs.X1.high"), Qt::MatchStartsWith).value(0);
        QVERIFY(item);
        inputs.parameter_edit(0, 0)->setFocus();
        QTest::mouseClick(list.viewport(), Qt::LeftButton, {}, list.visualItemRect(item).center());
        QTRY_COMPARE(QApplication::focusWidget(),
                     static_cast<QWidget*>(inputs.parameter_edit(0, 1)));
    }

    void the_jcgm101_9_2_3_example_runs() {
        auto p = page();
        open_jcgm101_9_2_3(*p);
        auto* tabs = child<QTabWidget>(*p, "workbenchTabs");
        QCOMPARE(tabs->currentIndex(), static_cast<int>(WorkbenchPage::ModelTab));
        run_and_wait(*p);
        QCOMPARE(tabs->currentIndex(), static_cast<int>(WorkbenchPage::ResultsTab)); // shown

        // JCGM 101 §9.2.3: GUM framework 0.00, u = 2.00, 95 % interval ±3.92 …
        QCOMPARE(label_text(*p, "gumEstimate"), QStringLiteral("0.00"));
        QCOMPARE(label_text(*p, "gumU"), QStringLiteral("2.00"));
        QCOMPARE(label_text(*p, "gumInterval"), QStringLiteral("[-3.92, 3.92]"));
        QCOMPARE(label_text(*p, "gumNuEff"), QStringLiteral("∞"));
        QCOMPARE(label_text(*p, "gumK"), QStringLiteral("1.960"));
        QCOMPARE(label_text(*p, "gumExpanded"), QStringLiteral("3.92"));
        // … Monte Carlo u = 2.00, ±3.88, within the noise of 10⁵ trials.
        const QList<double> mc_u = numbers_in(label_text(*p, "mcU"));
        QCOMPARE(mc_u.size(), 1);
        QVERIFY2(std::abs(mc_u[0] - 2.00) <= 0.02, qPrintable(label_text(*p, "mcU")));
        const QList<double> symmetric = numbers_in(label_text(*p, "mcSymmetric"));
        QCOMPARE(symmetric.size(), 2);
        QVERIFY2(std::abs(symmetric[0] + 3.88) <= 0.03 && std::abs(symmetric[1] - 3.88) <= 0.03,
                 qPrintable(label_text(*p, "mcSymmetric")));
        QCOMPARE(numbers_in(label_text(*p, "mcShortest")).size(), 2);
        QCOMPARE(digits(label_text(*p, "mcTrials")), QStringLiteral("100000"));
        // JCGM 101 §9.2.3: the end points differ by about 0.04, within δ = 0.05 (u = 2.0 to two
        // significant digits is 20·10⁻¹): validated.
        QVERIFY2(label_text(*p, "validationVerdict").contains(QStringLiteral("PASS")),
                 qPrintable(label_text(*p, "validationVerdict")));
        QVERIFY(label_text(*p, "validationVerdict").contains(QStringLiteral("validated by Monte")));
        const QString details = label_text(*p, "validationDetails");
        QVERIFY2(details.contains(QStringLiteral("δ = 0.05,")), qPrintable(details));
        const QList<double> d = numbers_in(details.mid(details.indexOf(QStringLiteral("d_low"))));
        QVERIFY2(d.size() >= 2 && std::abs(d[0] - 0.04) < 0.03 && std::abs(d[1] - 0.04) < 0.03,
                 qPrintable(details));

        // The budget: four inputs of a quarter each.
        QTableWidget& budget = p->results().budget_table();
        QCOMPARE(budget.rowCount(), 4);
        for (int r = 0; r < 4; ++r) {
            QCOMPARE(budget.item(r, WorkbenchResults::ShareColumn)->text(), QStringLiteral("25.0"));
            QCOMPARE(budget.item(r, WorkbenchResults::CColumn)->text(), QStringLiteral("1"));
        }
        // One output: no selector, no correlation matrix.
        QVERIFY(!child<QComboBox>(*p, "outputSelector")->isVisible());
        QVERIFY(!child<QTableWidget>(*p, "gumCorrelationTable")->isVisible());

        // The histogram: bars of a density (they add up to the 99.9 % shown) and the GUM curve.
        QCustomPlot& plot = p->results().histogram();
        auto* bars = qobject_cast<QCPBars*>(plot.plottable(0));
        QVERIFY(bars);
        QVERIFY(bars->data()->size() >= 20);
        double area = 0.0;
        for (auto it = bars->data()->constBegin(); it != bars->data()->constEnd(); ++it) {
            area += it->value * bars->width();
        }
        QVERIFY2(std::abs(area - 1.0) < 0.01, qPrintable(QString::number(area)));
        QVERIFY(plot.graphCount() >= 1);
        QCPGraph* gum = plot.graph(0);
        QVERIFY(gum->data()->size() > 100);
        // The normal density's peak, 1/(u·√(2π)) = 0.1995.
        double peak = 0.0;
        for (auto it = gum->data()->constBegin(); it != gum->data()->constEnd(); ++it) {
            peak = std::max(peak, it->value);
        }
        QVERIFY2(std::abs(peak - 0.1995) < 0.002, qPrintable(QString::number(peak)));

        // At three significant digits δ = 0.005: not validated.
        p->show_tab(WorkbenchPage::ModelTab);
        retype(child<QSpinBox>(*p, "mcDigits"), QStringLiteral("3"));
        auto* stale = child<QLabel>(*p, "resultsStale");
        QTRY_VERIFY(stale->isVisibleTo(&p->results())); // edited after the run
        run_and_wait(*p);
        QCOMPARE(tabs->currentIndex(), static_cast<int>(WorkbenchPage::ResultsTab));
        QVERIFY(!stale->isVisible());
        QVERIFY2(label_text(*p, "validationVerdict").contains(QStringLiteral("FAIL")),
                 qPrintable(label_text(*p, "validationVerdict")));
        QVERIFY(label_text(*p, "validationVerdict").contains(QStringLiteral("not validated")));
        QVERIFY2(label_text(*p, "validationDetails").contains(QStringLiteral("δ = 0.005,")),
                 qPrintable(label_text(*p, "validationDetails")));
    }

    void several_outputs_show_their_correlations() {
        auto p = page();
        open_through_dialog(*p, QStringLiteral(TRIAXCAL_TEST_DATA "/gum_h2_impedance.model.json"));
        QTRY_VERIFY(label_text(*p, "workbenchStatus").contains(QStringLiteral("Opened")));
        retype(child<QSpinBox>(*p, "mcTrials"), QStringLiteral("20000"));
        run_and_wait(*p);
        auto* selector = child<QComboBox>(*p, "outputSelector");
        QVERIFY(selector->isVisible());
        QCOMPARE(selector->count(), 3);
        auto* gum = child<QTableWidget>(*p, "gumCorrelationTable");
        QCOMPARE(gum->rowCount(), 3);
        QCOMPARE(gum->item(0, 0)->text(), QStringLiteral("1.0000"));
        // r(R, X) propagated from the inputs as Table H.2 rounds them: −0.5915 (by hand, c·V·cᵀ;
        // GUM Table H.4's −0.588 comes from the unrounded observations).
        QVERIFY2(std::abs(gum->item(0, 1)->data(Qt::UserRole).toDouble() + 0.5915) < 0.0005,
                 qPrintable(gum->item(0, 1)->text()));
        QVERIFY2(std::abs(gum->item(1, 2)->data(Qt::UserRole).toDouble() - 0.9928) < 0.0005,
                 qPrintable(gum->item(1, 2)->text()));
        QCOMPARE(child<QTableWidget>(*p, "mcCorrelationTable")->rowCount(), 3);
        const QString r_estimate = label_text(*p, "gumEstimate");
        selector->setCurrentIndex(2); // Z
        QVERIFY(label_text(*p, "gumEstimate") != r_estimate);
        QCOMPARE(p->results().output_index(), 2);
        QCOMPARE(p->results().histogram().xAxis->label(), QStringLiteral("Z"));
    }

    void cancel_stops_a_long_run() {
        auto p = page();
        open_jcgm101_9_2_3(*p);
        retype(child<QSpinBox>(*p, "mcTrials"), QStringLiteral("100000000"));
        QCOMPARE(child<QSpinBox>(*p, "mcTrials")->value(), 100000000);
        auto* progress = child<QProgressBar>(*p, "runProgress");
        auto* cancel = child<QPushButton>(*p, "cancelRunButton");

        // The GUI thread keeps turning while it runs: the longest gap between ticks of a 20 ms
        // timer stays far below the run's length.
        QElapsedTimer clock;
        clock.start();
        qint64 last = 0;
        qint64 longest_gap = 0;
        QTimer ticker;
        connect(&ticker, &QTimer::timeout, this, [&] {
            longest_gap = std::max(longest_gap, clock.elapsed() - last);
            last = clock.elapsed();
        });
        ticker.start(20);
        click(*p, "runButton");
        QVERIFY(p->running());
        QVERIFY(!child<QPushButton>(*p, "runButton")->isEnabled());
        QVERIFY(cancel->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(progress->value() > 0, run_timeout_ms);
        QVERIFY2(digits(progress->text()).endsWith(QStringLiteral("100000000")),
                 qPrintable(progress->text()));
        QTest::qWait(500);
        QVERIFY(p->running()); // 10⁸ trials take far longer than this

        QElapsedTimer stopping;
        stopping.start();
        QTest::mouseClick(cancel, Qt::LeftButton);
        QVERIFY(!cancel->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(!p->running(), run_timeout_ms);
        ticker.stop();
        QVERIFY2(stopping.elapsed() < 5000, qPrintable(QString::number(stopping.elapsed())));
        QVERIFY2(longest_gap < 1000, qPrintable(QString::number(longest_gap)));
        QVERIFY2(label_text(*p, "workbenchStatus").contains(QStringLiteral("Cancelled")),
                 qPrintable(label_text(*p, "workbenchStatus")));
        QVERIFY(!child<QLabel>(*p, "workbenchError")->isVisible());

        // Usable again: a short run ends with results.
        retype(child<QSpinBox>(*p, "mcTrials"), QStringLiteral("10000"));
        run_and_wait(*p);
        QCOMPARE(label_text(*p, "gumU"), QStringLiteral("2.00"));
        QVERIFY(label_text(*p, "workbenchStatus").contains(QStringLiteral("Evaluated")));
    }

    void a_model_saved_and_opened_is_the_same() {
        auto p = page();
        WorkbenchEditor& editor = p->editor();
        // Some of everything: a title, a correlation between normal inputs, adaptive settings.
        retype(child<QLineEdit>(*p, "modelTitle"), QStringLiteral("What-if: plane P35"));
        retype(&editor.outputs_editor(), QStringLiteral("Y = X1 + X2 * cos(phi)\nW = X1 * X3"));
        click(*p, "addMissingInputsButton");
        editor.inputs().distribution_combo(1)->setCurrentIndex(
            editor.inputs().distribution_combo(1)->findText(QStringLiteral("normal")));
        click(*p, "addCorrelationButton");
        QTableWidget& correlations = editor.inputs().correlations_table();
        QCOMPARE(correlations.rowCount(), 1);
        correlations.item(0, WorkbenchInputs::RColumn)->setText(QStringLiteral("0.25"));
        auto* adaptive = child<QCheckBox>(*p, "mcAdaptive");
        adaptive->setFocus();
        QTest::keyClick(adaptive, Qt::Key_Space);
        retype(child<QLineEdit>(*p, "mcSeed"), QStringLiteral("12345678901234"));
        QTRY_VERIFY(!editor.check_pending());
        QVERIFY2(editor.runnable(), editor.problems().empty()
                                        ? ""
                                        : engine::describe(editor.problems().front()).c_str());
        const std::string before = engine::model_to_json(editor.model());
        QCOMPARE(editor.model().correlations.size(), std::size_t{1});
        QVERIFY(editor.model().mc.adaptive);

        const QString path = lab_->dir.filePath(QStringLiteral("what-if.model.json"));
        click(*p, "saveModelButton");
        choose_file(*p, "saveModelDialog", path);
        QTRY_VERIFY(QFile::exists(path));
        auto parsed = engine::read_model_json(read_text(path).toStdString());
        QVERIFY(parsed.model);
        QCOMPARE(engine::model_to_json(*parsed.model), before);

        // Something else shown, then the file opened again.
        retype(&editor.outputs_editor(), QStringLiteral("Q = 1"));
        QTRY_VERIFY(!editor.check_pending());
        QVERIFY(engine::model_to_json(editor.model()) != before);
        open_through_dialog(*p, path);
        QTRY_VERIFY(label_text(*p, "workbenchStatus").contains(QStringLiteral("Opened")));
        QCOMPARE(engine::model_to_json(editor.model()), before);

        // A bad file: refused, naming it, and the model shown stays.
        QVERIFY(QDir(lab_->dir.path()).mkpath(QStringLiteral("received")));
        const QString bad = lab_->dir.filePath(QStringLiteral("received/broken.model.json"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format": "triaxcal-model/1", "outputs": {"Y": "X1 +"}, "inputs": {}})");
        f.close();
        open_through_dialog(*p, bad);
        auto* error = child<QLabel>(*p, "workbenchError");
        QTRY_VERIFY2(error->isVisible(), qPrintable(label_text(*p, "workbenchStatus")));
        QVERIFY2(error->text().contains(QStringLiteral("broken.model.json")) &&
                     error->text().contains(QStringLiteral("outputs.Y")),
                 qPrintable(error->text()));
        QCOMPARE(engine::model_to_json(editor.model()), before);

        // A model with problems is not saved (it could not be opened again).
        retype(&editor.outputs_editor(), QStringLiteral("Y = X1 +"));
        const QString unsaved = lab_->dir.filePath(QStringLiteral("unsaved.model.json"));
        QVERIFY(!p->save_model(unsaved));
        QVERIFY(!QFile::exists(unsaved));
        QVERIFY2(error->text().contains(QStringLiteral("problem")), qPrintable(error->text()));
    }

    void the_pdf_report_holds_the_results() {
        auto p = page();
        open_jcgm101_9_2_3(*p);
        retype(&p->editor().outputs_editor(), QStringLiteral("Ysum = X1 + X2 + X3 + X4"));
        retype(child<QSpinBox>(*p, "mcTrials"), QStringLiteral("20000"));
        run_and_wait(*p);
        const QString u = label_text(*p, "gumU");
        QCOMPARE(u, QStringLiteral("2.00"));
        const QString path = lab_->dir.filePath(QStringLiteral("report.pdf"));
        click(*p, "exportPdfButton");
        choose_file(*p, "exportPdfDialog", path);
        QTRY_VERIFY_WITH_TIMEOUT(!p->exporting(), run_timeout_ms);
        QVERIFY2(!child<QLabel>(*p, "workbenchError")->isVisible(),
                 qPrintable(child<QLabel>(*p, "workbenchError")->text()));
        QVERIFY(QFile::exists(path));
        QProcess pdftotext;
        pdftotext.start(QStringLiteral(TRIAXCAL_PDFTOTEXT), {path, QStringLiteral("-")});
        QVERIFY(pdftotext.waitForFinished(60000));
        QCOMPARE(pdftotext.exitCode(), 0);
        const QString text = QString::fromUtf8(pdftotext.readAllStandardOutput());
        QVERIFY2(text.contains(QStringLiteral("Ysum")), qPrintable(text));
        QVERIFY2(text.contains(u), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("X1 + X2 + X3 + X4")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("rectangular")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("3.92")), qPrintable(text));
    }

    void the_navigation_reaches_the_workbench() {
        lab_->context->set_user(metrologist_);
        MainWindow window(*lab_->context);
        auto* navigation = window.findChild<QListWidget*>(QStringLiteral("navigation"));
        auto* page = window.findChild<WorkbenchPage*>();
        QVERIFY(navigation && page);
        const int row = static_cast<int>(MainWindow::Screen::workbench);
        QCOMPARE(navigation->item(row)->text(), QStringLiteral("Uncertainty workbench"));
        QCOMPARE(navigation->item(row - 1)->text(), QStringLiteral("Review"));
        QCOMPARE(navigation->item(row + 1)->text(), QStringLiteral("Reference sensors"));
        auto* screens = qobject_cast<QStackedWidget*>(page->parentWidget());
        QVERIFY(screens);
        QCOMPARE(screens->count(), navigation->count());
        window.show_screen(MainWindow::Screen::workbench);
        QCOMPARE(screens->currentWidget(), static_cast<QWidget*>(page));
        window.show_screen(MainWindow::Screen::references);
        QCOMPARE(screens->currentIndex(), static_cast<int>(MainWindow::Screen::references));
    }

    void a_language_switch_keeps_the_model() {
        lab_->context->set_user(metrologist_);
        MainWindow window(*lab_->context);
        auto* page = window.findChild<WorkbenchPage*>();
        QVERIFY(page);
        retype(child<QLineEdit>(*page, "modelTitle"), QStringLiteral("Kept across languages"));
        retype(&page->editor().outputs_editor(), QStringLiteral("Z = X1 * X2"));
        QTRY_VERIFY(!page->editor().check_pending());
        QCOMPARE(page->editor().model().title, std::string("Kept across languages"));
        const std::string kept = engine::model_to_json(page->editor().model());
        QCOMPARE(language_in_use(), QStringLiteral("en"));
        const auto english = qScopeGuard([] {
            use_language(QStringLiteral("en"));
            save_language(QStringLiteral("en"));
        });
        QSignalSpy changed(&window, &MainWindow::languageChanged);
        for (const char* code : {"it", "en"}) {
            auto* language = child<QComboBox>(window, "languageCombo");
            QVERIFY(language);
            language->setCurrentIndex(language->findData(QString::fromLatin1(code)));
            QTRY_COMPARE(changed.count(), code[0] == 'i' ? 1 : 2);
            // The screens are new; the workbench shows the model as it was.
            page = window.findChild<WorkbenchPage*>();
            QVERIFY(page);
            QCOMPARE(engine::model_to_json(page->editor().model()), kept);
        }
        QCOMPARE(child<QListWidget>(window, "navigation")->item(1)->text(),
                 QStringLiteral("Calibrate"));
    }
};

QTEST_MAIN(TestGuiWorkbench)
#include "test_gui_workbench.moc"
