// The PDF certificate's signature (ISO 32000-1 §12.8). Signing appends an incremental update
// (§7.5.6) to the PDF as QPdfWriter writes it: a signature dictionary with a zero-filled
// /Contents placeholder, a widget annotation that is also the signature field, the first page
// re-emitted with the widget in /Annots, the catalog re-emitted with /AcroForm, and a new xref
// section whose trailer has /Prev. The original bytes stay untouched, so the file reads as
// before. The /ByteRange then covers everything but the placeholder, and the detached CMS
// signature over those bytes is hex-encoded into it.
//
// Only what such files need is parsed: a classic xref table (with /Prev chains) and direct
// objects; xref and object streams (PDF 1.5) are refused with a message, not misread.
//
// This file assembles the update and runs the checks; the PDF objects, the xref table and the
// page tree are read by pdf_objects.cpp, the CMS signature is made and checked by pdf_cms.cpp.
#include "pdf_cms.hpp"
#include "pdf_objects.hpp"

#include <triaxcal/report/pdf_signature.hpp>

#include <QByteArray>
#include <QByteArrayView>
#include <QDateTime>
#include <QString>
#include <QTimeZone>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace triaxcal::report {

using namespace detail;

namespace {

// 8 KiB of DER: an ECDSA or RSA-4096 signature with its certificate fits with room to spare.
constexpr qsizetype contents_hex_digits = 16384;

// ---- Writing the update -----------------------------------------------------------------------

QByteArray num(long long n) {
    return QByteArray::number(n);
}
QByteArray ref(long long n, int gen) {
    return num(n) + ' ' + num(gen) + " R";
}

// A text string (§7.9.2.2): ASCII as a literal string, anything else as UTF-16BE with its BOM.
QByteArray text_string(const std::string& utf8) {
    bool ascii = true;
    for (const char c : utf8) {
        ascii = ascii && c >= 0x20 && c < 0x7f;
    }
    if (ascii) {
        QByteArray s = "(";
        for (const char c : utf8) {
            if (c == '(' || c == ')' || c == '\\') {
                s += '\\';
            }
            s += c;
        }
        return s + ')';
    }
    QByteArray utf16 = "\xfe\xff";
    for (const QChar q : QString::fromStdString(utf8)) {
        const char16_t u = q.unicode();
        utf16 += static_cast<char>(u >> 8);
        utf16 += static_cast<char>(u & 0xff);
    }
    return '<' + utf16.toHex().toUpper() + '>';
}

// A dictionary re-emitted with its original entries, `key` replaced by `value`.
QByteArray dict_with(const QByteArray& pdf, const Object& dict, const char* key,
                     const QByteArray& value) {
    QByteArray out = "<<\n";
    for (const auto& [k, v] : dict.entries) {
        if (k.text != key) {
            out +=
                pdf.mid(k.begin, k.end - k.begin) + ' ' + pdf.mid(v.begin, v.end - v.begin) + '\n';
        }
    }
    return out + '/' + key + ' ' + value + "\n>>";
}

// "2026-12-18T10:00:00Z" → "D:20261218100000+00'00'" (§7.9.4); empty means now.
Result<QByteArray> pdf_date(const std::string& iso) {
    QDateTime t = iso.empty() ? QDateTime::currentDateTimeUtc()
                              : QDateTime::fromString(QString::fromStdString(iso), Qt::ISODate);
    if (t.isValid() && t.timeSpec() == Qt::LocalTime) {
        t.setTimeSpec(Qt::UTC); // the option is UTC: a time without an offset means UTC
    }
    if (!t.isValid()) {
        return make_error("the signing time \"" + iso +
                          "\" is not an ISO 8601 time; give it like 2026-12-18T10:00:00Z");
    }
    return "(D:" + t.toUTC().toString("yyyyMMddHHmmss").toLatin1() + "+00'00')";
}

// "D:YYYYMMDDHHmmSS+HH'mm'" with the optional parts of §7.9.4 → ISO 8601 UTC; the raw text if
// it is not a date.
std::string iso_date(const QByteArray& d) {
    const QByteArray s = d.startsWith("D:") ? d.mid(2) : d;
    auto field = [&](qsizetype at, qsizetype len, int fallback) {
        bool ok = false;
        const int v = s.mid(at, len).toInt(&ok);
        return s.size() >= at + len && ok ? v : fallback;
    };
    qsizetype digits = 0;
    while (digits < s.size() && digits < 14 && is_digit(s[digits])) {
        ++digits;
    }
    int offset = 0;
    if (digits < s.size() && (s[digits] == '+' || s[digits] == '-')) {
        offset = (field(digits + 1, 2, 0) * 3600 + field(digits + 4, 2, 0) * 60) *
                 (s[digits] == '-' ? -1 : 1);
    }
    const QDate date(field(0, 4, 0), digits >= 6 ? field(4, 2, 1) : 1,
                     digits >= 8 ? field(6, 2, 1) : 1);
    const QTime time(digits >= 10 ? field(8, 2, 0) : 0, digits >= 12 ? field(10, 2, 0) : 0,
                     digits >= 14 ? field(12, 2, 0) : 0);
    const QDateTime t(date, time, QTimeZone(offset));
    return digits >= 4 && t.isValid() ? t.toUTC().toString(Qt::ISODate).toStdString()
                                      : d.toStdString();
}

} // namespace

