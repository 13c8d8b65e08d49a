// The PDF signature: a two-page PDF from QPdfWriter is signed and checked by verify_pdf_signature
// and, independently, by poppler's pdfsig (signature valid) and pdftotext (the pages still read);
// changed, appended or missing bytes, unsigned, unsupported and non-PDF input are refused with
// a message.
#include <triaxcal/report/lab_key.hpp>
#include <triaxcal/report/pdf_signature.hpp>

#include <QBuffer>
#include <QFile>
#include <QPainter>
#include <QPdfWriter>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <string>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::report;

namespace {

const PdfSignatureOptions options{"TriaxCal demonstration laboratory",
                                  "Calibration certificate TXC-2026-0042 issued", "Torino, Italy",
                                  "2026-12-18T10:00:00Z"};

QByteArray two_page_pdf() {
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter writer(&buffer);
    writer.setTitle("Calibration certificate TXC-2026-0042");
    QPainter painter(&writer);
    painter.drawText(500, 500, "Page one of the calibration record");
    writer.newPage();
    painter.drawText(500, 500, "Page two of the calibration record");
    painter.end();
    return buffer.data();
}

// A minimal classic PDF from its objects (numbered from 1, object 1 the catalog), with a
// correct xref table, for page trees and /Annots that QPdfWriter does not write.
QByteArray build_pdf(const std::vector<QByteArray>& objects) {
    QByteArray pdf = "%PDF-1.4\n";
    std::vector<qsizetype> offsets;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        offsets.push_back(pdf.size());
        pdf += QByteArray::number(qsizetype(i + 1)) + " 0 obj\n" + objects[i] + "\nendobj\n";
    }
    const qsizetype xref = pdf.size();
    pdf +=
        "xref\n0 " + QByteArray::number(qsizetype(objects.size() + 1)) + "\n0000000000 65535 f \n";
    for (const qsizetype o : offsets) {
        pdf += QByteArray::number(o).rightJustified(10, '0') + " 00000 n \n";
    }
    pdf += "trailer\n<< /Size " + QByteArray::number(qsizetype(objects.size() + 1)) +
           " /Root 1 0 R >>\nstartxref\n" + QByteArray::number(xref) + "\n%%EOF\n";
    return pdf;
}

struct ToolRun {
    int exit_code = -1;
    QString output;
};

ToolRun run_tool(const QString& program, const QStringList& arguments) {
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, arguments);
    if (!p.waitForFinished(60000)) {
        return {-1, "did not finish: " + p.errorString()};
    }
    return {p.exitCode(), QString::fromUtf8(p.readAll())};
}

QByteArray flipped(QByteArray pdf, qsizetype at, int mask = 0x01) {
    pdf[at] = static_cast<char>(pdf[at] ^ mask);
    return pdf;
}

} // namespace

class TestPdfSignature : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void qpdfwriter_writes_a_classic_xref_table();
    void signing_appends_an_incremental_update();
    void signature_verifies();
    void pdfsig_reports_the_signature_valid();
    void pdftotext_still_reads_both_pages();
    void changed_byte_is_refused_data();
    void changed_byte_is_refused();
    void every_byte_of_the_signature_counts();
    void pdfsig_reports_a_changed_byte();
    void appended_or_missing_bytes_are_refused_data();
    void appended_or_missing_bytes_are_refused();
    void unsigned_pdf_is_refused();
    void unusual_page_trees_are_signed_data();
    void unusual_page_trees_are_signed();
    void unsupported_input_is_an_error_data();
    void unsupported_input_is_an_error();
    void signing_needs_a_good_key_and_time();
    void signing_a_signed_pdf_is_refused();
    void non_ascii_text_is_signed();

private:
    QString write(const QString& name, const QByteArray& data);

    QTemporaryDir dir_;
    LabKey key_;
    QByteArray original_;
    QByteArray signed_;
    QString signed_path_;
};

QString TestPdfSignature::write(const QString& name, const QByteArray& data) {
    QFile f(dir_.filePath(name));
    if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size()) {
        return {};
    }
    return f.fileName();
}

void TestPdfSignature::initTestCase() {
    QVERIFY(dir_.isValid());
    auto key = create_self_signed_lab_key({"TriaxCal demonstration laboratory certificate signing",
                                           "Laboratorio di prova accelerometri", 3650});
    QVERIFY2(key.ok(), key.ok() ? "" : key.error().message.c_str());
    key_ = *key;
    original_ = two_page_pdf();
    QVERIFY(original_.startsWith("%PDF-"));
    auto s = sign_pdf(original_, key_, options);
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().message.c_str());
    signed_ = *s;
    signed_path_ = write("signed.pdf", signed_);
    QVERIFY(!signed_path_.isEmpty());
}

