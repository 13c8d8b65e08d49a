// GUM framework against Monte Carlo (results_gum_mc_tab.hpp).
#include "results_gum_mc_tab.hpp"

#include "live_plots.hpp"
#include "results_export.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace triaxcal::ui {

namespace {

double number_or_nan(const QJsonValue& v) {
    return v.isDouble() ? v.toDouble() : std::numeric_limits<double>::quiet_NaN();
}

/// Element i (row-major) of a 3×3 matrix stored as rows of numbers.
double matrix_element(const QJsonValue& m, std::size_t i) {
    return number_or_nan(
        m.toArray()[static_cast<qsizetype>(i / 3)].toArray()[static_cast<qsizetype>(i % 3)]);
}

QTableWidgetItem* maybe_number(double v, int digits) {
    return std::isfinite(v) ? results::general_cell(v, digits) : results::cell(QStringLiteral("—"));
}

} // namespace

ResultsGumMcTab::ResultsGumMcTab(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("resultsGumMcTab"));
    auto* layout = new QVBoxLayout(this);
    table_ = new QTableWidget(this);
    table_->setObjectName(QStringLiteral("gumMcTable"));
    table_->setColumnCount(ColumnCount);
    table_->setHorizontalHeaderLabels(
        {tr("f (Hz)"), tr("Element"), tr("Value"), tr("u GUM"), tr("u Monte Carlo"),
         tr("u Monte Carlo / u GUM"), tr("k"), tr("U"), tr("Effective degrees of freedom"),
         tr("GUM interval low"), tr("GUM interval high"), tr("Monte Carlo interval low"),
         tr("Monte Carlo interval high"), tr("Shortest interval low"), tr("Shortest interval high"),
         tr("GUM validated"), tr("d low"), tr("d high"), tr("Tolerance δ")});
    table_->verticalHeader()->setVisible(false);
    layout->addWidget(table_, 1);

    plot_ = make_plot(this, QStringLiteral("gumMcPlot"));
    results::set_up_frequency_plot(*plot_, tr("u Monte Carlo / u GUM"));
    layout->addWidget(plot_, 1);

    auto* buttons = new QHBoxLayout;
    auto* export_plot = new QPushButton(tr("Export the plot…"), this);
    export_plot->setObjectName(QStringLiteral("export_gum_mc_plot"));
    auto* export_csv = new QPushButton(tr("Export the table as CSV…"), this);
    export_csv->setObjectName(QStringLiteral("exportGumMcCsv"));
    connect(export_plot, &QPushButton::clicked, this, &ResultsGumMcTab::plotExportRequested);
    connect(export_csv, &QPushButton::clicked, this, &ResultsGumMcTab::tableExportRequested);
    buttons->addWidget(export_plot);
    buttons->addWidget(export_csv);
    buttons->addStretch(1);
    layout->addLayout(buttons);
}

