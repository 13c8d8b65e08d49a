// Apparent per-position sensitivities (results_positions_tab.hpp).
#include "results_positions_tab.hpp"

#include "live_plots.hpp"
#include "results_export.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace triaxcal::ui {

namespace {

/// A JSON number, or NaN where the evaluation wrote null (a non-finite value).
double number_or_nan(const QJsonValue& v) {
    return v.isDouble() ? v.toDouble() : std::numeric_limits<double>::quiet_NaN();
}

/// One position at one frequency, as detail_json["positions"] holds it.
struct ApparentRow {
    double frequency_hz = 0.0;
    std::int64_t point_id = 0;
    QString name;
    std::array<double, 3> A_magnitude{};
    std::array<double, 3> apparent{};
    int main_axis = 2;
};

std::vector<ApparentRow> apparent_rows(const std::vector<store::FrequencyResult>& results) {
    std::vector<ApparentRow> rows;
    for (const store::FrequencyResult& r : results) {
        const QJsonArray positions =
            QJsonDocument::fromJson(QByteArray::fromStdString(r.detail_json))
                .object()
                .value(QStringLiteral("positions"))
                .toArray();
        for (const QJsonValue& v : positions) {
            const QJsonObject o = v.toObject();
            ApparentRow row;
            row.frequency_hz = r.frequency_hz;
            row.point_id = o.value(QStringLiteral("point_id")).toInteger();
            row.name = o.value(QStringLiteral("name")).toString();
            const QJsonArray A = o.value(QStringLiteral("A")).toArray();
            const QJsonArray s = o.value(QStringLiteral("apparent_sensitivity")).toArray();
            for (int k = 0; k < 3; ++k) {
                const QJsonArray c = A[k].toArray();
                const auto ki = static_cast<std::size_t>(k);
                row.A_magnitude[ki] = std::hypot(number_or_nan(c[0]), number_or_nan(c[1]));
                row.apparent[ki] = number_or_nan(s[k]);
                if (row.A_magnitude[ki] >
                    row.A_magnitude[static_cast<std::size_t>(row.main_axis)]) {
                    row.main_axis = k;
                }
            }
            rows.push_back(row);
        }
    }
    return rows;
}

QTableWidgetItem* maybe_number(double v, int digits) {
    return std::isfinite(v) ? results::general_cell(v, digits) : results::cell(QStringLiteral("—"));
}

} // namespace

ResultsPositionsTab::ResultsPositionsTab(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("resultsPositionsTab"));
    auto* layout = new QVBoxLayout(this);
    note_ = new QLabel(tr("Apparent sensitivity |o_k|/|A_k| of each MEMS axis at each position. "
                          "Only the axis with the largest acceleration (the main axis) is "
                          "meaningful: the others divide by a small |A_k|."),
                       this);
    note_->setObjectName(QStringLiteral("apparentNote"));
    note_->setWordWrap(true);
    layout->addWidget(note_);

    table_ = new QTableWidget(this);
    table_->setObjectName(QStringLiteral("apparentTable"));
    table_->setColumnCount(ColumnCount);
    table_->setHorizontalHeaderLabels(
        {tr("f (Hz)"), tr("Position"), tr("Plane"), tr("Tilt α (°)"), tr("Rotation ω (°)"),
         tr("Main axis"), tr("|Ax|/a_ref"), tr("|Ay|/a_ref"), tr("|Az|/a_ref"),
         tr("Apparent Sx (LSB per m/s²)"), tr("Apparent Sy (LSB per m/s²)"),
         tr("Apparent Sz (LSB per m/s²)")});
    table_->verticalHeader()->setVisible(false);
    layout->addWidget(table_, 1);

    plot_ = make_plot(this, QStringLiteral("apparentPlot"));
    results::set_up_frequency_plot(*plot_,
                                   tr("Apparent sensitivity of the main axis (LSB per m/s²)"));
    layout->addWidget(plot_, 1);

    auto* buttons = new QHBoxLayout;
    auto* export_plot = new QPushButton(tr("Export the plot…"), this);
    export_plot->setObjectName(QStringLiteral("export_apparent_plot"));
    auto* export_csv = new QPushButton(tr("Export the table as CSV…"), this);
    export_csv->setObjectName(QStringLiteral("exportApparentCsv"));
    connect(export_plot, &QPushButton::clicked, this, &ResultsPositionsTab::plotExportRequested);
    connect(export_csv, &QPushButton::clicked, this, &ResultsPositionsTab::tableExportRequested);
    buttons->addWidget(export_plot);
    buttons->addWidget(export_csv);
    buttons->addStretch(1);
    layout->addLayout(buttons);
}