void TestPdfSignature::qpdfwriter_writes_a_classic_xref_table() {
    // The signer reads only classic xref tables: check that QPdfWriter still writes one.
    const qsizetype tail = original_.lastIndexOf("startxref");
    QVERIFY(tail > 0);
    const qsizetype xref = original_.mid(tail + 9).trimmed().split('\n').front().toLongLong();
    QVERIFY2(original_.mid(xref, 4) == "xref", original_.mid(xref, 20).constData());
}

void TestPdfSignature::signing_appends_an_incremental_update() {
    QVERIFY(signed_.startsWith(original_));
    const QByteArray update = signed_.mid(original_.size());
    for (const char* part : {"/Type /Sig", "/SubFilter /adbe.pkcs7.detached", "/AcroForm",
                             "/SigFlags 3", "/FT /Sig", "/Prev ", "/M (D:20261218100000+00'00')"}) {
        QVERIFY2(update.contains(part), part);
    }
    QVERIFY(update.endsWith("%%EOF\n"));
}

void TestPdfSignature::signature_verifies() {
    auto check = verify_pdf_signature(signed_);
    QVERIFY2(check.ok(), check.ok() ? "" : check.error().message.c_str());
    QVERIFY(check->covers_whole_file);
    QVERIFY2(check->signer_subject.find("O=Laboratorio di prova accelerometri") !=
                 std::string::npos,
             check->signer_subject.c_str());
    QCOMPARE(check->certificate_pem, key_.certificate_pem);
    QCOMPARE(check->signing_time_utc, options.signing_time_utc);
}

void TestPdfSignature::pdfsig_reports_the_signature_valid() {
    const ToolRun run = run_tool(TRIAXCAL_PDFSIG, {signed_path_});
    // The certificate is self-signed, so only the signature itself is asserted, not the trust.
    QVERIFY2(run.output.contains("Signature Validation: Signature is Valid."),
             qPrintable(run.output));
    QVERIFY2(run.output.contains("Total document signed"), qPrintable(run.output));
    QVERIFY2(run.output.contains("adbe.pkcs7.detached"), qPrintable(run.output));
}

void TestPdfSignature::pdftotext_still_reads_both_pages() {
    const ToolRun run = run_tool(TRIAXCAL_PDFTOTEXT, {signed_path_, "-"});
    QVERIFY2(run.exit_code == 0, qPrintable(run.output));
    QVERIFY2(run.output.contains("Page one of the calibration record"), qPrintable(run.output));
    QVERIFY2(run.output.contains("Page two of the calibration record"), qPrintable(run.output));
    QVERIFY2(!run.output.contains("Syntax Error"), qPrintable(run.output));
}

void TestPdfSignature::changed_byte_is_refused_data() {
    QTest::addColumn<qsizetype>("offset");
    QTest::addColumn<int>("mask");
    QTest::addColumn<QString>("expected");
    const QString changed = "signed bytes of the PDF were changed after signing";
    const QString damaged = "signature value is damaged";
    const qsizetype contents = signed_.lastIndexOf("/Contents <") + 10;
    const qsizetype contents_end = signed_.indexOf('>', contents);
    QTest::newRow("original: header") << qsizetype(7) << 1 << changed;
    QTest::newRow("original: middle") << original_.size() / 2 << 1 << changed;
    QTest::newRow("original: its %%EOF") << original_.size() - 3 << 1 << changed;
    QTest::newRow("update: /Reason")
        << signed_.indexOf("/Reason", original_.size()) + 12 << 1 << changed;
    QTest::newRow("update: widget")
        << signed_.indexOf("/Widget", original_.size()) + 3 << 1 << changed;
    QTest::newRow("update: startxref") << signed_.lastIndexOf("startxref") + 11 << 1 << changed;
    QTest::newRow("update: last byte") << signed_.size() - 1 << 1 << changed;
    QTest::newRow("/ByteRange number")
        << signed_.lastIndexOf("/ByteRange [0 ") + 15 << 1 << "gap in its /ByteRange";
    QTest::newRow("/Contents: first digit") << contents + 1 << 1 << damaged;
    QTest::newRow("/Contents: digit 301") << contents + 301 << 1 << damaged;
    // The first hex letter switched to lower case: the same value, but not the same bytes.
    qsizetype letter = contents + 1;
    while (!QByteArrayView("ABCDEF").contains(signed_[letter])) {
        ++letter;
    }
    QTest::newRow("/Contents: letter case") << letter << 0x20 << damaged;
    QTest::newRow("/Contents: padding") << contents_end - 10 << 1 << damaged;
}

