// The DCC (dcc.hpp): the sample content's DCC is valid for the library's own validation and for
// the stock xmllint with the official XSDs; its values read back with an independent reader (Qt's
// QXmlStreamReader); broken documents are refused with the element and line named; special
// characters survive; content errors are named; the identity round-trips.
#include "sample_content.hpp"

#include <triaxcal/report/dcc.hpp>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::report;

namespace {

// A small element tree read with QXmlStreamReader: local names, attributes, text.
struct Node {
    QString name;
    QXmlStreamAttributes attributes;
    QString text;
    std::vector<Node> children;

    QString attr(const char* a) const { return attributes.value(QLatin1String(a)).toString(); }
    // Children by local name along `path` ("a/b/c"); every match at each level.
    std::vector<const Node*> all(const QString& path) const {
        std::vector<const Node*> level{this};
        for (const QString& part : path.split(QLatin1Char('/'))) {
            std::vector<const Node*> next;
            for (const Node* n : level) {
                for (const Node& c : n->children) {
                    if (c.name == part) {
                        next.push_back(&c);
                    }
                }
            }
            level = next;
        }
        return level;
    }
    const Node* one(const QString& path) const {
        auto v = all(path);
        return v.size() == 1 ? v.front() : nullptr;
    }
    QString text_at(const QString& path) const {
        const Node* n = one(path);
        return n ? n->text : QStringLiteral("<missing %1>").arg(path);
    }
};

Node read_tree(const std::string& xml) {
    QXmlStreamReader r(QByteArray::fromStdString(xml));
    Node root;
    std::vector<Node*> stack{&root};
    while (!r.atEnd()) {
        r.readNext();
        if (r.isStartElement()) {
            stack.back()->children.push_back({r.name().toString(), r.attributes(), {}, {}});
            stack.push_back(&stack.back()->children.back());
        } else if (r.isEndElement()) {
            stack.pop_back();
        } else if (r.isCharacters() && !r.isWhitespace()) {
            stack.back()->text += r.text();
        }
    }
    if (r.hasError()) {
        qWarning("XML read error: %s", qPrintable(r.errorString()));
    }
    return root.children.empty() ? Node{} : root.children.front();
}

std::vector<double> numbers(const QString& list) {
    std::vector<double> v;
    for (const QString& s : list.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
        v.push_back(s.toDouble());
    }
    return v;
}

// The quantity named `name` in the result of `axis` ("x", "y", "z").
const Node* quantity(const Node& dcc, const QString& axis, const QString& name) {
    for (const Node* r :
         dcc.all(QStringLiteral("measurementResults/measurementResult/results/result"))) {
        if (r->attr("refType") != QStringLiteral("triaxcal_axis_") + axis) {
            continue;
        }
        for (const Node* q : r->all(QStringLiteral("data/list/quantity"))) {
            if (q->text_at(QStringLiteral("name/content")).startsWith(name)) {
                return q;
            }
        }
    }
    return nullptr;
}

std::string dcc_of(const CertificateContent& c) {
    auto xml = write_dcc(c);
    if (!xml) {
        qWarning("write_dcc: %s", xml.error().message.c_str());
        return {};
    }
    return *xml;
}

struct Run {
    int exit_code;
    QString output;
};

// The stock xmllint, offline, the two PTB locations resolved through the on-disk catalog.
Run xmllint(const QString& schema, const QString& file) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XML_CATALOG_FILES"),
               QStringLiteral(TRIAXCAL_SCHEMAS "/catalog.xml"));
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QStringLiteral(TRIAXCAL_XMLLINT), {QStringLiteral("--nonet"), QStringLiteral("--noout"),
                                               QStringLiteral("--schema"), schema, file});
    p.waitForFinished(60000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAll())};
}

void write_file(const QString& path, const std::string& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text.data(), static_cast<qint64>(text.size()));
}

