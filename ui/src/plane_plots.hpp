// The plots of a plane library (the paper's figures 6-13): the normalised spurious amplitudes
// |X|, |Y| and |Z| (Z = z − 1, METHOD.md §3) in % of a_ref, and their phases in degrees relative
// to a_ref, versus frequency on a logarithmic axis, for one plane or several overlaid. One colour
// per plane, one line style and marker per component, error bars of one standard uncertainty.
// Each plot exports to PNG, SVG or PDF through a non-modal file chooser.
#pragma once

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/result.hpp>

#include <QString>
#include <QVector>
#include <QWidget>

#include <array>
#include <vector>

class QCustomPlot;
class QLabel;

namespace triaxcal::ui {

/// One characterisation to draw and the name its curves carry in the legend.
struct PlaneSeries {
    QString label; ///< e.g. "P35"
    engine::PlaneCharacterisation characterisation;
};

/// One spurious component of a characterisation as plotted, by increasing frequency.
struct SpuriousCurve {
    QVector<double> frequency_hz;
    QVector<double> amplitude_percent; ///< |component| in % of a_ref
    QVector<double> phase_deg;         ///< arg(component), −180° to 180°
    QVector<double> u_amplitude_percent;
    QVector<double> u_phase_deg;
};

/// X, Y and Z = z − 1 of a characterisation (indices 0, 1, 2).
std::array<SpuriousCurve, 3> spurious_curves(const engine::PlaneCharacterisation& c);

class PlanePlots : public QWidget {
    Q_OBJECT

public:
    enum Which { Amplitude, Phase };

    /// `name` prefixes the object names of the plots and buttons (tests find them by it).
    explicit PlanePlots(const QString& name, QWidget* parent = nullptr);

    /// Draws these characterisations (nothing: empty plots saying so). Plane i's X, Y and Z are
    /// graphs 3i, 3i + 1 and 3i + 2 of both plots.
    void set_planes(const std::vector<PlaneSeries>& planes);
    int planes_shown() const { return planes_; }

    QCustomPlot& plot(Which which) const;
    /// Writes one plot to `path` (.png, .svg or .pdf); the error says what to change.
    Result<bool> export_plot(Which which, const QString& path) const;

private:
    void choose_export_file(Which which);

    QString name_;
    QCustomPlot* amplitude_ = nullptr;
    QCustomPlot* phase_ = nullptr;
    QLabel* export_error_ = nullptr;
    int planes_ = 0;
};

} // namespace triaxcal::ui
