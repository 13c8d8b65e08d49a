// The laboratory's signing key: creation of a key and self-signed certificate, the check that
// key and certificate belong together, the certificate summary, and an independent reading of
// the certificate by the `openssl` command-line tool when it is installed.
#include <triaxcal/report/lab_key.hpp>

#include <QDateTime>
#include <QProcess>
#include <QStandardPaths>
#include <QTest>

#include <string>

using namespace triaxcal;
using namespace triaxcal::report;

namespace {

LabKeyRequest demo_request() {
    return {"TriaxCal demonstration laboratory certificate signing",
            "Laboratorio di prova accelerometri", 3650};
}

bool is_lower_hex(const std::string& s) {
    for (const char c : s) {
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) {
            return false;
        }
    }
    return true;
}

} // namespace

class TestLabKey : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void created_key_is_pkcs8_and_x509_pem();
    void created_key_passes_the_check();
    void two_keys_differ();
    void key_with_another_certificate_is_refused();
    void unreadable_pem_is_refused_naming_which_data();
    void unreadable_pem_is_refused_naming_which();
    void bad_request_is_refused_data();
    void bad_request_is_refused();
    void summary_names_the_laboratory();
    void summary_of_garbage_is_an_error();
    void sha256_hex_matches_known_vectors_data();
    void sha256_hex_matches_known_vectors();
    void openssl_tool_reads_the_certificate();

private:
    LabKey key_;
    LabKey other_;
};

void TestLabKey::initTestCase() {
    auto key = create_self_signed_lab_key(demo_request());
    QVERIFY2(key.ok(), key.ok() ? "" : key.error().message.c_str());
    key_ = *key;
    auto other = create_self_signed_lab_key({"Another signer", "Another laboratory", 30});
    QVERIFY2(other.ok(), other.ok() ? "" : other.error().message.c_str());
    other_ = *other;
}

void TestLabKey::created_key_is_pkcs8_and_x509_pem() {
    QVERIFY(key_.private_key_pem.starts_with("-----BEGIN PRIVATE KEY-----"));
    QVERIFY(key_.certificate_pem.starts_with("-----BEGIN CERTIFICATE-----"));
}

void TestLabKey::created_key_passes_the_check() {
    auto r = check_lab_key(key_);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
}

void TestLabKey::two_keys_differ() {
    QVERIFY(key_.private_key_pem != other_.private_key_pem);
    auto a = summarize_certificate(key_.certificate_pem);
    auto b = summarize_certificate(other_.certificate_pem);
    QVERIFY(a.ok() && b.ok());
    QVERIFY(a->fingerprint_sha256 != b->fingerprint_sha256);
}

void TestLabKey::key_with_another_certificate_is_refused() {
    auto r = check_lab_key({key_.private_key_pem, other_.certificate_pem});
    QVERIFY(!r.ok());
    QVERIFY2(r.error().message.find("does not belong to its certificate") != std::string::npos,
             r.error().message.c_str());
}

void TestLabKey::unreadable_pem_is_refused_naming_which_data() {
    QTest::addColumn<bool>("break_key");
    QTest::addColumn<QString>("replacement");
    QTest::addColumn<QString>("expected");
    QTest::newRow("garbage key") << true << "not a key"
                                 << "private key is not a readable";
    QTest::newRow("empty key") << true << ""
                               << "private key is not a readable";
    QTest::newRow("certificate as key") << true << ""
                                        << "private key is not a readable";
    QTest::newRow("garbage certificate") << false
                                         << "-----BEGIN CERTIFICATE-----\nAAAA\n"
                                            "-----END CERTIFICATE-----\n"
                                         << "certificate is not a readable";
    QTest::newRow("key as certificate") << false << ""
                                        << "certificate is not a readable";
}

void TestLabKey::unreadable_pem_is_refused_naming_which() {
    QFETCH(bool, break_key);
    QFETCH(QString, replacement);
    QFETCH(QString, expected);
    LabKey k = key_;
    std::string text = replacement.toStdString();
    if (QByteArray(QTest::currentDataTag()) == "certificate as key") {
        text = key_.certificate_pem;
    } else if (QByteArray(QTest::currentDataTag()) == "key as certificate") {
        text = key_.private_key_pem;
    }
    (break_key ? k.private_key_pem : k.certificate_pem) = text;
    auto r = check_lab_key(k);
    QVERIFY(!r.ok());
    QVERIFY2(r.error().message.find(expected.toStdString()) != std::string::npos,
             r.error().message.c_str());
}

