// The PDF certificate read back with independent tools (poppler's pdftotext, pdfinfo, pdfimages,
// pdftoppm): every page names the certificate and "Page i of n"; every mandatory item is stated;
// results are rounded per GUM §7.2.6; a frequency not validated by Monte Carlo is marked with a
// note naming its elements; 30 frequencies break across pages with each row printed once; the
// watermark, the reissue notice and the QR payload; no raster images; the same content gives
// the same bytes; a NaN in the results is an error, never a certificate.
#include "sample_content.hpp"

#include <triaxcal/report/pdf_certificate.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

using triaxcal::report::CertificateContent;
using triaxcal::report::content_sha256;
using triaxcal::report::FrequencyResult;
using triaxcal::report::PdfOptions;
using triaxcal::report::qr_payload;
using triaxcal::report::render_certificate_pdf;
using triaxcal::report::test::sample_content;

namespace {

QString squeeze(QString s) {
    return s.remove(QRegularExpression(QStringLiteral("\\s")));
}

QString poppler_tool(const char* name) {
    return QFileInfo(QStringLiteral(TRIAXCAL_PDFTOTEXT)).dir().filePath(QString::fromLatin1(name));
}

struct Tool {
    int exit_code = -1;
    QString out;
    QString err;
};

Tool run(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(60000)) {
        p.kill();
        p.waitForFinished();
        return {};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

// 30 frequencies from 5 Hz to 8 kHz (R10 series), S_xx different at each, so that each row
// can be found by its value.
CertificateContent thirty_frequencies() {
    CertificateContent c = sample_content();
    const FrequencyResult proto = c.results.front();
    c.results.clear();
    for (int i = 0; i < 30; ++i) {
        FrequencyResult r = proto;
        r.frequency_hz = std::round(5.0 * std::pow(10.0, i / 10.0) * 10.0) / 10.0;
        r.S[0] = 1600.0 + i;
        r.gum_validated = true;
        r.gum_not_validated.clear();
        c.results.push_back(r);
    }
    return c;
}

} // namespace

class TestPdfCertificate : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    int files_ = 0;

