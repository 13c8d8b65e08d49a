// The graphics of the PDF certificate (pdf_layout.hpp): plots against frequency on a log axis
// and the QR code, all drawn as vector paths so that they stay sharp at any zoom and print.
#include "pdf_layout.hpp"

#include <QPainter>
#include <QPainterPath>
#include <QPen>
#include <qrencode.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace triaxcal::report::pdf {

namespace {

struct Range {
    double lo = 0.0;
    double hi = 1.0;
};

// A "nice" step (1, 2 or 5 × 10^n) giving about `count` intervals over `span`.
double nice_step(double span, int count) {
    const double raw = span / count;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        if (raw <= m * mag) {
            return m * mag;
        }
    }
    return 10.0 * mag;
}

int step_decimals(double step) {
    int dec = 0;
    while (dec < 6 &&
           std::abs(step * std::pow(10.0, dec) - std::round(step * std::pow(10.0, dec))) >
               1e-9 * std::pow(10.0, dec)) {
        ++dec;
    }
    return dec;
}

Range x_range(const Plot& plot) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const Series& s : plot.series) {
        for (double x : s.x) {
            lo = std::min(lo, std::log10(x));
            hi = std::max(hi, std::log10(x));
        }
    }
    if (!std::isfinite(lo)) {
        return {0.0, 1.0};
    }
    // A margin so that no point sits on the frame; a narrow set of frequencies is widened.
    const double pad = std::max(0.1, (0.6 - (hi - lo)) / 2.0);
    return {lo - pad, hi + pad};
}

Range y_range(const Plot& plot, double& step) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const Series& s : plot.series) {
        for (std::size_t i = 0; i < s.y.size(); ++i) {
            const double e = i < s.err.size() ? s.err[i] : 0.0;
            lo = std::min(lo, s.y[i] - e);
            hi = std::max(hi, s.y[i] + e);
        }
    }
    if (!std::isfinite(lo)) {
        lo = 0.0;
        hi = 1.0;
    }
    if (plot.y_from_zero && lo >= 0.0) {
        lo = 0.0;
    }
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
        hi += std::max(1.0, std::abs(hi) * 0.01);
        lo -= plot.y_from_zero ? 0.0 : std::max(1.0, std::abs(lo) * 0.01);
    }
    step = nice_step(hi - lo, 5);
    // Some room above and below the data, except below a zero that the axis starts from.
    const double bottom = plot.y_from_zero && lo == 0.0 ? 0.0 : std::floor(lo / step - 0.3) * step;
    return {bottom, std::ceil(hi / step + 0.3) * step};
}

void marker(QPainter& p, QPointF c, double r, int kind) {
    switch (kind) {
    case 1:
        p.drawRect(QRectF(c.x() - r * 0.9, c.y() - r * 0.9, r * 1.8, r * 1.8));
        break;
    case 2: {
        QPainterPath t;
        t.moveTo(c.x(), c.y() - r * 1.15);
        t.lineTo(c.x() + r * 1.05, c.y() + r * 0.75);
        t.lineTo(c.x() - r * 1.05, c.y() + r * 0.75);
        t.closeSubpath();
        p.drawPath(t);
        break;
    }
    default:
        p.drawEllipse(c, r, r);
    }
}

