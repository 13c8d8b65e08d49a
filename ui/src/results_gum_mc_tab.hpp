// The results review's GUM framework against Monte Carlo (METHOD.md §6, JCGM 101 §8): per
// frequency and element of S the value, u from the GUM framework and from Monte Carlo, their
// ratio, k, U, ν_eff, the GUM and Monte Carlo 95 % intervals and whether the Monte Carlo
// validated the GUM result, as a table, and u(MC)/u(GUM) versus frequency as a plot. Read from
// the results as stored (detail_json: k_S, nu_eff, the intervals, the validation), so a saved
// calibration shows the same as a fresh evaluation.
#pragma once

#include <triaxcal/store/results.hpp>

#include <QWidget>

#include <vector>

class QCustomPlot;
class QTableWidget;

namespace triaxcal::ui {

class ResultsGumMcTab : public QWidget {
    Q_OBJECT

public:
    enum Column {
        FrequencyColumn,
        ElementColumn,
        ValueColumn,
        UGumColumn,  ///< standard u, GUM framework
        UMcColumn,   ///< standard u, Monte Carlo
        RatioColumn, ///< u(MC)/u(GUM)
        KColumn,     ///< the element's own Student t factor
        UExpandedColumn,
        NuEffColumn,
        GumLowColumn, ///< GUM interval, then its upper end
        GumHighColumn,
        McLowColumn, ///< probabilistically symmetric Monte Carlo interval, then its upper end
        McHighColumn,
        McShortestLowColumn,
        McShortestHighColumn,
        ValidatedColumn, ///< "yes", "no" (highlighted) or "not run"
        DLowColumn,      ///< JCGM 101 §8 d_low, d_high and the tolerance δ
        DHighColumn,
        DeltaColumn,
        ColumnCount,
    };

    explicit ResultsGumMcTab(QWidget* parent = nullptr);

    void show_results(const std::vector<store::FrequencyResult>& results);

    QCustomPlot& plot() const { return *plot_; }
    const QTableWidget& table() const { return *table_; }

signals:
    void plotExportRequested();
    void tableExportRequested();

private:
    QCustomPlot* plot_ = nullptr;
    QTableWidget* table_ = nullptr;
};

} // namespace triaxcal::ui
