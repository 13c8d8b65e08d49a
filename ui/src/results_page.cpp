// Results review (results_page.hpp).
#include "results_page.hpp"

#include "live_plots.hpp"
#include "results_comparison_tab.hpp"
#include "results_export.hpp"
#include "results_gum_mc_tab.hpp"
#include "results_positions_tab.hpp"

#include <triaxcal/engine/sensitivity.hpp>
#include <triaxcal/session/result_json.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/store/results.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QHorizontalBarSeries>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <qcustomplot.h>

#include <algorithm>
#include <map>
#include <type_traits>

namespace triaxcal::ui {

using results::axis_colours;
using results::cell;
using results::element_names;
using results::number_cell;

ResultsPage::ResultsPage(AppContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
    setObjectName(QStringLiteral("resultsPage"));
    auto* layout = new QVBoxLayout(this);
    title_ = new QLabel(tr("<h2>Results</h2><p>No calibration chosen yet.</p>"), this);
    title_->setObjectName(QStringLiteral("resultsTitle"));
    title_->setWordWrap(true);
    layout->addWidget(title_);

    auto* tabs = new QTabWidget(this);
    tabs->setObjectName(QStringLiteral("resultsTabs"));
    layout->addWidget(tabs, 1);

    // Sensitivities
    auto* plots = new QWidget(tabs);
    auto* plots_layout = new QVBoxLayout(plots);
    main_plot_ = make_plot(plots, QStringLiteral("mainSensitivityPlot"));
    results::set_up_frequency_plot(*main_plot_, tr("Main sensitivity (LSB per m/s²)"));
    transverse_plot_ = make_plot(plots, QStringLiteral("transversePlot"));
    results::set_up_frequency_plot(*transverse_plot_, tr("Maximum transverse sensitivity (%)"));
    plots_layout->addWidget(main_plot_, 1);
    plots_layout->addWidget(transverse_plot_, 1);
    auto* plot_buttons = new QHBoxLayout;
    for (const auto& [label, which] :
         {std::pair{tr("Export the main sensitivities…"), QStringLiteral("main")},
          std::pair{tr("Export the transverse sensitivities…"), QStringLiteral("transverse")}}) {
        auto* b = new QPushButton(label, plots);
        b->setObjectName(QStringLiteral("export_%1_plot").arg(which));
        connect(b, &QPushButton::clicked, this, [this, which = which] { ask_plot_export(which); });
        plot_buttons->addWidget(b);
    }
    plot_buttons->addStretch(1);
    plots_layout->addLayout(plot_buttons);
    tabs->addTab(plots, tr("&Sensitivities"));

    // Matrix table
    auto* matrix_tab = new QWidget(tabs);
    auto* matrix_layout = new QVBoxLayout(matrix_tab);
    matrix_ = new QTableWidget(matrix_tab);
    matrix_->setObjectName(QStringLiteral("matrixTable"));
    const QStringList columns{tr("f (Hz)"),
                              tr("Sxx"),
                              tr("U(Sxx)"),
                              tr("Syy"),
                              tr("U(Syy)"),
                              tr("Szz"),
                              tr("U(Szz)"),
                              tr("k"),
                              tr("max transverse x (%)"),
                              tr("max transverse y (%)"),
                              tr("max transverse z (%)"),
                              tr("Sxy"),
                              tr("Sxz"),
                              tr("Syx"),
                              tr("Syz"),
                              tr("Szx"),
                              tr("Szy"),
                              tr("u(Sxx) GUM"),
                              tr("u(Sxx) Monte Carlo"),
                              tr("GUM validated")};
    matrix_->setColumnCount(static_cast<int>(columns.size()));
    matrix_->setHorizontalHeaderLabels(columns);
    matrix_->verticalHeader()->setVisible(false);
    matrix_layout->addWidget(matrix_, 1);
    auto* matrix_buttons = new QHBoxLayout;
    auto* matrix_csv = new QPushButton(tr("Export the table as CSV…"), matrix_tab);
    matrix_csv->setObjectName(QStringLiteral("exportMatrixCsv"));
    connect(matrix_csv, &QPushButton::clicked, this,
            [this] { ask_table_export(QStringLiteral("matrix")); });
    export_result_ = new QPushButton(tr("Export the result file…"), matrix_tab);
    export_result_->setObjectName(QStringLiteral("exportResultFile"));
    connect(export_result_, &QPushButton::clicked, this, [this] {
        save_with_dialog(tr("Result file (*.json)"),
                         [this](const QString& path) { return export_result_file(path); });
    });
    matrix_buttons->addWidget(matrix_csv);
    matrix_buttons->addWidget(export_result_);
    matrix_buttons->addStretch(1);
    matrix_layout->addLayout(matrix_buttons);
    tabs->addTab(matrix_tab, tr("&Matrix"));

    // Budget
    auto* budget_tab = new QWidget(tabs);
    auto* budget_layout = new QVBoxLayout(budget_tab);
    auto* choose = new QHBoxLayout;
    budget_frequency_ = new QComboBox(budget_tab);
    budget_frequency_->setObjectName(QStringLiteral("budgetFrequency"));
    budget_element_ = new QComboBox(budget_tab);
    budget_element_->setObjectName(QStringLiteral("budgetElement"));
    for (const char* e : element_names) {
        budget_element_->addItem(QString::fromLatin1(e));
    }
    auto* f_label = new QLabel(tr("&Frequency:"), budget_tab);
    f_label->setBuddy(budget_frequency_);
    auto* e_label = new QLabel(tr("&Element:"), budget_tab);
    e_label->setBuddy(budget_element_);
    choose->addWidget(f_label);
    choose->addWidget(budget_frequency_);
    choose->addWidget(e_label);
    choose->addWidget(budget_element_);
    choose->addStretch(1);
    budget_layout->addLayout(choose);
    budget_ = new QTableWidget(budget_tab);
    budget_->setObjectName(QStringLiteral("budgetTable"));
    budget_->setColumnCount(6);
    budget_->setHorizontalHeaderLabels(
        {tr("Input"), tr("Value"), tr("u"), tr("c"), tr("Contribution"), tr("Share (%)")});
    budget_->verticalHeader()->setVisible(false);
    budget_chart_ = new QChartView(budget_tab);
    budget_chart_->setObjectName(QStringLiteral("budgetChart"));
    budget_chart_->setRenderHint(QPainter::Antialiasing);
    auto* split = new QHBoxLayout;
    split->addWidget(budget_, 3);
    split->addWidget(budget_chart_, 2);
    budget_layout->addLayout(split, 1);
    auto* budget_csv = new QPushButton(tr("Export the budget as CSV…"), budget_tab);
    budget_csv->setObjectName(QStringLiteral("exportBudgetCsv"));
    connect(budget_csv, &QPushButton::clicked, this,
            [this] { ask_table_export(QStringLiteral("budget")); });
    budget_layout->addWidget(budget_csv, 0, Qt::AlignLeft);
    tabs->addTab(budget_tab, tr("&Budget"));

    // Apparent per-position sensitivities, GUM against Monte Carlo, earlier calibrations: each
    // its own widget (results_*_tab.hpp), exported through export_plot and export_table_csv.
    positions_ = new ResultsPositionsTab(tabs);
    tabs->addTab(positions_, tr("&Apparent per position"));
    gum_mc_ = new ResultsGumMcTab(tabs);
    tabs->addTab(gum_mc_, tr("&GUM and Monte Carlo"));
    comparison_ = new ResultsComparisonTab(context_.database_path(), tabs);
    connect(&context_, &AppContext::unitsChanged, this, [this] { show_results(results_); });
    tabs->addTab(comparison_, tr("&Comparison"));
    const auto exports = [this](auto* tab, const QString& which) {
        using Tab = std::remove_pointer_t<decltype(tab)>;
        connect(tab, &Tab::plotExportRequested, this, [this, which] { ask_plot_export(which); });
        connect(tab, &Tab::tableExportRequested, this, [this, which] { ask_table_export(which); });
    };
    exports(positions_, QStringLiteral("apparent"));
    exports(gum_mc_, QStringLiteral("gum_mc"));
    exports(comparison_, QStringLiteral("comparison"));

    connect(budget_frequency_, &QComboBox::currentIndexChanged, this, &ResultsPage::show_budget);
    connect(budget_element_, &QComboBox::currentIndexChanged, this, &ResultsPage::show_budget);
    export_result_->setEnabled(false);
}

namespace {

/// QChartView::setChart releases the chart it showed without deleting it.
void replace_chart(QChartView& view, QChart* chart) {
    QChart* old = view.chart();
    view.setChart(chart);
    delete old;
}

/// Where each point of a saved session was taken (a session has tens of positions and a few
/// hundred points: two short queries).
std::map<std::int64_t, PointPlace> point_places(store::Database& db, std::int64_t session_id) {
    std::map<std::int64_t, PointPlace> out;
    auto positions = store::list_positions(db, session_id);
    auto points = store::list_points(db, session_id);
    if (!positions || !points) {
        return out; // the table then says "unknown"; the numbers are still shown
    }
    std::map<std::int64_t, PointPlace> by_position;
    for (const store::Position& p : *positions) {
        by_position[p.id] =
            PointPlace{QString::fromStdString(p.plane_code), p.tilt_deg, p.rotation_deg};
    }
    for (const store::Point& p : *points) {
        if (const auto it = by_position.find(p.position_id); it != by_position.end()) {
            out[p.id] = it->second;
        }
    }
    return out;
}

} // namespace

void ResultsPage::show_evaluation(std::shared_ptr<const session::SessionEvaluation> evaluation) {
    evaluation_ = std::move(evaluation);
    std::vector<store::FrequencyResult> results;
    for (const auto& f : evaluation_->frequencies) {
        results.push_back(f.stored);
    }
    title_->setText(
        tr("<h2>Results</h2><p>Calibration %1, %2 of %3 frequencies evaluated, model %4.</p>")
            .arg(QString::fromStdString(evaluation_->session.uuid))
            .arg(evaluation_->frequencies.size())
            .arg(evaluation_->session.frequencies_hz.size())
            .arg(QString::fromLatin1(engine::to_string(evaluation_->session.model).data())));
    export_result_->setEnabled(true);
    std::map<std::int64_t, double> rotation;
    for (const store::Position& p : evaluation_->positions) {
        rotation[p.id] = p.rotation_deg;
    }
    std::map<std::int64_t, PointPlace> places;
    for (const session::EvaluatedPoint& p : evaluation_->points) {
        places[p.point.id] = PointPlace{QString::fromStdString(p.plane_code), p.tilt_deg,
                                        rotation[p.point.position_id]};
    }
    show_results(results);
    show_details(places, evaluation_->session.id, evaluation_->session.device_id);
}

void ResultsPage::show_session(std::int64_t session_id) {
    evaluation_.reset();
    export_result_->setEnabled(false);
    auto results = store::get_results(context_.db(), session_id);
    if (!results) {
        title_->setText(tr("<h2>Results</h2><p>The results cannot be read: %1</p>")
                            .arg(QString::fromStdString(results.error().message).toHtmlEscaped()));
        show_results({});
        show_details({}, session_id, std::nullopt);
        return;
    }
    title_->setText(results->empty()
                        ? tr("<h2>Results</h2><p>This calibration has not been evaluated yet.</p>")
                        : tr("<h2>Results</h2><p>Calibration %1, revision %2.</p>")
                              .arg(session_id)
                              .arg(results->front().revision));
    show_results(*results);
    auto session = store::get_session(context_.db(), session_id);
    show_details(point_places(context_.db(), session_id), session_id,
                 session ? std::optional<std::int64_t>(session->device_id) : std::nullopt);
}

void ResultsPage::show_details(const std::map<std::int64_t, PointPlace>& places,
                               std::optional<std::int64_t> session_id,
                               std::optional<std::int64_t> device_id) {
    positions_->show_results(results_, places);
    gum_mc_->show_results(results_);
    comparison_->show_results(session_id, device_id, results_);
}

void ResultsPage::show_results(const std::vector<store::FrequencyResult>& results) {
    results_ = results;
    // Stored results are in LSB/(m/s²); Settings → units may show them per g instead.
    const double unit = context_.sensitivity_factor();
    const QString unit_label = context_.sensitivity_label();
    for (int column : {1, 2, 3, 4, 5, 6, 11, 12, 13, 14, 15, 16, 17, 18}) {
        QTableWidgetItem* header = matrix_->horizontalHeaderItem(column);
        const QString base = header->data(Qt::UserRole).toString();
        if (base.isEmpty()) {
            header->setData(Qt::UserRole, header->text());
        }
        header->setText(tr("%1 (%2)").arg(header->data(Qt::UserRole).toString(), unit_label));
    }
    main_plot_->yAxis->setLabel(tr("Main sensitivity (%1)").arg(unit_label));
    matrix_->setRowCount(static_cast<int>(results.size()));
    main_plot_->clearPlottables();
    transverse_plot_->clearPlottables();
    std::array<QVector<double>, 3> main, err, transverse;
    QVector<double> f;
    for (std::size_t i = 0; i < results.size(); ++i) {
        const store::FrequencyResult& r = results[i];
        const int row = static_cast<int>(i);
        const engine::TransverseFigures t = engine::transverse_figures(r.S);
        f.append(r.frequency_hz);
        matrix_->setItem(row, 0, number_cell(r.frequency_hz, 1));
        for (int a = 0; a < 3; ++a) {
            matrix_->setItem(row, 1 + 2 * a, number_cell(unit * r.S(a, a), 3));
            matrix_->setItem(row, 2 + 2 * a, number_cell(unit * r.U_S(a, a), 3));
            matrix_->setItem(row, 8 + a,
                             number_cell(t.max_percent[static_cast<std::size_t>(a)], 3));
            main[static_cast<std::size_t>(a)].append(unit * r.S(a, a));
            err[static_cast<std::size_t>(a)].append(unit * r.U_S(a, a));
            transverse[static_cast<std::size_t>(a)].append(
                t.max_percent[static_cast<std::size_t>(a)]);
        }
        matrix_->setItem(row, 7, number_cell(r.k, 3));
        const std::array<std::pair<int, int>, 6> off{
            {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}}};
        for (std::size_t k = 0; k < off.size(); ++k) {
            matrix_->setItem(row, 11 + static_cast<int>(k),
                             number_cell(unit * r.S(off[k].first, off[k].second), 3));
        }
        matrix_->setItem(row, 17, number_cell(unit * r.u_S(0, 0), 4));
        matrix_->setItem(row, 18,
                         r.mc_u_S ? number_cell(unit * (*r.mc_u_S)(0, 0), 4) : cell(tr("not run")));
        matrix_->setItem(row, 19, cell(r.gum_validated ? tr("yes") : tr("no")));
    }
    matrix_->resizeColumnsToContents();
    const QStringList names{tr("Sxx"), tr("Syy"), tr("Szz")};
    const QStringList tnames{tr("x"), tr("y"), tr("z")};
    for (int a = 0; a < 3; ++a) {
        const auto ai = static_cast<std::size_t>(a);
        auto* g = main_plot_->addGraph();
        g->setName(names[a]);
        g->setData(f, main[ai]);
        g->setPen(QPen(axis_colours[ai], 1.5));
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, axis_colours[ai], 5));
        auto* bars = new QCPErrorBars(main_plot_->xAxis, main_plot_->yAxis);
        bars->removeFromLegend();
        bars->setDataPlottable(g);
        bars->setData(err[ai]);
        bars->setPen(QPen(axis_colours[ai], 1.0));
        auto* tg = transverse_plot_->addGraph();
        tg->setName(tnames[a]);
        tg->setData(f, transverse[ai]);
        tg->setPen(QPen(axis_colours[ai], 1.5));
        tg->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, axis_colours[ai], 5));
    }
    for (QCustomPlot* p : {main_plot_, transverse_plot_}) {
        p->rescaleAxes();
        if (!f.isEmpty()) {
            p->xAxis->setRange(f.front() * 0.8, f.back() * 1.25);
        }
        p->yAxis->scaleRange(1.15, p->yAxis->range().center());
        p->replot();
    }
    const QSignalBlocker block(budget_frequency_);
    budget_frequency_->clear();
    for (const auto& r : results) {
        budget_frequency_->addItem(tr("%1 Hz").arg(r.frequency_hz));
    }
    show_budget();
}