void ResultsPositionsTab::show_results(const std::vector<store::FrequencyResult>& results,
                                       const std::map<std::int64_t, PointPlace>& places) {
    const std::vector<ApparentRow> rows = apparent_rows(results);
    const QStringList axes{tr("x"), tr("y"), tr("z")};
    table_->setRowCount(static_cast<int>(rows.size()));
    // One graph per position name, in the order the positions first appear.
    std::vector<QString> order;
    std::map<QString, std::pair<QVector<double>, QVector<double>>> series;
    std::map<QString, int> main_axis;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const ApparentRow& a = rows[i];
        const int r = static_cast<int>(i);
        table_->setItem(r, FrequencyColumn, results::number_cell(a.frequency_hz, 1));
        table_->setItem(r, PositionColumn, results::cell(a.name));
        const auto place = places.find(a.point_id);
        if (place != places.end()) {
            table_->setItem(r, PlaneColumn, results::cell(place->second.plane));
            table_->setItem(r, TiltColumn, results::number_cell(place->second.tilt_deg, 1));
            table_->setItem(r, RotationColumn, results::number_cell(place->second.rotation_deg, 1));
        } else {
            for (int c : {PlaneColumn, TiltColumn, RotationColumn}) {
                table_->setItem(r, c, results::cell(tr("unknown")));
            }
        }
        table_->setItem(r, MainAxisColumn, results::cell(axes[a.main_axis]));
        for (int k = 0; k < 3; ++k) {
            const auto ki = static_cast<std::size_t>(k);
            table_->setItem(r, AxColumn + k, maybe_number(a.A_magnitude[ki], 4));
            table_->setItem(r, ApparentXColumn + k, maybe_number(a.apparent[ki], 6));
        }
        if (main_axis.count(a.name) == 0) {
            order.push_back(a.name);
            main_axis[a.name] = a.main_axis;
        }
        const double main = a.apparent[static_cast<std::size_t>(a.main_axis)];
        if (std::isfinite(main)) {
            series[a.name].first.append(a.frequency_hz);
            series[a.name].second.append(main);
        }
    }
    table_->resizeColumnsToContents();

    plot_->clearPlottables();
    for (std::size_t i = 0; i < order.size(); ++i) {
        const QString& name = order[i];
        auto* g = plot_->addGraph();
        g->setName(tr("%1 (%2)").arg(name, axes[main_axis[name]]));
        g->setData(series[name].first, series[name].second);
        // Hues spread around the wheel: the positions are many and of equal standing.
        const QColor colour = QColor::fromHsv(
            static_cast<int>(360.0 * static_cast<double>(i) / static_cast<double>(order.size())),
            200, 200);
        g->setPen(QPen(colour, 1.5));
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour, 5));
    }
    plot_->rescaleAxes();
    if (!results.empty()) {
        const auto [lo, hi] =
            std::minmax_element(results.begin(), results.end(), [](const auto& a, const auto& b) {
                return a.frequency_hz < b.frequency_hz;
            });
        plot_->xAxis->setRange(lo->frequency_hz * 0.8, hi->frequency_hz * 1.25);
    }
    plot_->yAxis->scaleRange(1.15, plot_->yAxis->range().center());
    plot_->replot();
}

} // namespace triaxcal::ui