void TestLabKey::bad_request_is_refused_data() {
    QTest::addColumn<QString>("common_name");
    QTest::addColumn<QString>("organisation");
    QTest::addColumn<int>("days");
    QTest::addColumn<QString>("expected");
    QTest::newRow("no common name") << ""
                                    << "Lab" << 10 << "needs a common name";
    QTest::newRow("no organisation") << "Signer"
                                     << "" << 10 << "needs a common name";
    QTest::newRow("zero days") << "Signer"
                               << "Lab" << 0 << "out of range";
    QTest::newRow("negative days") << "Signer"
                                   << "Lab" << -5 << "out of range";
    QTest::newRow("common name too long")
        << QString(65, QChar('x')) << "Lab" << 10 << "at most 64 characters";
}

void TestLabKey::bad_request_is_refused() {
    QFETCH(QString, common_name);
    QFETCH(QString, organisation);
    QFETCH(int, days);
    QFETCH(QString, expected);
    auto r =
        create_self_signed_lab_key({common_name.toStdString(), organisation.toStdString(), days});
    QVERIFY(!r.ok());
    QVERIFY2(r.error().message.find(expected.toStdString()) != std::string::npos,
             r.error().message.c_str());
}

void TestLabKey::summary_names_the_laboratory() {
    auto s = summarize_certificate(key_.certificate_pem);
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().message.c_str());
    const std::string expected_subject = "CN=TriaxCal demonstration laboratory certificate "
                                         "signing, O=Laboratorio di prova accelerometri";
    QCOMPARE(s->subject, expected_subject);
    QCOMPARE(s->issuer, s->subject); // self-signed
    QCOMPARE(s->fingerprint_sha256.size(), std::size_t{64});
    QVERIFY(is_lower_hex(s->fingerprint_sha256));
    // notAfter is 3650 days from now: ISO 8601 UTC, about ten years ahead.
    QCOMPARE(s->not_after.size(), std::size_t{20});
    QVERIFY2(s->not_after.ends_with('Z'), s->not_after.c_str());
    const QDateTime not_after =
        QDateTime::fromString(QString::fromStdString(s->not_after), Qt::ISODate);
    QVERIFY(not_after.isValid());
    const qint64 days = QDateTime::currentDateTimeUtc().daysTo(not_after);
    QVERIFY2(days >= 3649 && days <= 3650, QByteArray::number(days));
}

void TestLabKey::summary_of_garbage_is_an_error() {
    auto s = summarize_certificate("garbage");
    QVERIFY(!s.ok());
    QVERIFY2(s.error().message.find("certificate is not a readable") != std::string::npos,
             s.error().message.c_str());
}

void TestLabKey::sha256_hex_matches_known_vectors_data() {
    QTest::addColumn<QByteArray>("input");
    QTest::addColumn<QString>("expected");
    // FIPS 180-2 appendix B and the empty message.
    QTest::newRow("empty") << QByteArray()
                           << "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855";
    QTest::newRow("abc") << QByteArray("abc")
                         << "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
}

void TestLabKey::sha256_hex_matches_known_vectors() {
    QFETCH(QByteArray, input);
    QFETCH(QString, expected);
    QCOMPARE(QString::fromStdString(sha256_hex(input)), expected);
}

void TestLabKey::openssl_tool_reads_the_certificate() {
    const QString openssl = QStandardPaths::findExecutable("openssl");
    if (openssl.isEmpty()) {
        QSKIP("the openssl command-line tool is not installed");
    }
    QProcess p;
    p.start(openssl, {"x509", "-noout", "-subject", "-ext", "keyUsage,basicConstraints"});
    QVERIFY(p.waitForStarted());
    p.write(QByteArray::fromStdString(key_.certificate_pem));
    p.closeWriteChannel();
    QVERIFY(p.waitForFinished(30000));
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    QVERIFY2(p.exitCode() == 0, qPrintable(QString::fromUtf8(p.readAllStandardError())));
    QVERIFY2(out.contains("O = Laboratorio di prova accelerometri"), qPrintable(out));
    QVERIFY2(out.contains("CN = TriaxCal demonstration laboratory certificate signing"),
             qPrintable(out));
    QVERIFY2(out.contains("Digital Signature, Non Repudiation"), qPrintable(out));
    QVERIFY2(out.contains("CA:FALSE"), qPrintable(out));
}

QTEST_MAIN(TestLabKey)
#include "test_lab_key.moc"
