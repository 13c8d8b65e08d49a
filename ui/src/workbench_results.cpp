// The workbench's results (workbench_results.hpp).
#include "workbench_results.hpp"

#include "live_plots.hpp"
#include "results_export.hpp"
#include "workbench_format.hpp"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace triaxcal::ui {

using workbench::qs;
using workbench::shown;
using workbench::shown_interval;
using workbench::shown_u;

namespace {

const QColor gum_colour(0xd6, 0x27, 0x28);
const QColor mc_colour(0x1f, 0x77, 0xb4);

/// The GUM framework's density of the output at x: (Y − y)/u is t with ν_eff degrees of
/// freedom (normal for ν_eff = ∞).
double gum_density(double x, double y, double u, double nu) {
    const double t = (x - y) / u;
    if (!std::isfinite(nu) || nu > 1e7) {
        return std::exp(-0.5 * t * t) / (u * std::sqrt(2.0 * std::numbers::pi));
    }
    const double log_c = std::lgamma((nu + 1.0) / 2.0) - std::lgamma(nu / 2.0) -
                         0.5 * std::log(nu * std::numbers::pi);
    return std::exp(log_c - (nu + 1.0) / 2.0 * std::log1p(t * t / nu)) / u;
}

/// A vertical line from 0 to `top` at x, in the legend when `name` is given.
void vertical_line(QCustomPlot& plot, double x, double top, const QPen& pen, const QString& name) {
    QCPGraph* g = plot.addGraph();
    g->setData({x, x}, {0.0, top}, true);
    g->setPen(pen);
    if (name.isEmpty()) {
        g->removeFromLegend();
    } else {
        g->setName(name);
    }
}

QTableWidget* matrix_table(QWidget* parent, const QString& object_name) {
    auto* table = new QTableWidget(parent);
    table->setObjectName(object_name);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    return table;
}

void fill_matrix(QTableWidget& table, const Eigen::MatrixXd& m, const QStringList& names) {
    table.setRowCount(static_cast<int>(m.rows()));
    table.setColumnCount(static_cast<int>(m.cols()));
    table.setHorizontalHeaderLabels(names);
    table.setVerticalHeaderLabels(names);
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        for (Eigen::Index c = 0; c < m.cols(); ++c) {
            table.setItem(static_cast<int>(r), static_cast<int>(c),
                          results::number_cell(m(r, c), 4));
        }
    }
    table.resizeColumnsToContents();
}

} // namespace

void put_legend_below(QCustomPlot& plot) {
    // In a row of its own under the axes: inside them it would hide the distribution.
    plot.axisRect()->insetLayout()->take(plot.legend);
    plot.plotLayout()->addElement(1, 0, plot.legend);
    plot.plotLayout()->setRowStretchFactor(1, 0.001);
    plot.legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    plot.legend->setWrap(3);
    plot.legend->setBorderPen(Qt::NoPen);
    plot.legend->setMargins(QMargins(4, 0, 4, 2));
}

