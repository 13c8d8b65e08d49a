// The plane library's plots (plane_plots.hpp).
#include "plane_plots.hpp"

#include "live_plots.hpp"
#include "plot_export.hpp"
#include "sign_in_page.hpp" // make_error_label, show_error

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace triaxcal::ui {

namespace {

// Ten distinguishable colours (matplotlib's tab10), one per plane, reused past ten planes.
const std::array<QColor, 10> plane_colours{
    QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
    QColor(0xd6, 0x27, 0x28), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
    QColor(0xe3, 0x77, 0xc2), QColor(0x7f, 0x7f, 0x7f), QColor(0xbc, 0xbd, 0x22),
    QColor(0x17, 0xbe, 0xcf)};
// X solid with discs, Y dashed with squares, Z dotted with triangles: the component reads from
// the line alone, also in a greyscale print.
const std::array<Qt::PenStyle, 3> component_lines{Qt::SolidLine, Qt::DashLine, Qt::DotLine};
const std::array<QCPScatterStyle::ScatterShape, 3> component_markers{
    QCPScatterStyle::ssDisc, QCPScatterStyle::ssSquare, QCPScatterStyle::ssTriangle};

void log_frequency_axis(QCustomPlot& plot) {
    plot.xAxis->setLabel(PlanePlots::tr("Frequency (Hz)"));
    plot.xAxis->setScaleType(QCPAxis::stLogarithmic);
    plot.xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    plot.xAxis->setRange(4, 4000);
}

QCPTextElement* add_title(QCustomPlot& plot, const QString& text) {
    plot.plotLayout()->insertRow(0);
    auto* title = new QCPTextElement(&plot, text, QFont(plot.font().family(), -1, QFont::Bold));
    title->setTextColor(plot.palette().color(QPalette::WindowText));
    plot.plotLayout()->addElement(0, 0, title);
    return title;
}

QCPTextElement* title_of(QCustomPlot& plot) {
    return qobject_cast<QCPTextElement*>(plot.plotLayout()->element(0, 0));
}

} // namespace

std::array<SpuriousCurve, 3> spurious_curves(const engine::PlaneCharacterisation& c) {
    std::vector<engine::PlanePoint> points = c.points;
    std::sort(points.begin(), points.end(),
              [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
    const double a_ref = c.a_ref_rms > 0.0 ? c.a_ref_rms : 1.0;
    std::array<SpuriousCurve, 3> out;
    for (const auto& p : points) {
        // Z is what the vertical beam sees beyond the intended motion (METHOD.md §3).
        const std::array<Complex, 3> components{p.phasors.x, p.phasors.y,
                                                        p.phasors.z - Complex(1.0, 0.0)};
        for (std::size_t k = 0; k < 3; ++k) {
            SpuriousCurve& curve = out[k];
            curve.frequency_hz.append(p.frequency_hz);
            curve.amplitude_percent.append(100.0 * std::abs(components[k]));
            curve.phase_deg.append(std::arg(components[k]) * 180.0 / std::numbers::pi);
            curve.u_amplitude_percent.append(100.0 * p.u_amplitude_ms2 / a_ref);
            curve.u_phase_deg.append(p.u_phase_deg);
        }
    }
    return out;
}

PlanePlots::PlanePlots(const QString& name, QWidget* parent) : QWidget(parent), name_(name) {
    setObjectName(name);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    amplitude_ = make_plot(this, name + QStringLiteral("Amplitude"));
    log_frequency_axis(*amplitude_);
    amplitude_->yAxis->setLabel(tr("Spurious amplitude (% of a_ref)"));
    add_title(*amplitude_, tr("Normalised spurious amplitudes"));
    phase_ = make_plot(this, name + QStringLiteral("Phase"));
    log_frequency_axis(*phase_);
    phase_->yAxis->setLabel(tr("Spurious phase (°)"));
    phase_->yAxis->setRange(-180, 180);
    auto ticker = QSharedPointer<QCPAxisTickerFixed>(new QCPAxisTickerFixed);
    ticker->setTickStep(90.0);
    phase_->yAxis->setTicker(ticker);
    add_title(*phase_, tr("Spurious phases"));
    for (QCustomPlot* plot : {amplitude_, phase_}) {
        plot->legend->setVisible(true);
        plot->legend->setFillOrder(QCPLegend::foColumnsFirst);
        plot->legend->setWrap(3); // one column per plane: X, Y, Z under each other
        plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
        layout->addWidget(plot, 1);
    }

    auto* buttons = new QHBoxLayout;
    const std::array<std::pair<Which, QString>, 2> exports{
        std::pair{Amplitude, tr("Export the &amplitudes…")},
        std::pair{Phase, tr("Export the p&hases…")}};
    for (const auto& [which, text] : exports) {
        auto* button = new QPushButton(text, this);
        button->setObjectName(name + (which == Amplitude ? QStringLiteral("ExportAmplitude")
                                                         : QStringLiteral("ExportPhase")));
        connect(button, &QPushButton::clicked, this,
                [this, which = which] { choose_export_file(which); });
        buttons->addWidget(button);
    }
    buttons->addStretch(1);
    layout->addLayout(buttons);
    export_error_ = make_error_label(this, name + QStringLiteral("ExportError"));
    layout->addWidget(export_error_);
    set_planes({});
}

QCustomPlot& PlanePlots::plot(Which which) const {
    return which == Amplitude ? *amplitude_ : *phase_;
}

void PlanePlots::set_planes(const std::vector<PlaneSeries>& planes) {
    planes_ = static_cast<int>(planes.size());
    const QStringList components{tr("X"), tr("Y"), tr("Z")};
    double f_min = 4.0, f_max = 4000.0;
    bool any = false;
    for (QCustomPlot* plot : {amplitude_, phase_}) {
        plot->clearPlottables();
    }
    for (std::size_t i = 0; i < planes.size(); ++i) {
        const QColor colour = plane_colours[i % plane_colours.size()];
        const auto curves = spurious_curves(planes[i].characterisation);
        for (std::size_t k = 0; k < 3; ++k) {
            const SpuriousCurve& c = curves[k];
            if (!c.frequency_hz.isEmpty()) {
                f_min = any ? std::min(f_min, c.frequency_hz.front()) : c.frequency_hz.front();
                f_max = any ? std::max(f_max, c.frequency_hz.back()) : c.frequency_hz.back();
                any = true;
            }
            for (Which which : {Amplitude, Phase}) {
                QCustomPlot& target = plot(which);
                QCPGraph* graph = target.addGraph();
                graph->setName(QStringLiteral("%1 %2").arg(planes[i].label, components[k]));
                graph->setPen(QPen(colour, 1.5, component_lines[k]));
                graph->setScatterStyle(QCPScatterStyle(component_markers[k], colour, colour, 6));
                graph->setData(c.frequency_hz,
                               which == Amplitude ? c.amplitude_percent : c.phase_deg, true);
                auto* bars = new QCPErrorBars(target.xAxis, target.yAxis);
                bars->removeFromLegend();
                bars->setDataPlottable(graph);
                bars->setData(which == Amplitude ? c.u_amplitude_percent : c.u_phase_deg);
                bars->setPen(QPen(colour, 1.0));
            }
        }
    }
    if (auto* title = title_of(*amplitude_)) {
        title->setText(planes.empty() ? tr("Normalised spurious amplitudes: choose a plane")
                                      : tr("Normalised spurious amplitudes"));
    }
    for (QCustomPlot* plot : {amplitude_, phase_}) {
        plot->xAxis->setRange(f_min / 1.4, f_max * 1.4); // room for the end markers
        plot->legend->setVisible(!planes.empty());
    }
    if (any) {
        amplitude_->yAxis->rescale(true);
        amplitude_->yAxis->setRange(0.0, amplitude_->yAxis->range().upper * 1.15);
    } else {
        amplitude_->yAxis->setRange(0.0, 10.0);
    }
    amplitude_->replot(QCustomPlot::rpQueuedReplot);
    phase_->replot(QCustomPlot::rpQueuedReplot);
}

Result<bool> PlanePlots::export_plot(Which which, const QString& path) const {
    return save_plot_file(plot(which), path,
                          which == Amplitude ? tr("Normalised spurious amplitudes")
                                             : tr("Spurious phases"));
}

void PlanePlots::choose_export_file(Which which) {
    auto* dialog = new QFileDialog(this, tr("Export the plot"), QString(),
                                   tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"));
    dialog->setObjectName(name_ + QStringLiteral("ExportDialog"));
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setDefaultSuffix(QStringLiteral("png")); // a name typed without one is a PNG
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QFileDialog::fileSelected, this, [this, which](const QString& path) {
        const auto ok = export_plot(which, path);
        show_error(export_error_, ok ? QString() : sentence(ok.error()));
    });
    dialog->open(); // not exec(): the event loop keeps running
}

} // namespace triaxcal::ui
