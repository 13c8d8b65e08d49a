// The workbench's model editor (workbench_editor.hpp).
#include "workbench_editor.hpp"

#include "workbench_format.hpp"
#include "workbench_inputs.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QRegularExpressionValidator>
#include <QSpinBox>
#include <QTextBlock>
#include <QTimer>
#include <QVBoxLayout>

#include <array>
#include <set>
#include <utility>

namespace triaxcal::ui {

using workbench::qs;

namespace {

constexpr int check_delay_ms = 300;
constexpr int most_trials = 2'000'000'000;

/// The editor index of UTF-8 byte `byte` of `text` (ModelProblem positions are bytes).
int index_of_byte(const QString& text, int byte) {
    const QByteArray utf8 = text.toUtf8();
    return static_cast<int>(QString::fromUtf8(utf8.left(std::max(0, byte))).size());
}

QSpinBox* count_spin(QWidget* parent, const QString& object_name, int low, int high) {
    auto* spin = new QSpinBox(parent);
    spin->setObjectName(object_name);
    spin->setRange(low, high);
    spin->setGroupSeparatorShown(true);
    return spin;
}

} // namespace

WorkbenchEditor::WorkbenchEditor(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("workbenchEditor"));
    auto* layout = new QVBoxLayout(this);

    title_ = new QLineEdit(this);
    title_->setObjectName(QStringLiteral("modelTitle"));
    title_->setPlaceholderText(tr("Optional: what the model is for"));
    auto* title_row = new QFormLayout;
    title_row->addRow(tr("Titl&e:"), title_);
    layout->addLayout(title_row);

    outputs_ = new QPlainTextEdit(this);
    outputs_->setObjectName(QStringLiteral("outputsEditor"));
    outputs_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    outputs_->setLineWrapMode(QPlainTextEdit::NoWrap);
    outputs_->setPlaceholderText(tr("Y = X1 + X2 * cos(phi)"));
    outputs_->setTabChangesFocus(true);
    outputs_->setMinimumHeight(64);
    auto* outputs_label =
        new QLabel(tr("<b>O&utputs</b>, one a line: <tt>NAME = expression</tt> (muParser: "
                      "+ − * / ^, sqrt, exp, ln, log10, sin, cos, tan, hypot, pi, …)"),
                   this);
    outputs_label->setBuddy(outputs_);
    outputs_label->setWordWrap(true);
    auto* left = new QVBoxLayout;
    left->addWidget(outputs_label);
    left->addWidget(outputs_, 3);

    problem_list_ = new QListWidget(this);
    problem_list_->setObjectName(QStringLiteral("modelProblems"));
    problem_list_->setWordWrap(true);
    problem_list_->setMaximumHeight(96);
    problem_list_->setToolTip(tr("Click a problem to go to it"));
    left->addWidget(problem_list_, 2);

