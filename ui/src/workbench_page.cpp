// The uncertainty workbench (workbench_page.hpp).
#include "workbench_page.hpp"

#include "sign_in_page.hpp"
#include "workbench_budget.hpp"
#include "workbench_editor.hpp"
#include "workbench_format.hpp"
#include "workbench_pdf.hpp"

#include <QDateTime>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace triaxcal::ui {

using workbench::qs;

namespace {

/// FORMATS.md §7's example without its correlation: Monte Carlo draws correlated inputs as
/// one multivariate normal, and X2 is rectangular.
constexpr std::string_view example_model = R"json({
  "format": "triaxcal-model/1",
  "title": "Example of FORMATS.md §7",
  "outputs": {"Y": "X1 + X2 * cos(phi)"},
  "inputs": {
    "X1":  {"dist": "normal", "mean": 1.0, "sd": 0.1, "dof": 12},
    "X2":  {"dist": "rectangular", "low": 0.9, "high": 1.1},
    "phi": {"dist": "t", "mean": 0.0, "scale": 0.01, "dof": 5}
  },
  "coverage_probability": 0.95,
  "mc": {"trials": 1000000, "seed": 1}
})json";

constexpr qint64 largest_model_file = 16 * 1024 * 1024;
constexpr int progress_steps = 1000;

/// An engine message that starts with a file name, as the end of a sentence (sentence() would
/// capitalise the name).
QString clause(const Error& error) {
    QString text = qs(error.message);
    if (!text.endsWith(QLatin1Char('.'))) {
        text += QLatin1Char('.');
    }
    return text;
}

QPushButton* button(const QString& text, const QString& object_name, QWidget* parent) {
    auto* b = new QPushButton(text, parent);
    b->setObjectName(object_name);
    return b;
}

} // namespace

WorkbenchPage::WorkbenchPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("workbenchPage"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("<h2>Uncertainty workbench</h2>"), this));

    // The file and run controls serve the model and its results (hidden on the budget tab).
    run_bar_ = new QWidget(this);
    auto* run_layout = new QVBoxLayout(run_bar_);
    run_layout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    auto* open = button(tr("&Open model…"), QStringLiteral("openModelButton"), run_bar_);
    auto* save = button(tr("&Save model…"), QStringLiteral("saveModelButton"), run_bar_);
    export_ = button(tr("Export &PDF…"), QStringLiteral("exportPdfButton"), run_bar_);
    run_ = button(tr("&Run"), QStringLiteral("runButton"), run_bar_);
    run_->setToolTip(tr("GUM framework and Monte Carlo on the model shown"));
    cancel_ = button(tr("&Cancel"), QStringLiteral("cancelRunButton"), run_bar_);
    progress_ = new QProgressBar(run_bar_);
    progress_->setObjectName(QStringLiteral("runProgress"));
    progress_->setRange(0, progress_steps);
    progress_->setValue(0);
    progress_->setTextVisible(true);
    progress_->setFormat(QString());
    bar->addWidget(open);
    bar->addWidget(save);
    bar->addWidget(export_);
    bar->addSpacing(24);
    bar->addWidget(run_);
    bar->addWidget(cancel_);
    bar->addWidget(progress_, 1);
    run_layout->addLayout(bar);
    status_ = new QLabel(run_bar_);
    status_->setObjectName(QStringLiteral("workbenchStatus"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    error_ = make_error_label(run_bar_, QStringLiteral("workbenchError"));
    run_layout->addWidget(status_);
    run_layout->addWidget(error_);
    layout->addWidget(run_bar_);

    // Model and results on tabs of their own: side by side, neither has room enough at the
    // window's usual size (the inputs table and the histogram want the width).
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("workbenchTabs"));
    editor_ = new WorkbenchEditor(tabs_);
    results_ = new WorkbenchResults(tabs_);
    budget_ = new WorkbenchBudgetTab(context_, tabs_);
    tabs_->addTab(editor_, tr("Model"));
    tabs_->addTab(results_, tr("Results"));
    tabs_->addTab(budget_, tr("Calibration budget"));
    layout->addWidget(tabs_, 1);
    connect(tabs_, &QTabWidget::currentChanged, this,
            [this](int tab) { run_bar_->setVisible(tab != BudgetTab); });

    progress_timer_ = new QTimer(this);
    progress_timer_->setInterval(100);
    connect(progress_timer_, &QTimer::timeout, this, &WorkbenchPage::update_progress);
    connect(run_, &QPushButton::clicked, this, &WorkbenchPage::run);
    connect(cancel_, &QPushButton::clicked, this, &WorkbenchPage::cancel);
    connect(open, &QPushButton::clicked, this, &WorkbenchPage::ask_open);
    connect(save, &QPushButton::clicked, this, &WorkbenchPage::ask_save);
    connect(export_, &QPushButton::clicked, this, &WorkbenchPage::ask_export);
    connect(editor_, &WorkbenchEditor::checked, this, &WorkbenchPage::model_checked);

    auto example = engine::parse_model_json(example_model, "the example model");
    if (example) {
        editor_->set_model(*example);
        show_status(tr("An example model is loaded: edit it, open a model file, or run it."));
    } else {
        show_status({}, clause(example.error()));
    }
    update_controls();
}

