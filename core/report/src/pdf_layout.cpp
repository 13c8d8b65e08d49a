// The page-layout engine of the PDF certificate (pdf_layout.hpp): geometry, fonts, text
// wrapping with the writer's metrics, the flow of blocks and the tables that break across pages.
#include "pdf_layout.hpp"

#include <QPainter>
#include <QPen>
#include <QTextLayout>
#include <QTextOption>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace triaxcal::report::pdf {

Geometry make_geometry(double dpi, QSizeF page) {
    Geometry g;
    g.dpi = dpi;
    g.page = QRectF(QPointF(0, 0), page);
    const double left = g.mm(20.0);
    const double width = page.width() - 2.0 * left;
    g.header = QRectF(left, g.mm(12.0), width, g.mm(15.5));
    g.body = QRectF(left, g.mm(34.0), width, page.height() - g.mm(34.0) - g.mm(22.0));
    g.footer = QRectF(left, page.height() - g.mm(18.0), width, g.mm(8.0));
    return g;
}

namespace {

QFont font(double points, QFont::Weight weight = QFont::Normal, bool italic = false,
           bool mono = false) {
    QFont f;
    // DejaVu is on every machine the project builds on; the others are fallbacks elsewhere.
    f.setFamilies(mono ? QStringList{QStringLiteral("DejaVu Sans Mono"),
                                     QStringLiteral("Liberation Mono"), QStringLiteral("Courier")}
                       : QStringList{QStringLiteral("DejaVu Sans"),
                                     QStringLiteral("Liberation Sans"), QStringLiteral("Arial")});
    f.setStyleHint(mono ? QFont::Monospace : QFont::SansSerif);
    f.setPointSizeF(points);
    f.setWeight(weight);
    f.setItalic(italic);
    // Unhinted outlines: the metrics then scale exactly with the point size, so the layout
    // measured here is the one the PDF viewer shows.
    f.setHintingPreference(QFont::PreferNoHinting);
    // No ligatures: with them "certificate" is extracted (copied, searched) as "certiﬁcate".
    f.setStyleStrategy(QFont::PreferNoShaping);
    return f;
}

} // namespace

Fonts make_fonts() {
    Fonts f;
    f.body = font(8.8);
    f.bold = font(8.8, QFont::Bold);
    f.italic = font(8.8, QFont::Normal, true);
    f.small = font(7.2);
    f.small_bold = font(7.2, QFont::Bold);
    f.table = font(7.8);
    f.table_bold = font(7.8, QFont::Bold);
    f.title = font(20.0, QFont::Bold);
    f.subtitle = font(11.5);
    f.heading = font(10.2, QFont::Bold);
    f.header_lab = font(9.6, QFont::Bold);
    f.header_title = font(9.6, QFont::Bold);
    f.mono = font(5.2, QFont::Normal, false, true);
    return f;
}

// --- text ------------------------------------------------------------------------------------

std::vector<QString> Typesetter::wrap(const QString& text, const QFont& font, double width) const {
    std::vector<QString> lines;
    for (const QString& para : text.split(QLatin1Char('\n'))) {
        if (para.isEmpty()) {
            lines.emplace_back();
            continue;
        }
        QTextLayout layout(para, font, device_);
        QTextOption option;
        option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
        layout.setTextOption(option);
        layout.beginLayout();
        for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
            line.setLineWidth(width);
            lines.push_back(para.mid(line.textStart(), line.textLength()).trimmed());
        }
        layout.endLayout();
    }
    return lines;
}

namespace {

struct Run {
    QString text;
    bool sub = false;
};

// "S_{xy}/S_{xx}" → S, xy (sub), /S, xx (sub).
std::vector<Run> parse_rich(const QString& markup) {
    std::vector<Run> runs;
    qsizetype i = 0;
    while (i < markup.size()) {
        const qsizetype open = markup.indexOf(QStringLiteral("_{"), i);
        if (open < 0) {
            runs.push_back({markup.mid(i), false});
            break;
        }
        const qsizetype close = markup.indexOf(QLatin1Char('}'), open);
        if (close < 0) {
            runs.push_back({markup.mid(i), false});
            break;
        }
        if (open > i) {
            runs.push_back({markup.mid(i, open - i), false});
        }
        runs.push_back({markup.mid(open + 2, close - open - 2), true});
        i = close + 1;
    }
    return runs;
}

QFont sub_font(const QFont& f) {
    QFont s = f;
    s.setPointSizeF(f.pointSizeF() * 0.72);
    return s;
}

} // namespace

