// Results review of one calibration: the main sensitivities versus frequency with their
// expanded uncertainties as error bars, the transverse sensitivities in %, the matrix table per
// frequency (S ± U, k, transverse maxima, GUM against Monte Carlo), the uncertainty budget of
// the chosen frequency and element as a table and a chart of its largest contributions, the
// apparent per-position sensitivities, GUM against Monte Carlo for all nine elements and the
// comparison with earlier calibrations of the device (the last three are tabs of their own,
// results_*_tab.hpp). Every plot exports PNG, SVG and PDF, every table CSV, and a fresh
// evaluation also the result file (FORMATS.md §6).
#pragma once

#include <triaxcal/session/evaluation.hpp>
#include <triaxcal/ui/app_context.hpp>

#include <QWidget>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>

class QComboBox;
class QCustomPlot;
class QLabel;
class QPushButton;
class QTableWidget;

class QChartView;

namespace triaxcal::ui {

class ResultsComparisonTab;
class ResultsGumMcTab;
class ResultsPositionsTab;
struct PointPlace;

class ResultsPage : public QWidget {
    Q_OBJECT

public:
    explicit ResultsPage(AppContext& context, QWidget* parent = nullptr);

    /// Shows a calibration just evaluated (its result file can then be exported too).
    void show_evaluation(std::shared_ptr<const session::SessionEvaluation> evaluation);
    /// Shows the latest saved results of a session.
    void show_session(std::int64_t session_id);

    /// Exports (also what the buttons do, through a file dialog).
    /// `which`: "main", "transverse", "apparent", "gum_mc" or "comparison"; .png, .svg or .pdf.
    Result<bool> export_plot(const QString& which, const QString& path) const;
    /// `which`: "matrix", "budget", "apparent", "gum_mc" or "comparison".
    Result<bool> export_table_csv(const QString& which, const QString& path) const;
    Result<bool> export_result_file(const QString& path) const;

private:
    void show_results(const std::vector<store::FrequencyResult>& results);
    void show_budget();
    /// The tabs of their own: positions, GUM against Monte Carlo, comparison.
    void show_details(const std::map<std::int64_t, PointPlace>& places,
                      std::optional<std::int64_t> session_id,
                      std::optional<std::int64_t> device_id);
    void ask_plot_export(const QString& which);
    void ask_table_export(const QString& which);
    void save_with_dialog(const QString& filter, std::function<Result<bool>(const QString&)> save);

    AppContext& context_;
    std::shared_ptr<const session::SessionEvaluation> evaluation_;
    std::vector<store::FrequencyResult> results_;
    QLabel* title_ = nullptr;
    QCustomPlot* main_plot_ = nullptr;
    QCustomPlot* transverse_plot_ = nullptr;
    QTableWidget* matrix_ = nullptr;
    QComboBox* budget_frequency_ = nullptr;
    QComboBox* budget_element_ = nullptr;
    QTableWidget* budget_ = nullptr;
    QChartView* budget_chart_ = nullptr;
    QPushButton* export_result_ = nullptr;
    ResultsPositionsTab* positions_ = nullptr;
    ResultsGumMcTab* gum_mc_ = nullptr;
    ResultsComparisonTab* comparison_ = nullptr;
};

} // namespace triaxcal::ui