void draw_plot(QPainter& p, const Doc& d, const QRectF& outer, const Plot& plot) {
    const Fonts& f = d.fonts;
    const Typesetter& ts = d.ts;
    const QFont& tick = f.small;
    const double lh = ts.line_height(tick);
    const QRectF area(outer.left() + d.geo.mm(17.0), outer.top() + d.geo.mm(6.5),
                      outer.width() - d.geo.mm(19.0), outer.height() - d.geo.mm(16.0));
    const Range xr = x_range(plot);
    double ystep = 1.0;
    const Range yr = y_range(plot, ystep);
    auto px = [&](double hz) {
        return area.left() + (std::log10(hz) - xr.lo) / (xr.hi - xr.lo) * area.width();
    };
    auto py = [&](double v) {
        return area.bottom() - (v - yr.lo) / (yr.hi - yr.lo) * area.height();
    };

    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    // Grid: every 1…9 × 10^n on the frequency axis (labelled at 1, 2, 5), the y steps.
    const QPen minor(QColor(0xe3, 0xe6, 0xea), d.geo.pt(0.3));
    const QPen major(QColor(0xc4, 0xca, 0xd1), d.geo.pt(0.4));
    p.setFont(tick);
    for (int dec = static_cast<int>(std::floor(xr.lo)); dec <= static_cast<int>(std::ceil(xr.hi));
         ++dec) {
        for (int m = 1; m <= 9; ++m) {
            const double hz = m * std::pow(10.0, dec);
            const double l = std::log10(hz);
            if (l < xr.lo || l > xr.hi) {
                continue;
            }
            const double x = px(hz);
            const bool labelled = m == 1 || m == 2 || m == 5;
            p.setPen(m == 1 ? major : minor);
            p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
            p.setPen(QPen(ink::text, d.geo.pt(0.5)));
            p.drawLine(QPointF(x, area.bottom()),
                       QPointF(x, area.bottom() - d.geo.mm(m == 1 ? 1.2 : 0.7)));
            if (labelled) {
                const QString label = number_text(hz);
                const double w = ts.metrics(tick).horizontalAdvance(label);
                p.setPen(ink::text);
                p.drawText(
                    QPointF(x - w / 2.0, area.bottom() + d.geo.mm(1.2) + ts.metrics(tick).ascent()),
                    label);
            }
        }
    }
    const int ydec = step_decimals(ystep);
    for (double v = yr.lo; v <= yr.hi + ystep * 1e-6; v += ystep) {
        const double y = py(v);
        p.setPen(major);
        p.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
        p.setPen(QPen(ink::text, d.geo.pt(0.5)));
        p.drawLine(QPointF(area.left(), y), QPointF(area.left() + d.geo.mm(1.2), y));
        const QString label = fixed(v, ydec);
        const double w = ts.metrics(tick).horizontalAdvance(label);
        p.drawText(QPointF(area.left() - d.geo.mm(1.2) - w, y + ts.metrics(tick).ascent() * 0.35),
                   label);
    }
    p.setPen(QPen(ink::text, d.geo.pt(0.6)));
    p.setBrush(Qt::NoBrush);
    p.drawRect(area);

    // Axis labels: the frequency below, the quantity along the left edge.
    const QFont& lf = f.small;
    const double xw = ts.rich_width(plot.x_label, lf);
    p.setPen(ink::text);
    draw_rich(p, ts,
              QPointF(area.center().x() - xw / 2.0, area.bottom() + d.geo.mm(2.0) + lh * 1.9),
              plot.x_label, lf);
    p.save();
    p.translate(outer.left() + ts.metrics(lf).ascent(), area.center().y());
    p.rotate(-90.0);
    draw_rich(p, ts, QPointF(-ts.rich_width(plot.y_label, lf) / 2.0, 0.0), plot.y_label, lf);
    p.restore();

    // Series, clipped to the plot area: lines, error bars, markers.
    p.save();
    p.setClipRect(area);
    const double r = d.geo.mm(0.75);
    const double cap = d.geo.mm(0.8);
    for (std::size_t s = 0; s < plot.series.size(); ++s) {
        const Series& ser = plot.series[s];
        const double shift = std::pow(10.0, (static_cast<double>(s) - 1.0) * plot.stagger_decades);
        QPainterPath line;
        for (std::size_t i = 0; i < ser.x.size(); ++i) {
            const QPointF c(px(ser.x[i] * shift), py(ser.y[i]));
            i == 0 ? line.moveTo(c) : line.lineTo(c);
        }
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(ser.color, d.geo.pt(0.6)));
        p.drawPath(line);
        p.setPen(QPen(ser.color, d.geo.pt(0.7), Qt::SolidLine, Qt::FlatCap));
        for (std::size_t i = 0; i < ser.x.size() && i < ser.err.size(); ++i) {
            const double x = px(ser.x[i] * shift);
            const double y0 = py(ser.y[i] - ser.err[i]);
            const double y1 = py(ser.y[i] + ser.err[i]);
            p.drawLine(QPointF(x, y0), QPointF(x, y1));
            p.drawLine(QPointF(x - cap, y0), QPointF(x + cap, y0));
            p.drawLine(QPointF(x - cap, y1), QPointF(x + cap, y1));
        }
        p.setPen(QPen(ser.color.darker(130), d.geo.pt(0.4)));
        p.setBrush(ser.color);
        for (std::size_t i = 0; i < ser.x.size(); ++i) {
            marker(p, QPointF(px(ser.x[i] * shift), py(ser.y[i])), r, ser.marker);
        }
    }
    p.restore();

    // Legend above the plot area, right-aligned.
    double x = area.right();
    const double ly = area.top() - d.geo.mm(2.4);
    for (auto it = plot.series.rbegin(); it != plot.series.rend(); ++it) {
        const double w = ts.rich_width(it->name, tick);
        x -= w;
        p.setPen(ink::text);
        draw_rich(p, ts, QPointF(x, ly + ts.metrics(tick).ascent() * 0.35), it->name, tick);
        x -= d.geo.mm(2.0);
        p.setPen(QPen(it->color, d.geo.pt(0.6)));
        p.drawLine(QPointF(x - d.geo.mm(3.5), ly), QPointF(x + d.geo.mm(1.0), ly));
        p.setPen(QPen(it->color.darker(130), d.geo.pt(0.4)));
        p.setBrush(it->color);
        marker(p, QPointF(x - d.geo.mm(1.25), ly), r, it->marker);
        x -= d.geo.mm(9.0);
    }
    p.restore();
}

} // namespace