void TestPdfSignature::changed_byte_is_refused() {
    QFETCH(qsizetype, offset);
    QFETCH(int, mask);
    QFETCH(QString, expected);
    QVERIFY(offset > 0 && offset < signed_.size());
    auto check = verify_pdf_signature(flipped(signed_, offset, mask));
    QVERIFY2(!check.ok(), "a changed byte was not noticed");
    QVERIFY2(check.error().message.find(expected.toStdString()) != std::string::npos,
             check.error().message.c_str());
}

void TestPdfSignature::every_byte_of_the_signature_counts() {
    // Every hex digit of the CMS (the fields no signature covers included) and every 61st byte
    // elsewhere; the full sweep of every byte and bit was run once and found none unnoticed.
    const qsizetype contents = signed_.lastIndexOf("/Contents <") + 11;
    qsizetype digits_end = signed_.indexOf('>', contents);
    while (signed_[digits_end - 1] == '0') {
        --digits_end;
    }
    std::vector<qsizetype> offsets;
    for (qsizetype i = contents; i < digits_end + 8; ++i) {
        offsets.push_back(i);
    }
    for (qsizetype i = 0; i < signed_.size(); i += 61) {
        offsets.push_back(i);
    }
    for (const qsizetype i : offsets) {
        const bool unnoticed = verify_pdf_signature(flipped(signed_, i)).ok();
        QVERIFY2(!unnoticed, qPrintable(QString("a change of byte %1 went unnoticed").arg(i)));
    }
}

void TestPdfSignature::pdfsig_reports_a_changed_byte() {
    const QString path = write("changed.pdf", flipped(signed_, original_.size() / 2));
    const ToolRun run = run_tool(TRIAXCAL_PDFSIG, {path});
    QVERIFY2(!run.output.contains("Signature is Valid."), qPrintable(run.output));
}

void TestPdfSignature::appended_or_missing_bytes_are_refused_data() {
    QTest::addColumn<QByteArray>("pdf");
    QTest::addColumn<QString>("expected");
    QTest::newRow("a comment appended") << signed_ + "% appended\n"
                                        << "appended after signing";
    QTest::newRow("an object appended") << signed_ + "99 0 obj\n(text)\nendobj\n"
                                        << "appended after signing";
    QTest::newRow("one byte appended") << signed_ + "\n"
                                       << "appended after signing";
    QTest::newRow("last bytes cut off") << signed_.left(signed_.size() - 4) << "cut off";
}

void TestPdfSignature::appended_or_missing_bytes_are_refused() {
    QFETCH(QByteArray, pdf);
    QFETCH(QString, expected);
    auto check = verify_pdf_signature(pdf);
    QVERIFY(!check.ok());
    QVERIFY2(check.error().message.find(expected.toStdString()) != std::string::npos,
             check.error().message.c_str());
}

void TestPdfSignature::unsigned_pdf_is_refused() {
    auto check = verify_pdf_signature(original_);
    QVERIFY(!check.ok());
    QCOMPARE(check.error().message, std::string("the PDF has no signature"));
}

void TestPdfSignature::unusual_page_trees_are_signed_data() {
    QTest::addColumn<QByteArray>("pdf");
    const QByteArray catalog = "<< /Type /Catalog /Pages 2 0 R >>";
    const QByteArray pages = "<< /Type /Pages /Kids [3 0 R] /Count 1 >>";
    const QByteArray page = "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 200 200]";
    const QByteArray link = "<< /Type /Annot /Subtype /Link /Rect [10 10 50 50] /Border [0 0 0] "
                            "/A << /S /URI /URI (https://example.org) >> >>";
    QTest::newRow("no /Annots") << build_pdf({catalog, pages, page + " >>"});
    QTest::newRow("inline empty /Annots") << build_pdf({catalog, pages, page + " /Annots [] >>"});
    QTest::newRow("inline /Annots with a link")
        << build_pdf({catalog, pages, page + " /Annots [4 0 R] >>", link});
    QTest::newRow("indirect /Annots with a link")
        << build_pdf({catalog, pages, page + " /Annots 5 0 R >>", link, "[4 0 R]"});
    QTest::newRow("two-level page tree")
        << build_pdf({catalog, "<< /Type /Pages /Kids [4 0 R] /Count 1 >>",
                      "<< /Type /Page /Parent 4 0 R /MediaBox [0 0 200 200] >>",
                      "<< /Type /Pages /Parent 2 0 R /Kids [3 0 R] /Count 1 >>"});
}

