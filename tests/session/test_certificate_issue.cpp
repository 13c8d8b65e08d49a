// Issuing a certificate (certificate_issue.hpp) from an approved review, and what makes it
// trustworthy: both files signed with the laboratory key and checked by independent tools
// (xmllint against the official DCC schemas offline, xmlsec1 --verify, pdfsig), `verify`
// refusing one changed byte, `db check` seeing a changed row, the content stating the records,
// a reissue superseding the old certificate, and the issue refused while an item is missing.
#include "certificate_lab.hpp"
#include "result_checks.hpp"

#include <triaxcal/report/dcc.hpp>
#include <triaxcal/report/lab_key.hpp>
#include <triaxcal/session/certificate_issue.hpp>
#include <triaxcal/session/review.hpp>
#include <triaxcal/store/check.hpp>
#include <triaxcal/store/raw_records.hpp>
#include <triaxcal/store/settings.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

using namespace triaxcal;
using namespace triaxcal::test;
using store::SignatureMeaning;

namespace {

using triaxcal::test::contains;

session::DraftRequest draft_request(std::int64_t session_id) {
    session::DraftRequest r = lab_draft_request(session_id);
    r.details.deviations = {"The 630 Hz point was measured twice after a cable fault."};
    return r;
}

/// Prepares, signs (olivia, marco, marco) and leaves the draft approved.
void approve(CertificateLab& l, session::DraftRequest request) {
    store::Database& db = *l.db;
    auto draft = session::prepare_certificate_draft(db, l.operator_id, request);
    QVERIFY2(draft, draft ? "" : draft.error().message.c_str());
    const auto at = QDateTime::currentDateTimeUtc();
    for (auto [m, who] : {std::pair{SignatureMeaning::performed, "olivia"},
                          std::pair{SignatureMeaning::reviewed, "marco"},
                          std::pair{SignatureMeaning::approved, "marco"}}) {
        auto s = session::sign(db, {l.session_id, m, who, ""}, lab_password, at);
        QVERIFY2(s, s ? "" : s.error().message.c_str());
    }
}

struct Tool {
    int exit_code = -1;
    QString output;
};

Tool run_tool(const QString& program, const QStringList& args, const QStringList& env = {}) {
    QProcess p;
    QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
    for (const QString& kv : env) {
        e.insert(kv.section(QLatin1Char('='), 0, 0), kv.section(QLatin1Char('='), 1));
    }
    p.setProcessEnvironment(e);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    if (!p.waitForFinished(120000)) {
        return {};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAll())};
}

void write_file(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

} // namespace

class TestCertificateIssue : public QObject {
    Q_OBJECT

    CertificateLabs labs_;

    CertificateLab lab(bool with_customer = true) { return labs_.make(with_customer); }

private slots:
    void initTestCase() { QVERIFY(labs_.init()); }

    void an_approved_calibration_is_issued_signed_and_verifiable() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        auto key = session::ensure_laboratory_key(db, lab_actor);
        OK(key);
        // Not before approval, and only by a metrologist.
        auto early = session::issue_certificate(db, l.metrologist_id, l.session_id, *key);
        QVERIFY(!early.ok());
        approve(l, draft_request(l.session_id));
        auto by_operator = session::issue_certificate(db, l.operator_id, l.session_id, *key);
        QVERIFY(!by_operator.ok());
        QVERIFY2(contains(by_operator.error().message, "only an active metrologist"),
                 by_operator.error().message.c_str());
        auto issued = session::issue_certificate(db, l.second_metrologist_id, l.session_id, *key);
        OK(issued);
        QCOMPARE(issued->certificate.status, store::CertificateStatus::issued);
        auto after = session::review_status(db, l.session_id);
        QCOMPARE(after->stage, session::ReviewStage::issued);
        QCOMPARE(after->signatures.size(), std::size_t{3}); // those of the issued body
        QVERIFY(!after->next);