    auto* settings = new QGroupBox(tr("Settings"), this);
    auto* grid = new QGridLayout(settings);
    coverage_ = new QDoubleSpinBox(settings);
    coverage_->setObjectName(QStringLiteral("coverageProbability"));
    coverage_->setDecimals(4);
    coverage_->setRange(0.5, 0.9999);
    coverage_->setSingleStep(0.01);
    coverage_->setValue(0.95);
    trials_ = count_spin(settings, QStringLiteral("mcTrials"), 1, most_trials);
    trials_->setValue(1'000'000);
    adaptive_ = new QCheckBox(tr("&Adaptive (JCGM 101 §7.9)"), settings);
    adaptive_->setObjectName(QStringLiteral("mcAdaptive"));
    digits_ = count_spin(settings, QStringLiteral("mcDigits"), 1, 6);
    digits_->setValue(2);
    digits_->setToolTip(tr("Significant digits of u and of the interval that must be stable "
                           "(adaptive), and of the GUM validation's tolerance"));
    max_trials_ = count_spin(settings, QStringLiteral("mcMaxTrials"), 1, most_trials);
    max_trials_->setValue(50'000'000);
    max_trials_->setToolTip(tr("Adaptive: stop without converging beyond this many trials"));
    seed_ = new QLineEdit(settings);
    seed_->setObjectName(QStringLiteral("mcSeed"));
    seed_->setValidator(
        new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9]{1,20}")), seed_));
    seed_->setText(QStringLiteral("1"));
    higher_order_ = new QCheckBox(tr("GUM &higher-order terms (JCGM 100 §5.1.2)"), settings);
    higher_order_->setObjectName(QStringLiteral("gumHigherOrder"));
    higher_order_->setToolTip(tr("Adds the second-order terms of the Taylor series for a "
                                 "non-linear model (uncorrelated inputs)"));
    const auto label = [settings](const QString& text, QWidget* buddy) {
        auto* l = new QLabel(text, settings);
        l->setBuddy(buddy);
        return l;
    };
    const std::array<std::pair<QString, QWidget*>, 5> rows{{
        {tr("Co&verage probability:"), coverage_},
        {tr("Monte Carlo &trials:"), trials_},
        {tr("See&d:"), seed_},
        {tr("Si&gnificant digits:"), digits_},
        {tr("Adaptive: ma&ximum trials:"), max_trials_},
    }};
    for (int r = 0; r < 3; ++r) {
        const auto& [text, field] = rows[static_cast<std::size_t>(r)];
        grid->addWidget(label(text, field), r, 0);
        grid->addWidget(field, r, 1);
    }
    grid->addWidget(adaptive_, 3, 0, 1, 2);
    for (int r = 3; r < 5; ++r) {
        const auto& [text, field] = rows[static_cast<std::size_t>(r)];
        grid->addWidget(label(text, field), r + 1, 0);
        grid->addWidget(field, r + 1, 1);
    }
    grid->addWidget(higher_order_, 6, 0, 1, 2);
    grid->setColumnStretch(1, 1);
    grid->setRowStretch(7, 1);

    // The outputs and their problems beside the settings, the inputs below at full width.
    auto* top = new QHBoxLayout;
    top->addLayout(left, 3);
    top->addWidget(settings, 2);
    layout->addLayout(top, 2);
    inputs_ = new WorkbenchInputs(this);
    layout->addWidget(inputs_, 3);

    check_timer_ = new QTimer(this);
    check_timer_->setSingleShot(true);
    check_timer_->setInterval(check_delay_ms);
    connect(check_timer_, &QTimer::timeout, this, &WorkbenchEditor::check_now);
    connect(outputs_, &QPlainTextEdit::textChanged, this, &WorkbenchEditor::edited);
    connect(title_, &QLineEdit::textChanged, this, &WorkbenchEditor::edited);
    connect(inputs_, &WorkbenchInputs::edited, this, &WorkbenchEditor::edited);
    connect(inputs_, &WorkbenchInputs::addMissingRequested, this,
            &WorkbenchEditor::add_missing_inputs);
    connect(coverage_, &QDoubleSpinBox::valueChanged, this, &WorkbenchEditor::edited);
    connect(trials_, &QSpinBox::valueChanged, this, &WorkbenchEditor::edited);
    connect(digits_, &QSpinBox::valueChanged, this, &WorkbenchEditor::edited);
    connect(max_trials_, &QSpinBox::valueChanged, this, &WorkbenchEditor::edited);
    connect(seed_, &QLineEdit::textChanged, this, &WorkbenchEditor::edited);
    connect(higher_order_, &QCheckBox::toggled, this, &WorkbenchEditor::edited);
    connect(adaptive_, &QCheckBox::toggled, this, [this](bool on) {
        trials_->setEnabled(!on);
        max_trials_->setEnabled(on);
        edited();
    });
    max_trials_->setEnabled(false);
    const auto go = [this](QListWidgetItem* item) {
        go_to_problem(problem_list_->row(item));
    };
    connect(problem_list_, &QListWidget::itemClicked, this, go);
    connect(problem_list_, &QListWidget::itemActivated, this, go);
}