void ResultsGumMcTab::show_results(const std::vector<store::FrequencyResult>& results) {
    table_->setRowCount(static_cast<int>(9 * results.size()));
    std::array<QVector<double>, 9> ratio_f, ratio;
    const QColor failed = QColor(0xff, 0xd0, 0xd0);
    int row = 0;
    for (const store::FrequencyResult& r : results) {
        const QJsonObject detail =
            QJsonDocument::fromJson(QByteArray::fromStdString(r.detail_json)).object();
        const QJsonObject mc = detail.value(QStringLiteral("mc")).toObject();
        const bool mc_run = r.mc_u_S.has_value() && mc.value(QStringLiteral("run")).toBool();
        const QJsonArray not_validated =
            detail.value(QStringLiteral("gum_not_validated")).toArray();
        for (std::size_t i = 0; i < 9; ++i, ++row) {
            const auto a = static_cast<Eigen::Index>(i / 3);
            const auto b = static_cast<Eigen::Index>(i % 3);
            const QString name = QString::fromLatin1(results::element_names[i]);
            const auto qi = static_cast<qsizetype>(i);
            table_->setItem(row, FrequencyColumn, results::number_cell(r.frequency_hz, 1));
            table_->setItem(row, ElementColumn, results::cell(name));
            table_->setItem(row, ValueColumn, results::general_cell(r.S(a, b), 7));
            table_->setItem(row, UGumColumn, results::general_cell(r.u_S(a, b), 4));
            table_->setItem(row, UExpandedColumn, results::general_cell(r.U_S(a, b), 4));
            table_->setItem(
                row, KColumn,
                maybe_number(matrix_element(detail.value(QStringLiteral("k_S")), i), 4));
            table_->setItem(
                row, NuEffColumn,
                maybe_number(matrix_element(detail.value(QStringLiteral("nu_eff")), i), 4));
            const QJsonArray gum_interval =
                detail.value(QStringLiteral("gum_interval")).toArray()[qi].toArray();
            table_->setItem(row, GumLowColumn, maybe_number(number_or_nan(gum_interval[0]), 7));
            table_->setItem(row, GumHighColumn, maybe_number(number_or_nan(gum_interval[1]), 7));
            if (!mc_run) {
                for (int c :
                     {UMcColumn, RatioColumn, McLowColumn, McHighColumn, McShortestLowColumn,
                      McShortestHighColumn, DLowColumn, DHighColumn, DeltaColumn}) {
                    table_->setItem(row, c, results::cell(QStringLiteral("—")));
                }
                table_->setItem(row, ValidatedColumn, results::cell(tr("not run")));
                continue;
            }
            const double u_mc = (*r.mc_u_S)(a, b);
            table_->setItem(row, UMcColumn, results::general_cell(u_mc, 4));
            const double q = u_mc / r.u_S(a, b);
            table_->setItem(row, RatioColumn, maybe_number(q, 4));
            if (std::isfinite(q)) {
                ratio_f[i].append(r.frequency_hz);
                ratio[i].append(q);
            }
            const QJsonArray symmetric =
                mc.value(QStringLiteral("interval_symmetric")).toArray()[qi].toArray();
            const QJsonArray shortest =
                mc.value(QStringLiteral("interval_shortest")).toArray()[qi].toArray();
            table_->setItem(row, McLowColumn, maybe_number(number_or_nan(symmetric[0]), 7));
            table_->setItem(row, McHighColumn, maybe_number(number_or_nan(symmetric[1]), 7));
            table_->setItem(row, McShortestLowColumn, maybe_number(number_or_nan(shortest[0]), 7));
            table_->setItem(row, McShortestHighColumn, maybe_number(number_or_nan(shortest[1]), 7));
            const QJsonObject v = mc.value(QStringLiteral("validation")).toArray()[qi].toObject();
            table_->setItem(row, DLowColumn,
                            maybe_number(number_or_nan(v.value(QStringLiteral("d_low"))), 3));
            table_->setItem(row, DHighColumn,
                            maybe_number(number_or_nan(v.value(QStringLiteral("d_high"))), 3));
            table_->setItem(row, DeltaColumn,
                            maybe_number(number_or_nan(v.value(QStringLiteral("delta"))), 3));
            // gum_not_validated is what the certificate reports; the table says the same.
            const bool validated = !not_validated.contains(QJsonValue(name));
            QTableWidgetItem* verdict = results::cell(validated ? tr("yes") : tr("no"));
            if (!validated) {
                verdict->setBackground(failed);
                verdict->setForeground(QColor(Qt::black));
                verdict->setToolTip(v.value(QStringLiteral("note")).toString());
            }
            table_->setItem(row, ValidatedColumn, verdict);
        }
    }
    table_->resizeColumnsToContents();

    plot_->clearPlottables();
    for (std::size_t i = 0; i < 9; ++i) {
        auto* g = plot_->addGraph();
        g->setName(QString::fromLatin1(results::element_names[i]));
        g->setData(ratio_f[i], ratio[i]);
        // The output axis's colour; main elements solid, transverse ones dashed.
        const QColor colour = results::axis_colours[i / 3];
        const bool main = i % 4 == 0;
        g->setPen(QPen(colour, main ? 2.0 : 1.0, main ? Qt::SolidLine : Qt::DashLine));
        g->setScatterStyle(
            QCPScatterStyle(main ? QCPScatterStyle::ssDisc : QCPScatterStyle::ssCircle, colour, 5));
    }
    plot_->rescaleAxes();
    if (!results.empty()) {
        const auto [lo, hi] =
            std::minmax_element(results.begin(), results.end(), [](const auto& x, const auto& y) {
                return x.frequency_hz < y.frequency_hz;
            });
        plot_->xAxis->setRange(lo->frequency_hz * 0.8, hi->frequency_hz * 1.25);
    }
    plot_->yAxis->scaleRange(1.15, plot_->yAxis->range().center());
    plot_->replot();
}

} // namespace triaxcal::ui