        // The stored content is what the files state, and it states the records.
        auto content = session::stored_content(issued->certificate);
        OK(content);
        QCOMPARE(report::content_sha256(*content), *issued->certificate.content_sha256);
        QCOMPARE(content->customer.name, std::string("Acme Sensors S.r.l."));
        QCOMPARE(content->received_on, std::string("2026-12-01"));
        QCOMPARE(content->authorised_by, std::string("Full marco"));
        QCOMPARE(content->issued_by, std::string("Full giulia"));
        QCOMPARE(content->signatures.size(), std::size_t{3});
        QCOMPARE(content->conditions.temperature, std::string("(23.3 ± 0.2) °C"));
        QCOMPARE(content->results.size(), std::size_t{2});
        QVERIFY(contains(content->deviations.back(), "cable fault"));
        auto results = store::get_results(db, l.session_id);
        OK(results);
        for (std::size_t i = 0; i < results->size(); ++i) {
            for (int k = 0; k < 3; ++k) {
                QCOMPARE(content->results[i].S[static_cast<std::size_t>(k)], (*results)[i].S(k, k));
                QCOMPARE(content->results[i].U[static_cast<std::size_t>(k)],
                         (*results)[i].U_S(k, k));
            }
            const double ratio = 100.0 * (*results)[i].S(0, 1) / (*results)[i].S(0, 0);
            QCOMPARE(content->results[i].transverse_percent[0][0], ratio);
        }
        QVERIFY(!content->traceability.certificate_number.empty());

        // Both files are raw records; exporting gives them byte for byte.
        const QString out = labs_.path(QStringLiteral("out"));
        OK(session::export_certificate(db, issued->certificate, out));
        QFile pdf(out + QStringLiteral("/certificate.pdf"));
        QFile xml(out + QStringLiteral("/certificate.xml"));
        QVERIFY(pdf.open(QIODevice::ReadOnly) && xml.open(QIODevice::ReadOnly));
        const QByteArray pdf_bytes = pdf.readAll();
        const QByteArray xml_bytes = xml.readAll();
        QCOMPARE(pdf_bytes, issued->pdf);
        QCOMPARE(xml_bytes, issued->xml);

        // verify accepts both.
        for (const QByteArray* file : {&pdf_bytes, &xml_bytes}) {
            auto v = session::verify_certificate_file(db, *file);
            OK(v);
            QVERIFY2(v->intact, v->problems.empty() ? "" : v->problems.front().c_str());
            QCOMPARE(v->number, issued->certificate.number);
            QVERIFY(!v->earlier_key); // signed with the key in force
        }

        // Independent tools: the DCC against the official XSDs offline, its signature with the
        // stock xmlsec1, the PDF's signature with poppler's pdfsig.
        const QString schemas = QStringLiteral(TRIAXCAL_SCHEMAS);
        const Tool lint = run_tool(
            QStringLiteral(TRIAXCAL_XMLLINT),
            {QStringLiteral("--nonet"), QStringLiteral("--noout"), QStringLiteral("--schema"),
             schemas + QStringLiteral("/triaxcal_certificate_v1.xsd"), xml.fileName()},
            {QStringLiteral("XML_CATALOG_FILES=") + schemas + QStringLiteral("/catalog.xml")});
        QVERIFY2(lint.exit_code == 0, qPrintable(lint.output));
        write_file(labs_.path(QStringLiteral("lab.pem")),
                   QByteArray::fromStdString(key->certificate_pem));
        const Tool xmlsec =
            run_tool(QStringLiteral(TRIAXCAL_XMLSEC1),
                     {QStringLiteral("--verify"), QStringLiteral("--enabled-reference-uris"),
                      QStringLiteral("empty"), QStringLiteral("--trusted-pem"),
                      labs_.path(QStringLiteral("lab.pem")), xml.fileName()});
        QVERIFY2(xmlsec.exit_code == 0, qPrintable(xmlsec.output));
        const Tool pdfsig = run_tool(QStringLiteral(TRIAXCAL_PDFSIG), {pdf.fileName()});
        QVERIFY2(pdfsig.output.contains(QStringLiteral("Signature is Valid")),
                 qPrintable(pdfsig.output));

