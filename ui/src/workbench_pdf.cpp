// The workbench's PDF report (workbench_pdf.hpp).
#include "workbench_pdf.hpp"

#include "workbench_format.hpp"

#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>
#include <QUrl>
#include <qcustomplot.h>

#include <cmath>

namespace triaxcal::ui::workbench {

namespace {

QString h(std::string_view s) {
    return qs(s).toHtmlEscaped();
}

/// A table with a header row; cells are HTML already.
QString table(const QStringList& header, const QList<QStringList>& rows) {
    QString html = QStringLiteral("<table border='1' cellspacing='0' cellpadding='3' width='100%' "
                                  "style='border-collapse:collapse'><tr>");
    for (const QString& cell : header) {
        html += QStringLiteral("<th align='left' bgcolor='#e8e8e8'>%1</th>").arg(cell);
    }
    html += QStringLiteral("</tr>");
    for (const QStringList& row : rows) {
        html += QStringLiteral("<tr>");
        for (const QString& cell : row) {
            html += QStringLiteral("<td>%1</td>").arg(cell);
        }
        html += QStringLiteral("</tr>");
    }
    return html + QStringLiteral("</table>");
}

/// "low = −1.732051<br>high = 1.732051": seven significant digits (the model file has them all).
QString parameters_text(const engine::Distribution& d) {
    const auto names = engine::distribution_parameters(d.kind);
    const std::vector<double> values = engine::distribution_parameter_values(d);
    QStringList parts;
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
        parts << QStringLiteral("%1&nbsp;=&nbsp;%2")
                     .arg(qs(names[i]).toHtmlEscaped(), QString::number(values[i], 'g', 7));
    }
    return parts.join(QStringLiteral("<br>"));
}

QString model_section(const engine::UncertaintyModel& m) {
    QString html = QStringLiteral("<h2>%1</h2>").arg(WorkbenchResults::tr("Model"));
    QList<QStringList> outputs;
    for (const engine::ModelOutput& o : m.outputs) {
        outputs << QStringList{h(o.name), QStringLiteral("<tt>%1</tt>").arg(h(o.expression))};
    }
    html += QStringLiteral("<h3>%1</h3>").arg(WorkbenchResults::tr("Outputs")) +
            table({WorkbenchResults::tr("Output"), WorkbenchResults::tr("Expression")}, outputs);
    QList<QStringList> inputs;
    for (const engine::ModelInputSpec& in : m.inputs) {
        const double u = in.distribution.standard_uncertainty();
        inputs << QStringList{h(in.name),
                              h(engine::distribution_file_name(in.distribution.kind)),
                              parameters_text(in.distribution),
                              std::isinf(in.dof) ? QStringLiteral("∞") : exact_text(in.dof),
                              QString::number(in.distribution.mean(), 'g', 7),
                              QString::number(u, 'g', 7)};
    }
    html +=
        QStringLiteral("<h3>%1</h3>").arg(WorkbenchResults::tr("Inputs")) +
        table({WorkbenchResults::tr("Input"), WorkbenchResults::tr("Distribution"),
               WorkbenchResults::tr("Parameters"), WorkbenchResults::tr("Degrees of freedom"),
               WorkbenchResults::tr("Expectation"), WorkbenchResults::tr("Standard uncertainty")},
              inputs);
    html += QStringLiteral("<h3>%1</h3>").arg(WorkbenchResults::tr("Correlations"));
    if (m.correlations.empty()) {
        html += QStringLiteral("<p>%1</p>")
                    .arg(WorkbenchResults::tr("None: the inputs are independent."));
    } else {
        QList<QStringList> rows;
        for (const engine::ModelCorrelation& c : m.correlations) {
            rows << QStringList{h(c.first), h(c.second), exact_text(c.r)};
        }
        html += table({WorkbenchResults::tr("Input"), WorkbenchResults::tr("Input"),
                       WorkbenchResults::tr("r")},
                      rows);
    }
    const QString trials =
        m.mc.adaptive ? WorkbenchResults::tr(
                            "adaptive (JCGM 101 §7.9) to %1 significant digits, at most %L2 trials")
                            .arg(m.mc.significant_digits)
                            .arg(m.mc.max_trials)
                      : WorkbenchResults::tr("%L1 trials").arg(m.mc.trials);
    html += QStringLiteral("<h3>%1</h3><p>").arg(WorkbenchResults::tr("Settings")) +
            WorkbenchResults::tr(
                "Coverage probability: %1. Monte Carlo: %2, seed %3. GUM framework: %4.")
                .arg(exact_text(m.coverage_probability), trials, QString::number(m.mc.seed),
                     m.higher_order
                         ? WorkbenchResults::tr("with the higher-order terms (JCGM 100 §5.1.2)")
                         : WorkbenchResults::tr("first order"))
                .toHtmlEscaped() +
            QStringLiteral("</p>");
    return html;
}

QString output_section(const WorkbenchRun& run, std::size_t i) {
    const engine::ModelOutputResult& out = run.result.outputs[i];
    const engine::GumOutput& g = out.gum;
    const engine::McOutput& mc = out.mc;
    const engine::GumValidation& v = out.validation;
    const QString name = h(run.model.outputs[i].name);
    // Each output after the first on a page of its own: its table, budget and histogram together.
    QString html =
        QStringLiteral("<h3%1>%2</h3>")
            .arg(i > 0 ? QStringLiteral(" style='page-break-before: always'") : QString(),
                 WorkbenchResults::tr("Output %1").arg(name));
    const QString dash = QStringLiteral("—");
    const QString percent = QString::number(g.coverage_probability * 100.0, 'g', 4);
    html += table(
        {QString(), WorkbenchResults::tr("GUM framework"), WorkbenchResults::tr("Monte Carlo")},
        {{WorkbenchResults::tr("Estimate / mean"), shown(g.estimate, g.u), shown(mc.mean, mc.u)},
         {WorkbenchResults::tr("Standard uncertainty u"), shown_u(g.u), shown_u(mc.u)},
         {WorkbenchResults::tr("%1 % coverage interval").arg(percent),
          shown_interval(g.interval_low, g.interval_high, g.u),
          WorkbenchResults::tr("%1 (probabilistically symmetric)")
              .arg(shown_interval(mc.interval_symmetric_low, mc.interval_symmetric_high, mc.u))},
         {WorkbenchResults::tr("Shortest %1 % interval").arg(percent), dash,
          shown_interval(mc.interval_shortest_low, mc.interval_shortest_high, mc.u)},
         {WorkbenchResults::tr("Effective degrees of freedom"),
          std::isfinite(g.nu_eff) ? QString::number(g.nu_eff, 'f', 1) : QStringLiteral("∞"), dash},
         {WorkbenchResults::tr("Coverage factor k"), QString::number(g.k, 'f', 3), dash},
         {WorkbenchResults::tr("Expanded uncertainty U"), shown(g.U, g.u), dash},
         {WorkbenchResults::tr("Trials"), dash, QStringLiteral("%L1").arg(run.result.trials)}});
    html +=
        QStringLiteral("<p><b>%1</b> %2</p>")
            .arg(
                v.validated
                    ? WorkbenchResults::tr("PASS: GUM validated by Monte Carlo (JCGM 101 §8).")
                    : WorkbenchResults::tr("FAIL: GUM not validated by Monte Carlo (JCGM 101 §8)."),
                WorkbenchResults::tr("δ = %1, d_low = %2, d_high = %3.")
                        .arg(QString::number(v.delta, 'g', 3), QString::number(v.d_low, 'g', 3),
                             QString::number(v.d_high, 'g', 3)) +
                    (v.note.empty() ? QString() : QStringLiteral(" ") + h(v.note)));
    QList<QStringList> budget;
    for (const engine::BudgetLine& line : g.budget) {
        budget << QStringList{h(line.input),
                              QString::number(line.value, 'g', 7),
                              QString::number(line.u, 'g', 4),
                              QString::number(line.c, 'g', 4),
                              QString::number(line.contribution, 'g', 4),
                              QString::number(line.share * 100.0, 'f', 1)};
    }
    html += QStringLiteral("<p>%1</p>").arg(WorkbenchResults::tr("Budget (GUM framework):")) +
            table({WorkbenchResults::tr("Input"), WorkbenchResults::tr("Value"),
                   WorkbenchResults::tr("u"), WorkbenchResults::tr("Sensitivity coefficient c"),
                   WorkbenchResults::tr("Contribution c·u"), WorkbenchResults::tr("Share (%)")},
                  budget);
    if (!mc.values.empty()) {
        html +=
            QStringLiteral("<p><img src='%1' width='640' height='352'></p>").arg(histogram_name(i));
    }
    return html;
}

QString matrix_html(const Eigen::MatrixXd& m, const engine::UncertaintyModel& model) {
    QStringList header{QString()};
    for (const engine::ModelOutput& o : model.outputs) {
        header << h(o.name);
    }
    QList<QStringList> rows;
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        QStringList row{header.value(static_cast<int>(r) + 1)};
        for (Eigen::Index c = 0; c < m.cols(); ++c) {
            row << QString::number(m(r, c), 'f', 4);
        }
        rows << row;
    }
    return table(header, rows);
}

} // namespace