Result<QByteArray> sign_pdf(const QByteArray& pdf, const LabKey& key,
                            const PdfSignatureOptions& options) {
    if (auto k = check_lab_key(key); !k) {
        return k.error();
    }
    auto date = pdf_date(options.signing_time_utc);
    if (!date) {
        return date.error();
    }
    if (pdf.size() > INT_MAX / 2) {
        return make_error("the PDF is too large to sign (over 1 GiB)");
    }
    auto doc_result = read_document(pdf);
    if (!doc_result) {
        return doc_result.error();
    }
    const Document& doc = **doc_result;
    const Object* root = doc.trailer.get("Root");
    const Object* size = doc.trailer.get("Size");
    if (root == nullptr || root->kind != Kind::reference || size == nullptr || !size->is_int() ||
        size->number < 1 || size->number > max_objects) {
        return pdf_error("the trailer has no /Root reference or no valid /Size");
    }
    auto catalog = doc.load(root->number);
    if (!catalog || catalog->kind != Kind::dict) {
        return catalog ? pdf_error("the catalog is not a dictionary") : catalog.error();
    }
    if (catalog->get("AcroForm") != nullptr) {
        return make_error("the PDF already has a form (/AcroForm), perhaps an earlier signature; "
                          "only a PDF as TriaxCal writes it can be signed");
    }
    auto page = first_page(doc, *catalog);
    if (!page) {
        return page.error();
    }
    QByteArray annots = "[";
    if (const Object* a = page->dict.get("Annots")) {
        auto array = doc.resolve(*a);
        if (!array || array->kind != Kind::array) {
            return array ? pdf_error("the first page's /Annots is not an array") : array.error();
        }
        for (const Object& item : array->items) {
            annots += pdf.mid(item.begin, item.end - item.begin) + ' ';
        }
    }
    long long next = size->number;
    for (const auto& [n, offset] : doc.offsets) {
        next = std::max(next, n + 1);
    }
    const long long sig = next;
    const long long widget = next + 1;

    QByteArray out = pdf;
    if (!out.endsWith('\n') && !out.endsWith('\r')) {
        out += '\n';
    }
    std::map<long long, std::pair<qsizetype, int>> written;
    auto begin_object = [&](long long n, int gen) {
        written[n] = {out.size(), gen};
        out += num(n) + ' ' + num(gen) + " obj\n";
    };
    begin_object(sig, 0);
    out += "<< /Type /Sig /Filter /Adobe.PPKLite /SubFilter /adbe.pkcs7.detached\n/ByteRange ";
    const QByteArray range_placeholder = "[0 0000000000 0000000000 0000000000]";
    const qsizetype range_at = out.size();
    out += range_placeholder + "\n/Contents ";
    const qsizetype contents_at = out.size();
    out += '<' + QByteArray(contents_hex_digits, '0') + ">\n";
    const qsizetype after = out.size() - 1; // just past the closing '>'
    for (const auto& [k, v] :
         {std::pair{"/Name ", &options.signer_name}, std::pair{"/Reason ", &options.reason},
          std::pair{"/Location ", &options.location}}) {
        if (!v->empty()) {
            out += k + text_string(*v) + '\n';
        }
    }
    out += "/M " + *date + "\n>>\nendobj\n";
    begin_object(widget, 0);
    out += "<< /Type /Annot /Subtype /Widget /FT /Sig /Rect [0 0 0 0] /F 132 /T (Signature1)\n/V " +
           ref(sig, 0) + " /P " + ref(page->number, page->generation) + "\n>>\nendobj\n";
    begin_object(page->number, page->generation);
    out += dict_with(pdf, page->dict, "Annots", annots + ref(widget, 0) + ']') + "\nendobj\n";
    begin_object(root->number, root->generation);
    out +=
        dict_with(pdf, *catalog, "AcroForm", "<< /Fields [" + ref(widget, 0) + "] /SigFlags 3 >>") +
        "\nendobj\n";

    const qsizetype xref_at = out.size();
    out += "xref\n";
    for (auto it = written.begin(); it != written.end();) {
        auto run_end = it;
        long long count = 0;
        while (run_end != written.end() && run_end->first == it->first + count) {
            ++run_end;
            ++count;
        }
        out += num(it->first) + ' ' + num(count) + '\n';
        for (; it != run_end; ++it) {
            std::array<char, 24> entry{};
            std::snprintf(entry.data(), entry.size(), "%010lld %05d n \n",
                          static_cast<long long>(it->second.first), it->second.second);
            out += entry.data();
        }
    }
    out += "trailer\n<< /Size " + num(widget + 1) + " /Root " + ref(root->number, root->generation);
    for (const char* copied : {"Info", "ID"}) {
        if (const Object* o = doc.trailer.get(copied)) {
            out += " /" + QByteArray(copied) + ' ' + pdf.mid(o->begin, o->end - o->begin);
        }
    }
    out += " /Prev " + num(doc.startxref) + " >>\nstartxref\n" + num(xref_at) + "\n%%EOF\n";

    QByteArray range = "[0 " + num(contents_at) + ' ' + num(after) + ' ' + num(out.size() - after);
    range += QByteArray(range_placeholder.size() - range.size() - 1, ' ') + ']';
    out.replace(range_at, range.size(), range);
    auto der = cms_sign(out.left(contents_at) + out.mid(after), key);
    if (!der) {
        return der.error();
    }
    const QByteArray hex = der->toHex().toUpper();
    if (hex.size() > contents_hex_digits) {
        return make_error("the signature (" + std::to_string(der->size()) +
                          " bytes) does not fit the space reserved in the PDF; use a laboratory "
                          "certificate with a smaller key");
    }
    out.replace(contents_at + 1, hex.size(), hex);
    return out;
}

