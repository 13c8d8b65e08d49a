// The sections of the PDF certificate other than the results (pdf_layout.hpp): the items of
// ISO/IEC 17025:2017 §7.8.2.1 and §7.8.4.1 in the order a reader of a calibration certificate
// looks for them, then the signatures with the QR code and the end mark.
#include "pdf_layout.hpp"

#include <triaxcal/report/certificate_content.hpp>

#include <QDateTime>
#include <QPainter>
#include <QPen>

#include <cmath>

namespace triaxcal::report::pdf {

namespace {

QString or_dash(const std::string& s) {
    return s.empty() ? QStringLiteral("—") : qs(s);
}

QString degrees(double v) {
    return number_text(v) + QStringLiteral("°");
}

// "2026-12-16T15:02:11Z" → "2026-12-16 15:02:11" (the column says UTC); anything else as it is.
QString utc_text(const std::string& iso) {
    const QDateTime t = QDateTime::fromString(qs(iso), Qt::ISODate);
    if (!t.isValid()) {
        return qs(iso);
    }
    return t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
}

QString meaning_text(const std::string& meaning) {
    if (meaning == "performed") {
        return QStringLiteral("Performed by");
    }
    if (meaning == "reviewed") {
        return QStringLiteral("Reviewed by");
    }
    if (meaning == "approved") {
        return QStringLiteral("Approved by");
    }
    QString m = qs(meaning);
    if (!m.isEmpty()) {
        m[0] = m[0].toUpper();
    }
    return m;
}

// "about 95 %" from 0.9545; a probability that rounds to 100 % keeps one decimal (99.7 %).
QString coverage_text(double p) {
    const double percent = p * 100.0;
    const QString n = std::round(percent) >= 100.0 ? QString::number(percent, 'f', 1)
                                                   : QString::number(std::round(percent), 'f', 0);
    return QStringLiteral("about ") + n + QChar(0x00a0) + QLatin1Char('%'); // never "95" / "%"
}

} // namespace

void add_title(Doc& d, const CertificateContent& c) {
    const double title_h = d.ts.line_height(d.fonts.title);
    double top = d.flow.take(title_h);
    const double x = d.flow.left();
    const QString title = qs(c.title);
    const double title_base = top + d.ts.metrics(d.fonts.title).ascent();
    const Fonts& f = d.fonts;
    d.flow.paint([=](QPainter& p) {
        p.setFont(f.title);
        p.setPen(ink::accent);
        p.drawText(QPointF(x, title_base), title);
    });
    const double sub_h = d.ts.line_height(f.subtitle);
    top = d.flow.take(sub_h);
    const QString number = QStringLiteral("Certificate number  ") + or_dash(c.number);
    const double sub_base = top + d.ts.metrics(f.subtitle).ascent();
    d.flow.paint([=](QPainter& p) {
        p.setFont(f.subtitle);
        p.setPen(ink::text);
        p.drawText(QPointF(x, sub_base), number);
    });
    d.flow.skip(d.geo.mm(2.0));
    if (!c.supersedes_number.empty()) {
        // The reissue notice is boxed on the first page: whoever holds the old certificate must
        // not miss that it is withdrawn.
        const QString notice = QStringLiteral("This certificate replaces certificate ") +
                               qs(c.supersedes_number) + QStringLiteral(", which is withdrawn: ") +
                               (c.supersedes_reason.empty() ? QStringLiteral("no reason recorded")
                                                            : qs(c.supersedes_reason)) +
                               QStringLiteral(".");
        const double pad = d.geo.mm(2.0);
        const auto lines = d.ts.wrap(notice, f.bold, d.flow.width() - 2.0 * pad);
        const double lh = d.ts.line_height(f.bold);
        const double h = static_cast<double>(lines.size()) * lh + 2.0 * pad;
        const double box_top = d.flow.take(h);
        const double w = d.flow.width();
        const double ascent = d.ts.metrics(f.bold).ascent();
        const double pen = d.geo.pt(0.8);
        d.flow.paint([=](QPainter& p) {
            p.setPen(QPen(ink::accent, pen));
            p.setBrush(ink::shade);
            p.drawRect(QRectF(x, box_top, w, h));
            p.setFont(f.bold);
            p.setPen(ink::text);
            for (std::size_t i = 0; i < lines.size(); ++i) {
                p.drawText(QPointF(x + pad, box_top + pad + ascent + static_cast<double>(i) * lh),
                           lines[i]);
            }
        });
        d.flow.skip(d.geo.mm(2.0));
    }
}

void add_identification(Doc& d, const CertificateContent& c) {
    add_heading(d, QStringLiteral("Calibration laboratory"));
    add_field(d, QStringLiteral("Name"), or_dash(c.laboratory.name));
    add_field(d, QStringLiteral("Address"), qs(c.laboratory.address));
    add_field(d, QStringLiteral("Contact"), qs(c.laboratory.contact));
    add_field(d, QStringLiteral("Accreditation"), qs(c.laboratory.accreditation));

    add_heading(d, QStringLiteral("Customer"));
    add_field(d, QStringLiteral("Name"), or_dash(c.customer.name));
    add_field(d, QStringLiteral("Address"), qs(c.customer.address));
    add_field(d, QStringLiteral("Contact"), qs(c.customer.contact));

    add_heading(d, QStringLiteral("Calibrated item"));
    const Item& it = c.item;
    add_field(d, QStringLiteral("Description"), or_dash(it.description));
    add_field(d, QStringLiteral("Manufacturer"), or_dash(it.manufacturer));
    add_field(d, QStringLiteral("Model"), or_dash(it.model));
    add_field(d, QStringLiteral("Serial number"), or_dash(it.serial));
    if (it.nominal_lsb_per_g > 0.0) {
        add_field(d, QStringLiteral("Nominal scale"),
                  number_text(it.nominal_lsb_per_g) + QStringLiteral(" LSB/g (declared)"));
    }
    if (it.range_g > 0.0) {
        add_field(d, QStringLiteral("Measuring range"),
                  QStringLiteral("±") + number_text(it.range_g) + QStringLiteral(" g"));
    }
    if (it.odr_hz > 0.0) {
        add_field(d, QStringLiteral("Output data rate"),
                  number_text(it.odr_hz) + QStringLiteral(" Hz (nominal)"));
    }
    add_field(d, QStringLiteral("Condition on receipt"), or_dash(it.condition));

    add_heading(d, QStringLiteral("Place and dates"));
    add_field(d, QStringLiteral("Place of calibration"), or_dash(c.place));
    add_field(d, QStringLiteral("Date of receipt"), or_dash(c.received_on));
    const QString when =
        c.calibrated_to.empty() || c.calibrated_to == c.calibrated_from
            ? or_dash(c.calibrated_from)
            : or_dash(c.calibrated_from) + QStringLiteral(" to ") + qs(c.calibrated_to);
    add_field(d, QStringLiteral("Date of calibration"), when);
    add_field(d, QStringLiteral("Date of issue"),
              c.issued_on.empty() ? QStringLiteral("not issued (draft)") : qs(c.issued_on));
}

void add_method(Doc& d, const CertificateContent& c) {
    add_heading(d, QStringLiteral("Calibration method"));
    add_paragraph(d, or_dash(c.method), d.fonts.body);
    add_field(d, QStringLiteral("Correction model"), qs(c.correction_model));
    if (!c.planes.empty()) {
        d.flow.skip(d.geo.mm(1.0));
        Table t;
        t.caption = QStringLiteral("Inclined planes used, each corrected with the spurious "
                                   "motion of its characterisation:");
        t.widths = {14, 14, 24, 48};
        t.header = {{{QStringLiteral("Plane"), Qt::AlignLeft},
                     {QStringLiteral("Tilt"), Qt::AlignRight},
                     {QStringLiteral("Characterised on"), Qt::AlignLeft},
                     {QStringLiteral("Rotations ω of the item on the plane"), Qt::AlignLeft}}};
        for (const PlaneUsed& p : c.planes) {
            QStringList rotations;
            for (double w : p.rotations_deg) {
                rotations << degrees(w);
            }
            t.rows.push_back(
                {{qs(p.code), Qt::AlignLeft},
                 {degrees(p.tilt_deg), Qt::AlignRight},
                 {or_dash(p.characterised_on), Qt::AlignLeft},
                 {rotations.isEmpty() ? QStringLiteral("—") : rotations.join(QStringLiteral(", ")),
                  Qt::AlignLeft}});
        }
        add_table(d, t);
    }

    add_heading(d, QStringLiteral("Environmental conditions"));
    add_field(d, QStringLiteral("Temperature"), or_dash(c.conditions.temperature));
    add_field(d, QStringLiteral("Relative humidity"), qs(c.conditions.humidity));
    add_field(d, QStringLiteral("Air pressure"), qs(c.conditions.pressure));

    add_heading(d, QStringLiteral("Metrological traceability"));
    const Traceability& tr = c.traceability;
    add_field(d, QStringLiteral("Reference standard"), or_dash(tr.reference_description));
    add_field(d, QStringLiteral("Its certificate"), or_dash(tr.certificate_number));
    add_field(d, QStringLiteral("Calibrated by"), or_dash(tr.calibrated_by));
    add_field(d, QStringLiteral("Calibrated on"), or_dash(tr.calibrated_on));
    add_field(d, QStringLiteral("Calibration due"), or_dash(tr.due_on));
    if (!tr.statement.empty()) {
        d.flow.skip(d.geo.mm(1.0));
        add_paragraph(d, qs(tr.statement), d.fonts.body);
    }
}

void add_statements(Doc& d, const CertificateContent& c) {
    add_heading(d, QStringLiteral("Measurement uncertainty"));
    if (!c.uncertainty_statement.empty()) {
        add_paragraph(d, qs(c.uncertainty_statement), d.fonts.body);
    }
    add_paragraph(d,
                  QStringLiteral("The coverage factor k of each result is stated with it; the "
                                 "intervals ± U have a coverage probability of ") +
                      coverage_text(c.coverage_probability) + QStringLiteral("."),
                  d.fonts.body);

    add_heading(d, QStringLiteral("Scope, adjustment and conformity"));
    add_paragraph(d, qs(c.scope_statement), d.fonts.bold);
    add_paragraph(d, qs(c.adjustment), d.fonts.body);
    add_paragraph(d, qs(c.conformity), d.fonts.body);

    add_heading(d, QStringLiteral("Deviations, additions and exclusions"));
    if (c.deviations.empty()) {
        add_paragraph(d, QStringLiteral("None."), d.fonts.body);
    } else {
        std::vector<QString> items;
        for (const std::string& s : c.deviations) {
            items.push_back(qs(s));
        }
        add_list(d, items);
    }
    if (!c.remarks.empty()) {
        add_heading(d, QStringLiteral("Remarks"));
        add_paragraph(d, qs(c.remarks), d.fonts.body);
    }

    add_heading(d, QStringLiteral("Record"));
    add_field(d, QStringLiteral("Calibration session"), or_dash(c.session_uuid));
    add_field(d, QStringLiteral("Result revision"), QString::number(c.result_revision));
    add_field(d, QStringLiteral("Software"), or_dash(c.software));
}

void add_signatures(Doc& d, const CertificateContent& c, const QrCode& qr,
                    const std::string& payload) {
    const double qr_w = d.geo.mm(40.0);
    const double gap = d.geo.mm(6.0);
    const double left_w = d.flow.width() - qr_w - gap;
    const QFont& mono = d.fonts.mono;
    const double mono_lh = d.ts.line_height(mono);
    // The payload below the code, broken where a reader expects: the number, then the hash.
    const std::string hash_prefix = " sha256:";
    const auto cut = payload.rfind(hash_prefix);
    std::vector<QString> payload_lines;
    if (cut == std::string::npos) {
        payload_lines = d.ts.wrap(qs(payload), mono, qr_w);
    } else {
        payload_lines = d.ts.wrap(qs(payload.substr(0, cut)), mono, qr_w);
        payload_lines.push_back(QStringLiteral("sha256:"));
        const std::string hash = payload.substr(cut + hash_prefix.size());
        for (std::size_t i = 0; i < hash.size(); i += 32) {
            payload_lines.push_back(qs(hash.substr(i, 32)));
        }
    }
    const double qr_h = qr_w + static_cast<double>(payload_lines.size()) * mono_lh;
    // The heading, the signatures and the code stay together on one page.
    d.flow.keep(std::max(qr_h, d.geo.mm(48.0)) + d.geo.mm(12.0));
    add_heading(d, QStringLiteral("Signatures and authorisation"));
    const double top = d.flow.y();
    const double qr_x = d.flow.left() + left_w + gap;
    d.flow.paint([=](QPainter& p) {
        paint_qr(p, QRectF(qr_x, top, qr_w, qr_w), qr);
        p.setFont(mono);
        p.setPen(ink::text);
        const double ascent = QFontMetricsF(mono, p.device()).ascent();
        for (std::size_t i = 0; i < payload_lines.size(); ++i) {
            p.drawText(QPointF(qr_x, top + qr_w + ascent + static_cast<double>(i) * mono_lh),
                       payload_lines[i]);
        }
    });

    Table t;
    t.width = left_w;
    t.widths = {21, 27, 19, 33};
    t.keep_rows = 4;
    t.header = {{{QStringLiteral("Signature"), Qt::AlignLeft},
                 {QStringLiteral("Name"), Qt::AlignLeft},
                 {QStringLiteral("Function"), Qt::AlignLeft},
                 {QStringLiteral("Date and time (UTC)"), Qt::AlignLeft}}};
    for (const SignatureManifestation& s : c.signatures) {
        t.rows.push_back({{meaning_text(s.meaning), Qt::AlignLeft},
                          {or_dash(s.signer_name), Qt::AlignLeft},
                          {or_dash(s.signer_role), Qt::AlignLeft},
                          {utc_text(s.signed_at), Qt::AlignLeft}});
    }
    if (t.rows.empty()) {
        t.rows.push_back({{QStringLiteral("Not signed yet"), Qt::AlignLeft, 4}});
    }
    add_table(d, t);
    const QString authorised =
        QStringLiteral("Authorised by ") + or_dash(c.authorised_by) +
        (c.authorised_by_role.empty()
             ? QString()
             : QStringLiteral(" (") + qs(c.authorised_by_role) + QStringLiteral(")"));
    add_paragraph(d, authorised, d.fonts.bold, 0.0, ink::text, left_w);
    add_paragraph(
        d,
        c.issued_by.empty()
            ? QStringLiteral("Not issued yet (draft).")
            : QStringLiteral("Issued by ") + qs(c.issued_by) +
                  (c.issued_on.empty() ? QString() : QStringLiteral(" on ") + qs(c.issued_on)),
        d.fonts.body, 0.0, ink::text, left_w);
    add_paragraph(d,
                  QStringLiteral("The signatures are electronic: each is recorded with the "
                                 "content it signed. The QR code carries the certificate number "
                                 "and the SHA-256 of the certificate's content, printed below it."),
                  d.fonts.small, 0.0, ink::muted, left_w);
    const double bottom = top + qr_h;
    if (d.flow.y() < bottom) {
        d.flow.skip(bottom - d.flow.y());
    }
}

void add_end_mark(Doc& d) {
    const QFont& f = d.fonts.small_bold;
    const double lh = d.ts.line_height(f);
    d.flow.skip(d.geo.mm(5.0));
    const double top = d.flow.take(lh);
    const QString text = QStringLiteral("End of certificate");
    const double w = d.ts.metrics(f).horizontalAdvance(text);
    const double cx = d.flow.left() + d.flow.width() / 2.0;
    const double baseline = top + d.ts.metrics(f).ascent();
    const double mid = top + lh / 2.0;
    const double x0 = d.flow.left();
    const double x1 = d.flow.left() + d.flow.width();
    const double pad = d.geo.mm(3.0);
    const double pen = d.geo.pt(0.5);
    d.flow.paint([=](QPainter& p) {
        p.setPen(QPen(ink::rule, pen));
        p.drawLine(QPointF(x0, mid), QPointF(cx - w / 2.0 - pad, mid));
        p.drawLine(QPointF(cx + w / 2.0 + pad, mid), QPointF(x1, mid));
        p.setFont(f);
        p.setPen(ink::accent);
        p.drawText(QPointF(cx - w / 2.0, baseline), text);
    });
}

} // namespace triaxcal::report::pdf
