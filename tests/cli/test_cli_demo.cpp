// `triaxcal-cli demo` end to end (issue 4's must-shows): the demo's sensitivities against the
// simulator's ground truth within their expanded uncertainties at every frequency, and the
// imeko2020 model's larger errors where the planes' spurious motion exceeds 1 %; crash safety:
// SIGKILLed at 20 seeded random moments and resumed each time, the final result equals an
// uninterrupted run's, no point is duplicated and `db check` passes; and `--export-run` writes
// a run directory whose `analyze` (into another database) reproduces the demo's result (to the
// rounding of the plane tables' amplitude-and-phase text).
//
// The ground truth comes from the simulator's own model of the sensor
// (SimulatedRig::mems_sensitivity_at), not from anything the engine computes.
#include <triaxcal/rig/sim/simulated_rig.hpp>
#include <triaxcal/session/auth.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/users.hpp>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <csignal>
#include <random>

using namespace triaxcal;

namespace {

struct Run {
    int code = -1;
    QByteArray out;
    QByteArray err;
};

Run cli(const QStringList& args, int timeout_ms = 900'000, const QByteArray& input = {}) {
    QProcess p;
    p.start(QStringLiteral(TRIAXCAL_CLI), args);
    if (!input.isEmpty()) {
        p.write(input);
    }
    p.closeWriteChannel();
    p.waitForFinished(timeout_ms);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

QJsonObject read_json(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    return QJsonDocument::fromJson(f.readAll()).object();
}

Eigen::Matrix3d matrix(const QJsonValue& v) {
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            m(r, c) = v.toArray()[r].toArray()[c].toDouble();
        }
    }
    return m;
}

/// The simulated sensor's true S at f (the demo's bench: same seed, same range).
Eigen::Matrix3d truth(std::uint64_t seed, double f) {
    auto sim = rig::sim::SimulatedRig::create(rig::sim::default_sim_config(seed));
    return sim ? sim->mems_sensitivity_at(f) : Eigen::Matrix3d::Zero();
}

/// The largest |x'|, |y'| spurious amplitude (relative) of any plane at f, from the database.
double max_spurious(store::Database& db, double f) {
    double worst = 0.0;
    auto planes = store::list_planes(db);
    for (const auto& p : planes ? *planes : std::vector<store::Plane>{}) {
        auto ch = store::current_plane_characterisation(db, p.id);
        if (!ch || !*ch) {
            continue;
        }
        auto at = engine::interpolate_plane((*ch)->characterisation, f);
        if (at) {
            worst = std::max({worst, std::abs(at->phasors.x), std::abs(at->phasors.y)});
        }
    }
    return worst;
}

/// Runs an independent tool (xmllint, xmlsec1, pdfsig): exit code and merged output.
std::pair<int, QString> tool(const QString& program, const QStringList& args,
                             const QString& env = {}) {
    QProcess p;
    QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
    if (!env.isEmpty()) {
        e.insert(env.section(QLatin1Char('='), 0, 0), env.section(QLatin1Char('='), 1));
    }
    p.setProcessEnvironment(e);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    p.waitForFinished(120000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAll())};
}

