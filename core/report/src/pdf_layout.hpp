// The small page-layout engine behind the PDF certificate (pdf_certificate.cpp): text measured
// with the PDF writer's own font metrics, blocks (headings, paragraphs, labelled fields, tables
// that break across pages with their header repeated) placed top-down on pages, and the number
// formatting of the results (GUM §7.2.6 rounding). Layout is a first pass that records, per page,
// what to paint; painting is a second pass, when the number of pages is known for "Page x of y".
//
// Private to triaxcal_report: not installed, not part of the API.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QColor>
#include <QFont>
#include <QFontMetricsF>
#include <QRectF>
#include <QSizeF>
#include <QString>

#include <functional>
#include <optional>
#include <string>
#include <vector>

class QPainter;
class QPaintDevice;

namespace triaxcal::report {
struct CertificateContent;
}

namespace triaxcal::report::pdf {

/// Page geometry in device units (the writer's dots), origin at the page's top-left corner.
struct Geometry {
    double dpi = 1200.0;
    QRectF page;   ///< the whole sheet
    QRectF header; ///< laboratory, title, number, "Page x of y"
    QRectF body;   ///< where the flow of blocks goes
    QRectF footer; ///< the reproduction note
    double mm(double v) const { return v * dpi / 25.4; }
    double pt(double v) const { return v * dpi / 72.0; }
};

/// Margins of 20 mm left and right; the header and footer inside the top and bottom 20 mm.
Geometry make_geometry(double dpi, QSizeF page);

struct Fonts {
    QFont body, bold, italic, small, small_bold, table, table_bold, title, subtitle, heading,
        header_lab, header_title, mono;
};

Fonts make_fonts();

/// The ink of the certificate: near-black text, a muted accent for rules and headings.
namespace ink {
inline const QColor text{0x1a, 0x1a, 0x1a};
inline const QColor muted{0x55, 0x5b, 0x63};
inline const QColor accent{0x1f, 0x3a, 0x5f};
inline const QColor rule{0x9a, 0xa3, 0xad};
inline const QColor shade{0xec, 0xef, 0xf3};
} // namespace ink

/// Text measured with the paint device's metrics, so that what is laid out is what is drawn.
class Typesetter {
public:
    explicit Typesetter(QPaintDevice& device) : device_(&device) {}

    QFontMetricsF metrics(const QFont& font) const { return QFontMetricsF(font, device_); }
    double line_height(const QFont& font) const { return metrics(font).lineSpacing(); }
    /// Word-wrapped lines (explicit '\n' kept); a word longer than `width` is broken.
    std::vector<QString> wrap(const QString& text, const QFont& font, double width) const;
    /// Width of a line with subscripts written "S_{xy}".
    double rich_width(const QString& markup, const QFont& font) const;
    QPaintDevice& device() const { return *device_; }

private:
    QPaintDevice* device_;
};

/// Draws a line with subscripts ("S_{xy}") with its baseline at `baseline`.
void draw_rich(QPainter& p, const Typesetter& ts, QPointF baseline, const QString& markup,
               const QFont& font);

using Paint = std::function<void(QPainter&)>;

struct Page {
    std::vector<Paint> items;
};

/// Places blocks top-down in the body area, starting a new page when one does not fit.
class Flow {
public:
    explicit Flow(const Geometry& geometry);

    double left() const { return geo_.body.left(); }
    double width() const { return geo_.body.width(); }
    double y() const { return y_; }
    double remaining() const { return geo_.body.bottom() - y_; }
    bool at_page_top() const { return y_ <= geo_.body.top(); }

    void new_page();
    /// Reserves `height` (on a new page when it does not fit here); returns its top.
    double take(double height);
    /// Vertical space, dropped at the top of a page.
    void skip(double height);
    /// Starts a new page unless `height` fits below (keeps a heading with what follows).
    void keep(double height);
    void paint(Paint item) { pages_.back().items.push_back(std::move(item)); }