void ResultsPage::show_budget() {
    budget_->setRowCount(0);
    const int fi = budget_frequency_->currentIndex();
    if (fi < 0 || fi >= static_cast<int>(results_.size())) {
        replace_chart(*budget_chart_, new QChart);
        return;
    }
    const QString element = budget_element_->currentText();
    const QJsonArray lines =
        QJsonDocument::fromJson(
            QByteArray::fromStdString(results_[static_cast<std::size_t>(fi)].budget_json))
            .array();
    std::vector<QJsonObject> rows;
    for (const QJsonValue& v : lines) {
        if (v.toObject().value(QStringLiteral("quantity")).toString() == element) {
            rows.push_back(v.toObject());
        }
    }
    std::sort(rows.begin(), rows.end(), [](const QJsonObject& a, const QJsonObject& b) {
        return std::abs(a.value(QStringLiteral("contribution")).toDouble()) >
               std::abs(b.value(QStringLiteral("contribution")).toDouble());
    });
    budget_->setRowCount(static_cast<int>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const QJsonObject& o = rows[i];
        const int r = static_cast<int>(i);
        budget_->setItem(r, 0, cell(o.value(QStringLiteral("input")).toString()));
        budget_->setItem(r, 1,
                         cell(QString::number(o.value(QStringLiteral("value")).toDouble(), 'g', 6),
                              o.value(QStringLiteral("value")).toDouble()));
        budget_->setItem(r, 2,
                         cell(QString::number(o.value(QStringLiteral("u")).toDouble(), 'g', 4),
                              o.value(QStringLiteral("u")).toDouble()));
        budget_->setItem(r, 3,
                         cell(QString::number(o.value(QStringLiteral("c")).toDouble(), 'g', 4),
                              o.value(QStringLiteral("c")).toDouble()));
        budget_->setItem(
            r, 4,
            cell(QString::number(o.value(QStringLiteral("contribution")).toDouble(), 'g', 4),
                 o.value(QStringLiteral("contribution")).toDouble()));
        budget_->setItem(r, 5, number_cell(100.0 * o.value(QStringLiteral("share")).toDouble(), 2));
    }
    budget_->resizeColumnsToContents();

    // The ten largest contributions (absolute), largest on top.
    auto* chart = new QChart;
    chart->setTitle(
        tr("Largest contributions to u(%1) at %2").arg(element, budget_frequency_->currentText()));
    auto* set = new QBarSet(tr("|c·u| (LSB per m/s²)"));
    QStringList categories;
    const std::size_t shown = std::min<std::size_t>(10, rows.size());
    for (std::size_t i = shown; i-- > 0;) {
        *set << std::abs(rows[i].value(QStringLiteral("contribution")).toDouble());
        categories << rows[i].value(QStringLiteral("input")).toString();
    }
    auto* series = new QHorizontalBarSeries;
    series->append(set);
    chart->addSeries(series);
    auto* y = new QBarCategoryAxis;
    y->append(categories);
    chart->addAxis(y, Qt::AlignLeft);
    series->attachAxis(y);
    auto* x = new QValueAxis;
    chart->addAxis(x, Qt::AlignBottom);
    series->attachAxis(x);
    chart->legend()->setVisible(false);
    chart->setTheme(palette().color(QPalette::Window).lightness() < 128 ? QChart::ChartThemeDark
                                                                        : QChart::ChartThemeLight);
    replace_chart(*budget_chart_, chart);
}