WorkbenchPage::~WorkbenchPage() {
    if (state_) {
        state_->cancel = true; // the evaluation stops at its next block
    }
    for (QThread* thread : {worker_.data(), exporter_.data()}) {
        if (thread) {
            thread->wait(); // their answers are dropped: this is gone
        }
    }
}

void WorkbenchPage::refresh() {
    budget_->refresh();
}

void WorkbenchPage::show_tab(Tab tab) {
    tabs_->setCurrentIndex(tab);
}

void WorkbenchPage::show_status(const QString& status, const QString& error) {
    status_->setText(status);
    status_->setVisible(!status.isEmpty());
    show_error(error_, error);
}

void WorkbenchPage::update_controls() {
    run_->setEnabled(!running());
    cancel_->setEnabled(running() && state_ && !state_->cancel);
    export_->setEnabled(last_run_ && !exporting());
    export_->setToolTip(last_run_ ? tr("The last run's model and results as a PDF report")
                                  : tr("Run the model first: the report shows its results"));
}

void WorkbenchPage::model_checked() {
    if (last_run_) {
        results_->set_stale(engine::model_to_json(editor_->model()) !=
                            engine::model_to_json(last_run_->model));
    }
}

void WorkbenchPage::run() {
    if (running()) {
        return;
    }
    editor_->check_now();
    if (!editor_->runnable()) {
        show_status({}, tr("The model has %n problem(s), listed under the outputs: correct them "
                           "and run again.",
                           nullptr, static_cast<int>(editor_->problems().size())));
        tabs_->setCurrentIndex(ModelTab);
        return;
    }
    const engine::UncertaintyModel model = editor_->model();
    auto state = std::make_shared<RunState>();
    state_ = state;
    adaptive_ = model.mc.adaptive;
    total_trials_ = adaptive_ ? model.mc.max_trials : model.mc.trials;
    elapsed_.start();
    worker_ = run_in_background(
        this,
        [model, state] {
            engine::EvaluateOptions options;
            options.keep_values = true; // the histogram
            options.cancel = &state->cancel;
            options.trials_done = &state->trials_done;
            return engine::evaluate_model(model, options);
        },
        [this, model](Result<engine::ModelResult> result) {
            run_finished(model, std::move(result));
        });
    progress_->setValue(0);
    update_progress();
    progress_timer_->start();
    show_status(tr("Evaluating: the GUM framework, then %1.")
                    .arg(adaptive_ ? tr("Monte Carlo until its results are stable")
                                   : tr("%L1 Monte Carlo trials").arg(total_trials_)));
    update_controls();
}

void WorkbenchPage::cancel() {
    if (!running() || !state_) {
        return;
    }
    state_->cancel = true;
    show_status(tr("Cancelling…"));
    update_controls();
}

void WorkbenchPage::update_progress() {
    if (!state_) {
        return;
    }
    const std::size_t done = state_->trials_done.load(std::memory_order_relaxed);
    const double fraction =
        total_trials_ > 0 ? std::min(1.0, static_cast<double>(done) / total_trials_) : 0.0;
    progress_->setValue(static_cast<int>(fraction * progress_steps));
    progress_->setFormat(adaptive_
                             ? tr("%L1 trials (adaptive, at most %L2)").arg(done).arg(total_trials_)
                             : tr("%L1 of %L2 trials").arg(done).arg(total_trials_));
}

void WorkbenchPage::run_finished(const engine::UncertaintyModel& model,
                                 Result<engine::ModelResult> result) {
    progress_timer_->stop();
    update_progress();
    const bool cancelled = state_ && state_->cancel;
    const std::size_t done = state_ ? state_->trials_done.load() : 0;
    state_.reset();
    worker_.clear();
    const QString seconds = QString::number(elapsed_.elapsed() / 1000.0, 'f', 1);
    if (result) {
        auto run = std::make_shared<WorkbenchRun>();
        run->model = model;
        run->result = std::move(*result);
        last_run_ = run;
        results_->show_run(last_run_);
        model_checked();
        show_status(tr("Evaluated in %1 s.").arg(seconds));
        if (tabs_->currentIndex() == ModelTab) {
            tabs_->setCurrentIndex(ResultsTab); // what was asked for; the model is a click away
        }
    } else if (cancelled) {
        progress_->setValue(0);
        progress_->setFormat(QString());
        show_status(
            tr("Cancelled after %L1 trials. %2")
                .arg(done)
                .arg(last_run_ ? tr("The results shown are those of the run before.") : QString()));
    } else {
        show_status({}, tr("The model could not be evaluated: %1").arg(clause(result.error())));
    }
    update_controls();
    emit runFinished();
}

