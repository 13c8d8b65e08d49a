// The uncertainty workbench's PDF report (workbench_page.hpp): the title, the model as run
// (outputs, inputs with their distributions, correlations, settings), and per output the GUM
// and Monte Carlo results, the JCGM 101 §8 comparison, the budget and the histogram; the outputs'
// correlation matrices when there are several. Laid out as HTML by QTextDocument (text, so it
// can be searched and copied) and printed through QPdfWriter on A4.
//
// Three steps because of threads: the HTML and the histograms' pictures (QCustomPlot is a
// widget) are made on the GUI thread in a few milliseconds; writing the PDF, the slow part,
// runs on a worker.
#pragma once

#include "workbench_results.hpp"

#include <triaxcal/engine/result.hpp>

#include <QImage>
#include <QString>

#include <vector>

namespace triaxcal::ui::workbench {

/// The report as HTML; output i's histogram is the image resource histogram_name(i).
QString report_html(const WorkbenchRun& run, const QString& generated_at);
QString histogram_name(std::size_t output);
/// Each output's histogram as a picture, black on white (GUI thread).
std::vector<QImage> histogram_images(const WorkbenchRun& run);
/// Writes the PDF to `path` (any thread); the error names the file and what to do.
Result<bool> write_report_pdf(const QString& path, const QString& title, const QString& html,
                              const std::vector<QImage>& histograms);

} // namespace triaxcal::ui::workbench
