// The live plots (live_plots.hpp).
#include "live_plots.hpp"

#include <QVBoxLayout>
#include <qcustomplot.h>

namespace triaxcal::ui {

namespace {

const std::array<QColor, 3> axis_colours{QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                                         QColor(0x1f, 0x77, 0xb4)}; // x red, y green, z blue

void style_axis(QCPAxis* axis, const QPalette& palette) {
    const QColor text = palette.color(QPalette::WindowText);
    axis->setBasePen(QPen(text));
    axis->setTickPen(QPen(text));
    axis->setSubTickPen(QPen(text));
    axis->setTickLabelColor(text);
    axis->setLabelColor(text);
    axis->grid()->setPen(QPen(palette.color(QPalette::Mid), 0, Qt::DotLine));
}

} // namespace

QCustomPlot* make_plot(QWidget* parent, const QString& object_name) {
    auto* plot = new QCustomPlot(parent);
    plot->setObjectName(object_name);
    const QPalette palette = parent ? parent->palette() : QPalette();
    plot->setBackground(palette.brush(QPalette::Base));
    for (QCPAxis* axis : {plot->xAxis, plot->yAxis, plot->xAxis2, plot->yAxis2}) {
        style_axis(axis, palette);
    }
    plot->legend->setBrush(palette.brush(QPalette::Base));
    plot->legend->setTextColor(palette.color(QPalette::Text));
    plot->setAntialiasedElements(QCP::aePlottables);
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot->axisRect()->setRangeZoom(Qt::Horizontal);
    plot->axisRect()->setRangeDrag(Qt::Horizontal);
    plot->setMinimumHeight(140);
    return plot;
}

LivePlots::LivePlots(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    signals_ = make_plot(this, QStringLiteral("signalPlot"));
    signals_->xAxis->setLabel(tr("Time (ms)"));
    signals_->yAxis->setLabel(tr("Reference (m/s²)"));
    signals_->yAxis2->setLabel(tr("MEMS (LSB)"));
    signals_->yAxis2->setVisible(true);
    auto* ref = signals_->addGraph(signals_->xAxis, signals_->yAxis);
    ref->setName(tr("Reference"));
    ref->setPen(QPen(palette().color(QPalette::WindowText), 1.5));
    const QStringList names{tr("MEMS x"), tr("MEMS y"), tr("MEMS z")};
    for (int a = 0; a < 3; ++a) {
        auto* g = signals_->addGraph(signals_->xAxis, signals_->yAxis2);
        g->setName(names[a]);
        g->setPen(QPen(axis_colours[static_cast<std::size_t>(a)], 1.0));
    }
    signals_->legend->setVisible(true);

    spectrum_ = make_plot(this, QStringLiteral("spectrumPlot"));
    spectrum_->xAxis->setLabel(tr("Frequency (Hz)"));
    spectrum_->yAxis->setLabel(tr("MEMS (dB)"));
    spectrum_->addGraph()->setPen(QPen(palette().color(QPalette::Highlight), 1.0));
    spectrum_->yAxis->setRange(-140, 5);

    sensitivity_ = make_plot(this, QStringLiteral("sensitivityPlot"));
    sensitivity_->xAxis->setLabel(tr("Frequency (Hz)"));
    sensitivity_->yAxis->setLabel(tr("LSB·s²/m"));
    sensitivity_->xAxis->setScaleType(QCPAxis::stLogarithmic);
    sensitivity_->xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    sensitivity_->xAxis->setRange(4, 4000);
    const QStringList axis_names{tr("x"), tr("y"), tr("z")};
    for (int a = 0; a < 3; ++a) {
        auto* g = sensitivity_->addGraph();
        g->setName(axis_names[a]);
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssDisc, axis_colours[static_cast<std::size_t>(a)], 5));
    }
    auto* rejected = sensitivity_->addGraph();
    rejected->setName(tr("rejected"));
    rejected->setLineStyle(QCPGraph::lsNone);
    rejected->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssCross, palette().color(QPalette::WindowText), 8));
    sensitivity_->legend->setVisible(true);
    sensitivity_->legend->setFillOrder(QCPLegend::foColumnsFirst);
    sensitivity_->legend->setWrap(4);
    sensitivity_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);

    layout->addWidget(signals_, 1);
    layout->addWidget(spectrum_, 1);
    layout->addWidget(sensitivity_, 1);
}

void LivePlots::add_point(const PointView& p) {
    ++points_;
    signals_->graph(0)->setData(p.t_ms, p.reference_ms2, true);
    for (int a = 0; a < 3; ++a) {
        signals_->graph(a + 1)->setData(p.t_mems_ms, p.mems_lsb[static_cast<std::size_t>(a)], true);
    }
    signals_->rescaleAxes();
    signals_->replot(QCustomPlot::rpQueuedReplot);

    spectrum_->graph(0)->setData(p.spectrum_hz, p.spectrum_db, true);
    if (!p.spectrum_hz.isEmpty()) {
        spectrum_->xAxis->setRange(0, p.spectrum_hz.back());
    }
    spectrum_->replot(QCustomPlot::rpQueuedReplot);

    if (p.accepted) {
        for (int a = 0; a < 3; ++a) {
            sensitivity_->graph(a)->addData(p.frequency_hz,
                                            p.output_per_a_ref[static_cast<std::size_t>(a)]);
        }
    } else {
        const auto& o = p.output_per_a_ref;
        sensitivity_->graph(3)->addData(p.frequency_hz, *std::max_element(o.begin(), o.end()));
    }
    sensitivity_->rescaleAxes();
    sensitivity_->xAxis->setRange(4, 4000);
    sensitivity_->replot(QCustomPlot::rpQueuedReplot);
}

void LivePlots::clear() {
    points_ = 0;
    for (QCustomPlot* plot : {signals_, spectrum_, sensitivity_}) {
        for (int g = 0; g < plot->graphCount(); ++g) {
            plot->graph(g)->data()->clear();
        }
        plot->replot(QCustomPlot::rpQueuedReplot);
    }
}

} // namespace triaxcal::ui