    std::vector<Page> take_pages() { return std::move(pages_); }
    std::size_t page_count() const { return pages_.size(); }

private:
    Geometry geo_;
    double y_;
    std::vector<Page> pages_;
};

/// Everything a block needs to lay itself out.
struct Doc {
    Geometry geo;
    Fonts fonts;
    Typesetter ts;
    Flow flow;
    int section = 0; ///< the number of the last numbered heading
};

// --- blocks ------------------------------------------------------------------------------------

/// A numbered section heading ("3  Calibrated item"), kept with what follows it.
void add_heading(Doc& d, const QString& text);
/// Wrapped text between `indent` and `indent + width` (0: to the right edge of the body).
void add_paragraph(Doc& d, const QString& text, const QFont& font, double indent = 0.0,
                   const QColor& color = ink::text, double width = 0.0);
/// A label in a fixed column and its value beside it, wrapped; nothing when the value is empty.
void add_field(Doc& d, const QString& label, const QString& value);
/// Bulleted lines.
void add_list(Doc& d, const std::vector<QString>& items);

struct Cell {
    QString text; ///< '\n' separates lines; "S_{xy}" marks a subscript (header cells)
    Qt::Alignment align = Qt::AlignHCenter;
    int span = 1;
};

struct Table {
    QString caption; ///< the sentence introducing the table, kept on the page it starts on
    std::vector<double> widths; ///< relative column widths, scaled to the body's width
    std::vector<std::vector<Cell>> header;
    std::vector<std::vector<Cell>> rows;
    double indent = 0.0;
    double width = 0.0; ///< 0: to the right edge of the body
    int keep_rows = 2;  ///< rows that must fit with the header on the page the table starts on
};

/// A table that breaks between rows, repeating its header with "(continued)".
void add_table(Doc& d, const Table& t);

// --- graphics ----------------------------------------------------------------------------------

struct Series {
    QString name;
    QColor color;
    int marker = 0;        ///< 0 circle, 1 square, 2 triangle: told apart in grey print too
    std::vector<double> x; ///< frequencies in Hz
    std::vector<double> y;
    std::vector<double> err; ///< half-length of the error bar at each point; empty: none
};

struct Plot {
    QString x_label; ///< may hold subscripts "S_{kk}"
    QString y_label;
    std::vector<Series> series;
    bool y_from_zero = false;
    /// Series i is drawn shifted by (i - 1) × this on the log-frequency axis, in decades, so
    /// that error bars at the same frequency do not hide each other.
    double stagger_decades = 0.0;
};

/// A plot on a log-frequency axis, vector-drawn, with its caption below; kept on one page.
void add_plot(Doc& d, const Plot& plot, double height_mm, const QString& caption);

/// A QR code's modules, row-major, `size` × `size`, true where dark.
struct QrCode {
    int size = 0;
    std::vector<bool> dark;
};

/// Encodes `payload` as 8-bit data at error-correction level M (libqrencode).
Result<QrCode> encode_qr(const std::string& payload);
/// Fills the dark modules as one vector path inside `square`, which includes the quiet zone of
/// four modules on each side.
void paint_qr(QPainter& p, const QRectF& square, const QrCode& qr);

// --- the certificate's sections (pdf_sections.cpp, pdf_results.cpp) ---------------------------

void add_title(Doc& d, const CertificateContent& c);
/// Laboratory, customer, item, place and dates.
void add_identification(Doc& d, const CertificateContent& c);
/// Method and planes, environmental conditions, traceability.
void add_method(Doc& d, const CertificateContent& c);
/// The results tables per frequency with the Monte Carlo notes, and the plots.
void add_results(Doc& d, const CertificateContent& c);
/// Uncertainty, scope, adjustment, conformity, deviations, remarks, the record behind it.
void add_statements(Doc& d, const CertificateContent& c);
/// The signature manifestations and authorisation, with the QR code beside them.
void add_signatures(Doc& d, const CertificateContent& c, const QrCode& qr,
                    const std::string& payload);
void add_end_mark(Doc& d);

// --- formatting ----------------------------------------------------------------------------------

/// A value and its expanded uncertainty rounded per GUM §7.2.6: U to two significant digits,
/// the value to the same decimal place.
struct Rounded {
    QString value;
    QString uncertainty;
    int decimals = 0; ///< decimal places used (negative: rounded to tens, hundreds, …)
};

Rounded round_gum(double value, double uncertainty);
/// `v` with `decimals` places (negative: rounded to a power of ten), a true minus sign, no "-0".
QString fixed(double v, int decimals);
/// The decimal places at which U rounds to two significant digits.
int gum_decimals(double uncertainty);
QString frequency_text(double hz);
/// A plain number with up to six significant digits ("6660", "16384", "12.5").
QString number_text(double v);
/// "LSB/(m/s^2)" as printed: "LSB/(m/s²)".
QString display_unit(const std::string& unit);
QString qs(const std::string& s);

/// The axis of the j-th transverse ratio of axis k (x: y, z; y: x, z; z: x, y).
constexpr std::size_t other_axis(std::size_t k, std::size_t j) {
    return j == 0 ? (k == 0 ? 1 : 0) : (k == 2 ? 1 : 2);
}

/// The first value of `c` that cannot be printed (non-finite, or a U or frequency ≤ 0), named
/// with where it is; nothing when every value is printable.
std::optional<std::string> find_unprintable(const CertificateContent& c);

} // namespace triaxcal::report::pdf