void plot_histogram(QCustomPlot& plot, const engine::ModelOutputResult& output,
                    const QString& output_name) {
    plot.clearPlottables();
    plot.xAxis->setLabel(output_name);
    plot.yAxis->setLabel(WorkbenchResults::tr("Probability density"));
    plot.legend->setVisible(true);
    const std::vector<double>& values = output.mc.values;
    const engine::GumOutput& gum = output.gum;
    const engine::McOutput& mc = output.mc;
    if (values.empty()) {
        plot.legend->setVisible(false);
        return;
    }
    // The middle 99.9 % of the values and the intervals: long tails would squeeze the bars.
    const auto m = values.size();
    const auto at = [&](double fraction) {
        return values[std::min(m - 1, static_cast<std::size_t>(fraction * static_cast<double>(m)))];
    };
    double low = std::min(
        {at(0.0005), gum.interval_low, mc.interval_symmetric_low, mc.interval_shortest_low});
    double high = std::max(
        {at(0.9995), gum.interval_high, mc.interval_symmetric_high, mc.interval_shortest_high});
    if (!(high > low)) {
        const double half = std::max(std::abs(low) * 1e-6, 1e-12);
        low -= half;
        high += half;
    }
    const int bins = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(m)) / 4.0), 20, 120);
    const double width = (high - low) / bins;
    QVector<double> keys(bins);
    QVector<double> density(bins);
    double top = 0.0;
    for (int b = 0; b < bins; ++b) {
        const double from = low + b * width;
        const auto first = std::lower_bound(values.begin(), values.end(), from);
        const auto last = b + 1 == bins
                              ? std::upper_bound(values.begin(), values.end(), high)
                              : std::lower_bound(values.begin(), values.end(), from + width);
        keys[b] = from + width / 2.0;
        density[b] = static_cast<double>(last - first) / (static_cast<double>(m) * width);
        top = std::max(top, density[b]);
    }
    auto* bars = new QCPBars(plot.xAxis, plot.yAxis);
    bars->setWidth(width);
    bars->setData(keys, density, true);
    bars->setName(WorkbenchResults::tr("Monte Carlo, %L1 trials").arg(m));
    // Lighter lines on a dark palette (make_plot gives the axes the palette's text colour).
    const bool dark = plot.xAxis->basePen().color().lightness() > 128;
    const QColor gum_line = dark ? gum_colour.lighter(140) : gum_colour;
    const QColor mc_line = dark ? QColor(0x9e, 0xcb, 0xff) : mc_colour.darker(130);
    QColor fill = dark ? mc_colour.lighter(130) : mc_colour;
    fill.setAlpha(dark ? 140 : 90);
    bars->setBrush(fill);
    bars->setPen(QPen(dark ? mc_colour.lighter(170) : mc_colour.lighter(120), 0.5));

    if (gum.u > 0.0 && std::isfinite(gum.u)) {
        constexpr int points = 400;
        QVector<double> x(points);
        QVector<double> y(points);
        for (int i = 0; i < points; ++i) {
            x[i] = low + (high - low) * i / (points - 1);
            y[i] = gum_density(x[i], gum.estimate, gum.u, gum.nu_eff);
            top = std::max(top, y[i]);
        }
        QCPGraph* curve = plot.addGraph();
        curve->setData(x, y, true);
        curve->setPen(QPen(gum_line, 2.0));
        curve->setName(std::isfinite(gum.nu_eff)
                           ? WorkbenchResults::tr("GUM framework: t, ν_eff = %1")
                                 .arg(QString::number(gum.nu_eff, 'f', 1))
                           : WorkbenchResults::tr("GUM framework: normal"));
    }
    const double line_top = top * 1.05;
    const QPen gum_pen(gum_line, 1.5, Qt::DashLine);
    const QPen mc_pen(mc_line, 1.5, Qt::SolidLine);
    const QPen shortest_pen(mc_line, 1.2, Qt::DotLine);
    vertical_line(plot, gum.interval_low, line_top, gum_pen, WorkbenchResults::tr("GUM interval"));
    vertical_line(plot, gum.interval_high, line_top, gum_pen, {});
    vertical_line(plot, mc.interval_symmetric_low, line_top, mc_pen,
                  WorkbenchResults::tr("Monte Carlo interval"));
    vertical_line(plot, mc.interval_symmetric_high, line_top, mc_pen, {});
    vertical_line(plot, mc.interval_shortest_low, line_top, shortest_pen,
                  WorkbenchResults::tr("Monte Carlo shortest interval"));
    vertical_line(plot, mc.interval_shortest_high, line_top, shortest_pen, {});
    plot.xAxis->setRange(low - (high - low) * 0.02, high + (high - low) * 0.02);
    plot.yAxis->setRange(0.0, top * 1.08);
}

