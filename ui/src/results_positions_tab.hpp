// The results review's apparent per-position sensitivities (METHOD.md §5, the paper's o_k/|A_k|):
// per frequency and position (plane α, rotation ω) the axis accelerations per unit a_ref and the
// apparent sensitivity of each MEMS axis, as a table, and the apparent sensitivity of each
// position's main axis (the one with the largest |A_k|) versus frequency as a plot. The numbers
// are those the evaluation kept in each result's detail_json ("positions"), so a saved
// calibration shows them as a fresh evaluation does, without evaluating again.
#pragma once

#include <triaxcal/store/results.hpp>

#include <QString>
#include <QWidget>

#include <cstdint>
#include <map>
#include <vector>

class QCustomPlot;
class QLabel;
class QTableWidget;

namespace triaxcal::ui {

/// Where a measured point was taken: its position's plane and angles.
struct PointPlace {
    QString plane;
    double tilt_deg = 0.0;
    double rotation_deg = 0.0;
};

class ResultsPositionsTab : public QWidget {
    Q_OBJECT

public:
    enum Column {
        FrequencyColumn,
        PositionColumn,
        PlaneColumn,
        TiltColumn,
        RotationColumn,
        MainAxisColumn,
        AxColumn,                       ///< |A_x|/a_ref, then y, z
        ApparentXColumn = AxColumn + 3, ///< |o_x|/|A_x|, then y, z
        ColumnCount = ApparentXColumn + 3,
    };

    explicit ResultsPositionsTab(QWidget* parent = nullptr);

    /// Shows the positions of `results`; `places` (by point id) names their planes and angles.
    void show_results(const std::vector<store::FrequencyResult>& results,
                      const std::map<std::int64_t, PointPlace>& places);

    QCustomPlot& plot() const { return *plot_; }
    const QTableWidget& table() const { return *table_; }

signals:
    void plotExportRequested();
    void tableExportRequested();

private:
    QLabel* note_ = nullptr;
    QCustomPlot* plot_ = nullptr;
    QTableWidget* table_ = nullptr;
};

} // namespace triaxcal::ui