void WorkbenchEditor::set_model(const engine::UncertaintyModel& model) {
    {
        const QSignalBlocker blocks[] = {
            QSignalBlocker(outputs_), QSignalBlocker(title_),    QSignalBlocker(coverage_),
            QSignalBlocker(trials_),  QSignalBlocker(digits_),   QSignalBlocker(max_trials_),
            QSignalBlocker(seed_),    QSignalBlocker(adaptive_), QSignalBlocker(higher_order_)};
        QStringList lines;
        for (const engine::ModelOutput& output : model.outputs) {
            lines << qs(output.name) + QStringLiteral(" = ") + qs(output.expression);
        }
        outputs_->setPlainText(lines.join(QLatin1Char('\n')));
        title_->setText(qs(model.title));
        coverage_->setValue(model.coverage_probability);
        trials_->setValue(static_cast<int>(std::min<std::size_t>(model.mc.trials, most_trials)));
        adaptive_->setChecked(model.mc.adaptive);
        trials_->setEnabled(!model.mc.adaptive);
        max_trials_->setEnabled(model.mc.adaptive);
        digits_->setValue(model.mc.significant_digits);
        max_trials_->setValue(
            static_cast<int>(std::min<std::size_t>(model.mc.max_trials, most_trials)));
        seed_->setText(QString::number(model.mc.seed));
        higher_order_->setChecked(model.higher_order);
    }
    inputs_->set_inputs(model.inputs, model.correlations);
    check_now();
}

void WorkbenchEditor::edited() {
    check_timer_->start(); // restarted by every edit: one check after the typing pauses
}

bool WorkbenchEditor::check_pending() const {
    return check_timer_->isActive();
}

void WorkbenchEditor::check_now() {
    check_timer_->stop();
    engine::UncertaintyModel m;
    std::vector<engine::ModelProblem> local;
    lines_.clear();
    for (QTextBlock block = outputs_->document()->begin(); block.isValid(); block = block.next()) {
        const QString text = block.text();
        const QString trimmed = text.trimmed();
        if (trimmed.isEmpty() || trimmed.startsWith(QLatin1Char('#'))) {
            continue; // blank lines and comments
        }
        const int equals = static_cast<int>(text.indexOf(QLatin1Char('=')));
        if (equals < 0) {
            local.push_back({"outputs", -1, 0, 0,
                             tr("line %1 has no '=': write each output as NAME = expression")
                                 .arg(block.blockNumber() + 1)
                                 .toStdString()});
            continue;
        }
        OutputLine line;
        line.name = text.left(equals).trimmed().toStdString();
        line.block = block.blockNumber();
        int start = equals + 1;
        while (start < text.size() && text[start].isSpace()) {
            ++start;
        }
        line.expression_start = start;
        line.expression = text.mid(start).trimmed();
        m.outputs.push_back({line.name, line.expression.toStdString()});
        lines_.push_back(std::move(line));
    }
    m.title = title_->text().trimmed().toStdString();
    WorkbenchInputs::Read read = inputs_->read();
    m.inputs = std::move(read.inputs);
    m.correlations = std::move(read.correlations);
    m.coverage_probability = coverage_->value();
    m.mc.trials = static_cast<std::size_t>(trials_->value());
    m.mc.adaptive = adaptive_->isChecked();
    m.mc.significant_digits = digits_->value();
    m.mc.max_trials = static_cast<std::size_t>(max_trials_->value());
    bool seed_ok = false;
    m.mc.seed = seed_->text().toULongLong(&seed_ok);
    if (!seed_ok) {
        local.push_back(
            {"mc.seed", -1, 0, 0, tr("type the seed as a whole number, e.g. 1").toStdString()});
        m.mc.seed = 1;
    }
    m.higher_order = higher_order_->isChecked();

    problems_ = std::move(local);
    problems_.insert(problems_.end(), read.problems.begin(), read.problems.end());
    const std::vector<engine::ModelProblem> checked_problems = engine::check_model(m);
    problems_.insert(problems_.end(), checked_problems.begin(), checked_problems.end());
    model_ = std::move(m);
    show_problems();
    emit checked();
}