double Typesetter::rich_width(const QString& markup, const QFont& font) const {
    double w = 0.0;
    const QFont sub = sub_font(font);
    for (const Run& r : parse_rich(markup)) {
        w += metrics(r.sub ? sub : font).horizontalAdvance(r.text);
    }
    return w;
}

void draw_rich(QPainter& p, const Typesetter& ts, QPointF baseline, const QString& markup,
               const QFont& font) {
    const QFont sub = sub_font(font);
    const double drop = ts.metrics(font).ascent() * 0.22;
    double x = baseline.x();
    for (const Run& r : parse_rich(markup)) {
        const QFont& f = r.sub ? sub : font;
        p.setFont(f);
        p.drawText(QPointF(x, baseline.y() + (r.sub ? drop : 0.0)), r.text);
        x += ts.metrics(f).horizontalAdvance(r.text);
    }
}

// --- flow ------------------------------------------------------------------------------------

Flow::Flow(const Geometry& geometry) : geo_(geometry), y_(geometry.body.top()) {
    pages_.emplace_back();
}

void Flow::new_page() {
    pages_.emplace_back();
    y_ = geo_.body.top();
}

double Flow::take(double height) {
    if (height > remaining() && !at_page_top()) {
        new_page();
    }
    const double top = y_;
    y_ += height;
    return top;
}

void Flow::skip(double height) {
    if (!at_page_top()) {
        y_ = std::min(y_ + height, geo_.body.bottom());
    }
}

void Flow::keep(double height) {
    if (height > remaining() && !at_page_top()) {
        new_page();
    }
}

// --- blocks ----------------------------------------------------------------------------------

namespace {

void paint_line(Doc& d, double x, double top, const QString& text, const QFont& f,
                const QColor& color) {
    const double baseline = top + d.ts.metrics(f).ascent();
    d.flow.paint([=](QPainter& p) {
        p.setFont(f);
        p.setPen(color);
        p.drawText(QPointF(x, baseline), text);
    });
}

} // namespace

void add_heading(Doc& d, const QString& text) {
    const QFont& f = d.fonts.heading;
    const QString numbered = QString::number(++d.section) + QStringLiteral("   ") + text;
    const double lh = d.ts.line_height(f);
    const double h = lh + d.geo.mm(2.2);
    d.flow.skip(d.geo.mm(4.0));
    // A heading never ends a page: it needs room for some of what it introduces.
    d.flow.keep(h + d.geo.mm(16.0));
    const double top = d.flow.take(h);
    paint_line(d, d.flow.left(), top, numbered, f, ink::accent);
    const double rule_y = top + lh + d.geo.mm(0.6);
    const double x0 = d.flow.left();
    const double x1 = x0 + d.flow.width();
    const double pen = d.geo.pt(0.5);
    d.flow.paint([=](QPainter& p) {
        p.setPen(QPen(ink::rule, pen));
        p.drawLine(QPointF(x0, rule_y), QPointF(x1, rule_y));
    });
}

void add_paragraph(Doc& d, const QString& text, const QFont& font, double indent,
                   const QColor& color, double width) {
    const double lh = d.ts.line_height(font);
    const double w = width > 0.0 ? width : d.flow.width() - indent;
    for (const QString& line : d.ts.wrap(text, font, w)) {
        const double top = d.flow.take(lh);
        paint_line(d, d.flow.left() + indent, top, line, font, color);
    }
    d.flow.skip(d.geo.mm(1.6));
}

