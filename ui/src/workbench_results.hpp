// The uncertainty workbench's results (workbench_page.hpp), per output (chosen when there are
// several): the GUM framework's estimate, u, ν_eff (∞ when infinite), k, U and interval; the
// Monte Carlo mean, u, probabilistically symmetric and shortest intervals and trials; the JCGM
// 101 §8 comparison as PASS ("GUM validated by Monte Carlo") or FAIL, with δ, d_low and d_high;
// the budget (input, value, u, c, contribution, share); the outputs' correlation matrices (GUM
// and Monte Carlo) when there are several; and the histogram of the Monte Carlo values as a
// probability density with the GUM framework's density over it and both intervals marked.
#pragma once

#include <triaxcal/engine/uncertainty_model.hpp>

#include <QWidget>

#include <memory>

class QComboBox;
class QCustomPlot;
class QLabel;
class QTableWidget;

namespace triaxcal::ui {

/// The model and what evaluate_model returned for it, as one run's record.
struct WorkbenchRun {
    engine::UncertaintyModel model;
    engine::ModelResult result;
};

/// Moves a plot's legend under its axes, in rows of three (once per plot).
void put_legend_below(QCustomPlot& plot);
/// Draws output `output`'s Monte Carlo values on `plot` as a histogram normalised to a density
/// (the middle 99.9 % of them), the GUM framework's density (normal for ν_eff = ∞, else the t
/// distribution of ν_eff degrees of freedom scaled by u, which its k comes from), and the GUM
/// and Monte Carlo intervals. Shared by the screen and the PDF.
void plot_histogram(QCustomPlot& plot, const engine::ModelOutputResult& output,
                    const QString& output_name);

class WorkbenchResults : public QWidget {
    Q_OBJECT

public:
    enum BudgetColumn {
        InputColumn,
        ValueColumn,
        UColumn,
        CColumn,
        ContributionColumn,
        ShareColumn,
        BudgetColumnCount
    };

    explicit WorkbenchResults(QWidget* parent = nullptr);

    void show_run(std::shared_ptr<const WorkbenchRun> run);
    /// No results: says `message` instead.
    void clear(const QString& message);
    /// Says the model was changed after the run shown (the results are of the model as run).
    void set_stale(bool stale);
    void show_output(int index);
    int output_index() const { return output_; }
    const std::shared_ptr<const WorkbenchRun>& run() const { return run_; }

    QCustomPlot& histogram() const { return *histogram_; }
    QTableWidget& budget_table() const { return *budget_; }

private:
    QLabel* value_label(const QString& object_name);
    QString good_colour() const;
    QString bad_colour() const;

    std::shared_ptr<const WorkbenchRun> run_;
    int output_ = 0;
    QLabel* heading_ = nullptr;
    QLabel* stale_ = nullptr;
    QComboBox* selector_ = nullptr;
    QWidget* body_ = nullptr;
    QLabel* gum_estimate_ = nullptr;
    QLabel* gum_u_ = nullptr;
    QLabel* gum_nu_ = nullptr;
    QLabel* gum_k_ = nullptr;
    QLabel* gum_expanded_ = nullptr;
    QLabel* gum_interval_ = nullptr;
    QLabel* mc_mean_ = nullptr;
    QLabel* mc_u_ = nullptr;
    QLabel* mc_symmetric_ = nullptr;
    QLabel* mc_shortest_ = nullptr;
    QLabel* mc_trials_ = nullptr;
    QLabel* interval_heading_ = nullptr;
    QLabel* shortest_heading_ = nullptr;
    QLabel* verdict_ = nullptr;
    QLabel* validation_ = nullptr;
    QCustomPlot* histogram_ = nullptr;
    QTableWidget* budget_ = nullptr;
    QWidget* correlations_ = nullptr;
    QTableWidget* gum_correlation_ = nullptr;
    QTableWidget* mc_correlation_ = nullptr;
};

} // namespace triaxcal::ui