// The 1-based line of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
    const auto at = text.find(needle);
    return at == std::string::npos
               ? -1
               : 1 + static_cast<int>(
                         std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

void replace_once(std::string& s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    QVERIFY2(at != std::string::npos, from.c_str());
    s.replace(at, from.size(), to);
}

// The element `name` (with its start tag's prefix, e.g. "dcc:coreData") cut out whole.
std::string without_element(std::string xml, const std::string& name) {
    const auto begin = xml.find("<" + name + ">");
    const std::string close = "</" + name + ">";
    const auto end = xml.find(close, begin);
    if (begin == std::string::npos || end == std::string::npos) {
        return {};
    }
    xml.erase(begin, end + close.size() - begin);
    return xml;
}

} // namespace

class TestDcc : public QObject {
    Q_OBJECT

private slots:
    void sample_is_valid() {
        const std::string xml = dcc_of(test::sample_content());
        QVERIFY(!xml.empty());
        const auto valid = validate_dcc(xml);
        QVERIFY2(valid.ok(), valid.ok() ? "" : valid.error().message.c_str());
        QVERIFY(xml.find("schemaVersion=\"3.1.2\"") != std::string::npos);
    }

    // The official XSDs by the stock tool: the whole DCC against dcc_extension_schema() (which
    // imports the official DCC schema), and the DCC without our comment against the official
    // schema alone. The full DCC fails the official schema alone only for the strict wildcard of
    // dcc:comment, which is why the extension schema exists.
    void xmllint_accepts_it() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string xml = dcc_of(test::sample_content());
        const QString file = dir.filePath(QStringLiteral("dcc.xml"));
        const QString bare = dir.filePath(QStringLiteral("bare.xml"));
        const QString ext = dir.filePath(QStringLiteral("triaxcal_certificate.xsd"));
        write_file(file, xml);
        write_file(bare, without_element(xml, "dcc:comment"));
        write_file(ext, std::string(dcc_extension_schema()));
        const QString official = QStringLiteral(TRIAXCAL_SCHEMAS "/dcc_v3.1.2.xsd");

