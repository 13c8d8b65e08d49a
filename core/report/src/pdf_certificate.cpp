// The PDF certificate (pdf_certificate.hpp): checks that every value can be printed, lays the
// sections out (pdf_layout.hpp) to know the number of pages, then paints each page with its
// header ("Page x of y"), footer and the draft watermark, and fixes the creation date.
//
// Reproducibility: Qt 6.4's QPdfWriter has no API for the creation date; it stamps the current
// UTC time in the information dictionary as "/CreationDate (D:YYYYMMDDHHmmSSZ)" and writes no
// XMP metadata, document ID or other time-dependent bytes. The dictionary is uncompressed and
// comes before every stream, so the fourteen digits are replaced in place (same length: the
// cross-reference offsets stay right). With that, the same content and options give the same
// bytes within one process. Across processes the embedded fonts are written in the order of a
// QHash inside QPdfEngine, which is seeded per process: the bytes are the same only when the
// program fixes the seed (QT_HASH_SEED=0, or QHashSeed::setDeterministicGlobalSeed() before
// any hash is made); the pages, text and metadata are the same either way.
#include "pdf_layout.hpp"

#include <triaxcal/report/pdf_certificate.hpp>

#include <QBuffer>
#include <QDateTime>
#include <QGuiApplication>
#include <QLoggingCategory>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QPen>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace triaxcal::report {

