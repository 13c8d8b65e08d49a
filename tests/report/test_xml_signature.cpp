// The DCC's enveloped XML signature (xml_signature.hpp): the signed sample DCC verifies here and
// with the stock xmlsec1, stays valid for xmllint with the official XSDs, signs exactly the
// unsigned DCC; any changed byte, a missing or doubled signature and garbage are refused; RSA
// keys work as well as the laboratory's EC key.
#include "sample_content.hpp"

#include <triaxcal/report/dcc.hpp>
#include <triaxcal/report/lab_key.hpp>
#include <triaxcal/report/xml_signature.hpp>

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

using namespace triaxcal;
using namespace triaxcal::report;

namespace {

struct Run {
    int exit_code;
    QString output;
};

Run run(const QString& program, const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XML_CATALOG_FILES"),
               QStringLiteral(TRIAXCAL_SCHEMAS "/catalog.xml"));
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    if (!p.waitForFinished(60000)) {
        return {-1, QStringLiteral("did not finish: ") + p.errorString()};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAll())};
}

bool write_file(const QString& path, const std::string& text) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(text.data(), static_cast<qint64>(text.size())) ==
                                               static_cast<qint64>(text.size());
}

std::string read_file(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll().toStdString() : std::string();
}

// `s` with the first `from` replaced by `to`; empty when `from` is not there.
std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    if (at == std::string::npos) {
        return {};
    }
    return s.replace(at, from.size(), to);
}

// The text between `open` and `close` (the first occurrence).
std::string between(const std::string& s, const std::string& open, const std::string& close) {
    const auto a = s.find(open);
    const auto b = s.find(close, a);
    return a == std::string::npos || b == std::string::npos
               ? std::string()
               : s.substr(a + open.size(), b - a - open.size());
}

// One character of the text inside `open`…`close` changed (in its middle), so base64 stays base64.
std::string flip_inside(const std::string& s, const std::string& open, const std::string& close) {
    const std::string inner = between(s, open, close);
    if (inner.size() < 8) {
        return {};
    }
    std::string changed = inner;
    char& c = changed[changed.size() / 2];
    c = c == 'A' ? 'B' : 'A';
    return replaced(s, open + inner, open + changed);
}

} // namespace

class TestXmlSignature : public QObject {
    Q_OBJECT

    LabKey key_;
    std::string unsigned_;
    std::string signed_;

private slots:
    void initTestCase() {
        auto key = create_self_signed_lab_key(
            {"TriaxCal test DCC signing", "Laboratorio di prova accelerometri", 30});
        QVERIFY2(key.ok(), key.ok() ? "" : key.error().message.c_str());
        key_ = *key;
        auto xml = write_dcc(test::sample_content());
        QVERIFY2(xml.ok(), xml.ok() ? "" : xml.error().message.c_str());
        unsigned_ = *xml;
        auto s = sign_dcc(unsigned_, key_);
        QVERIFY2(s.ok(), s.ok() ? "" : s.error().message.c_str());
        signed_ = *s;
    }

    void signed_dcc_verifies() {
        const auto check = verify_dcc_signature(signed_);
        QVERIFY2(check.ok(), check.ok() ? "" : check.error().message.c_str());
        QCOMPARE(check->signer_subject, summarize_certificate(key_.certificate_pem)->subject);
        QVERIFY(check->signer_subject.find("CN=TriaxCal test DCC signing") != std::string::npos);
        QCOMPARE(QString::fromStdString(check->certificate_pem).trimmed(),
                 QString::fromStdString(key_.certificate_pem).trimmed());
        QVERIFY(signed_.find("http://www.w3.org/2001/04/xmldsig-more#ecdsa-sha256") !=
                std::string::npos);
        QVERIFY(signed_.find("http://www.w3.org/2001/10/xml-exc-c14n#") != std::string::npos);
        QVERIFY(signed_.find("<ds:Reference URI=\"\">") != std::string::npos);
        const auto id = read_dcc_identity(signed_);
        QVERIFY(id.ok());
        QCOMPARE(id->number, test::sample_content().number);
    }