bool WorkbenchEditor::locate(const engine::ModelProblem& problem, int& position,
                             int& length) const {
    const QString field = qs(problem.field);
    if (!field.startsWith(QLatin1String("outputs."))) {
        return false;
    }
    const std::string name = field.mid(8).toStdString();
    for (const OutputLine& line : lines_) {
        if (line.name != name) {
            continue;
        }
        const QTextBlock block = outputs_->document()->findBlockByNumber(line.block);
        const QString text = block.text();
        if (problem.position >= 0 && !line.expression.isEmpty()) {
            // The character at the position; one past the end (e.g. "unexpected end") marks the
            // last one.
            const int at = std::min(index_of_byte(line.expression, problem.position),
                                    static_cast<int>(line.expression.size()) - 1);
            position = block.position() + line.expression_start + at;
            length = 1;
            return true;
        }
        // The whole name (a bad name, an empty expression).
        int name_start = 0;
        while (name_start < text.size() && text[name_start].isSpace()) {
            ++name_start;
        }
        position = block.position() + name_start;
        length = std::max(1, static_cast<int>(qs(line.name).size()));
        return true;
    }
    return false;
}

void WorkbenchEditor::show_problems() {
    problem_list_->clear();
    QList<QTextEdit::ExtraSelection> marks;
    QTextCharFormat wavy;
    wavy.setUnderlineStyle(QTextCharFormat::WaveUnderline);
    wavy.setUnderlineColor(QColor(0xd0, 0x10, 0x20));
    for (const engine::ModelProblem& problem : problems_) {
        auto* item = new QListWidgetItem(qs(engine::describe(problem)), problem_list_);
        item->setData(Qt::UserRole, qs(problem.field));
        int position = 0;
        int length = 0;
        if (locate(problem, position, length)) {
            QTextEdit::ExtraSelection mark;
            mark.cursor = QTextCursor(outputs_->document());
            mark.cursor.setPosition(position);
            mark.cursor.setPosition(position + length, QTextCursor::KeepAnchor);
            mark.format = wavy;
            mark.format.setToolTip(qs(problem.message));
            marks.append(mark);
        }
    }
    if (problems_.empty()) {
        auto* item = new QListWidgetItem(tr("No problems: the model can run."), problem_list_);
        item->setFlags(Qt::ItemIsEnabled);
    }
    outputs_->setExtraSelections(marks);
}

void WorkbenchEditor::go_to_problem(int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= problems_.size()) {
        return;
    }
    const engine::ModelProblem& problem = problems_[static_cast<std::size_t>(index)];
    int position = 0;
    int length = 0;
    if (locate(problem, position, length)) {
        QTextCursor cursor(outputs_->document());
        cursor.setPosition(position);
        outputs_->setTextCursor(cursor);
        outputs_->setFocus();
        return;
    }
    if (inputs_->focus_field(problem.field)) {
        return;
    }
    const QString field = qs(problem.field);
    if (field == QLatin1String("coverage_probability")) {
        coverage_->setFocus();
    } else if (field == QLatin1String("mc.trials")) {
        (adaptive_->isChecked() ? max_trials_ : trials_)->setFocus();
    } else if (field.startsWith(QLatin1String("mc.significant_digits"))) {
        digits_->setFocus();
    } else if (field.startsWith(QLatin1String("mc.max_trials"))) {
        max_trials_->setFocus();
    } else if (field == QLatin1String("mc.seed")) {
        seed_->setFocus();
    } else if (field == QLatin1String("gum.higher_order")) {
        higher_order_->setFocus();
    } else if (field.startsWith(QLatin1String("outputs"))) {
        outputs_->setFocus();
    }
}

int WorkbenchEditor::add_missing_inputs() {
    check_now();
    std::set<std::string> known;
    for (const engine::ModelInputSpec& input : model_.inputs) {
        known.insert(input.name);
    }
    for (const engine::ModelOutput& output : model_.outputs) {
        known.insert(output.name);
    }
    std::vector<std::string> missing;
    for (const engine::ModelOutput& output : model_.outputs) {
        for (const std::string& name : engine::names_used(output.expression)) {
            if (known.insert(name).second) {
                missing.push_back(name);
            }
        }
    }
    const int added = inputs_->add_inputs(missing);
    check_now();
    return added;
}

} // namespace triaxcal::ui
