// Comparison with earlier calibrations of the device (results_comparison_tab.hpp).
#include "results_comparison_tab.hpp"

#include "live_plots.hpp"
#include "results_export.hpp"

#include <triaxcal/store/database.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QThread>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace triaxcal::ui {

std::vector<MainSensitivities> main_sensitivities(const std::vector<store::FrequencyResult>& r) {
    std::vector<MainSensitivities> out;
    out.reserve(r.size());
    for (const store::FrequencyResult& f : r) {
        MainSensitivities m;
        m.frequency_hz = f.frequency_hz;
        for (int a = 0; a < 3; ++a) {
            m.S[static_cast<std::size_t>(a)] = f.S(a, a);
            m.U[static_cast<std::size_t>(a)] = f.U_S(a, a);
        }
        out.push_back(m);
    }
    return out;
}

namespace {

/// Runs on the worker thread, over a connection of its own (database.hpp: one per thread).
Result<std::vector<EarlierCalibration>> read_earlier(const QString& path, std::int64_t device_id,
                                                     std::optional<std::int64_t> exclude) {
    store::DatabaseOptions options;
    options.create = false;
    auto db = store::Database::open(path, options);
    if (!db) {
        return db.error();
    }
    auto sessions = store::list_sessions(*db);
    if (!sessions) {
        return sessions.error();
    }
    std::vector<EarlierCalibration> out;
    for (const store::SessionSummary& s : *sessions) {
        if (s.session.device_id != device_id || (exclude && s.session.id == *exclude)) {
            continue;
        }
        auto results = store::get_results(*db, s.session.id);
        if (!results) {
            return results.error();
        }
        if (results->empty()) {
            continue;
        }
        EarlierCalibration e;
        e.session_id = s.session.id;
        e.uuid = QString::fromStdString(s.session.uuid);
        e.date = QString::fromStdString(s.session.finished_at.value_or(s.session.created_at));
        e.revision = results->front().revision;
        e.frequencies = main_sensitivities(*results);
        out.push_back(std::move(e));
    }
    return out;
}

/// The same frequency of another sweep (frequencies are planned values, equal up to rounding).
const MainSensitivities* at_frequency(const std::vector<MainSensitivities>& in, double f) {
    const auto it = std::find_if(in.begin(), in.end(), [f](const MainSensitivities& m) {
        return std::abs(m.frequency_hz - f) <= 1e-9 * std::abs(f);
    });
    return it == in.end() ? nullptr : &*it;
}

void add_series(QCustomPlot& plot, const std::vector<MainSensitivities>& data, int axis,
                const QString& name, const QPen& pen, QCPScatterStyle::ScatterShape shape) {
    QVector<double> f, s, u;
    for (const MainSensitivities& m : data) {
        f.append(m.frequency_hz);
        s.append(m.S[static_cast<std::size_t>(axis)]);
        u.append(m.U[static_cast<std::size_t>(axis)]);
    }
    auto* g = plot.addGraph();
    g->setName(name);
    g->setData(f, s);
    g->setPen(pen);
    g->setScatterStyle(QCPScatterStyle(shape, pen.color(), 6));
    auto* bars = new QCPErrorBars(plot.xAxis, plot.yAxis);
    bars->removeFromLegend();
    bars->setDataPlottable(g);
    bars->setData(u);
    bars->setPen(QPen(pen.color(), 1.0));
}

} // namespace

ResultsComparisonTab::ResultsComparisonTab(QString database_path, QWidget* parent)
    : QWidget(parent), database_path_(std::move(database_path)) {
    setObjectName(QStringLiteral("resultsComparisonTab"));
    auto* layout = new QVBoxLayout(this);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("comparisonStatus"));
    status_->setWordWrap(true);
    layout->addWidget(status_);

    auto* split = new QSplitter(Qt::Horizontal, this);
    list_ = new QListWidget(split);
    list_->setObjectName(QStringLiteral("comparisonList"));
    list_->setToolTip(tr("Tick the earlier calibrations to compare with"));
    plot_ = make_plot(split, QStringLiteral("comparisonPlot"));
    results::set_up_frequency_plot(*plot_, tr("Main sensitivity (LSB per m/s²)"));
    split->addWidget(list_);
    split->addWidget(plot_);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 3);
    layout->addWidget(split, 1);

    table_ = new QTableWidget(this);
    table_->setObjectName(QStringLiteral("comparisonTable"));
    table_->setColumnCount(ColumnCount);
    table_->setHorizontalHeaderLabels({tr("Earlier calibration"), tr("f (Hz)"), tr("Element"),
                                       tr("S this"), tr("U this"), tr("S earlier"), tr("U earlier"),
                                       tr("Difference"), tr("Difference (%)"), tr("E_n"),
                                       tr("Agrees (|E_n| ≤ 1)")});
    table_->verticalHeader()->setVisible(false);
    layout->addWidget(table_, 1);

    auto* buttons = new QHBoxLayout;
    auto* export_plot = new QPushButton(tr("Export the plot…"), this);
    export_plot->setObjectName(QStringLiteral("export_comparison_plot"));
    auto* export_csv = new QPushButton(tr("Export the table as CSV…"), this);
    export_csv->setObjectName(QStringLiteral("exportComparisonCsv"));
    connect(export_plot, &QPushButton::clicked, this, &ResultsComparisonTab::plotExportRequested);
    connect(export_csv, &QPushButton::clicked, this, &ResultsComparisonTab::tableExportRequested);
    buttons->addWidget(export_plot);
    buttons->addWidget(export_csv);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    connect(list_, &QListWidget::itemChanged, this, &ResultsComparisonTab::update_comparison);
}