QByteArray read_file(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool write_file(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

/// The result without what names this database's rows or session (ids, uuid).
QJsonObject comparable(QJsonObject result) {
    result.remove(QStringLiteral("session"));
    QJsonArray positions;
    for (const QJsonValue& v : result.value(QStringLiteral("positions")).toArray()) {
        QJsonObject o = v.toObject();
        o.remove(QStringLiteral("point_id"));
        positions.append(o);
    }
    result.insert(QStringLiteral("positions"), positions);
    QJsonArray rejected;
    for (const QJsonValue& v : result.value(QStringLiteral("rejected")).toArray()) {
        QJsonObject o = v.toObject();
        o.remove(QStringLiteral("point_id"));
        rejected.append(o);
    }
    result.insert(QStringLiteral("rejected"), rejected);
    return result;
}

/// a and b agree: the same keys, lengths, strings and flags, numbers within the tolerance of
/// their field (relative 1e-9, ν_eff 1e-6; a budget line's contribution and share to 1e-8
/// absolute, its sensitivity coefficient c not compared: c·u is the contribution). `why` names
/// the first field that does not.
bool agree(const QJsonValue& a, const QJsonValue& b, const QString& path, QString& why) {
    const QString key = path.section(QLatin1Char('.'), -1).section(QLatin1Char('['), 0, 0);
    if (a.isDouble() && b.isDouble()) {
        const double x = a.toDouble(), y = b.toDouble();
        if (key == QLatin1String("c")) {
            return true;
        }
        const double tolerance =
            key == QLatin1String("contribution") || key == QLatin1String("share") ? 1e-8
            : key == QLatin1String("nu_eff") ? 1e-6 * std::abs(x)
                                             : 1e-9 * std::abs(x);
        if (std::abs(x - y) <= tolerance) {
            return true;
        }
        why = QStringLiteral("%1: %2 against %3").arg(path).arg(x, 0, 'g', 17).arg(y, 0, 'g', 17);
        return false;
    }
    if (a.type() != b.type()) {
        why = path + QStringLiteral(": not the same kind of value");
        return false;
    }
    if (a.isObject()) {
        const QJsonObject oa = a.toObject(), ob = b.toObject();
        if (oa.keys() != ob.keys()) {
            why = path + QStringLiteral(": keys differ");
            return false;
        }
        for (const QString& k : oa.keys()) {
            if (!agree(oa.value(k), ob.value(k), path + QLatin1Char('.') + k, why)) {
                return false;
            }
        }
        return true;
    }
    if (a.isArray()) {
        const QJsonArray aa = a.toArray(), ab = b.toArray();
        if (aa.size() != ab.size()) {
            why = path + QStringLiteral(": %1 against %2 entries").arg(aa.size()).arg(ab.size());
            return false;
        }
        for (qsizetype i = 0; i < aa.size(); ++i) {
            if (!agree(aa[i], ab[i], path + QStringLiteral("[%1]").arg(i), why)) {
                return false;
            }
        }
        return true;
    }
    if (a != b) {
        why = path + QStringLiteral(": ") + a.toVariant().toString() + QStringLiteral(" against ") +
              b.toVariant().toString();
        return false;
    }
    return true;
}

} // namespace

class TestCliDemo : public QObject {
    Q_OBJECT

private slots:
    void agrees_with_the_ground_truth_and_imeko2020_does_worse() {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("lab.sqlite"));
        const std::uint64_t seed = 1;
        Run rotation = cli({QStringLiteral("--db"), db, QStringLiteral("demo"),
                            QStringLiteral("--out"), dir.filePath(QStringLiteral("rotation"))});
        QVERIFY2(rotation.code == 0, rotation.err.right(2000).constData());
        Run imeko = cli({QStringLiteral("--db"), db, QStringLiteral("demo"),
                         QStringLiteral("--out"), dir.filePath(QStringLiteral("imeko")),
                         QStringLiteral("--model"), QStringLiteral("imeko2020")});
        QVERIFY2(imeko.code == 0, imeko.err.right(2000).constData());

        const QJsonObject r = read_json(dir.filePath(QStringLiteral("rotation/result.json")));
        const QJsonObject m = read_json(dir.filePath(QStringLiteral("imeko/result.json")));
        QCOMPARE(r.value(QStringLiteral("format")).toString(), QStringLiteral("triaxcal-result/1"));
        QCOMPARE(m.value(QStringLiteral("model")).toString(), QStringLiteral("imeko2020"));
        const QJsonArray rf = r.value(QStringLiteral("frequencies")).toArray();
        const QJsonArray mf = m.value(QStringLiteral("frequencies")).toArray();
        QCOMPARE(rf.size(), 29); // 5 Hz to 3150 Hz in 1/3 octaves, every one evaluated
        QCOMPARE(mf.size(), rf.size());

        auto opened = store::Database::open(db);
        QVERIFY(opened);
        double worst_ratio = 0.0;
        int spurious_frequencies = 0;
        for (qsizetype i = 0; i < rf.size(); ++i) {
            const QJsonObject fr = rf[i].toObject();
            const double f = fr.value(QStringLiteral("frequency_hz")).toDouble();
            const Eigen::Matrix3d T = truth(seed, f);
            const Eigen::Matrix3d S = matrix(fr.value(QStringLiteral("S")));
            const Eigen::Matrix3d U = matrix(fr.value(QStringLiteral("U_S")));
            for (int a = 0; a < 3; ++a) {
                for (int b = 0; b < 3; ++b) {
                    const double err = std::abs(S(a, b) - T(a, b));
                    worst_ratio = std::max(worst_ratio, err / U(a, b));
                    QVERIFY2(err <= U(a, b),
                             qPrintable(QStringLiteral("%1 Hz, S(%2,%3): |error| %4 > U %5")
                                            .arg(f)
                                            .arg(a)
                                            .arg(b)
                                            .arg(err)
                                            .arg(U(a, b))));
                }
            }
            // imeko2020 on the same records: worse wherever a plane moves sideways by > 1 %.
            if (max_spurious(*opened, f) > 0.01) {
                ++spurious_frequencies;
                const Eigen::Matrix3d Sm = matrix(mf[i].toObject().value(QStringLiteral("S")));
                const double e_rot = (S - T).cwiseAbs().maxCoeff();
                const double e_imeko = (Sm - T).cwiseAbs().maxCoeff();
                QVERIFY2(
                    e_imeko > e_rot,
                    qPrintable(QStringLiteral("%1 Hz: imeko2020 error %2 not above rotation's %3")
                                   .arg(f)
                                   .arg(e_imeko)
                                   .arg(e_rot)));
            }
        }
        qInfo("largest |error|/U over 29 frequencies × 9 elements: %.2f; %d frequencies with "
              "spurious motion above 1 %%",
              worst_ratio, spurious_frequencies);
        QVERIFY(spurious_frequencies > 0); // the bench does have such frequencies
    }

    // The uninterrupted fast run both tests below compare with, and its exported run directory.
    void initTestCase() {
        QVERIFY(dir_.isValid());
        QElapsedTimer clock;
        clock.start();
        Run whole = cli(
            QStringList{QStringLiteral("--db"), dir_.filePath(QStringLiteral("a.sqlite"))} + fast_ +
            QStringList{QStringLiteral("--out"), dir_.filePath(QStringLiteral("a")),
                        QStringLiteral("--export-run"), dir_.filePath(QStringLiteral("a-run"))});
        whole_ms_ = clock.elapsed();
        QVERIFY2(whole.code == 0, whole.err.right(2000).constData());
        whole_ = read_json(dir_.filePath(QStringLiteral("a/result.json")));
        QVERIFY(!whole_.isEmpty());
    }

    // analyze of the exported run, into a database that has never seen the demo, gives the
    // demo's result: the same records, judged and evaluated again, with the same seed.
    void the_exported_run_analyzed_gives_the_same_result() {
        QVERIFY(QFile::exists(dir_.filePath(QStringLiteral("a-run/run.json"))));
        const QString out = dir_.filePath(QStringLiteral("analyzed.json"));
        Run analyzed =
            cli({QStringLiteral("--db"), dir_.filePath(QStringLiteral("other.sqlite")),
                 QStringLiteral("analyze"), dir_.filePath(QStringLiteral("a-run")),
                 QStringLiteral("--out"), out, QStringLiteral("--seed"), QStringLiteral("11"),
                 QStringLiteral("--trials"), QStringLiteral("10000")});
        QVERIFY2(analyzed.code == 0, (analyzed.out + analyzed.err).right(3000).constData());
        // The structure, every string and flag, the plane names and the record counts are the
        // same; the numbers agree to rounding: the plane phasors stored as complex numbers are
        // written to planes/*.csv as amplitude and phase (FORMATS.md §3), which gives them back
        // to ~1e-15 relative. S then agrees to ~1e-13, U to ~1e-10 (GUM's numerical
        // derivatives), far below any uncertainty.
        QString why;
        QVERIFY2(
            agree(comparable(whole_), comparable(read_json(out)), QStringLiteral("result"), why),
            qPrintable(QStringLiteral("analyze of the export: ") + why));
    }

    // The demo ends by issuing both files, signed by the demo users: the DCC passes the official
    // schemas offline and the stock xmlsec1, the PDF's signature poppler's pdfsig; `verify`
    // accepts them and refuses one changed byte; `db check` refuses a changed row.
    void the_demo_issues_a_signed_certificate_that_verify_checks() {
        const QString out = dir_.filePath(QStringLiteral("a"));
        const QString db = dir_.filePath(QStringLiteral("a.sqlite"));
        const QString pdf = out + QStringLiteral("/certificate.pdf");
        const QString xml = out + QStringLiteral("/certificate.xml");
        QVERIFY(QFile::exists(pdf) && QFile::exists(xml));
        const QString schemas = QStringLiteral(TRIAXCAL_SCHEMAS);
        auto [lint, lint_out] =
            tool(QStringLiteral(TRIAXCAL_XMLLINT),
                 {QStringLiteral("--nonet"), QStringLiteral("--noout"), QStringLiteral("--schema"),
                  schemas + QStringLiteral("/triaxcal_certificate_v1.xsd"), xml},
                 QStringLiteral("XML_CATALOG_FILES=") + schemas + QStringLiteral("/catalog.xml"));
        QVERIFY2(lint == 0, qPrintable(lint_out));
        Run key =
            cli({QStringLiteral("--db"), db, QStringLiteral("certificate"), QStringLiteral("key")});
        QVERIFY2(key.code == 0 && key.out.startsWith("-----BEGIN CERTIFICATE-----"),
                 key.err.constData());
        QVERIFY(write_file(dir_.filePath(QStringLiteral("lab.pem")), key.out));
        auto [xmlsec, xmlsec_out] =
            tool(QStringLiteral(TRIAXCAL_XMLSEC1),
                 {QStringLiteral("--verify"), QStringLiteral("--enabled-reference-uris"),
                  QStringLiteral("empty"), QStringLiteral("--trusted-pem"),
                  dir_.filePath(QStringLiteral("lab.pem")), xml});
        QVERIFY2(xmlsec == 0, qPrintable(xmlsec_out));
        auto [pdfsig, pdfsig_out] = tool(QStringLiteral(TRIAXCAL_PDFSIG), {pdf});
        QVERIFY2(pdfsig_out.contains(QStringLiteral("Signature is Valid")), qPrintable(pdfsig_out));
        QVERIFY2(pdfsig_out.contains(QStringLiteral("TriaxCal demonstration laboratory")),
                 qPrintable(pdfsig_out));

        for (const QString& file : {pdf, xml}) {
            Run ok = cli({QStringLiteral("--db"), db, QStringLiteral("--json"),
                          QStringLiteral("verify"), file});
            QVERIFY2(ok.code == 0, (ok.out + ok.err).constData());
            const QJsonObject v = QJsonDocument::fromJson(ok.out).object();
            QVERIFY(v.value(QStringLiteral("intact")).toBool());
            QCOMPARE(v.value(QStringLiteral("status")).toString(), QStringLiteral("issued"));
            QByteArray bytes = read_file(file);
            const qsizetype at = bytes.size() / 2;
            bytes[at] = static_cast<char>(bytes[at] ^ 0x20);
            const QString changed = file + QStringLiteral(".changed");
            QVERIFY(write_file(changed, bytes));
            Run bad = cli({QStringLiteral("--db"), db, QStringLiteral("--json"),
                           QStringLiteral("verify"), changed});
            QVERIFY2(bad.code == 1, (bad.out + bad.err).constData());
            const QJsonObject b = QJsonDocument::fromJson(bad.out).object();
            QVERIFY2(!b.value(QStringLiteral("intact")).toBool(), bad.out.constData());
            QVERIFY(!b.value(QStringLiteral("problems")).toArray().isEmpty());
            // A status only for a certificate the database knows, never a default "issued".
            QVERIFY2(b.value(QStringLiteral("number")).toString().isEmpty()
                         ? b.value(QStringLiteral("status")).isNull()
                         : b.value(QStringLiteral("status")).toString() == QLatin1String("issued"),
                     bad.out.constData());
        }

        // A row of the certificate changed behind TriaxCal's back, in a backup copy.
        const QString copy = dir_.filePath(QStringLiteral("tampered.sqlite"));
        Run backup =
            cli({QStringLiteral("--db"), db, QStringLiteral("db"), QStringLiteral("backup"), copy});
        QVERIFY2(backup.code == 0, backup.err.constData());
        Run clean =
            cli({QStringLiteral("--db"), copy, QStringLiteral("db"), QStringLiteral("check")});
        QVERIFY2(clean.code == 0, (clean.out + clean.err).constData());
        {
            auto opened = store::Database::open(copy);
            QVERIFY(opened);
            QSqlQuery q(opened->connection());
            QVERIFY(q.exec(QStringLiteral("DROP TRIGGER certificates_issued_immutable")));
            QVERIFY(q.exec(
                QStringLiteral("UPDATE certificates SET issued_at = '2020-01-01T00:00:00.000Z'")));
            QVERIFY(q.exec(QStringLiteral(
                "CREATE TRIGGER certificates_issued_immutable BEFORE UPDATE ON certificates "
                "BEGIN SELECT 1; END")));
        }
        Run check = cli({QStringLiteral("--db"), copy, QStringLiteral("--json"),
                         QStringLiteral("db"), QStringLiteral("check")});
        QCOMPARE(check.code, 1);
        bool named = false;
        for (const QJsonValue& f : QJsonDocument::fromJson(check.out)
                                       .object()
                                       .value(QStringLiteral("findings"))
                                       .toArray()) {
            named = named || (f.toObject().value(QStringLiteral("table")).toString() ==
                                  QLatin1String("certificates") &&
                              f.toObject().value(QStringLiteral("code")).toString() ==
                                  QLatin1String("data_changed"));
        }
        QVERIFY2(named, check.out.constData());
    }

    // The review workflow headless: prepare, sign with the password on standard input (a wrong
    // one and an operator's approval refused), issue, export; on an analysed run.
    void the_review_runs_headless() {
        const QString db = dir_.filePath(QStringLiteral("review.sqlite"));
        Run analyzed = cli({QStringLiteral("--db"), db, QStringLiteral("analyze"),
                            dir_.filePath(QStringLiteral("a-run")), QStringLiteral("--out"),
                            dir_.filePath(QStringLiteral("review.json")),
                            QStringLiteral("--trials"), QStringLiteral("10000")});
        QVERIFY2(analyzed.code == 0, analyzed.err.right(2000).constData());
        const QString uuid = read_json(dir_.filePath(QStringLiteral("review.json")))
                                 .value(QStringLiteral("session"))
                                 .toObject()
                                 .value(QStringLiteral("uuid"))
                                 .toString();
        QVERIFY(!uuid.isEmpty());
        std::int64_t operator_id = 0;
        {
            auto opened = store::Database::open(db);
            QVERIFY(opened);
            const store::Actor a{std::nullopt, "tester", "review test set-up"};
            QVERIFY(store::save_laboratory(*opened, a, {"Lab", "Via 1, Torino", "", "", {}}));
            auto session = store::find_session(*opened, uuid.toStdString());
            QVERIFY(session && *session);
            operator_id = (*session)->operator_id;
            auto customer = store::insert_customer(*opened, a, {0, "Customer", "Via 2", "", {}});
            auto device = store::get_device(*opened, (*session)->device_id);
            QVERIFY(customer && device);
            device->customer_id = *customer;
            QVERIFY(store::update_device(*opened, a, *device));
            store::ConditionsReading r;
            r.session_id = (*session)->id;
            QVERIFY(store::record_conditions(*opened, a, r));
            auto hash = session::hash_password("a long password");
            QVERIFY(hash);
            QVERIFY(store::set_password_hash(*opened, a, operator_id, *hash));
            store::User m;
            m.username = "maria";
            m.full_name = "Maria Rossi";
            m.role = store::Role::metrologist;
            m.password_hash = *hash;
            QVERIFY(store::insert_user(*opened, a, m));
            QVERIFY(session::ensure_laboratory_key(*opened, a));
        }
        auto opened = store::Database::open(db);
        const std::string operator_name = store::get_user(*opened, operator_id)->username;
        const QString op = QString::fromStdString(operator_name);
        const QStringList base{QStringLiteral("--db"), db, QStringLiteral("--json"),
                               QStringLiteral("certificate")};
        Run prepared =
            cli(base + QStringList{QStringLiteral("prepare"), uuid, QStringLiteral("--by"), op,
                                   QStringLiteral("--received"), QStringLiteral("2026-12-01"),
                                   QStringLiteral("--condition"), QStringLiteral("as new")});
        QVERIFY2(prepared.code == 0, prepared.err.constData());
        QCOMPARE(QJsonDocument::fromJson(prepared.out)
                     .object()
                     .value(QStringLiteral("stage"))
                     .toString(),
                 QStringLiteral("awaiting_performed"));
        const auto sign = [&](const char* meaning, const QString& user,
                              const QByteArray& password) {
            return cli(base + QStringList{QStringLiteral("sign"), uuid, QStringLiteral("--meaning"),
                                          QLatin1String(meaning), QStringLiteral("--user"), user},
                       120000, password + "\n");
        };
        QCOMPARE(sign("performed", op, "wrong password").code, 1);
        QVERIFY2(sign("performed", op, "a long password").code == 0, "performed");
        Run refused = sign("reviewed", op, "a long password");
        QCOMPARE(refused.code, 1);
        QVERIFY2(refused.err.contains("only a metrologist"), refused.err.constData());
        QVERIFY(sign("reviewed", QStringLiteral("maria"), "a long password").code == 0);
        Run approved = sign("approved", QStringLiteral("maria"), "a long password");
        QVERIFY2(approved.code == 0, approved.err.constData());
        QCOMPARE(QJsonDocument::fromJson(approved.out)
                     .object()
                     .value(QStringLiteral("stage"))
                     .toString(),
                 QStringLiteral("approved"));
        const QString out = dir_.filePath(QStringLiteral("review-out"));
        Run issued = cli(base + QStringList{QStringLiteral("issue"), uuid, QStringLiteral("--by"),
                                            QStringLiteral("maria"), QStringLiteral("--out"), out});
        QVERIFY2(issued.code == 0, issued.err.constData());
        for (const char* name : {"/certificate.pdf", "/certificate.xml"}) {
            Run v = cli(
                {QStringLiteral("--db"), db, QStringLiteral("verify"), out + QLatin1String(name)});
            QVERIFY2(v.code == 0, v.err.constData());
        }
    }

    void killed_twenty_times_resumes_to_the_same_result() {
        const QTemporaryDir& dir = dir_;
        const QStringList& fast = fast_;
        const qint64 whole_ms = whole_ms_;
        const QString db = dir.filePath(QStringLiteral("b.sqlite"));
        const QStringList args =
            QStringList{QStringLiteral("--db"), db} + fast +
            QStringList{QStringLiteral("--out"), dir.filePath(QStringLiteral("b"))};
        // Moments up to a third of the whole run: the resumed runs have less left to do, and
        // one that finishes first loses its result.json, so the next run takes the completed
        // session up again (and may be killed while evaluating it).
        std::mt19937 rng(20261213);
        std::uniform_int_distribution<qint64> moment(20, std::max<qint64>(60, whole_ms / 3));
        int killed = 0;
        int finished = 0;
        while (killed < 20 && finished < 20) {
            QProcess p;
            p.start(QStringLiteral(TRIAXCAL_CLI), args);
            QVERIFY(p.waitForStarted());
            if (!p.waitForFinished(static_cast<int>(moment(rng)))) {
                ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
                p.waitForFinished();
                ++killed;
            } else {
                QCOMPARE(p.exitCode(), 0);
                ++finished;
                QFile::remove(dir.filePath(QStringLiteral("b/result.json")));
            }
        }
        QCOMPARE(killed, 20);
        QFile::remove(dir.filePath(QStringLiteral("b/result.json")));
        Run last = cli(args);
        QVERIFY2(last.code == 0, last.err.right(2000).constData());

        const QJsonObject& a = whole_;
        const QJsonObject b = read_json(dir.filePath(QStringLiteral("b/result.json")));
        QVERIFY(!a.isEmpty() && !b.isEmpty());
        QCOMPARE(b.value(QStringLiteral("positions")).toArray().size(), 40); // none twice
        const QJsonObject ca = comparable(a);
        const QJsonObject cb = comparable(b);
        for (const QString& key : ca.keys()) {
            QVERIFY2(ca.value(key) == cb.value(key),
                     qPrintable(QStringLiteral("result.json: %1 differs").arg(key)));
        }
        QCOMPARE(cb.keys(), ca.keys());

        Run check = cli({QStringLiteral("--db"), db, QStringLiteral("--json"), QStringLiteral("db"),
                         QStringLiteral("check")});
        QVERIFY2(check.code == 0, (check.out + check.err).right(3000).constData());
        QVERIFY(QJsonDocument::fromJson(check.out).object().value(QStringLiteral("ok")).toBool());
    }

private:
    QTemporaryDir dir_;
    const QStringList fast_{QStringLiteral("demo"), QStringLiteral("--fast"),
                            QStringLiteral("--seed"), QStringLiteral("11")};
    qint64 whole_ms_ = 0;
    QJsonObject whole_;
};

QTEST_GUILESS_MAIN(TestCliDemo)
#include "test_cli_demo.moc"