WorkbenchResults::WorkbenchResults(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("workbenchResults"));
    auto* layout = new QVBoxLayout(this);

    heading_ = new QLabel(this);
    heading_->setObjectName(QStringLiteral("resultsHeading"));
    heading_->setWordWrap(true);
    stale_ = new QLabel(tr("The model was changed after this run: the results are of the model "
                           "as it was run. Run again to update them."),
                        this);
    stale_->setObjectName(QStringLiteral("resultsStale"));
    stale_->setWordWrap(true);
    stale_->setStyleSheet(QStringLiteral("QLabel { color: #b36b00; }"));
    stale_->hide();
    selector_ = new QComboBox(this);
    selector_->setObjectName(QStringLiteral("outputSelector"));
    auto* top = new QHBoxLayout;
    top->addWidget(heading_, 1);
    top->addWidget(selector_);
    layout->addLayout(top);
    layout->addWidget(stale_);

    body_ = new QWidget(this);
    auto* body = new QVBoxLayout(body_);
    body->setContentsMargins(0, 0, 0, 0);
    auto* grid = new QGridLayout;
    grid->setHorizontalSpacing(16);
    auto* gum_title = new QLabel(tr("<b>GUM framework</b>"), body_);
    auto* mc_title = new QLabel(tr("<b>Monte Carlo</b>"), body_);
    grid->addWidget(gum_title, 0, 1);
    grid->addWidget(mc_title, 0, 3);
    interval_heading_ = new QLabel(body_);
    shortest_heading_ = new QLabel(body_);
    const QStringList row_names{tr("Estimate / mean:"),
                                tr("Standard uncertainty u:"),
                                QString(), // the intervals' headings say their probability
                                QString(),
                                tr("Effective degrees of freedom ν_eff:"),
                                tr("Coverage factor k:"),
                                tr("Expanded uncertainty U:"),
                                tr("Trials:")};
    for (int r = 0; r < static_cast<int>(row_names.size()); ++r) {
        QLabel* name = r == 2   ? interval_heading_
                       : r == 3 ? shortest_heading_
                                : new QLabel(row_names[r], body_);
        grid->addWidget(name, r + 1, 0);
    }
    gum_estimate_ = value_label(QStringLiteral("gumEstimate"));
    gum_u_ = value_label(QStringLiteral("gumU"));
    gum_interval_ = value_label(QStringLiteral("gumInterval"));
    gum_nu_ = value_label(QStringLiteral("gumNuEff"));
    gum_k_ = value_label(QStringLiteral("gumK"));
    gum_expanded_ = value_label(QStringLiteral("gumExpanded"));
    mc_mean_ = value_label(QStringLiteral("mcMean"));
    mc_u_ = value_label(QStringLiteral("mcU"));
    mc_symmetric_ = value_label(QStringLiteral("mcSymmetric"));
    mc_symmetric_->setToolTip(tr("Probabilistically symmetric (JCGM 101 §7.7)"));
    mc_shortest_ = value_label(QStringLiteral("mcShortest"));
    mc_trials_ = value_label(QStringLiteral("mcTrials"));
    const auto none = [this] {
        auto* label = new QLabel(QStringLiteral("—"), body_);
        label->setEnabled(false); // dimmed: not something this method gives
        return label;
    };
    const std::array<QWidget*, 8> gum_cells{gum_estimate_, gum_u_, gum_interval_, none(),
                                            gum_nu_,       gum_k_, gum_expanded_, none()};
    const std::array<QWidget*, 8> mc_cells{mc_mean_, mc_u_,  mc_symmetric_, mc_shortest_,
                                           none(),   none(), none(),        mc_trials_};
    for (int r = 0; r < 8; ++r) {
        grid->addWidget(gum_cells[static_cast<std::size_t>(r)], r + 1, 1);
        grid->addWidget(mc_cells[static_cast<std::size_t>(r)], r + 1, 3);
    }
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    grid->setColumnMinimumWidth(2, 8);
    verdict_ = value_label(QStringLiteral("validationVerdict"));
    validation_ = value_label(QStringLiteral("validationDetails"));
    validation_->setWordWrap(true);
    auto* summary = new QWidget(body_);
    auto* summary_layout = new QVBoxLayout(summary);
    summary_layout->setContentsMargins(0, 0, 0, 0);
    summary_layout->addLayout(grid);
    summary_layout->addSpacing(6);
    summary_layout->addWidget(verdict_);
    summary_layout->addWidget(validation_);
    summary_layout->addStretch(1);

    histogram_ = make_plot(body_, QStringLiteral("histogramPlot"));
    histogram_->setMinimumHeight(220);
    put_legend_below(*histogram_);

    budget_ = new QTableWidget(0, BudgetColumnCount, body_);
    budget_->setObjectName(QStringLiteral("budgetTable"));
    budget_->setHorizontalHeaderLabels({tr("Input"), tr("Value"), tr("u"),
                                        tr("Sensitivity coefficient c"), tr("Contribution c·u"),
                                        tr("Share (%)")});
    budget_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    budget_->verticalHeader()->hide();
    budget_->horizontalHeader()->setStretchLastSection(true);
    auto* budget_box = new QWidget(body_);
    auto* budget_layout = new QVBoxLayout(budget_box);
    budget_layout->setContentsMargins(0, 0, 0, 0);
    budget_layout->addWidget(new QLabel(tr("<b>Budget</b> (GUM framework)"), budget_box));
    budget_layout->addWidget(budget_);
    correlations_ = new QWidget(body_);
    auto* correlation_layout = new QGridLayout(correlations_);
    correlation_layout->setContentsMargins(0, 0, 0, 0);
    correlation_layout->addWidget(
        new QLabel(tr("<b>Correlations of the outputs</b>"), correlations_), 0, 0, 1, 2);
    gum_correlation_ = matrix_table(correlations_, QStringLiteral("gumCorrelationTable"));
    mc_correlation_ = matrix_table(correlations_, QStringLiteral("mcCorrelationTable"));
    correlation_layout->addWidget(new QLabel(tr("GUM framework"), correlations_), 1, 0);
    correlation_layout->addWidget(new QLabel(tr("Monte Carlo"), correlations_), 1, 1);
    correlation_layout->addWidget(gum_correlation_, 2, 0);
    correlation_layout->addWidget(mc_correlation_, 2, 1);

    // The numbers beside the histogram; the budget (and correlations) under them.
    auto* upper = new QWidget(body_);
    auto* upper_layout = new QHBoxLayout(upper);
    upper_layout->setContentsMargins(0, 0, 0, 0);
    upper_layout->addWidget(summary, 0);
    upper_layout->addWidget(histogram_, 1);
    auto* lower = new QWidget(body_);
    auto* lower_layout = new QHBoxLayout(lower);
    lower_layout->setContentsMargins(0, 0, 0, 0);
    lower_layout->addWidget(budget_box, 3);
    lower_layout->addWidget(correlations_, 2);
    auto* split = new QSplitter(Qt::Vertical, body_);
    split->addWidget(upper);
    split->addWidget(lower);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setChildrenCollapsible(false);
    body->addWidget(split, 1);
    layout->addWidget(body_, 1);

    connect(selector_, &QComboBox::currentIndexChanged, this, &WorkbenchResults::show_output);
    clear(tr("Run the model to see its results."));
}