QString histogram_name(std::size_t output) {
    return QStringLiteral("histogram-%1.png").arg(output);
}

QString report_html(const WorkbenchRun& run, const QString& generated_at) {
    const engine::UncertaintyModel& m = run.model;
    QString html = QStringLiteral("<html><body>");
    html += QStringLiteral("<h1>%1</h1>")
                .arg(m.title.empty()
                         ? WorkbenchResults::tr("Uncertainty evaluation")
                         : WorkbenchResults::tr("Uncertainty evaluation: %1").arg(h(m.title)));
    html += QStringLiteral("<p>%1</p>")
                .arg(WorkbenchResults::tr(
                         "TriaxCal uncertainty workbench, %1. The GUM framework (JCGM 100:2008) "
                         "and Monte Carlo (JCGM 101:2008) on the same model, compared as JCGM 101 "
                         "§8 says.")
                         .arg(generated_at.toHtmlEscaped()));
    html += model_section(m);
    html += QStringLiteral("<h2 style='page-break-before: always'>%1</h2><p>%2</p>")
                .arg(WorkbenchResults::tr("Results"),
                     WorkbenchResults::tr("%L1 Monte Carlo trials, seed %2.")
                             .arg(run.result.trials)
                             .arg(run.result.seed) +
                         (run.result.converged
                              ? QString()
                              : QStringLiteral(" ") +
                                    WorkbenchResults::tr(
                                        "The adaptive run did not stabilise within its limit.")));
    for (std::size_t i = 0; i < run.result.outputs.size(); ++i) {
        html += output_section(run, i);
    }
    if (run.result.outputs.size() > 1) {
        html += QStringLiteral("<h3>%1</h3><p>%2</p>")
                    .arg(WorkbenchResults::tr("Correlations of the outputs"),
                         WorkbenchResults::tr("GUM framework:")) +
                matrix_html(run.result.gum_correlation, m) +
                QStringLiteral("<p>%1</p>").arg(WorkbenchResults::tr("Monte Carlo:")) +
                matrix_html(run.result.mc_correlation, m);
    }
    return html + QStringLiteral("</body></html>");
}

