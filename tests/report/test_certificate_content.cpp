// The certificate's content: its canonical JSON and hashes, and the completeness check that
// refuses a certificate lacking an item of ISO/IEC 17025:2017 §7.8.2.1 / §7.8.4.1, naming it.
#include "sample_content.hpp"

#include <triaxcal/report/certificate_content.hpp>
#include <triaxcal/report/lab_key.hpp>

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <cmath>
#include <functional>
#include <limits>

using namespace triaxcal::report;

namespace {

struct Removal {
    const char* name;
    std::function<void(CertificateContent&)> remove;
    const char* key;    ///< the MissingItem::key expected
    const char* clause; ///< its clause
    Completeness level = Completeness::body;
};

const std::vector<Removal>& removals() {
    static const std::vector<Removal> table = {
        {"title", [](CertificateContent& c) { c.title.clear(); }, "title", "§7.8.2.1 a"},
        {"laboratory", [](CertificateContent& c) { c.laboratory.name = "  "; }, "laboratory",
         "§7.8.2.1 b"},
        {"laboratory address", [](CertificateContent& c) { c.laboratory.address.clear(); },
         "laboratory_address", "§7.8.2.1 b"},
        {"place", [](CertificateContent& c) { c.place.clear(); }, "place", "§7.8.2.1 c"},
        {"number", [](CertificateContent& c) { c.number.clear(); }, "number", "§7.8.2.1 d"},
        {"customer", [](CertificateContent& c) { c.customer.name.clear(); }, "customer",
         "§7.8.2.1 e"},
        {"customer contact",
         [](CertificateContent& c) {
             c.customer.address.clear();
             c.customer.contact.clear();
         },
         "customer_contact", "§7.8.2.1 e"},
        {"method", [](CertificateContent& c) { c.method.clear(); }, "method", "§7.8.2.1 f"},
        {"correction model", [](CertificateContent& c) { c.correction_model.clear(); },
         "correction_model", "§7.8.2.1 f"},
        {"planes", [](CertificateContent& c) { c.planes.clear(); }, "planes", "§7.8.2.1 f"},
        {"plane characterisation date",
         [](CertificateContent& c) { c.planes[1].characterised_on = "2026-13-01"; },
         "plane_characterisation", "§7.8.2.1 f"},
        {"item serial", [](CertificateContent& c) { c.item.serial.clear(); }, "item",
         "§7.8.2.1 g"},
        {"item model", [](CertificateContent& c) { c.item.model.clear(); }, "item", "§7.8.2.1 g"},
        {"item condition", [](CertificateContent& c) { c.item.condition.clear(); },
         "item_condition", "§7.8.2.1 g"},
        {"date of receipt", [](CertificateContent& c) { c.received_on.clear(); }, "received_on",
         "§7.8.2.1 h"},
        {"date of calibration", [](CertificateContent& c) { c.calibrated_from = "yesterday"; },
         "calibrated_on", "§7.8.2.1 i"},
        {"calibration dates reversed",
         [](CertificateContent& c) { c.calibrated_to = "2026-12-01"; }, "calibrated_on",
         "§7.8.2.1 i"},
        {"scope statement", [](CertificateContent& c) { c.scope_statement.clear(); },
         "scope_statement", "§7.8.2.1 l"},
        {"unit", [](CertificateContent& c) { c.unit.clear(); }, "unit", "§7.8.2.1 m"},
        {"results", [](CertificateContent& c) { c.results.clear(); }, "results", "§7.8.2.1 m"},
        {"a result not a number",
         [](CertificateContent& c) { c.results[1].S[1] = std::numeric_limits<double>::quiet_NaN(); },
         "results", "§7.8.2.1 m"},
        {"an uncertainty missing",
         [](CertificateContent& c) {
             c.results[0].U[2] = std::numeric_limits<double>::infinity();
         },
         "results", "§7.8.2.1 m"},
        {"a coverage factor missing", [](CertificateContent& c) { c.results[2].k[0] = 0.0; },
         "results", "§7.8.2.1 m"},
        {"GUM failure not named",
         [](CertificateContent& c) { c.results[2].gum_not_validated.clear(); }, "gum_validation",
         "§7.8.4.1 a"},
        {"authorising person", [](CertificateContent& c) { c.authorised_by.clear(); },
         "authorised_by", "§7.8.2.1 o", Completeness::issued},
        {"uncertainty statement", [](CertificateContent& c) { c.uncertainty_statement.clear(); },
         "uncertainty_statement", "§7.8.4.1 a"},
        {"coverage probability", [](CertificateContent& c) { c.coverage_probability = 0.0; },
         "coverage_probability", "§7.8.4.1 a"},
        {"environmental conditions",
         [](CertificateContent& c) { c.conditions.temperature.clear(); }, "conditions",
         "§7.8.4.1 b"},
        {"traceability: reference",
         [](CertificateContent& c) { c.traceability.reference_description.clear(); },
         "traceability", "§7.8.4.1 c"},
        {"traceability: certificate",
         [](CertificateContent& c) { c.traceability.certificate_number.clear(); },
         "traceability", "§7.8.4.1 c"},
        {"adjustment", [](CertificateContent& c) { c.adjustment.clear(); }, "adjustment",
         "§7.8.4.1 d"},
        {"conformity", [](CertificateContent& c) { c.conformity.clear(); }, "conformity",
         "§7.8.4.1 e"},
        {"reissue reason",
         [](CertificateContent& c) { c.supersedes_number = "TXC-2026-0001"; },
         "supersedes_reason", "§7.8.2.1 d"},
        {"date of issue", [](CertificateContent& c) { c.issued_on.clear(); }, "issued_on",
         "§7.8.2.1 j", Completeness::issued},
        {"issuer", [](CertificateContent& c) { c.issued_by.clear(); }, "issued_by", "§7.8.2.1 o",
         Completeness::issued},
        {"performed signature",
         [](CertificateContent& c) { c.signatures.erase(c.signatures.begin()); },
         "performed_signature", "§7.8.2.1 o", Completeness::issued},
        {"reviewed signature", [](CertificateContent& c) { c.signatures[1].signer_name.clear(); },
         "reviewed_signature", "§7.8.2.1 o", Completeness::issued},
        {"approved signature", [](CertificateContent& c) { c.signatures.pop_back(); },
         "approved_signature", "§7.8.2.1 o", Completeness::issued},
    };
    return table;
}

} // namespace