    // Renders `c` to a file; empty when rendering failed (the failure is reported).
    QString render_file(const CertificateContent& c, const PdfOptions& o = {}) {
        const auto pdf = render_certificate_pdf(c, o);
        if (!pdf.ok()) {
            qWarning("render failed: %s", pdf.error().message.c_str());
            return {};
        }
        const QString path = dir_.filePath(QStringLiteral("c%1.pdf").arg(++files_));
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(*pdf) != pdf->size()) {
            return {};
        }
        return path;
    }

    static QString text(const QString& pdf, int page = 0, bool raw = false) {
        QStringList args{raw ? QStringLiteral("-raw") : QStringLiteral("-layout")};
        if (page > 0) {
            args << QStringLiteral("-f") << QString::number(page) << QStringLiteral("-l")
                 << QString::number(page);
        }
        args << pdf << QStringLiteral("-");
        const Tool t = run(QStringLiteral(TRIAXCAL_PDFTOTEXT), args);
        if (t.exit_code != 0) {
            qWarning("pdftotext failed: %s", qPrintable(t.err));
        }
        return t.out;
    }

    static QString info(const QString& pdf) {
        return run(poppler_tool("pdfinfo"), {QStringLiteral("-isodates"), pdf}).out;
    }

    static int pages(const QString& pdf) {
        const auto m = QRegularExpression(QStringLiteral("^Pages:\\s+(\\d+)$"),
                                          QRegularExpression::MultilineOption)
                           .match(info(pdf));
        return m.hasMatch() ? m.captured(1).toInt() : -1;
    }

    // Every page: the number and "Page i of n" with n from pdfinfo.
    static void verify_pages(const QString& pdf, const QString& number) {
        const int n = pages(pdf);
        QVERIFY2(n >= 2, qPrintable(QStringLiteral("pages: %1").arg(n)));
        for (int i = 1; i <= n; ++i) {
            const QString t = text(pdf, i);
            QVERIFY2(t.contains(number), qPrintable(QStringLiteral("page %1: %2").arg(i).arg(t)));
            const QString of = QStringLiteral("Page %1 of %2").arg(i).arg(n);
            QVERIFY2(t.contains(of),
                     qPrintable(QStringLiteral("page %1 lacks \"%2\"").arg(i).arg(of)));
        }
    }

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void every_page_names_the_certificate_and_page_of_n() {
        const QString pdf = render_file(sample_content());
        QVERIFY(!pdf.isEmpty());
        verify_pages(pdf, QStringLiteral("TXC-2026-0042"));
    }

    void metadata_and_page_size() {
        const QString pdf = render_file(sample_content());
        QVERIFY(!pdf.isEmpty());
        const QString i = info(pdf);
        QVERIFY2(i.contains(QStringLiteral("Creator:         TriaxCal")), qPrintable(i));
        QVERIFY2(
            i.contains(QStringLiteral("Title:           Calibration certificate TXC-2026-0042")),
            qPrintable(i));
        QVERIFY2(i.contains(QStringLiteral("(A4)")), qPrintable(i));
    }

    void states_every_mandatory_item_data() {
        QTest::addColumn<QString>("expected");
        const char* items[] = {"Laboratorio di prova accelerometri",
                               "ACCREDIA LAT N° 999",
                               "Place of calibration At the laboratory: Strada delle Cacce 91",
                               "Acme Sensors S.r.l.",
                               "Via Roma 1, 20100 Milano, Italy",
                               "qa@acme.example",
                               "3-axis digital MEMS accelerometer",
                               "Manufacturer ST",
                               "Model LIS3DH",
                               "Serial number SN-000123",
                               "Measuring range ±2 g",
                               "Output data rate 6660 Hz",
                               "No visible damage; connector intact",
                               "Date of receipt 2026-12-10",
                               "Date of calibration 2026-12-15 to 2026-12-16",
                               "Date of issue 2026-12-18",
                               "Simultaneous 3-axis comparison calibration",
                               "P35 35° 2026-12-01 0°, 90°, 180°, 270°",
                               "Temperature (23.1 ± 0.4) °C",
                               "Relative humidity (45 ± 3) %rh",
                               "Air pressure (1013 ± 2) hPa",
                               "Brüel & Kjær 8305 s/n 2541711",
                               "INRIM-23-0456",
                               "Calibration due 2027-09-01",
                               "Traceable to the SI through",
                               "coverage probability of about 95 %",
                               "LSB/(m/s²)",
                               "The results relate only to the item calibrated.",
                               "The item was not adjusted: the results are as received.",
                               "No statement of conformity to a specification is made.",
                               "5 Hz was not evaluated: fewer than three accepted positions.",
                               "6a1c1f3e-0c2d-4f7e-9a55-3e2b1d0c9f88",
                               "Result revision 1",
                               "Software TriaxCal 0.1.0",
                               "Date and time (UTC)",
                               "Performed by Luca Bianchi operator 2026-12-16 15:02:11",
                               "Reviewed by Dr. Maria Rossi metrologist 2026-12-17 09:12:40",
                               "Approved by Dr. Maria Rossi metrologist 2026-12-18 08:30:05",
                               "Authorised by Dr. Maria Rossi (metrologist)",
                               "Issued by Dr. Maria Rossi",
                               "End of certificate"};
        for (const char* e : items) {
            QTest::newRow(e) << QString::fromUtf8(e);
        }
        // The rows of the main table: f, then S ± U and k of each axis, rounded per GUM.
        QTest::newRow("10 Hz") << QStringLiteral(
            "10 1671.2 ± 8.4 2.00 1669.9 ± 8.3 2.00 1673.4 ± 8.9 2.05");
        QTest::newRow("80 Hz") << QStringLiteral(
            "80 1671.3 ± 8.4 2.00 1669.9 ± 8.3 2.00 1673.4 ± 8.9 2.05");
        QTest::newRow("630 Hz") << QStringLiteral(
            "630 † 1671.9 ± 8.4 2.00 1669.9 ± 8.3 2.00 1673.4 ± 8.9 2.05");
        QTest::newRow("transverse") << QStringLiteral(
            "10 0.52 ± 0.20 −0.31 ± 0.20 0.12 ± 0.20 1.04 ± 0.21 −0.77 ± 0.22 0.25 ± 0.20");
        QTest::newRow("maximum and deviation")
            << QStringLiteral("80 0.60 1.05 0.81 0.03 −0.05 0.16");
    }
    void states_every_mandatory_item() {
        QFETCH(QString, expected);
        static const QString pdf = render_file(sample_content());
        static const QString all = text(pdf).simplified();
        QVERIFY(!pdf.isEmpty());
        QVERIFY2(all.contains(expected),
                 qPrintable(QStringLiteral("missing \"%1\" in:\n%2").arg(expected, all)));
    }

    void rounds_per_gum_data() {
        QTest::addColumn<double>("S");
        QTest::addColumn<double>("U");
        QTest::addColumn<QString>("expected");
        QTest::newRow("two digits") << 1671.2345 << 8.4 << QStringLiteral("1671.2 ± 8.4");
        QTest::newRow("U over ten") << 1671.2345 << 12.3 << QStringLiteral("1671 ± 12");
        QTest::newRow("U rounds up a digit") << 1671.2345 << 9.96 << QStringLiteral("1671 ± 10");
        QTest::newRow("U in hundreds") << 1671.2345 << 123.0 << QStringLiteral("1670 ± 120");
        QTest::newRow("small") << 1.234567 << 0.0456 << QStringLiteral("1.235 ± 0.046");
        QTest::newRow("trailing zero kept") << 1671.0 << 0.2 << QStringLiteral("1671.00 ± 0.20");
    }
    void rounds_per_gum() {
        QFETCH(double, S);
        QFETCH(double, U);
        QFETCH(QString, expected);
        CertificateContent c = sample_content();
        c.results[0].S[0] = S;
        c.results[0].U[0] = U;
        const QString pdf = render_file(c);
        QVERIFY(!pdf.isEmpty());
        const QString all = text(pdf).simplified();
        QVERIFY2(all.contains(QStringLiteral("10 ") + expected + QStringLiteral(" 2.00")),
                 qPrintable(all));
    }

    void names_the_elements_not_validated_by_monte_carlo() {
        const QString pdf = render_file(sample_content());
        QVERIFY(!pdf.isEmpty());
        const QString all = text(pdf).simplified();
        QVERIFY(all.contains(QStringLiteral("630 † 1671.9")));
        QVERIFY(!all.contains(QStringLiteral("80 †")));
        QVERIFY(!all.contains(QStringLiteral("10 †")));
        const QRegularExpression note(QStringLiteral(
            "† The uncertainty evaluated by the GUM method .*not validated by the Monte Carlo "
            "method .*at 630 Hz for Szx\\."));
        QVERIFY2(note.match(all).hasMatch(), qPrintable(all));
    }

    void thirty_frequencies_break_across_pages() {
        const QString sample = render_file(sample_content());
        const QString pdf = render_file(thirty_frequencies());
        QVERIFY(!sample.isEmpty() && !pdf.isEmpty());
        QVERIFY2(pages(pdf) > pages(sample),
                 qPrintable(
                     QStringLiteral("%1 pages, the sample %2").arg(pages(pdf)).arg(pages(sample))));
        verify_pages(pdf, QStringLiteral("TXC-2026-0042"));
        const QString all = text(pdf).simplified();
        for (const FrequencyResult& r : thirty_frequencies().results) {
            const QString f = QString::number(r.frequency_hz, 'g', 6);
            const QString row = QStringLiteral("(^| )") + QRegularExpression::escape(f) +
                                QStringLiteral(" ") + QString::number(r.S[0], 'f', 1) +
                                QStringLiteral(" ± 8.4 2.00 ");
            const auto n = all.count(QRegularExpression(row));
            QVERIFY2(n == 1, qPrintable(QStringLiteral("%1 Hz: %2 rows").arg(f).arg(n)));
        }
        QVERIFY(all.contains(QStringLiteral("(continued)")));
        QVERIFY(all.contains(QStringLiteral("End of certificate")));
    }

    void watermark_data() {
        QTest::addColumn<QString>("watermark");
        QTest::newRow("draft") << QStringLiteral("DRAFT - not valid as a certificate");
        QTest::newRow("none") << QString();
    }
    void watermark() {
        QFETCH(QString, watermark);
        PdfOptions o;
        o.watermark = watermark.toStdString();
        const QString pdf = render_file(sample_content(), o);
        QVERIFY(!pdf.isEmpty());
        const int n = pages(pdf);
        QVERIFY(n >= 2);
        // Diagonal text comes out of pdftotext a glyph a line: compared without white space.
        const QString mark = squeeze(QStringLiteral("DRAFT - not valid as a certificate"));
        for (int i = 1; i <= n; ++i) {
            QCOMPARE(squeeze(text(pdf, i, true)).contains(mark), !watermark.isEmpty());
        }
    }

    void reissue_notice_data() {
        QTest::addColumn<QString>("supersedes");
        QTest::newRow("reissue") << QStringLiteral("TXC-2026-0041");
        QTest::newRow("first issue") << QString();
    }
    void reissue_notice() {
        QFETCH(QString, supersedes);
        CertificateContent c = sample_content();
        c.supersedes_number = supersedes.toStdString();
        c.supersedes_reason = "the serial number was misprinted";
        const QString pdf = render_file(c);
        QVERIFY(!pdf.isEmpty());
        const QString all = text(pdf).simplified();
        const QString notice = QStringLiteral("This certificate replaces certificate ") +
                               supersedes +
                               QStringLiteral(", which is withdrawn: the serial number was "
                                              "misprinted.");
        QCOMPARE(all.contains(notice), !supersedes.isEmpty());
        QCOMPARE(all.contains(QStringLiteral("This certificate replaces")), !supersedes.isEmpty());
    }

    void no_deviations_say_none() {
        CertificateContent c = sample_content();
        c.deviations.clear();
        const QString pdf = render_file(c);
        QVERIFY(!pdf.isEmpty());
        QVERIFY(text(pdf).simplified().contains(
            QStringLiteral("Deviations, additions and exclusions None.")));
    }

    void qr_payload_is_printed_on_the_last_page() {
        const CertificateContent c = sample_content();
        const std::string payload = qr_payload(c);
        QCOMPARE(payload, "TriaxCal certificate TXC-2026-0042 sha256:" + content_sha256(c));
        QVERIFY(QRegularExpression(QStringLiteral("^TriaxCal certificate TXC-2026-0042 "
                                                  "sha256:[0-9a-f]{64}$"))
                    .match(QString::fromStdString(payload))
                    .hasMatch());
        const QString pdf = render_file(c);
        QVERIFY(!pdf.isEmpty());
        const int n = pages(pdf);
        // Printed in short lines below the code: compared without the line breaks.
        const QString flat = squeeze(QString::fromStdString(payload));
        QVERIFY2(squeeze(text(pdf, n, true)).contains(flat), qPrintable(text(pdf, n, true)));
        for (int i = 1; i < n; ++i) {
            QVERIFY(!squeeze(text(pdf, i, true)).contains(flat));
        }
    }

    // The code itself, read by an independent decoder where one is installed (zbar-tools).
    void qr_code_decodes_to_the_payload() {
        const QString zbarimg = QStandardPaths::findExecutable(QStringLiteral("zbarimg"));
        if (zbarimg.isEmpty()) {
            QSKIP("zbarimg (zbar-tools) is not installed: the QR code is not decoded");
        }
        const QString pdf = render_file(sample_content());
        QVERIFY(!pdf.isEmpty());
        const int n = pages(pdf);
        const QString png = dir_.filePath(QStringLiteral("qr"));
        QCOMPARE(run(poppler_tool("pdftoppm"),
                     {QStringLiteral("-r"), QStringLiteral("300"), QStringLiteral("-png"),
                      QStringLiteral("-singlefile"), QStringLiteral("-f"), QString::number(n),
                      QStringLiteral("-l"), QString::number(n), pdf, png})
                     .exit_code,
                 0);
        const Tool t = run(
            zbarimg, {QStringLiteral("-q"), QStringLiteral("--raw"), png + QStringLiteral(".png")});
        QCOMPARE(t.out.trimmed(), QString::fromStdString(qr_payload(sample_content())));
    }

    void is_vector_without_raster_images() {
        const QString pdf = render_file(sample_content());
        QVERIFY(!pdf.isEmpty());
        const Tool t = run(poppler_tool("pdfimages"), {QStringLiteral("-list"), pdf});
        QCOMPARE(t.exit_code, 0);
        // Only the two header lines of the listing: not one image in the file.
        QCOMPARE(t.out.trimmed().split(QLatin1Char('\n')).size(), 2);
    }

    void same_content_gives_the_same_bytes() {
        const auto a = render_certificate_pdf(sample_content());
        const auto b = render_certificate_pdf(sample_content());
        QVERIFY(a.ok() && b.ok());
        QVERIFY(*a == *b);
        const QString pdf = render_file(sample_content());
        QVERIFY(info(pdf).contains(QStringLiteral("CreationDate:    2026-12-18T00:00:00")));
        PdfOptions o;
        o.creation_time_utc = "2027-01-02T03:04:05Z";
        const QString fixed = render_file(sample_content(), o);
        QVERIFY2(info(fixed).contains(QStringLiteral("CreationDate:    2027-01-02T03:04:05")),
                 qPrintable(info(fixed)));
    }

    void a_bad_creation_time_is_an_error() {
        PdfOptions o;
        o.creation_time_utc = "yesterday";
        const auto pdf = render_certificate_pdf(sample_content(), o);
        QVERIFY(!pdf.ok());
        QVERIFY2(pdf.error().message.find("\"yesterday\" is not an ISO 8601") != std::string::npos,
                 pdf.error().message.c_str());
    }

    void unprintable_values_are_errors_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("message");
        QTest::newRow("NaN S") << 0 << QStringLiteral("S_xx at 10 Hz is not a number (NaN)");
        QTest::newRow("infinite U")
            << 1 << QStringLiteral("the expanded uncertainty of S_yy at 80 Hz is infinite");
        QTest::newRow("zero U") << 2
                                << QStringLiteral(
                                       "the expanded uncertainty of S_zz at 630 Hz is 0");
        QTest::newRow("NaN transverse")
            << 3 << QStringLiteral("S_zy/S_zz at 10 Hz is not a number");
        QTest::newRow("NaN frequency")
            << 4 << QStringLiteral("the frequency of result 2 is not a number");
        QTest::newRow("NaN deviation")
            << 5 << QStringLiteral("the deviation from nominal of S_xx at 10 Hz is not a number");
        QTest::newRow("no results") << 6 << QStringLiteral("it has no results");
        QTest::newRow("coverage probability over 1")
            << 7 << QStringLiteral("the coverage probability is 95, not a probability below 1");
    }
    void unprintable_values_are_errors() {
        QFETCH(int, which);
        QFETCH(QString, message);
        CertificateContent c = sample_content();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        switch (which) {
        case 0:
            c.results[0].S[0] = nan;
            break;
        case 1:
            c.results[1].U[1] = std::numeric_limits<double>::infinity();
            break;
        case 2:
            c.results[2].U[2] = 0.0;
            break;
        case 3:
            c.results[0].transverse_percent[2][1] = nan;
            break;
        case 4:
            c.results[1].frequency_hz = nan;
            break;
        case 5:
            (*c.results[0].deviation_from_nominal_percent)[0] = nan;
            break;
        case 7:
            c.coverage_probability = 95.0;
            break;
        default:
            c.results.clear();
        }
        const auto pdf = render_certificate_pdf(c);
        QVERIFY(!pdf.ok());
        const QString got = QString::fromStdString(pdf.error().message);
        QVERIFY2(got.startsWith(QStringLiteral("cannot render certificate TXC-2026-0042: ")),
                 qPrintable(got));
        QVERIFY2(got.contains(message), qPrintable(got));
    }

    void pages_render_to_images() {
        const QString pdf = render_file(sample_content());
        QVERIFY(!pdf.isEmpty());
        const int n = pages(pdf);
        QTemporaryDir images;
        QVERIFY(images.isValid());
        const Tool t = run(poppler_tool("pdftoppm"),
                           {QStringLiteral("-r"), QStringLiteral("60"), QStringLiteral("-png"), pdf,
                            images.filePath(QStringLiteral("page"))});
        QCOMPARE(t.exit_code, 0);
        const QStringList files =
            QDir(images.path()).entryList({QStringLiteral("page-*.png")}, QDir::Files, QDir::Name);
        QCOMPARE(files.size(), n);
        for (const QString& f : files) {
            const QImage img(images.filePath(f));
            QVERIFY2(!img.isNull(), qPrintable(f));
            // A page is white paper with some ink on it: neither blank nor a black square.
            qsizetype ink = 0;
            for (int y = 0; y < img.height(); ++y) {
                for (int x = 0; x < img.width(); ++x) {
                    ink += qGray(img.pixel(x, y)) < 200 ? 1 : 0;
                }
            }
            const double share = static_cast<double>(ink) / (img.width() * img.height());
            QVERIFY2(share > 0.01 && share < 0.5,
                     qPrintable(QStringLiteral("%1: %2 % ink").arg(f).arg(share * 100.0)));
        }
    }
};

QTEST_MAIN(TestPdfCertificate)
#include "test_pdf_certificate.moc"