void add_field(Doc& d, const QString& label, const QString& value) {
    if (value.trimmed().isEmpty()) {
        return;
    }
    const double label_w = d.geo.mm(47.0);
    const QFont& lf = d.fonts.body;
    const QFont& vf = d.fonts.body;
    const double lh = d.ts.line_height(vf);
    const auto labels = d.ts.wrap(label, lf, label_w - d.geo.mm(3.0));
    const auto values = d.ts.wrap(value, vf, d.flow.width() - label_w);
    const double h = static_cast<double>(std::max(labels.size(), values.size())) * lh;
    const double top = d.flow.take(h + d.geo.mm(1.1));
    for (std::size_t i = 0; i < labels.size(); ++i) {
        paint_line(d, d.flow.left(), top + static_cast<double>(i) * lh, labels[i], lf, ink::muted);
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
        paint_line(d, d.flow.left() + label_w, top + static_cast<double>(i) * lh, values[i], vf,
                   ink::text);
    }
}

void add_list(Doc& d, const std::vector<QString>& items) {
    const QFont& f = d.fonts.body;
    const double lh = d.ts.line_height(f);
    const double indent = d.geo.mm(5.0);
    for (const QString& item : items) {
        const auto lines = d.ts.wrap(item, f, d.flow.width() - indent);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const double top = d.flow.take(lh);
            if (i == 0) {
                paint_line(d, d.flow.left() + d.geo.mm(1.0), top, QStringLiteral("–"), f,
                           ink::text);
            }
            paint_line(d, d.flow.left() + indent, top, lines[i], f, ink::text);
        }
        d.flow.skip(d.geo.mm(0.8));
    }
    d.flow.skip(d.geo.mm(1.0));
}

// --- tables ----------------------------------------------------------------------------------

namespace {

struct PlacedCell {
    double x = 0.0;
    double w = 0.0;
    std::vector<QString> lines;
    bool rich = false;
    Qt::Alignment align;
};

struct PlacedRow {
    std::vector<PlacedCell> cells;
    double height = 0.0;
};

PlacedRow place_row(const Doc& d, const std::vector<Cell>& cells, const std::vector<double>& col_x,
                    const std::vector<double>& col_w, const QFont& f) {
    const double pad_x = d.geo.mm(1.2);
    const double pad_y = d.geo.mm(0.9);
    const double lh = d.ts.line_height(f);
    PlacedRow row;
    std::size_t col = 0;
    std::size_t most_lines = 1;
    for (const Cell& c : cells) {
        if (col >= col_x.size()) {
            break; // a row with more cells than columns: the extra ones are not drawn
        }
        const std::size_t span =
            std::clamp<std::size_t>(static_cast<std::size_t>(c.span), 1, col_x.size() - col);
        PlacedCell pc;
        pc.x = col_x[col] + pad_x;
        pc.w = std::accumulate(col_w.begin() + static_cast<std::ptrdiff_t>(col),
                               col_w.begin() + static_cast<std::ptrdiff_t>(col + span), 0.0) -
               2.0 * pad_x;
        pc.align = c.align;
        pc.rich = c.text.contains(QStringLiteral("_{"));
        for (const QString& part : c.text.split(QLatin1Char('\n'))) {
            if (pc.rich) {
                pc.lines.push_back(part);
            } else {
                for (QString& l : d.ts.wrap(part, f, pc.w)) {
                    pc.lines.push_back(std::move(l));
                }
            }
        }
        most_lines = std::max(most_lines, pc.lines.size());
        row.cells.push_back(std::move(pc));
        col += span;
    }
    row.height = static_cast<double>(most_lines) * lh + 2.0 * pad_y;
    return row;
}

void paint_row(Doc& d, const PlacedRow& row, double top, const QFont& f, bool shaded, double x0,
               double x1) {
    const double pad_y = d.geo.mm(0.9);
    const double lh = d.ts.line_height(f);
    const double ascent = d.ts.metrics(f).ascent();
    const Typesetter ts = d.ts;
    d.flow.paint([=](QPainter& p) {
        if (shaded) {
            p.fillRect(QRectF(x0, top, x1 - x0, row.height), ink::shade);
        }
        p.setPen(ink::text);
        for (const PlacedCell& c : row.cells) {
            for (std::size_t i = 0; i < c.lines.size(); ++i) {
                const QString& line = c.lines[i];
                const double w =
                    c.rich ? ts.rich_width(line, f) : ts.metrics(f).horizontalAdvance(line);
                double x = c.x;
                if (c.align & Qt::AlignHCenter) {
                    x = c.x + (c.w - w) / 2.0;
                } else if (c.align & Qt::AlignRight) {
                    x = c.x + c.w - w;
                }
                const QPointF base(x, top + pad_y + ascent + static_cast<double>(i) * lh);
                if (c.rich) {
                    draw_rich(p, ts, base, line, f);
                } else {
                    p.setFont(f);
                    p.drawText(base, line);
                }
            }
        }
    });
}

void paint_rule(Doc& d, double y, double x0, double x1, double width_pt, const QColor& color) {
    const double w = d.geo.pt(width_pt);
    d.flow.paint([=](QPainter& p) {
        p.setPen(QPen(color, w, Qt::SolidLine, Qt::FlatCap));
        p.drawLine(QPointF(x0, y), QPointF(x1, y));
    });
}

} // namespace