class TestCertificateContent : public QObject {
    Q_OBJECT

private slots:
    void sample_is_complete() {
        const CertificateContent c = test::sample_content();
        const auto body = check_completeness(c, Completeness::body);
        QVERIFY2(body.empty(), describe_missing(body).c_str());
        const auto issued = check_completeness(c, Completeness::issued);
        QVERIFY2(issued.empty(), describe_missing(issued).c_str());
    }

    void removing_an_item_is_refused_naming_it_data() {
        QTest::addColumn<int>("index");
        for (std::size_t i = 0; i < removals().size(); ++i) {
            QTest::newRow(removals()[i].name) << static_cast<int>(i);
        }
    }
    void removing_an_item_is_refused_naming_it() {
        QFETCH(int, index);
        const Removal& r = removals()[static_cast<std::size_t>(index)];
        CertificateContent c = test::sample_content();
        r.remove(c);
        const auto missing = check_completeness(c, Completeness::issued);
        QCOMPARE(missing.size(), std::size_t{1}); // exactly the item removed
        QCOMPARE(QString::fromStdString(missing[0].key), QString::fromLatin1(r.key));
        QVERIFY2(missing[0].clause.find(r.clause) != std::string::npos, missing[0].clause.c_str());
        QVERIFY(!missing[0].what.empty());
        const std::string message = describe_missing(missing);
        QVERIFY(message.find(missing[0].what) != std::string::npos);
        QVERIFY(message.find(r.clause) != std::string::npos);
        // The body level ignores what only the issue adds, and sees everything else.
        const auto body = check_completeness(c, Completeness::body);
        QCOMPARE(body.size(), r.level == Completeness::body ? std::size_t{1} : std::size_t{0});
    }

    void canonical_json_is_sorted_compact_and_hashed() {
        const CertificateContent c = test::sample_content();
        const QByteArray compact = QJsonDocument(content_json(c)).toJson(QJsonDocument::Compact);
        QVERIFY(compact.startsWith("{\"adjustment\":")); // keys in sorted order
        const QByteArray expected =
            QCryptographicHash::hash(compact, QCryptographicHash::Sha256).toHex();
        QCOMPARE(QByteArray::fromStdString(content_sha256(c)), expected);
        QCOMPARE(content_sha256(c).size(), std::size_t{64});
    }

    void body_excludes_what_the_issue_adds() {
        CertificateContent c = test::sample_content();
        const std::string body = body_sha256(c);
        const std::string content = content_sha256(c);
        QVERIFY(body != content);
        c.signatures.pop_back();
        c.issued_on = "2027-01-01";
        c.issued_by = "someone else";
        QCOMPARE(body_sha256(c), body);   // what the signatories signed is unchanged
        QVERIFY(content_sha256(c) != content);
        const QJsonObject json = body_json(c);
        QVERIFY(!json.contains("signatures"));
        QVERIFY(!json.contains("issued_on"));
    }

    void every_field_changes_the_hash_data() {
        QTest::addColumn<int>("index");
        for (std::size_t i = 0; i < removals().size(); ++i) {
            if (removals()[i].level == Completeness::body) {
                QTest::newRow(removals()[i].name) << static_cast<int>(i);
            }
        }
    }
    void every_field_changes_the_hash() {
        QFETCH(int, index);
        CertificateContent c = test::sample_content();
        const std::string before = body_sha256(c);
        removals()[static_cast<std::size_t>(index)].remove(c);
        QVERIFY(body_sha256(c) != before);
    }

    void a_digit_of_a_result_changes_the_hash() {
        CertificateContent c = test::sample_content();
        const std::string before = body_sha256(c);
        c.results[1].S[0] = std::nextafter(c.results[1].S[0], 1e9);
        QVERIFY(body_sha256(c) != before);
    }

    void json_reads_back_to_the_same_content() {
        const CertificateContent c = test::sample_content();
        auto back = content_from_json(content_json(c));
        QVERIFY2(back.ok(), back ? "" : back.error().message.c_str());
        QCOMPARE(content_json(*back), content_json(c));
        QCOMPARE(content_sha256(*back), content_sha256(c));
        QCOMPARE(back->results[2].gum_not_validated.front(), std::string("Szx"));
        auto body = content_from_json(body_json(c));
        QVERIFY(body.ok());
        QCOMPARE(body_sha256(*body), body_sha256(c));
        QVERIFY(body->signatures.empty());
        QJsonObject broken = content_json(c);
        broken.insert("number", 42);
        auto refused = content_from_json(broken);
        QVERIFY(!refused.ok());
        QVERIFY(refused.error().message.find("'number'") != std::string::npos);
    }

    void non_finite_numbers_are_null_not_garbage() {
        CertificateContent c = test::sample_content();
        c.results[0].S[0] = std::numeric_limits<double>::quiet_NaN();
        const QJsonObject json = body_json(c);
        const QJsonValue s = json["results"].toArray()[0].toObject()["S"].toArray()[0];
        QVERIFY(s.isNull());
    }
};

QTEST_GUILESS_MAIN(TestCertificateContent)
#include "test_certificate_content.moc"
