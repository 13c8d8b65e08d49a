// The results review's comparison with earlier calibrations of the same device: the device's
// other calibrations that have results (read on a worker thread over its own database
// connection, since a device's history can be long), of which the user ticks one or more; their
// main sensitivities ± U overlaid on this calibration's versus frequency, and per common
// frequency and axis the difference and the normalised error E_n = (S1 − S2)/√(U1² + U2²)
// (ISO/IEC 17043), |E_n| > 1 highlighted and said in words.
#pragma once

#include <triaxcal/store/results.hpp>

#include <QString>
#include <QWidget>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

class QCustomPlot;
class QLabel;
class QListWidget;
class QTableWidget;

namespace triaxcal::ui {

/// The main sensitivities of one frequency of a calibration, with their expanded uncertainties.
struct MainSensitivities {
    double frequency_hz = 0.0;
    std::array<double, 3> S{};
    std::array<double, 3> U{};
};

/// Another calibration of the device, as the comparison lists it.
struct EarlierCalibration {
    std::int64_t session_id = 0;
    QString uuid;
    QString date; ///< finished, else created (as stored)
    int revision = 0;
    std::vector<MainSensitivities> frequencies;
};

/// The main sensitivities of stored results.
std::vector<MainSensitivities> main_sensitivities(const std::vector<store::FrequencyResult>& r);

class ResultsComparisonTab : public QWidget {
    Q_OBJECT

public:
    enum Column {
        CalibrationColumn,
        FrequencyColumn,
        AxisColumn,
        SThisColumn,
        UThisColumn,
        SEarlierColumn,
        UEarlierColumn,
        DifferenceColumn,        ///< S1 − S2
        DifferencePercentColumn, ///< (S1 − S2)/S2 in %
        EnColumn,
        AgreesColumn, ///< "yes" for |E_n| ≤ 1, "no" (highlighted) otherwise
        ColumnCount,
    };

    explicit ResultsComparisonTab(QString database_path, QWidget* parent = nullptr);
    ~ResultsComparisonTab() override;

    /// Shows this calibration's `results` and lists the other calibrations of `device_id` (all
    /// but `session_id`) in the background; nothing to compare without a device.
    void show_results(std::optional<std::int64_t> session_id, std::optional<std::int64_t> device_id,
                      const std::vector<store::FrequencyResult>& results);

    /// Whether the list of earlier calibrations is being read.
    bool loading() const { return loading_; }
    const std::vector<EarlierCalibration>& candidates() const { return candidates_; }
    /// Ticks the listed calibration of that session (as a click on its box does).
    bool select(std::int64_t session_id, bool selected = true);

    QCustomPlot& plot() const { return *plot_; }
    const QTableWidget& table() const { return *table_; }

signals:
    /// The list of earlier calibrations was read (also when it is empty or failed).
    void candidatesLoaded();
    void plotExportRequested();
    void tableExportRequested();

private:
    void start_loading(std::int64_t device_id, std::optional<std::int64_t> session_id);
    void loaded(int generation, std::vector<EarlierCalibration> found, QString error);
    void update_comparison();

    QString database_path_;
    int generation_ = 0; ///< a later show_results() makes an earlier load's answer stale
    bool loading_ = false;
    std::vector<MainSensitivities> current_;
    std::vector<EarlierCalibration> candidates_;
    QLabel* status_ = nullptr;
    QListWidget* list_ = nullptr;
    QCustomPlot* plot_ = nullptr;
    QTableWidget* table_ = nullptr;
};

} // namespace triaxcal::ui