std::vector<QImage> histogram_images(const WorkbenchRun& run) {
    std::vector<QImage> images;
    QCustomPlot plot; // never shown: its default look, black on white, suits paper
    put_legend_below(plot);
    for (std::size_t i = 0; i < run.result.outputs.size(); ++i) {
        plot_histogram(plot, run.result.outputs[i], qs(run.model.outputs[i].name));
        images.push_back(plot.toPixmap(640, 352, 2.0).toImage());
    }
    return images;
}

Result<bool> write_report_pdf(const QString& path, const QString& title, const QString& html,
                              const std::vector<QImage>& histograms) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        return make_error(path.toStdString() + ": cannot write: " +
                          file.errorString().toStdString() + "; choose another folder or name");
    }
    {
        QPdfWriter writer(&file);
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                         QMarginsF(18, 15, 18, 15), QPageLayout::Millimeter));
        writer.setTitle(title);
        writer.setCreator(QStringLiteral("TriaxCal"));
        QTextDocument document;
        for (std::size_t i = 0; i < histograms.size(); ++i) {
            document.addResource(QTextDocument::ImageResource, QUrl(histogram_name(i)),
                                 histograms[i]);
        }
        document.setHtml(html);
        document.print(&writer);
    }
    if (!file.commit()) {
        return make_error(path.toStdString() + ": cannot write: " +
                          file.errorString().toStdString() + "; choose another folder or name");
    }
    return true;
}

} // namespace triaxcal::ui::workbench