void add_plot(Doc& d, const Plot& plot, double height_mm, const QString& caption) {
    const double h = d.geo.mm(height_mm);
    const auto caption_lines = d.ts.wrap(caption, d.fonts.small, d.flow.width());
    const double ch = static_cast<double>(caption_lines.size()) * d.ts.line_height(d.fonts.small);
    d.flow.keep(h + ch);
    const double top = d.flow.take(h);
    const QRectF rect(d.flow.left(), top, d.flow.width(), h);
    d.flow.paint([plot, rect, &d](QPainter& p) { draw_plot(p, d, rect, plot); });
    add_paragraph(d, caption, d.fonts.small, 0.0, ink::muted);
}

// --- QR code ---------------------------------------------------------------------------------

Result<QrCode> encode_qr(const std::string& payload) {
    errno = 0;
    std::unique_ptr<QRcode, decltype(&QRcode_free)> code(
        QRcode_encodeString(payload.c_str(), 0, QR_ECLEVEL_M, QR_MODE_8, 1), &QRcode_free);
    if (!code) {
        const int err = errno;
        return make_error("the QR code of the certificate could not be encoded (" +
                          std::string(err == ERANGE
                                          ? "the payload of " + std::to_string(payload.size()) +
                                                " bytes is too long for a QR code"
                                          : std::strerror(err)) +
                          "); shorten the certificate number");
    }
    QrCode qr;
    qr.size = code->width;
    const auto n = static_cast<std::size_t>(qr.size);
    qr.dark.resize(n * n);
    for (std::size_t i = 0; i < n * n; ++i) {
        qr.dark[i] = (code->data[i] & 1U) != 0; // bit 0: dark module (qrencode.h)
    }
    return qr;
}

void paint_qr(QPainter& p, const QRectF& square, const QrCode& qr) {
    const double m = square.width() / (qr.size + 8);
    const auto n = static_cast<std::size_t>(qr.size);
    // One path of horizontal runs, filled once: no seams between modules in any viewer.
    QPainterPath path;
    path.setFillRule(Qt::WindingFill);
    for (std::size_t y = 0; y < n; ++y) {
        std::size_t x = 0;
        while (x < n) {
            if (!qr.dark[y * n + x]) {
                ++x;
                continue;
            }
            const std::size_t start = x;
            while (x < n && qr.dark[y * n + x]) {
                ++x;
            }
            path.addRect(QRectF(square.left() + (4.0 + static_cast<double>(start)) * m,
                                square.top() + (4.0 + static_cast<double>(y)) * m,
                                static_cast<double>(x - start) * m, m));
        }
    }
    p.save();
    p.setRenderHint(QPainter::Antialiasing, false);
    p.fillPath(path, Qt::black);
    p.restore();
}

} // namespace triaxcal::report::pdf
