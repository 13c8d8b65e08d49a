// What the tabs of the results review share: read-only table cells that show a rounded number
// and hold the exact one (for CSV and tests), a table written as CSV at full precision, a plot
// written as PNG, SVG or PDF by its file name, and the axis colours. One place, so every table
// and plot of the review exports the same way.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QColor>
#include <QString>
#include <QVariant>

#include <array>

class QCustomPlot;
class QTableWidget;
class QTableWidgetItem;

namespace triaxcal::ui::results {

/// x, y, z as the plots colour them.
extern const std::array<QColor, 3> axis_colours;
/// "Sxx", "Sxy", …, "Szz": row-major, as the engine and the budget name the elements.
extern const std::array<const char*, 9> element_names;

/// A read-only cell showing `shown` and holding the exact value (Qt::UserRole) when given.
QTableWidgetItem* cell(const QString& shown, const QVariant& exact = {});
/// A number rounded to `decimals` for display, exact underneath.
QTableWidgetItem* number_cell(double v, int decimals);
/// A number in `digits` significant digits for display, exact underneath.
QTableWidgetItem* general_cell(double v, int digits);

/// The table as CSV: the header, then every row, numbers held exactly at full precision.
Result<bool> write_csv(const QTableWidget& table, const QString& path);
/// The plot as .png, .svg or .pdf (chosen by the file name), 1200 × 700.
Result<bool> write_plot(QCustomPlot& plot, const QString& title, const QString& path);
/// A log-frequency x axis labelled for frequency, with a legend.
void set_up_frequency_plot(QCustomPlot& plot, const QString& y_label);

} // namespace triaxcal::ui::results