ResultsComparisonTab::~ResultsComparisonTab() {
    // A worker still reading posts its answer to this object: let it finish first (a read of a
    // device's calibrations takes milliseconds).
    for (QThread* worker : findChildren<QThread*>()) {
        worker->wait();
    }
}

void ResultsComparisonTab::show_results(std::optional<std::int64_t> session_id,
                                        std::optional<std::int64_t> device_id,
                                        const std::vector<store::FrequencyResult>& results) {
    ++generation_;
    current_ = main_sensitivities(results);
    candidates_.clear();
    {
        const QSignalBlocker block(list_);
        list_->clear();
    }
    update_comparison();
    if (!device_id) {
        loading_ = false;
        status_->setText(tr("No calibration to compare with: the device is not known."));
        emit candidatesLoaded();
        return;
    }
    start_loading(*device_id, session_id);
}

void ResultsComparisonTab::start_loading(std::int64_t device_id,
                                         std::optional<std::int64_t> session_id) {
    loading_ = true;
    status_->setText(tr("Reading the other calibrations of this device…"));
    const int generation = generation_;
    QThread* worker = QThread::create([this, path = database_path_, device_id, session_id,
                                       generation] {
        auto found = read_earlier(path, device_id, session_id);
        // Queued to this object's (the GUI) thread; the destructor waits for this thread, so
        // `this` is alive here.
        QMetaObject::invokeMethod(
            this,
            [this, generation, list = found ? std::move(*found) : std::vector<EarlierCalibration>{},
             error = found ? QString() : QString::fromStdString(found.error().message)]() mutable {
                loaded(generation, std::move(list), error);
            },
            Qt::QueuedConnection);
    });
    worker->setParent(this);
    connect(worker, &QThread::finished, worker, &QObject::deleteLater);
    worker->start();
}

void ResultsComparisonTab::loaded(int generation, std::vector<EarlierCalibration> found,
                                  QString error) {
    if (generation != generation_) {
        return; // another calibration is shown by now
    }
    loading_ = false;
    candidates_ = std::move(found);
    {
        const QSignalBlocker block(list_);
        list_->clear();
        for (const EarlierCalibration& e : candidates_) {
            auto* item = new QListWidgetItem(tr("Calibration %1, %2 (revision %3)")
                                                 .arg(e.session_id)
                                                 .arg(e.date)
                                                 .arg(e.revision),
                                             list_);
            item->setToolTip(e.uuid);
            item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(e.session_id));
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
            item->setCheckState(Qt::Unchecked);
        }
    }
    if (!error.isEmpty()) {
        status_->setText(tr("The other calibrations cannot be read: %1").arg(error));
    } else if (candidates_.empty()) {
        status_->setText(tr("No other calibration of this device has results."));
    } else {
        status_->setText(tr("%n other calibration(s) of this device have results: tick those to "
                            "compare with.",
                            nullptr, static_cast<int>(candidates_.size())));
    }
    update_comparison();
    emit candidatesLoaded();
}

bool ResultsComparisonTab::select(std::int64_t session_id, bool selected) {
    for (int i = 0; i < list_->count(); ++i) {
        QListWidgetItem* item = list_->item(i);
        if (item->data(Qt::UserRole).toLongLong() == session_id) {
            item->setCheckState(selected ? Qt::Checked : Qt::Unchecked);
            return true;
        }
    }
    return false;
}