Result<bool> ResultsPage::export_plot(const QString& which, const QString& path) const {
    const std::map<QString, QCustomPlot*> plots{
        {QStringLiteral("main"), main_plot_},
        {QStringLiteral("transverse"), transverse_plot_},
        {QStringLiteral("apparent"), &positions_->plot()},
        {QStringLiteral("gum_mc"), &gum_mc_->plot()},
        {QStringLiteral("comparison"), &comparison_->plot()},
    };
    const auto it = plots.find(which);
    if (it == plots.end()) {
        return make_error("no plot \"" + which.toStdString() +
                          "\": choose main, transverse, apparent, gum_mc or comparison");
    }
    return results::write_plot(*it->second, which, path);
}

Result<bool> ResultsPage::export_table_csv(const QString& which, const QString& path) const {
    const std::map<QString, const QTableWidget*> tables{
        {QStringLiteral("matrix"), matrix_},
        {QStringLiteral("budget"), budget_},
        {QStringLiteral("apparent"), &positions_->table()},
        {QStringLiteral("gum_mc"), &gum_mc_->table()},
        {QStringLiteral("comparison"), &comparison_->table()},
    };
    const auto it = tables.find(which);
    if (it == tables.end()) {
        return make_error("no table \"" + which.toStdString() +
                          "\": choose matrix, budget, apparent, gum_mc or comparison");
    }
    return results::write_csv(*it->second, path);
}

Result<bool> ResultsPage::export_result_file(const QString& path) const {
    if (!evaluation_) {
        return make_error("the result file is written from a fresh evaluation: evaluate the "
                          "calibration again to export it");
    }
    return session::write_result_file(path, session::result_to_json(*evaluation_));
}

void ResultsPage::ask_plot_export(const QString& which) {
    save_with_dialog(tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"),
                     [this, which](const QString& path) { return export_plot(which, path); });
}

void ResultsPage::ask_table_export(const QString& which) {
    save_with_dialog(tr("CSV table (*.csv)"),
                     [this, which](const QString& path) { return export_table_csv(which, path); });
}

void ResultsPage::save_with_dialog(const QString& filter,
                                   std::function<Result<bool>(const QString&)> save) {
    auto* dialog = new QFileDialog(this, tr("Export"), QString(), filter);
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QFileDialog::fileSelected, this, [this, save](const QString& path) {
        if (auto ok = save(path); !ok) {
            title_->setText(title_->text() +
                            tr("<p><b>Export failed:</b> %1</p>")
                                .arg(QString::fromStdString(ok.error().message).toHtmlEscaped()));
        }
    });
    dialog->open(); // not exec(): the event loop keeps running
}

} // namespace triaxcal::ui