Result<bool> WorkbenchPage::save_model(const QString& path) {
    editor_->check_now();
    const QString name = QFileInfo(path).fileName();
    if (!editor_->runnable()) {
        const QString text = tr("%1 not saved: the model has %n problem(s), listed under the "
                                "outputs; correct them first (a model file with them could not "
                                "be opened again).",
                                nullptr, static_cast<int>(editor_->problems().size()))
                                 .arg(name);
        show_status({}, text);
        return make_error(text.toStdString());
    }
    QSaveFile file(path);
    const QByteArray bytes = QByteArray::fromStdString(engine::model_to_json(editor_->model()));
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        const QString text =
            tr("%1 not saved: %2. Choose another folder or name.").arg(path, file.errorString());
        show_status({}, text);
        return make_error(text.toStdString());
    }
    show_status(tr("Saved the model as %1.").arg(name));
    return true;
}

Result<bool> WorkbenchPage::open_model(const QString& path) {
    const QString name = QFileInfo(path).fileName();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        const QString text = tr("%1 cannot be opened: %2.").arg(path, file.errorString());
        show_status({}, text);
        return make_error(text.toStdString());
    }
    if (file.size() > largest_model_file) {
        const QString text = tr("%1 cannot be opened: it has %L2 bytes, far more than a model "
                                "file; choose the *.model.json file.")
                                 .arg(name)
                                 .arg(file.size());
        show_status({}, text);
        return make_error(text.toStdString());
    }
    const QByteArray bytes = file.readAll();
    auto model = engine::parse_model_json(
        std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
        name.toStdString());
    if (!model) {
        const QString text = tr("The model was not opened: %1").arg(clause(model.error()));
        show_status({}, text);
        return model.error();
    }
    editor_->set_model(*model);
    show_status(tr("Opened %1.").arg(name));
    return true;
}

void WorkbenchPage::export_pdf(const QString& path) {
    if (!last_run_ || exporting()) {
        return;
    }
    const QString html = workbench::report_html(
        *last_run_,
        QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")));
    std::vector<QImage> images = workbench::histogram_images(*last_run_);
    const QString title =
        last_run_->model.title.empty() ? tr("Uncertainty evaluation") : qs(last_run_->model.title);
    show_status(tr("Writing %1…").arg(QFileInfo(path).fileName()));
    exporter_ = run_in_background(
        this,
        [path, title, html, images = std::move(images)] {
            return workbench::write_report_pdf(path, title, html, images);
        },
        [this, path](Result<bool> written) {
            exporter_.clear();
            if (written) {
                show_status(tr("Exported the report as %1.").arg(QFileInfo(path).fileName()));
            } else {
                show_status({}, tr("The report was not exported: %1").arg(clause(written.error())));
            }
            update_controls();
            emit exportFinished();
        });
    update_controls();
}

std::optional<engine::UncertaintyModel> WorkbenchPage::model_to_keep() {
    editor_->check_now();
    if (!editor_->runnable()) {
        return std::nullopt;
    }
    return editor_->model();
}

void WorkbenchPage::show_model(const engine::UncertaintyModel& model) {
    editor_->set_model(model);
    show_status({});
}

void WorkbenchPage::ask_open() {
    auto* dialog = new QFileDialog(this, tr("Open a model"), QString(),
                                   tr("Uncertainty models (*.model.json);;JSON files (*.json);;"
                                      "All files (*)"));
    dialog->setObjectName(QStringLiteral("openModelDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setFileMode(QFileDialog::ExistingFile);
    dialog->setAcceptMode(QFileDialog::AcceptOpen);
    connect(dialog, &QFileDialog::fileSelected, this,
            [this](const QString& path) { open_model(path); });
    dialog->open(); // not exec(): the event loop keeps running
}

void WorkbenchPage::ask_save() {
    auto* dialog = new QFileDialog(this, tr("Save the model"), QString(),
                                   tr("Uncertainty models (*.model.json)"));
    dialog->setObjectName(QStringLiteral("saveModelDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setDefaultSuffix(QStringLiteral("model.json"));
    connect(dialog, &QFileDialog::fileSelected, this,
            [this](const QString& path) { save_model(path); });
    dialog->open();
}

void WorkbenchPage::ask_export() {
    auto* dialog =
        new QFileDialog(this, tr("Export the report"), QString(), tr("PDF document (*.pdf)"));
    dialog->setObjectName(QStringLiteral("exportPdfDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setDefaultSuffix(QStringLiteral("pdf"));
    connect(dialog, &QFileDialog::fileSelected, this, &WorkbenchPage::export_pdf);
    dialog->open();
}

} // namespace triaxcal::ui
