// Writes a QCustomPlot to a file chosen by its extension: PNG (bitmap at twice the size for
// print), SVG (vector, through QSvgGenerator) or PDF (vector), the way the results screen exports
// its plots, so every plot of the application is exported alike. The error names the file and
// what to do.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QRect>
#include <QSize>
#include <QString>
#include <QSvgGenerator>
#include <qcustomplot.h>

namespace triaxcal::ui {

inline Result<bool> save_plot_file(QCustomPlot& plot, const QString& path, const QString& title,
                                   QSize size = QSize(1200, 700)) {
    bool ok = false;
    if (path.endsWith(QLatin1String(".png"), Qt::CaseInsensitive)) {
        ok = plot.savePng(path, size.width(), size.height(), 2.0);
    } else if (path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive)) {
        ok = plot.savePdf(path, size.width(), size.height());
    } else if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setTitle(title);
        QCPPainter painter;
        ok = painter.begin(&svg);
        if (ok) {
            plot.toPainter(&painter, size.width(), size.height());
            painter.end();
        }
    } else {
        return make_error(path.toStdString() + ": choose a .png, .svg or .pdf file name");
    }
    if (!ok) {
        return make_error(path.toStdString() + ": the plot could not be written");
    }
    return true;
}

} // namespace triaxcal::ui