void TestPdfSignature::unusual_page_trees_are_signed() {
    QFETCH(QByteArray, pdf);
    auto s = sign_pdf(pdf, key_, options);
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().message.c_str());
    auto check = verify_pdf_signature(*s);
    QVERIFY2(check.ok(), check.ok() ? "" : check.error().message.c_str());
    const QString path = write("tree.pdf", *s);
    const ToolRun run = run_tool(TRIAXCAL_PDFSIG, {path});
    QVERIFY2(run.output.contains("Signature Validation: Signature is Valid."),
             qPrintable(run.output));
}

void TestPdfSignature::unsupported_input_is_an_error_data() {
    QTest::addColumn<QByteArray>("input");
    QTest::addColumn<QString>("expected");
    const QString not_pdf = "the file is not a PDF";
    QTest::newRow("empty") << QByteArray() << not_pdf;
    QTest::newRow("text") << QByteArray("hello, world\n") << not_pdf;
    QTest::newRow("binary") << QByteArray("\x00\xff\x10\x80 startxref 0", 16) << not_pdf;
    QTest::newRow("header only") << QByteArray("%PDF-1.4\n") << "no startxref";
    QTest::newRow("first half") << original_.left(original_.size() / 2) << "no startxref";
    QTest::newRow("startxref beyond the end")
        << QByteArray("%PDF-1.4\nstartxref\n99999\n%%EOF\n") << "not an offset";
    QTest::newRow("xref stream")
        << QByteArray("%PDF-1.5\n1 0 obj\n<< /Type /XRef /Size 2 /W [1 2 1] /Length 0 >>\n"
                      "stream\n\nendstream\nendobj\nstartxref\n9\n%%EOF\n")
        << "cross-reference stream";
    QTest::newRow("bad xref entry")
        << QByteArray("%PDF-1.4\nxref\n0 2\n0000000000 65535 f \nzz\ntrailer\n<< >>\n"
                      "startxref\n9\n%%EOF\n")
        << "bad cross-reference entry";
    QTest::newRow("missing root object")
        << build_pdf({"<< /Type /Catalog /Pages 7 0 R >>"}) << "object 7 is not in";
    QTest::newRow("deep nesting") << build_pdf({QByteArray(500, '[')}) << "nested too deeply";
}

void TestPdfSignature::unsupported_input_is_an_error() {
    QFETCH(QByteArray, input);
    QFETCH(QString, expected);
    auto s = sign_pdf(input, key_, options);
    QVERIFY(!s.ok());
    QVERIFY2(s.error().message.find(expected.toStdString()) != std::string::npos,
             s.error().message.c_str());
    auto check = verify_pdf_signature(input);
    QVERIFY(!check.ok());
    QVERIFY(!check.error().message.empty());
}

void TestPdfSignature::signing_needs_a_good_key_and_time() {
    auto other = create_self_signed_lab_key({"Other", "Other laboratory", 10});
    QVERIFY(other.ok());
    auto mixed = sign_pdf(original_, {key_.private_key_pem, other->certificate_pem}, options);
    QVERIFY(!mixed.ok());
    QVERIFY2(mixed.error().message.find("does not belong") != std::string::npos,
             mixed.error().message.c_str());
    PdfSignatureOptions bad_time = options;
    bad_time.signing_time_utc = "18/12/2026";
    auto timed = sign_pdf(original_, key_, bad_time);
    QVERIFY(!timed.ok());
    QVERIFY2(timed.error().message.find("not an ISO 8601 time") != std::string::npos,
             timed.error().message.c_str());
}

void TestPdfSignature::signing_a_signed_pdf_is_refused() {
    auto again = sign_pdf(signed_, key_, options);
    QVERIFY(!again.ok());
    QVERIFY2(again.error().message.find("already has a form") != std::string::npos,
             again.error().message.c_str());
}

void TestPdfSignature::non_ascii_text_is_signed() {
    PdfSignatureOptions o = options;
    o.reason = "Certificato di taratura n° 42 – emesso";
    o.location = "Torino (Italia) \\ laboratorio";
    o.signing_time_utc = "2026-12-18T11:30:00+01:00";
    auto s = sign_pdf(original_, key_, o);
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().message.c_str());
    auto check = verify_pdf_signature(*s);
    QVERIFY2(check.ok(), check.ok() ? "" : check.error().message.c_str());
    QCOMPARE(check->signing_time_utc, std::string("2026-12-18T10:30:00Z"));
    const ToolRun run = run_tool(TRIAXCAL_PDFSIG, {write("text.pdf", *s)});
    QVERIFY2(run.output.contains("Signature Validation: Signature is Valid."),
             qPrintable(run.output));
}

QTEST_MAIN(TestPdfSignature)
#include "test_pdf_signature.moc"