    // The enveloped transform takes the signature out: what is signed is byte for byte the
    // unsigned DCC, the signature sitting in its placeholder.
    void signs_exactly_the_unsigned_dcc() {
        const auto begin = signed_.find("<ds:Signature");
        const std::string close = "</ds:Signature>";
        const auto end = signed_.find(close);
        QVERIFY(begin != std::string::npos && end != std::string::npos);
        std::string stripped = signed_;
        stripped.erase(begin, end + close.size() - begin);
        stripped = replaced(stripped, "<triaxcal:signature></triaxcal:signature>",
                            "<triaxcal:signature/>");
        QVERIFY(stripped == unsigned_);
    }

    void signed_dcc_is_schema_valid() {
        const auto valid = validate_dcc(signed_);
        QVERIFY2(valid.ok(), valid.ok() ? "" : valid.error().message.c_str());
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("signed.xml"));
        const QString ext = dir.filePath(QStringLiteral("triaxcal_certificate.xsd"));
        QVERIFY(write_file(file, signed_) && write_file(ext, std::string(dcc_extension_schema())));
        const Run lint = run(QStringLiteral(TRIAXCAL_XMLLINT),
                             {QStringLiteral("--nonet"), QStringLiteral("--noout"),
                              QStringLiteral("--schema"), ext, file});
        QVERIFY2(lint.exit_code == 0, qPrintable(lint.output));
    }

    // The stock xmlsec1 with the laboratory's certificate as the trust anchor (it is self-signed),
    // only the whole-document reference allowed.
    void xmlsec1_accepts_it() {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("signed.xml"));
        const QString tampered = dir.filePath(QStringLiteral("tampered.xml"));
        const QString cert = dir.filePath(QStringLiteral("lab.pem"));
        QVERIFY(write_file(file, signed_) && write_file(cert, key_.certificate_pem));
        QVERIFY(write_file(tampered, replaced(signed_, "1671.24", "1671.25")));
        const QStringList args{QStringLiteral("--verify"),
                               QStringLiteral("--enabled-reference-uris"), QStringLiteral("empty"),
                               QStringLiteral("--trusted-pem"), cert};
        const Run ok = run(QStringLiteral(TRIAXCAL_XMLSEC1), args + QStringList{file});
        QVERIFY2(ok.exit_code == 0, qPrintable(ok.output));
        const Run bad = run(QStringLiteral(TRIAXCAL_XMLSEC1), args + QStringList{tampered});
        QVERIFY2(bad.exit_code != 0, qPrintable(bad.output));
    }

    void tampering_refused_data() {
        QTest::addColumn<QString>("change");
        QTest::addColumn<QString>("expected"); // in the error message
        QTest::newRow("a digit of S_xx") << "S"
                                         << "does not match";
        QTest::newRow("the uniqueIdentifier") << "unique"
                                              << "does not match";
        QTest::newRow("the number attribute") << "number"
                                              << "does not match";
        QTest::newRow("the customer") << "customer"
                                      << "does not match";
        QTest::newRow("a space added to a text") << "space"
                                                 << "does not match";
        QTest::newRow("an element added") << "element"
                                          << "does not match";
        QTest::newRow("the signature value") << "value"
                                             << "does not match";
        QTest::newRow("the digest value") << "digest"
                                          << "does not match";
        QTest::newRow("the certificate") << "certificate"
                                         << "";
        QTest::newRow("the reference URI") << "uri"
                                           << "cannot be checked";
        QTest::newRow("signature removed") << "removed"
                                           << "not signed";
        QTest::newRow("signature duplicated") << "duplicated"
                                              << "exactly one";
        QTest::newRow("truncated") << "truncated"
                                   << "well-formed";
    }
    void tampering_refused() {
        QFETCH(QString, change);
        QFETCH(QString, expected);
        const std::string& s = signed_;
        const std::string signature =
            "<ds:Signature" + between(s, "<ds:Signature", "</ds:Signature>") + "</ds:Signature>";
        std::string t;
        if (change == QStringLiteral("S")) {
            t = replaced(s, "1671.24", "1671.25");
        } else if (change == QStringLiteral("unique")) {
            t = replaced(s, "<dcc:uniqueIdentifier>TXC-2026-0042",
                         "<dcc:uniqueIdentifier>TXC-2026-0043");
        } else if (change == QStringLiteral("number")) {
            t = replaced(s, "number=\"TXC-2026-0042\"", "number=\"TXC-2026-0043\"");
        } else if (change == QStringLiteral("customer")) {
            t = replaced(s, "Acme Sensors", "Acme Sensars");
        } else if (change == QStringLiteral("space")) {
            t = replaced(s, "No visible damage", "No visible  damage");
        } else if (change == QStringLiteral("element")) {
            t = replaced(s, "<dcc:model>LIS3DH</dcc:model>",
                         "<dcc:model>LIS3DH</dcc:model><dcc:model>X</dcc:model>");
        } else if (change == QStringLiteral("value")) {
            t = flip_inside(s, "<ds:SignatureValue>", "</ds:SignatureValue>");
        } else if (change == QStringLiteral("digest")) {
            t = flip_inside(s, "<ds:DigestValue>", "</ds:DigestValue>");
        } else if (change == QStringLiteral("certificate")) {
            t = flip_inside(s, "<ds:X509Certificate>", "</ds:X509Certificate>");
        } else if (change == QStringLiteral("uri")) {
            t = replaced(s, "<ds:Reference URI=\"\">", "<ds:Reference URI=\"#x\">");
        } else if (change == QStringLiteral("removed")) {
            t = replaced(s, signature, "");
        } else if (change == QStringLiteral("duplicated")) {
            t = replaced(s, signature, signature + signature);
        } else if (change == QStringLiteral("doctype")) {
            t = replaced(s, "<dcc:digitalCalibrationCertificate",
                         "<!DOCTYPE dcc:digitalCalibrationCertificate [<!ATTLIST dcc:model x CDATA "
                         "\"1\">]>\n<dcc:digitalCalibrationCertificate");
        } else {
            t = s.substr(0, s.size() / 2);
        }
        QVERIFY2(!t.empty() && t != s, "the change did not apply");
        const auto check = verify_dcc_signature(t);
        if (change == QStringLiteral("certificate") && check.ok()) {
            // A changed byte outside the certificate's public key (its subject, its own
            // signature) leaves the XML signature valid: then the certificate returned is not the
            // laboratory's, and the caller, who compares it with the laboratory's, refuses it.
            QVERIFY(QString::fromStdString(check->certificate_pem).trimmed() !=
                    QString::fromStdString(key_.certificate_pem).trimmed());
            return;
        }
        QVERIFY(!check.ok());
        QVERIFY2(check.error().message.find(expected.toStdString()) != std::string::npos,
                 check.error().message.c_str());
    }

    void garbage_refused_data() {
        QTest::addColumn<QByteArray>("input");
        QTest::newRow("empty") << QByteArray();
        QTest::newRow("zeros") << QByteArray(64, '\0');
        QTest::newRow("text") << QByteArray("not xml at all");
        QTest::newRow("other document") << QByteArray("<a><b/></a>");
        QTest::newRow("empty signature")
            << QByteArray("<a><ds:Signature xmlns:ds=\"http://www.w3.org/2000/09/xmldsig#\"/></a>");
        QTest::newRow("deep nesting") << QByteArray(200000, '<');
    }
    void garbage_refused() {
        QFETCH(QByteArray, input);
        const std::string_view xml(input.constData(), static_cast<std::size_t>(input.size()));
        QVERIFY(!verify_dcc_signature(xml).ok());
        QVERIFY(!sign_dcc(xml, key_).ok());
    }

    void unsigned_dcc_refused() {
        const auto check = verify_dcc_signature(unsigned_);
        QVERIFY(!check.ok());
        QVERIFY(check.error().message.find("not signed") != std::string::npos);
    }

    void sign_errors_data() {
        QTest::addColumn<QString>("change");
        QTest::addColumn<QString>("expected");
        QTest::newRow("key not PEM") << "key"
                                     << "key";
        QTest::newRow("key of another certificate") << "mismatch"
                                                    << "key";
        QTest::newRow("already signed") << "signed"
                                        << "already signed";
        QTest::newRow("no placeholder") << "placeholder"
                                        << "placeholder";
    }
    void sign_errors() {
        QFETCH(QString, change);
        QFETCH(QString, expected);
        LabKey key = key_;
        std::string xml = unsigned_;
        if (change == QStringLiteral("key")) {
            key.private_key_pem = "-----BEGIN PRIVATE KEY-----\nAAAA\n-----END PRIVATE KEY-----\n";
        } else if (change == QStringLiteral("mismatch")) {
            auto other = create_self_signed_lab_key({"other", "other", 1});
            QVERIFY(other.ok());
            key.private_key_pem = other->private_key_pem;
        } else if (change == QStringLiteral("signed")) {
            xml = signed_;
        } else {
            xml = replaced(xml, "<triaxcal:signature/>", "");
        }
        const auto r = sign_dcc(xml, key);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().message.find(expected.toStdString()) != std::string::npos,
                 r.error().message.c_str());
    }

    // Several threads signing, verifying and validating at once (the one-time initialisations,
    // the shared compiled schema, the per-thread error collection).
    void concurrent_use() {
        std::atomic<int> good{0};
        std::vector<std::thread> threads;
        for (int t = 0; t < 4; ++t) {
            threads.emplace_back([&] {
                for (int i = 0; i < 3; ++i) {
                    auto s = sign_dcc(unsigned_, key_);
                    const bool ok = s.ok() && verify_dcc_signature(*s).ok() &&
                                    validate_dcc(*s).ok() &&
                                    !verify_dcc_signature(replaced(*s, "1671.24", "1671.25")).ok();
                    good += ok ? 1 : 0;
                }
            });
        }
        for (std::thread& t : threads) {
            t.join();
        }
        QCOMPARE(good.load(), 12);
    }

    // Someone else's key signs (the stock xmlsec1 writes it as a KeyValue) and the laboratory's
    // certificate is put beside it or in place of it: verify must not name the laboratory.
    void foreign_key_with_lab_certificate_refused() {
        QTemporaryDir dir;
        const QString k = dir.filePath(QStringLiteral("other.key"));
        const QString c = dir.filePath(QStringLiteral("other.pem"));
        const Run made =
            run(QStringLiteral("openssl"),
                {QStringLiteral("req"), QStringLiteral("-x509"), QStringLiteral("-newkey"),
                 QStringLiteral("rsa:2048"), QStringLiteral("-nodes"), QStringLiteral("-keyout"), k,
                 QStringLiteral("-out"), c, QStringLiteral("-subj"),
                 QStringLiteral("/CN=someone else"), QStringLiteral("-days"), QStringLiteral("2")});
        if (made.exit_code != 0) {
            QSKIP(qPrintable(QStringLiteral("the openssl tool could not make a key: ") +
                             made.output));
        }
        const std::string tmpl =
            "<ds:Signature xmlns:ds=\"http://www.w3.org/2000/09/xmldsig#\"><ds:SignedInfo>"
            "<ds:CanonicalizationMethod Algorithm=\"http://www.w3.org/2001/10/xml-exc-c14n#\"/>"
            "<ds:SignatureMethod Algorithm=\"http://www.w3.org/2001/04/xmldsig-more#rsa-sha256\"/>"
            "<ds:Reference URI=\"\"><ds:Transforms>"
            "<ds:Transform Algorithm=\"http://www.w3.org/2000/09/xmldsig#enveloped-signature\"/>"
            "<ds:Transform Algorithm=\"http://www.w3.org/2001/10/xml-exc-c14n#\"/></ds:Transforms>"
            "<ds:DigestMethod Algorithm=\"http://www.w3.org/2001/04/xmlenc#sha256\"/>"
            "<ds:DigestValue/></ds:Reference></ds:SignedInfo><ds:SignatureValue/>"
            "<ds:KeyInfo><ds:KeyValue/></ds:KeyInfo></ds:Signature>";
        const QString in = dir.filePath(QStringLiteral("template.xml"));
        const QString out = dir.filePath(QStringLiteral("foreign.xml"));
        QVERIFY(write_file(in, replaced(unsigned_, "<triaxcal:signature/>",
                                        "<triaxcal:signature>" + tmpl + "</triaxcal:signature>")));
        const Run sign = run(QStringLiteral(TRIAXCAL_XMLSEC1),
                             {QStringLiteral("--sign"), QStringLiteral("--privkey-pem"), k,
                              QStringLiteral("--output"), out, in});
        QVERIFY2(sign.exit_code == 0, qPrintable(sign.output));
        const std::string foreign = read_file(out);
        QVERIFY(foreign.find("<ds:KeyValue>") != std::string::npos);
        std::string lab_cert;
        for (const QString& line :
             QString::fromStdString(key_.certificate_pem).split(QLatin1Char('\n'))) {
            lab_cert +=
                line.startsWith(QStringLiteral("-----")) ? std::string() : line.toStdString();
        }
        const std::string x509 =
            "<ds:X509Data><ds:X509Certificate>" + lab_cert + "</ds:X509Certificate></ds:X509Data>";
        for (const std::string& t :
             {foreign, replaced(foreign, "</ds:KeyValue>", "</ds:KeyValue>" + x509),
              replaced(foreign, "<ds:KeyInfo>", "<ds:KeyInfo>" + x509)}) {
            QVERIFY(!t.empty());
            const auto check = verify_dcc_signature(t);
            QVERIFY2(!check.ok(), check.ok() ? check->signer_subject.c_str() : "");
        }
    }

    // An RSA laboratory key (made by the openssl tool) signs with RSA-SHA256.
    void rsa_key_signs() {
        QTemporaryDir dir;
        const QString k = dir.filePath(QStringLiteral("rsa.key")),
                      c = dir.filePath(QStringLiteral("rsa.pem"));
        const Run made =
            run(QStringLiteral("openssl"),
                {QStringLiteral("req"), QStringLiteral("-x509"), QStringLiteral("-newkey"),
                 QStringLiteral("rsa:2048"), QStringLiteral("-nodes"), QStringLiteral("-keyout"), k,
                 QStringLiteral("-out"), c, QStringLiteral("-subj"),
                 QStringLiteral("/CN=RSA test/O=Laboratorio"), QStringLiteral("-days"),
                 QStringLiteral("2")});
        if (made.exit_code != 0) {
            QSKIP(qPrintable(QStringLiteral("the openssl tool could not make an RSA key: ") +
                             made.output));
        }
        const LabKey rsa{read_file(k), read_file(c)};
        const auto s = sign_dcc(unsigned_, rsa);
        QVERIFY2(s.ok(), s.ok() ? "" : s.error().message.c_str());
        QVERIFY(s->find("http://www.w3.org/2001/04/xmldsig-more#rsa-sha256") != std::string::npos);
        const auto check = verify_dcc_signature(*s);
        QVERIFY2(check.ok(), check.ok() ? "" : check.error().message.c_str());
        QVERIFY(check->signer_subject.find("CN=RSA test") != std::string::npos);
        QVERIFY(!verify_dcc_signature(replaced(*s, "1671.24", "1671.25")).ok());
    }
};

QTEST_MAIN(TestXmlSignature)
#include "test_xml_signature.moc"
