// The uncertainty workbench's inputs and correlations (workbench_page.hpp): one row per input
// with its name, distribution (every kind of JCGM 101 §6.4, by its FORMATS.md §7 name), the
// distribution's parameters (labelled by what the kind takes, changing with it), the degrees of
// freedom for the GUM framework (empty: ∞), and the expectation and standard uncertainty the
// distribution gives (read-only); one row per correlation coefficient. Choosing another kind
// keeps the input's expectation and standard uncertainty where that kind can have them, so a
// normal input made rectangular is the rectangular of the same u.
#pragma once

#include <triaxcal/engine/uncertainty_model.hpp>

#include <QWidget>

#include <string>
#include <vector>

class QComboBox;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace triaxcal::ui {

class WorkbenchInputs : public QWidget {
    Q_OBJECT

public:
    enum InputColumn {
        NameColumn,
        DistributionColumn,
        FirstParameterColumn, ///< then the second and third (hidden fields when unused)
        SecondParameterColumn,
        ThirdParameterColumn,
        DofColumn,
        ExpectationColumn, ///< read-only, from the distribution
        UColumn,           ///< read-only, from the distribution
        InputColumnCount,
    };
    enum CorrelationColumn { FirstInputColumn, SecondInputColumn, RColumn, CorrelationColumnCount };

    explicit WorkbenchInputs(QWidget* parent = nullptr);

    void set_inputs(const std::vector<engine::ModelInputSpec>& inputs,
                    const std::vector<engine::ModelCorrelation>& correlations);

    /// What the tables hold. An input whose parameters do not make a distribution is kept as a
    /// constant (so the expressions' check does not call it unknown) and reported in `problems`.
    struct Read {
        std::vector<engine::ModelInputSpec> inputs;
        std::vector<engine::ModelCorrelation> correlations;
        std::vector<engine::ModelProblem> problems;
    };
    Read read() const;

    /// Appends an input (normal, mean 0, sd 1, to be edited) for each name not an input yet;
    /// the number added.
    int add_inputs(const std::vector<std::string>& names);
    /// Shows the cell a problem's field names ("inputs.X1.sd", "correlations[2]"); false when the
    /// field is not in these tables.
    bool focus_field(const std::string& field);

    QTableWidget& inputs_table() const { return *inputs_; }
    QTableWidget& correlations_table() const { return *correlations_; }
    /// The distribution picker and parameter fields of a row (for the tests' clicks).
    QComboBox* distribution_combo(int row) const;
    QLineEdit* parameter_edit(int row, int index) const;
    QString parameter_label(int row, int index) const;

signals:
    void edited();
    /// "Add missing inputs" was clicked: the page knows which names the outputs use.
    void addMissingRequested();

private:
    void append_input(const engine::ModelInputSpec& input);
    void append_correlation(const engine::ModelCorrelation& correlation);
    /// Shows the parameter fields of the row's kind with `values` (fewer: left empty).
    void set_parameters(int row, engine::DistributionKind kind, const std::vector<double>& values);
    void kind_changed(QComboBox* combo);
    void update_derived(int row);
    int row_of(const QWidget* cell_widget, int column) const;
    engine::DistributionKind kind(int row) const;

    QTableWidget* inputs_ = nullptr;
    QTableWidget* correlations_ = nullptr;
    QPushButton* remove_input_ = nullptr;
    QPushButton* remove_correlation_ = nullptr;
};

} // namespace triaxcal::ui