QString WorkbenchResults::good_colour() const {
    // Chosen to be readable on the palette, light or dark (as make_error_label does).
    return palette().color(QPalette::Window).lightness() < 128 ? QStringLiteral("#80dc80")
                                                               : QStringLiteral("#1b7f2a");
}

QString WorkbenchResults::bad_colour() const {
    return palette().color(QPalette::Window).lightness() < 128 ? QStringLiteral("#ff8080")
                                                               : QStringLiteral("#b00020");
}

QLabel* WorkbenchResults::value_label(const QString& object_name) {
    auto* label = new QLabel(body_);
    label->setObjectName(object_name);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

void WorkbenchResults::clear(const QString& message) {
    run_.reset();
    heading_->setText(message);
    selector_->hide();
    stale_->hide();
    body_->hide();
}

void WorkbenchResults::set_stale(bool stale) {
    stale_->setVisible(stale && run_);
}

void WorkbenchResults::show_run(std::shared_ptr<const WorkbenchRun> run) {
    run_ = std::move(run);
    const engine::ModelResult& r = run_->result;
    {
        const QSignalBlocker block(selector_);
        selector_->clear();
        for (const engine::ModelOutput& output : run_->model.outputs) {
            selector_->addItem(qs(output.name));
        }
        selector_->setCurrentIndex(std::clamp(output_, 0, selector_->count() - 1));
    }
    selector_->setVisible(selector_->count() > 1);
    QString heading = run_->model.title.empty()
                          ? tr("<b>Results</b>")
                          : tr("<b>Results: %1</b>").arg(qs(run_->model.title).toHtmlEscaped());
    heading += tr(" — %L1 trials, seed %2").arg(r.trials).arg(r.seed);
    if (!r.converged) {
        heading += QStringLiteral("<br><span style='color:%1'>%2</span>")
                       .arg(bad_colour(),
                            tr("The adaptive run did not stabilise within %L1 trials: raise the "
                               "limit or ask for fewer digits.")
                                .arg(run_->model.mc.max_trials)
                                .toHtmlEscaped());
    }
    heading_->setText(heading);
    stale_->hide();
    const bool several = r.outputs.size() > 1;
    correlations_->setVisible(several);
    if (several) {
        QStringList names;
        for (const engine::ModelOutput& output : run_->model.outputs) {
            names << qs(output.name);
        }
        fill_matrix(*gum_correlation_, r.gum_correlation, names);
        fill_matrix(*mc_correlation_, r.mc_correlation, names);
    }
    body_->show();
    show_output(selector_->currentIndex());
}

void WorkbenchResults::show_output(int index) {
    if (!run_ || index < 0 || static_cast<std::size_t>(index) >= run_->result.outputs.size()) {
        return;
    }
    output_ = index;
    const engine::ModelOutputResult& out = run_->result.outputs[static_cast<std::size_t>(index)];
    const engine::GumOutput& gum = out.gum;
    const engine::McOutput& mc = out.mc;
    const QString name = qs(run_->model.outputs[static_cast<std::size_t>(index)].name);
    const QString percent = QString::number(gum.coverage_probability * 100.0, 'g', 4);
    interval_heading_->setText(tr("%1 % coverage interval (symmetric):").arg(percent));
    shortest_heading_->setText(tr("Shortest %1 % interval:").arg(percent));
    gum_estimate_->setText(shown(gum.estimate, gum.u));
    gum_u_->setText(shown_u(gum.u));
    gum_nu_->setText(std::isfinite(gum.nu_eff) ? QString::number(gum.nu_eff, 'f', 1)
                                               : QStringLiteral("∞"));
    gum_k_->setText(QString::number(gum.k, 'f', 3));
    gum_expanded_->setText(shown(gum.U, gum.u));
    gum_interval_->setText(shown_interval(gum.interval_low, gum.interval_high, gum.u));
    mc_mean_->setText(shown(mc.mean, mc.u));
    mc_u_->setText(shown_u(mc.u));
    mc_symmetric_->setText(
        shown_interval(mc.interval_symmetric_low, mc.interval_symmetric_high, mc.u));
    mc_shortest_->setText(
        shown_interval(mc.interval_shortest_low, mc.interval_shortest_high, mc.u));
    mc_trials_->setText(tr("%L1").arg(run_->result.trials));

    const engine::GumValidation& v = out.validation;
    const bool pass = v.validated;
    verdict_->setText(QStringLiteral("<b style='color:%1'>%2</b> — %3")
                          .arg(pass ? good_colour() : bad_colour(), pass ? tr("PASS") : tr("FAIL"),
                               pass ? tr("GUM validated by Monte Carlo (JCGM 101 §8)")
                                    : tr("GUM not validated by Monte Carlo (JCGM 101 §8)")));
    QString details = tr("δ = %1, d_low = %2, d_high = %3 (u to %4 significant digits)")
                          .arg(QString::number(v.delta, 'g', 3), QString::number(v.d_low, 'g', 3),
                               QString::number(v.d_high, 'g', 3))
                          .arg(run_->model.mc.significant_digits);
    if (!v.note.empty()) {
        details += QStringLiteral(" ") + qs(v.note);
    }
    validation_->setText(details);

    budget_->setRowCount(static_cast<int>(gum.budget.size()));
    for (std::size_t i = 0; i < gum.budget.size(); ++i) {
        const engine::BudgetLine& line = gum.budget[i];
        const int row = static_cast<int>(i);
        budget_->setItem(row, InputColumn, results::cell(qs(line.input)));
        budget_->setItem(row, ValueColumn, results::general_cell(line.value, 7));
        budget_->setItem(row, UColumn, results::general_cell(line.u, 4));
        budget_->setItem(row, CColumn, results::general_cell(line.c, 4));
        budget_->setItem(row, ContributionColumn, results::general_cell(line.contribution, 4));
        budget_->setItem(
            row, ShareColumn,
            results::cell(QString::number(line.share * 100.0, 'f', 1), line.share * 100.0));
    }
    budget_->resizeColumnsToContents();

    plot_histogram(*histogram_, out, name);
    histogram_->replot();
}

} // namespace triaxcal::ui