namespace {

Q_LOGGING_CATEGORY(lc_pdf, "triaxcal.report.pdf")

constexpr int resolution_dpi = 1200;

using pdf::Doc;
using pdf::qs;
namespace ink = pdf::ink;

void paint_header(QPainter& p, const Doc& d, const CertificateContent& c, std::size_t page,
                  std::size_t pages) {
    const QRectF& h = d.geo.header;
    const pdf::Fonts& f = d.fonts;
    auto left = [&](const QFont& font, const QColor& color, double top, const QString& text) {
        p.setFont(font);
        p.setPen(color);
        p.drawText(QPointF(h.left(), top + d.ts.metrics(font).ascent()), text);
        return top + d.ts.line_height(font);
    };
    auto right = [&](const QFont& font, const QColor& color, double top, const QString& text) {
        p.setFont(font);
        p.setPen(color);
        const double w = d.ts.metrics(font).horizontalAdvance(text);
        p.drawText(QPointF(h.right() - w, top + d.ts.metrics(font).ascent()), text);
        return top + d.ts.line_height(font);
    };
    const QString title = qs(c.title);
    const QString number = QStringLiteral("Certificate number ") + qs(c.number);
    const QString page_of =
        QStringLiteral("Page %1 of %2").arg(page + 1).arg(static_cast<qulonglong>(pages));
    const double right_w = std::max({d.ts.metrics(f.header_title).horizontalAdvance(title),
                                     d.ts.metrics(f.body).horizontalAdvance(number),
                                     d.ts.metrics(f.body).horizontalAdvance(page_of)});
    // The laboratory on the left wraps before it runs into the identification on the right.
    const double left_w = std::max(h.width() - right_w - d.geo.mm(6.0), h.width() * 0.4);
    auto lab = d.ts.wrap(qs(c.laboratory.name), f.header_lab, left_w);
    if (lab.size() > 2) {
        // Two lines at most in the header; the full name is on the first page.
        QStringList rest;
        for (std::size_t i = 1; i < lab.size(); ++i) {
            rest << lab[i];
        }
        lab = {lab[0], d.ts.metrics(f.header_lab)
                           .elidedText(rest.join(QLatin1Char(' ')), Qt::ElideRight, left_w)};
    }
    double y = h.top();
    for (const QString& line : lab) {
        y = left(f.header_lab, ink::accent, y, line);
    }
    if (!c.laboratory.accreditation.empty()) {
        y = left(f.small_bold, ink::text, y,
                 QStringLiteral("Accredited calibration laboratory · ") +
                     qs(c.laboratory.accreditation));
    }
    const auto address = d.ts.wrap(qs(c.laboratory.address), f.small, left_w);
    if (!address.empty()) {
        left(f.small, ink::muted, y, address.front());
    }

    double r = h.top();
    r = right(f.header_title, ink::accent, r, title);
    r = right(f.body, ink::text, r, number);
    right(f.body, ink::text, r, page_of);

    p.setPen(QPen(ink::accent, d.geo.pt(1.0)));
    p.drawLine(QPointF(h.left(), h.bottom()), QPointF(h.right(), h.bottom()));
}

void paint_footer(QPainter& p, const Doc& d) {
    const QRectF& r = d.geo.footer;
    p.setPen(QPen(ink::rule, d.geo.pt(0.5)));
    p.drawLine(QPointF(r.left(), r.top()), QPointF(r.right(), r.top()));
    p.setFont(d.fonts.small);
    p.setPen(ink::muted);
    const auto lines =
        d.ts.wrap(QStringLiteral("This certificate may not be reproduced other than in full "
                                 "except with the written approval of the issuing laboratory."),
                  d.fonts.small, r.width());
    double y = r.top() + d.geo.mm(1.2) + d.ts.metrics(d.fonts.small).ascent();
    for (const QString& line : lines) {
        p.drawText(QPointF(r.left(), y), line);
        y += d.ts.line_height(d.fonts.small);
    }
}

void paint_watermark(QPainter& p, const Doc& d, const QString& text) {
    const QRectF& page = d.geo.page;
    const double angle = std::atan2(page.height(), page.width()) * 180.0 / std::numbers::pi;
    QFont f = d.fonts.title;
    const double natural = d.ts.metrics(f).horizontalAdvance(text);
    const double diagonal = std::hypot(page.width(), page.height());
    // Sized to run across about three quarters of the diagonal, whatever its length.
    f.setPointSizeF(std::clamp(f.pointSizeF() * diagonal * 0.72 / natural, 12.0, 96.0));
    const double w = d.ts.metrics(f).horizontalAdvance(text);
    p.save();
    p.translate(page.center());
    p.rotate(-angle);
    p.setFont(f);
    // Over the content, translucent: it cannot hide behind a shaded table, nor hide the text.
    p.setPen(QColor(0x80, 0x80, 0x80, 0x48));
    p.drawText(QPointF(-w / 2.0, d.ts.metrics(f).ascent() * 0.35), text);
    p.restore();
}

/// The creation date to stamp: the option, else the date of issue; nothing for a draft with
/// neither (Qt's current time stays).
Result<std::optional<QDateTime>> creation_time(const CertificateContent& c,
                                               const PdfOptions& options) {
    if (!options.creation_time_utc.empty()) {
        const QString s = qs(options.creation_time_utc);
        QDateTime t = QDateTime::fromString(s, Qt::ISODate);
        if (!t.isValid()) {
            const QDate day = QDate::fromString(s, Qt::ISODate);
            t = day.isValid() ? QDateTime(day, QTime(0, 0), Qt::UTC) : QDateTime();
        }
        if (!t.isValid()) {
            return make_error("the PDF creation time \"" + options.creation_time_utc +
                              "\" is not an ISO 8601 UTC time; write it like "
                              "2026-12-18T10:00:00Z");
        }
        return std::optional<QDateTime>(t.toUTC());
    }
    if (!c.issued_on.empty()) {
        const QDate day = QDate::fromString(qs(c.issued_on), Qt::ISODate);
        if (!day.isValid()) {
            return make_error("the date of issue \"" + c.issued_on +
                              "\" is not a date; write it as YYYY-MM-DD");
        }
        return std::optional<QDateTime>(QDateTime(day, QTime(0, 0), Qt::UTC));
    }
    return std::optional<QDateTime>();
}

/// Overwrites the digits of "/CreationDate (D:…Z)" that QPdfWriter stamped.
void fix_creation_date(QByteArray& pdf, const QDateTime& utc) {
    const QByteArray key = "/CreationDate (D:";
    const qsizetype at = pdf.indexOf(key);
    const qsizetype digits = at + key.size();
    bool expected = at >= 0 && digits + 16 <= pdf.size() && pdf.mid(digits + 14, 2) == "Z)";
    for (qsizetype i = digits; expected && i < digits + 14; ++i) {
        expected = pdf[i] >= '0' && pdf[i] <= '9';
    }
    const QByteArray stamp = utc.toString(QStringLiteral("yyyyMMddHHmmss")).toLatin1();
    if (!expected || stamp.size() != 14) {
        // Another Qt writes the date differently: the certificate is still right, only its
        // bytes then depend on when it was rendered.
        qCWarning(lc_pdf) << "the PDF's creation date could not be fixed: QPdfWriter's "
                             "information dictionary has an unexpected form";
        return;
    }
    pdf.replace(digits, 14, stamp);
}

std::string who(const CertificateContent& c) {
    return c.number.empty() ? std::string("the certificate") : "certificate " + c.number;
}

} // namespace