// ---- Verification ----------------------------------------------------------------------------

namespace {

// The dictionary around `at`, for its /M; nullopt if there is none that parses.
std::optional<Object> dictionary_around(const QByteArray& pdf, qsizetype at) {
    for (qsizetype obj = pdf.lastIndexOf(" obj", at); obj > 0;
         obj = pdf.lastIndexOf(" obj", obj - 1)) {
        // Back over "num gen" to the start of the object header.
        qsizetype start = obj;
        for (int field = 0; field < 2; ++field) {
            while (start > 0 && is_space(pdf[start - 1])) {
                --start;
            }
            while (start > 0 && is_digit(pdf[start - 1])) {
                --start;
            }
        }
        if (auto o = Parser(pdf, start).indirect(-1)) {
            if (o->kind == Kind::dict && o->begin < at && at < o->end) {
                return std::move(*o);
            }
            return std::nullopt;
        }
    }
    return std::nullopt;
}

} // namespace

Result<PdfSignatureCheck> verify_pdf_signature(const QByteArray& pdf) {
    if (!pdf.startsWith("%PDF-")) {
        return make_error("the file is not a PDF (it does not begin with \"%PDF-\")");
    }
    // The last /ByteRange and the /Contents in its gap are found from the bytes, not through
    // the xref and the form: a changed byte anywhere else is then reported as what it is,
    // changed signed bytes, rather than as whatever parse error it happens to cause.
    const qsizetype range_at = pdf.lastIndexOf("/ByteRange");
    if (range_at < 0) {
        return make_error("the PDF has no signature");
    }
    auto range = Parser(pdf, range_at + 10).object();
    std::array<long long, 4> r{};
    bool range_ok = range && range->kind == Kind::array && range->items.size() == 4;
    for (std::size_t i = 0; range_ok && i < 4; ++i) {
        range_ok = range->items[i].is_int() && range->items[i].number >= 0;
        r[i] = range_ok ? range->items[i].number : 0;
    }
    if (!range_ok) {
        return make_error("the PDF's signature is damaged: /ByteRange is not four numbers");
    }
    if (r[0] != 0) {
        return make_error("the PDF's signature does not cover the start of the file");
    }
    const QByteArrayView before_gap =
        QByteArrayView(pdf).first(std::min<long long>(r[1], pdf.size())).trimmed();
    auto contents = Parser(pdf, std::min<long long>(r[1], pdf.size())).object();
    if (!before_gap.endsWith("/Contents") || !contents || contents->kind != Kind::hex_string ||
        contents->begin != r[1] || contents->end != r[2]) {
        return make_error("the PDF's signature is damaged: the gap in its /ByteRange is not "
                          "exactly its /Contents value");
    }
    if (r[3] > pdf.size() - r[2]) { // r[2] is inside the file: its /Contents ends there
        return make_error("the PDF is shorter than its signature's /ByteRange; it was cut off "
                          "after signing");
    }
    auto cms = decode_contents(contents->text);
    if (!cms) {
        return cms.error();
    }
    const QByteArray signed_bytes = pdf.left(r[1]) + pdf.mid(r[2], r[3]);
    auto cert = check_signer(**cms, signed_bytes);
    if (!cert) {
        return cert.error();
    }
    if (r[2] + r[3] != pdf.size()) { // cannot overflow: checked above
        const auto extra = pdf.size() - r[2] - r[3];
        return make_error("the PDF has " + std::to_string(extra) +
                          (extra == 1 ? " byte" : " bytes") +
                          " after its signed part: something was appended after signing");
    }
    // The full check, as any reader does it; trust in the certificate is not its business.
    auto pem = verify_cms(**cms, **cert, signed_bytes);
    if (!pem) {
        return pem.error();
    }
    PdfSignatureCheck check;
    check.certificate_pem = std::move(*pem);
    auto summary = summarize_certificate(check.certificate_pem);
    if (!summary) {
        return summary.error();
    }
    check.signer_subject = summary->subject;
    if (const auto dict = dictionary_around(pdf, range_at)) {
        if (const Object* m = dict->get("M"); m != nullptr && m->kind == Kind::string) {
            check.signing_time_utc = iso_date(m->text);
        }
    }
    check.covers_whole_file = true;
    return check;
}

} // namespace triaxcal::report