void add_table(Doc& d, const Table& t) {
    const double x0 = d.flow.left() + t.indent;
    const double total = t.width > 0.0 ? t.width : d.flow.width() - t.indent;
    const double sum = std::accumulate(t.widths.begin(), t.widths.end(), 0.0);
    std::vector<double> col_x;
    std::vector<double> col_w;
    double x = x0;
    for (double w : t.widths) {
        col_x.push_back(x);
        col_w.push_back(w / sum * total);
        x += col_w.back();
    }
    const double x1 = x0 + total;

    std::vector<PlacedRow> header;
    double header_h = 0.0;
    for (const auto& cells : t.header) {
        header.push_back(place_row(d, cells, col_x, col_w, d.fonts.table_bold));
        header_h += header.back().height;
    }
    std::vector<PlacedRow> rows;
    for (const auto& cells : t.rows) {
        rows.push_back(place_row(d, cells, col_x, col_w, d.fonts.table));
    }

    const double continued_h = d.ts.line_height(d.fonts.small);
    auto emit_header = [&](bool continued) {
        if (continued) {
            const double top = d.flow.take(continued_h);
            paint_line(d, x0, top, QStringLiteral("(continued)"), d.fonts.small, ink::muted);
        }
        const double top = d.flow.y();
        paint_rule(d, top, x0, x1, 0.9, ink::accent);
        for (const PlacedRow& r : header) {
            paint_row(d, r, d.flow.take(r.height), d.fonts.table_bold, true, x0, x1);
        }
        paint_rule(d, d.flow.y(), x0, x1, 0.5, ink::accent);
    };

    const QFont& cf = d.fonts.body;
    const auto caption =
        t.caption.isEmpty() ? std::vector<QString>{} : d.ts.wrap(t.caption, cf, total);
    const double caption_h = static_cast<double>(caption.size()) * d.ts.line_height(cf);
    double first = caption_h + d.geo.mm(1.0) + header_h;
    for (std::size_t i = 0; i < rows.size() && i < static_cast<std::size_t>(t.keep_rows); ++i) {
        first += rows[i].height;
    }
    d.flow.keep(first);
    for (const QString& line : caption) {
        paint_line(d, x0, d.flow.take(d.ts.line_height(cf)), line, cf, ink::text);
    }
    if (!caption.empty()) {
        d.flow.take(d.geo.mm(1.0));
    }
    emit_header(false);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].height > d.flow.remaining()) {
            paint_rule(d, d.flow.y(), x0, x1, 0.9, ink::accent);
            d.flow.new_page();
            emit_header(true);
        }
        const double top = d.flow.take(rows[i].height);
        paint_row(d, rows[i], top, d.fonts.table, false, x0, x1);
        if (i + 1 < rows.size()) {
            paint_rule(d, top + rows[i].height, x0, x1, 0.25, ink::rule);
        }
    }
    paint_rule(d, d.flow.y(), x0, x1, 0.9, ink::accent);
    d.flow.skip(d.geo.mm(3.0));
}

} // namespace triaxcal::report::pdf