        Run full = xmllint(ext, file);
        QVERIFY2(full.exit_code == 0, qPrintable(full.output));
        Run alone = xmllint(official, bare);
        QVERIFY2(alone.exit_code == 0, qPrintable(alone.output));
        Run strict = xmllint(official, file);
        QVERIFY2(strict.exit_code != 0 && strict.output.contains(QStringLiteral("strict wildcard")),
                 qPrintable(strict.output));
    }

    void values_are_in_it() {
        const CertificateContent c = test::sample_content();
        const Node dcc = read_tree(dcc_of(c));
        QCOMPARE(dcc.name, QStringLiteral("digitalCalibrationCertificate"));
        const QString core = QStringLiteral("administrativeData/coreData/");
        QCOMPARE(dcc.text_at(core + "uniqueIdentifier"), QString::fromStdString(c.number));
        QCOMPARE(dcc.text_at(core + "countryCodeISO3166_1"), QStringLiteral("IT"));
        QCOMPARE(dcc.text_at(core + "receiptDate"), QString::fromStdString(c.received_on));
        QCOMPARE(dcc.text_at(core + "beginPerformanceDate"),
                 QString::fromStdString(c.calibrated_from));
        QCOMPARE(dcc.text_at(core + "endPerformanceDate"), QString::fromStdString(c.calibrated_to));
        QCOMPARE(dcc.text_at(QStringLiteral("administrativeData/customer/name/content")),
                 QString::fromStdString(c.customer.name));
        QCOMPARE(dcc.text_at(QStringLiteral("administrativeData/customer/eMail")),
                 QString::fromStdString(c.customer.contact));
        QCOMPARE(dcc.text_at(QStringLiteral(
                     "administrativeData/calibrationLaboratory/calibrationLaboratoryCode")),
                 QString::fromStdString(c.laboratory.accreditation));
        QCOMPARE(dcc.text_at(QStringLiteral(
                     "administrativeData/items/item/identifications/identification/value")),
                 QString::fromStdString(c.item.serial));
        QCOMPARE(dcc.text_at(QStringLiteral("administrativeData/dccSoftware/software/release")),
                 QStringLiteral("0.1.0"));

        // Every signature, the approver as the main signer.
        const auto persons = dcc.all(QStringLiteral("administrativeData/respPersons/respPerson"));
        QCOMPARE(persons.size(), c.signatures.size() + 1); // and the issuer
        for (std::size_t i = 0; i < c.signatures.size(); ++i) {
            QCOMPARE(persons[i]->text_at(QStringLiteral("person/name/content")),
                     QString::fromStdString(c.signatures[i].signer_name));
            QVERIFY(persons[i]
                        ->text_at(QStringLiteral("description/content"))
                        .contains(QString::fromStdString(c.signatures[i].signed_at)));
            QCOMPARE(persons[i]->text_at(QStringLiteral("mainSigner")),
                     c.signatures[i].meaning == "approved" ? QStringLiteral("true")
                                                           : QStringLiteral("false"));
        }

        // Statements: traceability with the reference's certificate, each deviation.
        bool traceability = false, deviation = false;
        for (const Node* s : dcc.all(QStringLiteral("administrativeData/statements/statement"))) {
            const QString text = s->text_at(QStringLiteral("declaration/content"));
            if (s->attr("refType") == QStringLiteral("triaxcal_traceability")) {
                traceability =
                    text.contains(QString::fromStdString(c.traceability.certificate_number)) &&
                    text.contains(QString::fromStdString(c.traceability.calibrated_by)) &&
                    s->text_at(QStringLiteral("date")) ==
                        QString::fromStdString(c.traceability.calibrated_on);
            }
            deviation |= text == QString::fromStdString(c.deviations.front());
        }
        QVERIFY(traceability);
        QVERIFY(deviation);

        // Results per axis: frequencies, S with U, k and p, transverse ratios.
        for (std::size_t a = 0; a < 3; ++a) {
            const QString axis = QString(QChar(u"xyz"[a]));
            const Node* f = quantity(dcc, axis, QStringLiteral("Frequency"));
            const Node* s =
                quantity(dcc, axis, QStringLiteral("Main sensitivity S_") + axis + axis);
            const Node* t = quantity(dcc, axis, QStringLiteral("Maximum transverse"));
            QVERIFY(f && s && t);
            const auto fs = numbers(f->text_at(QStringLiteral("realListXMLList/valueXMLList")));
            const auto ss = numbers(s->text_at(QStringLiteral("realListXMLList/valueXMLList")));
            const QString unc = QStringLiteral("realListXMLList/expandedUncXMLList/");
            const auto us = numbers(s->text_at(unc + "uncertaintyXMLList"));
            const auto ks = numbers(s->text_at(unc + "coverageFactorXMLList"));
            const auto ps = numbers(s->text_at(unc + "coverageProbabilityXMLList"));
            const auto ts = numbers(t->text_at(QStringLiteral("realListXMLList/valueXMLList")));
            QCOMPARE(f->text_at(QStringLiteral("realListXMLList/unitXMLList")),
                     QStringLiteral("\\hertz"));
            QCOMPARE(s->text_at(QStringLiteral("realListXMLList/unitXMLList")),
                     QStringLiteral("\\metre\\tothe{-1}\\second\\tothe{2}"));
            QCOMPARE(t->text_at(QStringLiteral("realListXMLList/unitXMLList")),
                     QStringLiteral("\\percent"));
            QCOMPARE(fs.size(), c.results.size());
            for (std::size_t i = 0; i < c.results.size(); ++i) {
                const FrequencyResult& r = c.results[i];
                // 15 significant digits: equal within QCOMPARE's relative 1e-12.
                QCOMPARE(fs[i], r.frequency_hz);
                QCOMPARE(ss.at(i), r.S[a]);
                QCOMPARE(us.at(i), r.U[a]);
                QCOMPARE(ks.at(i), r.k[a]);
                QCOMPARE(ps.at(i), c.coverage_probability);
                QCOMPARE(ts.at(i), r.max_transverse_percent[a]);
            }
        }
        const Node* sxy = quantity(dcc, QStringLiteral("x"),
                                   QStringLiteral("Transverse sensitivity ratio S_xy/S_xx"));
        QVERIFY(sxy);
        QCOMPARE(numbers(sxy->text_at(QStringLiteral("realListXMLList/valueXMLList"))).at(0),
                 c.results[0].transverse_percent[0][0]);

        // GUM validation per frequency: 630 Hz fails for Szx.
        const auto meta = dcc.all(
            QStringLiteral("measurementResults/measurementResult/measurementMetaData/metaData"));
        QCOMPARE(meta.size(), c.results.size());
        QCOMPARE(meta[0]->text_at(QStringLiteral("valid")), QStringLiteral("true"));
        QCOMPARE(meta[2]->text_at(QStringLiteral("valid")), QStringLiteral("false"));
        QVERIFY(meta[2]
                    ->text_at(QStringLiteral("declaration/content"))
                    .contains(QStringLiteral("Szx")));

        // Equipment: the reference and the three planes with their tilt.
        const auto equipment = dcc.all(QStringLiteral(
            "measurementResults/measurementResult/measuringEquipments/measuringEquipment"));
        QCOMPARE(equipment.size(), 1 + c.planes.size());
        QCOMPARE(equipment[2]->text_at(QStringLiteral(
                     "measuringEquipmentQuantities/measuringEquipmentQuantity/real/value")),
                 QStringLiteral("35"));
        QCOMPARE(dcc.one(QStringLiteral("comment/certificate"))->attr("number"),
                 QString::fromStdString(c.number));
        QVERIFY(dcc.one(QStringLiteral("comment/signature")) != nullptr);
        QVERIFY(dcc.one(QStringLiteral("comment/signature"))->children.empty());
    }

    // A broken DCC is refused with the element and its line named.
    void invalid_document_refused_data() {
        QTest::addColumn<QString>("change");
        QTest::addColumn<QString>("element");
        QTest::newRow("coreData removed") << "remove"
                                          << "administrativeData";
        QTest::newRow("wrong order") << "order"
                                     << "uniqueIdentifier";
        QTest::newRow("bad date") << "date"
                                  << "beginPerformanceDate";
        QTest::newRow("undeclared foreign element") << "foreign"
                                                    << "unknown";
        QTest::newRow("k below 1") << "k"
                                   << "coverageFactorXMLList";
    }
    void invalid_document_refused() {
        QFETCH(QString, change);
        QFETCH(QString, element);
        std::string xml = dcc_of(test::sample_content());
        std::string marker; // where the error is expected
        if (change == QStringLiteral("remove")) {
            xml = without_element(xml, "dcc:coreData");
            marker = "<dcc:administrativeData>";
        } else if (change == QStringLiteral("order")) {
            replace_once(xml, "<dcc:countryCodeISO3166_1>IT</dcc:countryCodeISO3166_1>", "");
            replace_once(
                xml, "<dcc:usedLangCodeISO639_1>",
                "<dcc:uniqueIdentifier>X</dcc:uniqueIdentifier><dcc:usedLangCodeISO639_1>");
            marker = "<dcc:uniqueIdentifier>X";
        } else if (change == QStringLiteral("date")) {
            replace_once(xml, "<dcc:beginPerformanceDate>2026-12-15",
                         "<dcc:beginPerformanceDate>2026-12-45");
            marker = "<dcc:beginPerformanceDate>";
        } else if (change == QStringLiteral("foreign")) {
            replace_once(xml, "<triaxcal:signature/>",
                         "<triaxcal:signature/><x:unknown xmlns:x=\"urn:x\"/>");
            marker = "<x:unknown";
        } else {
            replace_once(xml, "<si:coverageFactorXMLList>2 2 2</si:coverageFactorXMLList>",
                         "<si:coverageFactorXMLList>2 0.5 2</si:coverageFactorXMLList>");
            marker = "<si:coverageFactorXMLList>2 0.5";
        }
        QVERIFY(!xml.empty());
        const auto r = validate_dcc(xml);
        QVERIFY(!r.ok());
        const QString message = QString::fromStdString(r.error().message);
        const int line = line_of(xml, marker);
        QVERIFY2(message.contains(element), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("line %1:").arg(line)), qPrintable(message));
    }

    void not_xml_refused_data() {
        QTest::addColumn<QByteArray>("input");
        QTest::newRow("empty") << QByteArray();
        QTest::newRow("garbage") << QByteArray("\x00\x01garbage<<", 11);
        QTest::newRow("truncated")
            << QByteArray("<?xml version=\"1.0\"?><dcc:digitalCalibrationCertificate");
        QTest::newRow("other root") << QByteArray("<a/>");
        QTest::newRow("external entity")
            << QByteArray("<!DOCTYPE a [<!ENTITY e SYSTEM \"file:///etc/passwd\">]><a>&e;</a>");
    }
    void not_xml_refused() {
        QFETCH(QByteArray, input);
        const std::string_view xml(input.constData(), static_cast<std::size_t>(input.size()));
        QVERIFY(!validate_dcc(xml).ok());
        QVERIFY(!read_dcc_identity(xml).ok());
    }

    void special_characters_are_escaped() {
        CertificateContent c = test::sample_content();
        c.customer.name = "Müller & Söhne <Prüftechnik> \"A\" 'B' ° µ";
        c.number = "TXC-2026-0042 & <1>";
        c.remarks = "Temperature > 23 °C & < 24 °C; ]]> is fine";
        const std::string xml = dcc_of(c);
        QVERIFY(!xml.empty());
        QVERIFY(validate_dcc(xml).ok());
        QVERIFY(xml.find("Müller &amp; Söhne &lt;Prüftechnik&gt;") != std::string::npos);
        QVERIFY(xml.find("& S") == std::string::npos);
        const Node dcc = read_tree(xml);
        QCOMPARE(dcc.text_at(QStringLiteral("administrativeData/customer/name/content")),
                 QString::fromStdString(c.customer.name));
        QCOMPARE(dcc.text_at(QStringLiteral("administrativeData/coreData/uniqueIdentifier")),
                 QString::fromStdString(c.number));
        const auto id = read_dcc_identity(xml);
        QVERIFY(id.ok());
        QCOMPARE(id->number, c.number);
    }

    // Content that cannot make a valid DCC is refused with what to correct.
    void content_errors_data() {
        QTest::addColumn<QString>("change");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no number") << "number"
                                   << "no number";
        QTest::newRow("no results") << "results"
                                    << "no results";
        QTest::newRow("unknown unit") << "unit"
                                      << "LSB/g";
        QTest::newRow("k of zero") << "k"
                                   << "coverage factor of S_yy at 80 Hz";
        QTest::newRow("NaN sensitivity") << "nan"
                                         << "S_zz";
        QTest::newRow("control character") << "control"
                                           << "customer";
        QTest::newRow("broken UTF-8") << "utf8"
                                      << "model";
        QTest::newRow("bad date") << "date"
                                  << "receiptDate";
        QTest::newRow("no responsible person") << "persons"
                                               << "responsible person";
        QTest::newRow("partial deviation from nominal") << "nominal"
                                                        << "some frequencies";
    }
    void content_errors() {
        QFETCH(QString, change);
        QFETCH(QString, expected);
        CertificateContent c = test::sample_content();
        if (change == QStringLiteral("number")) {
            c.number.clear();
        } else if (change == QStringLiteral("results")) {
            c.results.clear();
        } else if (change == QStringLiteral("unit")) {
            c.unit = "LSB/g";
        } else if (change == QStringLiteral("k")) {
            c.results[1].k[1] = 0.0;
        } else if (change == QStringLiteral("nan")) {
            c.results[2].S[2] = std::numeric_limits<double>::quiet_NaN();
        } else if (change == QStringLiteral("control")) {
            c.customer.name = "Acme\x01";
        } else if (change == QStringLiteral("utf8")) {
            c.item.model = "LIS\xff";
        } else if (change == QStringLiteral("date")) {
            c.received_on = "10/12/2026";
        } else if (change == QStringLiteral("persons")) {
            c.signatures.clear();
            c.authorised_by.clear();
            c.issued_by.clear();
        } else {
            c.results[1].deviation_from_nominal_percent.reset();
        }
        const auto r = write_dcc(c);
        QVERIFY(!r.ok());
        QVERIFY2(QString::fromStdString(r.error().message).contains(expected),
                 r.error().message.c_str());
    }

    void country_code_data() {
        QTest::addColumn<QString>("address");
        QTest::addColumn<QString>("code");
        QTest::newRow("English name") << "Strada delle Cacce 91, 10135 Torino, Italy"
                                      << "IT";
        QTest::newRow("other country") << "Bundesallee 100, 38116 Braunschweig, Germany"
                                       << "DE";
        QTest::newRow("code") << "1 Rue X, Paris, FR"
                              << "FR";
        QTest::newRow("none") << "Somewhere 1"
                              << "ZZ";
    }
    void country_code() {
        QFETCH(QString, address);
        QFETCH(QString, code);
        CertificateContent c = test::sample_content();
        c.laboratory.address = address.toStdString();
        const Node dcc = read_tree(dcc_of(c));
        QCOMPARE(dcc.text_at(QStringLiteral("administrativeData/coreData/countryCodeISO3166_1")),
                 code);
    }

    void supersedes_is_stated() {
        CertificateContent c = test::sample_content();
        c.supersedes_number = "TXC-2026-0041";
        c.supersedes_reason = "wrong serial number";
        const Node dcc = read_tree(dcc_of(c));
        QCOMPARE(
            dcc.text_at(QStringLiteral("administrativeData/coreData/previousReport/referralID")),
            QStringLiteral("TXC-2026-0041"));
        QVERIFY(dcc.text_at(QStringLiteral(
                                "administrativeData/coreData/previousReport/referral/content"))
                    .contains(QStringLiteral("wrong serial number")));
    }

    void identity_round_trips() {
        const CertificateContent c = test::sample_content();
        const std::string xml = dcc_of(c);
        const auto id = read_dcc_identity(xml);
        QVERIFY2(id.ok(), id.ok() ? "" : id.error().message.c_str());
        QCOMPARE(id->number, c.number);
        QCOMPARE(id->content_sha256, content_sha256(c));
        QVERIFY(QRegularExpression(QStringLiteral("^[0-9a-f]{64}$"))
                    .match(QString::fromStdString(id->content_sha256))
                    .hasMatch());

        std::string changed = xml;
        replace_once(changed, "<dcc:uniqueIdentifier>TXC-2026-0042",
                     "<dcc:uniqueIdentifier>TXC-2026-0043");
        const auto mismatch = read_dcc_identity(changed);
        QVERIFY(!mismatch.ok());
        QVERIFY2(mismatch.error().message.find("differs") != std::string::npos,
                 mismatch.error().message.c_str());
        QVERIFY(!read_dcc_identity(without_element(xml, "dcc:comment")).ok());
    }
};

QTEST_MAIN(TestDcc)
#include "test_dcc.moc"