void ResultsComparisonTab::update_comparison() {
    const QStringList names{tr("Sxx"), tr("Syy"), tr("Szz")};
    std::vector<const EarlierCalibration*> chosen;
    for (int i = 0; i < list_->count() && i < static_cast<int>(candidates_.size()); ++i) {
        if (list_->item(i)->checkState() == Qt::Checked) {
            chosen.push_back(&candidates_[static_cast<std::size_t>(i)]);
        }
    }

    plot_->clearPlottables();
    for (int a = 0; a < 3; ++a) {
        add_series(*plot_, current_, a, tr("%1, this calibration").arg(names[a]),
                   QPen(results::axis_colours[static_cast<std::size_t>(a)], 2.0),
                   QCPScatterStyle::ssDisc);
    }
    const std::array<QCPScatterStyle::ScatterShape, 5> shapes{
        QCPScatterStyle::ssSquare, QCPScatterStyle::ssTriangle, QCPScatterStyle::ssDiamond,
        QCPScatterStyle::ssCross, QCPScatterStyle::ssStar};
    for (std::size_t j = 0; j < chosen.size(); ++j) {
        for (int a = 0; a < 3; ++a) {
            add_series(*plot_, chosen[j]->frequencies, a,
                       tr("%1, calibration %2").arg(names[a]).arg(chosen[j]->session_id),
                       QPen(results::axis_colours[static_cast<std::size_t>(a)].darker(
                                130 + 20 * static_cast<int>(j % 4)),
                            1.2, Qt::DashLine),
                       shapes[j % shapes.size()]);
        }
    }
    plot_->rescaleAxes();
    double lo = std::numeric_limits<double>::infinity();
    double hi = 0.0;
    for (const MainSensitivities& m : current_) {
        lo = std::min(lo, m.frequency_hz);
        hi = std::max(hi, m.frequency_hz);
    }
    if (hi > 0.0) {
        plot_->xAxis->setRange(lo * 0.8, hi * 1.25);
    }
    plot_->yAxis->scaleRange(1.15, plot_->yAxis->range().center());
    plot_->replot();

    // The differences at the frequencies both calibrations have.
    table_->setRowCount(0);
    const QColor disagrees(0xff, 0xd0, 0xd0);
    for (const EarlierCalibration* e : chosen) {
        for (const MainSensitivities& mine : current_) {
            const MainSensitivities* theirs = at_frequency(e->frequencies, mine.frequency_hz);
            if (!theirs) {
                continue;
            }
            for (std::size_t a = 0; a < 3; ++a) {
                const double s1 = mine.S[a];
                const double u1 = mine.U[a];
                const double s2 = theirs->S[a];
                const double u2 = theirs->U[a];
                const double en = (s1 - s2) / std::sqrt(u1 * u1 + u2 * u2);
                const int row = table_->rowCount();
                table_->insertRow(row);
                table_->setItem(row, CalibrationColumn,
                                results::cell(QString::number(e->session_id),
                                              QVariant::fromValue<qlonglong>(e->session_id)));
                table_->setItem(row, FrequencyColumn, results::number_cell(mine.frequency_hz, 1));
                table_->setItem(row, AxisColumn, results::cell(names[static_cast<int>(a)]));
                table_->setItem(row, SThisColumn, results::number_cell(s1, 3));
                table_->setItem(row, UThisColumn, results::number_cell(u1, 3));
                table_->setItem(row, SEarlierColumn, results::number_cell(s2, 3));
                table_->setItem(row, UEarlierColumn, results::number_cell(u2, 3));
                table_->setItem(row, DifferenceColumn, results::number_cell(s1 - s2, 3));
                table_->setItem(row, DifferencePercentColumn,
                                results::number_cell(100.0 * (s1 - s2) / s2, 3));
                const bool finite = std::isfinite(en);
                table_->setItem(row, EnColumn,
                                finite ? results::number_cell(en, 2)
                                       : results::cell(QStringLiteral("—")));
                const bool agrees = finite && std::abs(en) <= 1.0;
                table_->setItem(
                    row, AgreesColumn,
                    results::cell(finite ? (agrees ? tr("yes") : tr("no")) : tr("no uncertainty")));
                if (!agrees) {
                    // The whole row, so it stands out in a long table; the last column says it
                    // in words.
                    for (int c = 0; c < ColumnCount; ++c) {
                        table_->item(row, c)->setBackground(disagrees);
                        table_->item(row, c)->setForeground(QColor(Qt::black));
                    }
                }
            }
        }
    }
    table_->resizeColumnsToContents();
}

} // namespace triaxcal::ui