        // One changed byte in either file and verify fails.
        for (const QByteArray* file : {&pdf_bytes, &xml_bytes}) {
            for (double where : {0.3, 0.6, 0.97}) {
                QByteArray changed = *file;
                const auto at = static_cast<qsizetype>(where * static_cast<double>(changed.size()));
                changed[at] = static_cast<char>(changed[at] ^ 0x01);
                auto v = session::verify_certificate_file(db, changed);
                if (v) {
                    QVERIFY2(!v->intact, qPrintable(QStringLiteral("byte %1 changed").arg(at)));
                }
            }
        }
        // The database check is clean, and sees a certificate row changed behind its back.
        auto clean = store::check(db);
        OK(clean);
        QVERIFY(clean->ok());
        QSqlQuery q(db.connection());
        QVERIFY(q.exec(QStringLiteral("DROP TRIGGER certificates_issued_immutable")));
        QVERIFY(q.exec(QStringLiteral("UPDATE certificates SET content_json = "
                                      "replace(content_json, 'Acme', 'Acne')")));
        auto tampered = store::check(db);
        OK(tampered);
        QVERIFY(!tampered->ok());
        bool named = false;
        for (const store::Finding& f : tampered->findings) {
            named = named || (f.table == "certificates" && f.code == "data_changed" &&
                              f.row_id == issued->certificate.id);
        }
        QVERIFY(named);
        // verify too: the stored content no longer hashes to what the file states.
        auto v = session::verify_certificate_file(db, xml_bytes);
        OK(v);
        QVERIFY(!v->intact);
    }

    void an_issued_certificate_cannot_change_and_a_reissue_supersedes_it() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        auto key = session::ensure_laboratory_key(db, lab_actor);
        OK(key);
        approve(l, draft_request(l.session_id));
        auto first = session::issue_certificate(db, l.metrologist_id, l.session_id, *key);
        OK(first);
        // The row is immutable (trigger) and the results are frozen.
        QSqlQuery q(db.connection());
        QVERIFY(!q.exec(QStringLiteral("UPDATE certificates SET content_json = '{}' WHERE id = %1")
                            .arg(first->certificate.id)));
        QVERIFY(!q.exec(
            QStringLiteral("DELETE FROM certificates WHERE id = %1").arg(first->certificate.id)));
        // A new draft needs to supersede it, with a reason.
        auto plain =
            session::prepare_certificate_draft(db, l.operator_id, draft_request(l.session_id));
        QVERIFY(!plain.ok());
        QVERIFY2(contains(plain.error().message, "a correction is a reissue"),
                 plain.error().message.c_str());
        session::DraftRequest reissue = draft_request(l.session_id);
        reissue.supersedes_id = first->certificate.id;
        auto no_reason = session::prepare_certificate_draft(db, l.operator_id, reissue);
        QVERIFY(!no_reason.ok());
        reissue.reissue_reason = "the customer's address was wrong";
        evaluate(db, l.session_id); // the correction comes with a new evaluation
        approve(l, reissue);
        auto second = session::issue_certificate(db, l.metrologist_id, l.session_id, *key);
        OK(second);
        QVERIFY(second->certificate.number != first->certificate.number);
        QCOMPARE(second->certificate.supersedes_id, std::optional(first->certificate.id));
        auto content = session::stored_content(second->certificate);
        QCOMPARE(content->supersedes_number, first->certificate.number);
        QCOMPARE(content->supersedes_reason, reissue.reissue_reason);
        // The old one is superseded; verify of its file says so and names the new one.
        QCOMPARE(store::get_certificate(db, first->certificate.id)->status,
                 store::CertificateStatus::superseded);
        auto old = session::verify_certificate_file(db, first->xml);
        OK(old);
        QVERIFY(old->intact);
        QCOMPARE(old->status, store::CertificateStatus::superseded);
        QCOMPARE(old->superseded_by, second->certificate.number);
        auto check = store::check(db);
        OK(check);
        QVERIFY(check->ok());
    }

    void a_file_from_elsewhere_is_not_verified() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        auto key = session::ensure_laboratory_key(db, lab_actor);
        OK(key);
        approve(l, draft_request(l.session_id));
        auto issued = session::issue_certificate(db, l.metrologist_id, l.session_id, *key);
        OK(issued);
        // Another laboratory's database has never issued it, and has another key.
        CertificateLab other = lab();
        OK(session::ensure_laboratory_key(*other.db, lab_actor));
        auto v = session::verify_certificate_file(*other.db, issued->xml);
        OK(v);
        QVERIFY(!v->intact);
        QVERIFY(v->problems.size() >= 2); // not our key, not our record
        auto garbage = session::verify_certificate_file(db, QByteArray("not a certificate"));
        OK(garbage);
        QVERIFY(!garbage->intact);
    }

    // The key the simulated bench makes sits beside the database and is stored relative to it:
    // the database, its raw records and its key copied to another folder (the administrator's
    // guide's "moving the database") issue there with the same key, the old folder gone.
    void a_moved_database_keeps_its_key() {
        CertificateLab l = lab();
        auto key = session::ensure_laboratory_key(*l.db, lab_actor);
        OK(key);
        auto setting = store::get_setting(*l.db, "signing_identity");
        OK(setting);
        QVERIFY(setting->has_value());
        const QJsonObject identity =
            QJsonDocument::fromJson(QByteArray::fromStdString(**setting)).object();
        const QString stored = identity.value(QStringLiteral("key_file")).toString();
        QCOMPARE(stored, QFileInfo(l.db->path()).fileName() + QStringLiteral(".signing-key.pem"));

        QTemporaryDir elsewhere;
        const QString moved =
            elsewhere.filePath(QStringLiteral("moved/") + QFileInfo(l.db->path()).fileName());
        OK(store::backup(*l.db, moved));
        const QString old_key = l.db->path() + QStringLiteral(".signing-key.pem");
        QVERIFY(QFile::copy(old_key, moved + QStringLiteral(".signing-key.pem")));
        QVERIFY(QFile::rename(old_key, old_key + QStringLiteral(".gone")));
        {
            auto copy = store::Database::open(moved);
            OK(copy);
            auto moved_key = session::laboratory_key(*copy);
            OK(moved_key);
            QCOMPARE(moved_key->private_key_pem, key->private_key_pem);
        }
        // The original, its key gone, says which file it looked for and what to do.
        auto lost = session::laboratory_key(*l.db);
        QVERIFY(!lost);
        QVERIFY2(contains(lost.error().message, old_key.toStdString()),
                 lost.error().message.c_str());
        QVERIFY(QFile::rename(old_key + QStringLiteral(".gone"), old_key));

        // A key kept outside the database's folder is stored by its absolute path.
        const QString outside = elsewhere.filePath(QStringLiteral("keys/lab-key.pem"));
        QVERIFY(QDir().mkpath(QFileInfo(outside).absolutePath()));
        write_file(outside, QByteArray::fromStdString(key->private_key_pem));
        OK(session::install_laboratory_key(*l.db, lab_actor, outside, key->certificate_pem));
        auto again = store::get_setting(*l.db, "signing_identity");
        OK(again);
        QCOMPARE(QJsonDocument::fromJson(QByteArray::fromStdString(**again))
                     .object()
                     .value(QStringLiteral("key_file"))
                     .toString(),
                 QFileInfo(outside).absoluteFilePath());
        OK(session::laboratory_key(*l.db));
    }

    // A laboratory that installs a new key (its CA's, say) keeps what it issued before
    // verifiable: the replaced certificate is kept and verify accepts it, saying so.
    void a_key_change_keeps_earlier_certificates_verifiable() {
        CertificateLab l = lab();
        store::Database& db = *l.db;
        auto first = session::ensure_laboratory_key(db, lab_actor);
        OK(first);
        approve(l, draft_request(l.session_id));
        auto issued = session::issue_certificate(db, l.metrologist_id, l.session_id, *first);
        OK(issued);

        QTemporaryDir keys;
        const auto install_new_key = [&](const char* name) -> report::LabKey {
            auto key = report::create_self_signed_lab_key({name, "Full laboratory", 365});
            if (!key) {
                qFatal("%s", key.error().message.c_str());
            }
            const QString file = keys.filePath(QLatin1String(name) + QStringLiteral(".pem"));
            write_file(file, QByteArray::fromStdString(key->private_key_pem));
            auto ok = session::install_laboratory_key(db, lab_actor, file, key->certificate_pem);
            if (!ok) {
                qFatal("%s", ok.error().message.c_str());
            }
            return *key;
        };
        const report::LabKey second = install_new_key("second key");
        for (const QByteArray& file : {issued->pdf, issued->xml}) {
            auto v = session::verify_certificate_file(db, file);
            OK(v);
            QVERIFY2(v->intact, v->problems.empty() ? "" : v->problems.front().c_str());
            QVERIFY(v->earlier_key);
        }
        auto certificates = session::laboratory_certificates(db);
        OK(certificates);
        QCOMPARE(*certificates,
                 (std::vector<std::string>{second.certificate_pem, first->certificate_pem}));
        // The same certificate installed again is not "earlier"; a third key keeps both, newest
        // first.
        const QString again = keys.filePath(QStringLiteral("second-again.pem"));
        write_file(again, QByteArray::fromStdString(second.private_key_pem));
        OK(session::install_laboratory_key(db, lab_actor, again, second.certificate_pem));
        QCOMPARE(*session::laboratory_certificates(db),
                 (std::vector<std::string>{second.certificate_pem, first->certificate_pem}));
        const report::LabKey third = install_new_key("third key");
        QCOMPARE(*session::laboratory_certificates(db),
                 (std::vector<std::string>{third.certificate_pem, second.certificate_pem,
                                           first->certificate_pem}));
        auto v = session::verify_certificate_file(db, issued->xml);
        OK(v);
        QVERIFY(v->intact && v->earlier_key);
    }

    void missing_items_refuse_the_certificate_naming_them_data() {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("named");
        QTest::newRow("customer") << 0
                                  << QStringLiteral(
                                         "the customer's name (ISO/IEC 17025:2017 §7.8.2.1 e)");
        QTest::newRow("date of receipt")
            << 1
            << QStringLiteral("the date of receipt of the item (ISO/IEC 17025:2017 §7.8.2.1 h)");
        QTest::newRow("condition") << 2 << QStringLiteral("the condition of the item on receipt");
        QTest::newRow("laboratory address") << 3 << QStringLiteral("the laboratory's address");
    }
    void missing_items_refuse_the_certificate_naming_them() {
        QFETCH(int, which);
        QFETCH(QString, named);
        CertificateLab l = lab(which != 0);
        store::Database& db = *l.db;
        session::DraftRequest request = draft_request(l.session_id);
        if (which == 1) {
            request.details.received_on.clear();
        } else if (which == 2) {
            request.details.item_condition = " ";
        } else if (which == 3) {
            auto laboratory = store::get_laboratory(db);
            (*laboratory)->address.clear();
            OK(store::save_laboratory(db, lab_actor, **laboratory));
        }
        auto draft = session::prepare_certificate_draft(db, l.operator_id, request);
        QVERIFY(!draft.ok());
        QVERIFY2(contains(draft.error().message, named.toStdString()),
                 draft.error().message.c_str());
        QVERIFY(!session::review_status(db, l.session_id)->draft);
    }
};

QTEST_MAIN(TestCertificateIssue)
#include "test_certificate_issue.moc"
