// Shared cells and exports of the results review (results_export.hpp).
#include "results_export.hpp"

#include <QCoreApplication>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QTableWidget>
#include <QTextStream>
#include <qcustomplot.h>

namespace triaxcal::ui::results {

const std::array<QColor, 3> axis_colours{QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                                         QColor(0x1f, 0x77, 0xb4)};
const std::array<const char*, 9> element_names{"Sxx", "Sxy", "Sxz", "Syx", "Syy",
                                               "Syz", "Szx", "Szy", "Szz"};

QTableWidgetItem* cell(const QString& shown, const QVariant& exact) {
    auto* item = new QTableWidgetItem(shown);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    if (exact.isValid()) {
        item->setData(Qt::UserRole, exact);
    }
    return item;
}

QTableWidgetItem* number_cell(double v, int decimals) {
    return cell(QString::number(v, 'f', decimals), v);
}

QTableWidgetItem* general_cell(double v, int digits) {
    return cell(QString::number(v, 'g', digits), v);
}

Result<bool> write_csv(const QTableWidget& table, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        return make_error(path.toStdString() +
                          ": cannot write: " + file.errorString().toStdString());
    }
    QTextStream out(&file);
    const auto quoted = [](QString s) {
        return s.contains(QLatin1Char(',')) || s.contains(QLatin1Char('"'))
                   ? QLatin1Char('"') + s.replace(QStringLiteral("\""), QStringLiteral("\"\"")) +
                         QLatin1Char('"')
                   : s;
    };
    QStringList header;
    for (int c = 0; c < table.columnCount(); ++c) {
        header << quoted(table.horizontalHeaderItem(c) ? table.horizontalHeaderItem(c)->text()
                                                       : QString());
    }
    out << header.join(QLatin1Char(',')) << '\n';
    for (int r = 0; r < table.rowCount(); ++r) {
        QStringList row;
        for (int c = 0; c < table.columnCount(); ++c) {
            const QTableWidgetItem* item = table.item(r, c);
            // Numbers at full precision, not as shown.
            const QVariant exact = item ? item->data(Qt::UserRole) : QVariant();
            row << quoted(exact.isValid() && exact.typeId() == QMetaType::Double
                              ? QString::number(exact.toDouble(), 'g', 17)
                              : (item ? item->text() : QString()));
        }
        out << row.join(QLatin1Char(',')) << '\n';
    }
    out.flush();
    if (!file.commit()) {
        return make_error(path.toStdString() +
                          ": cannot write: " + file.errorString().toStdString());
    }
    return true;
}

Result<bool> write_plot(QCustomPlot& plot, const QString& title, const QString& path) {
    constexpr int width = 1200;
    constexpr int height = 700;
    bool ok = false;
    if (path.endsWith(QLatin1String(".png"), Qt::CaseInsensitive)) {
        ok = plot.savePng(path, width, height, 2.0);
    } else if (path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive)) {
        ok = plot.savePdf(path, width, height);
    } else if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(QSize(width, height));
        svg.setViewBox(QRect(0, 0, width, height));
        svg.setTitle(title);
        QCPPainter painter;
        ok = painter.begin(&svg);
        if (ok) {
            plot.toPainter(&painter, width, height);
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

void set_up_frequency_plot(QCustomPlot& plot, const QString& y_label) {
    plot.xAxis->setLabel(
        QCoreApplication::translate("triaxcal::ui::ResultsPage", "Frequency (Hz)"));
    plot.yAxis->setLabel(y_label);
    plot.xAxis->setScaleType(QCPAxis::stLogarithmic);
    plot.xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    plot.legend->setVisible(true);
}

} // namespace triaxcal::ui::results