std::string qr_payload(const CertificateContent& content) {
    return "TriaxCal certificate " + content.number + " sha256:" + content_sha256(content);
}

Result<QByteArray> render_certificate_pdf(const CertificateContent& content,
                                          const PdfOptions& options) {
    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        return make_error("cannot render " + who(content) +
                          ": the PDF needs a QGuiApplication for its fonts; create one before "
                          "rendering (QT_QPA_PLATFORM=offscreen works without a display)");
    }
    if (content.results.empty()) {
        return make_error("cannot render " + who(content) +
                          ": it has no results; evaluate the session before rendering");
    }
    if (auto bad = pdf::find_unprintable(content)) {
        return make_error("cannot render " + who(content) + ": " + *bad +
                          "; correct the evaluation (or the item's data) and render again");
    }
    auto created = creation_time(content, options);
    if (!created) {
        return make_error("cannot render " + who(content) + ": " + created.error().message);
    }
    const std::string payload = qr_payload(content);
    auto qr = pdf::encode_qr(payload);
    if (!qr) {
        return make_error("cannot render " + who(content) + ": " + qr.error().message);
    }

    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setResolution(resolution_dpi);
        // The margins are the layout's own (pdf_layout.cpp): the painter covers the whole sheet.
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                         QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
        writer.setTitle(qs(content.title + " " + content.number));
        writer.setCreator(QStringLiteral("TriaxCal"));

        const pdf::Geometry geo =
            pdf::make_geometry(writer.resolution(), QSizeF(writer.width(), writer.height()));
        Doc d{geo, pdf::make_fonts(), pdf::Typesetter(writer), pdf::Flow(geo)};
        // First pass: lay out, to know the number of pages every header states.
        pdf::add_title(d, content);
        pdf::add_identification(d, content);
        pdf::add_method(d, content);
        pdf::add_results(d, content);
        pdf::add_statements(d, content);
        pdf::add_signatures(d, content, *qr, payload);
        pdf::add_end_mark(d);
        const std::vector<pdf::Page> pages = d.flow.take_pages();

        // Second pass: paint.
        QPainter painter;
        if (!painter.begin(&writer)) {
            return make_error("cannot render " + who(content) +
                              ": the PDF writer could not be started");
        }
        const QString watermark = qs(options.watermark);
        for (std::size_t i = 0; i < pages.size(); ++i) {
            if (i > 0 && !writer.newPage()) {
                return make_error("cannot render " + who(content) + ": page " +
                                  std::to_string(i + 1) + " could not be started");
            }
            painter.setRenderHint(QPainter::Antialiasing, true);
            paint_header(painter, d, content, i, pages.size());
            for (const pdf::Paint& item : pages[i].items) {
                painter.save();
                item(painter);
                painter.restore();
            }
            paint_footer(painter, d);
            if (!watermark.isEmpty()) {
                paint_watermark(painter, d, watermark);
            }
        }
        if (!painter.end()) {
            return make_error("cannot render " + who(content) +
                              ": the PDF writer could not finish the file");
        }
    }
    if (created->has_value()) {
        fix_creation_date(bytes, **created);
    }
    return bytes;
}

} // namespace triaxcal::report
