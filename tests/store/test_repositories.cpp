// Round trips of the reference data: laboratory, settings and budget defaults, users,
// customers, devices, reference sensors with their calibrations, planes with their
// characterisations; and the triggers that keep calibration data unchanged.
#include "store_fixture.hpp"

#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/check.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/settings.hpp>
#include <triaxcal/store/users.hpp>

#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace triaxcal;
using namespace triaxcal::store;
using namespace triaxcal::store::testing;

namespace {

struct Fixture {
    QTemporaryDir dir;
    std::optional<Database> db;
    Fixture() {
        auto opened = Database::open(dir.filePath(QStringLiteral("lab.db")));
        if (opened) {
            db.emplace(std::move(*opened));
        }
    }
};

#define REQUIRE_OK(expr)                                                                           \
    do {                                                                                           \
        const auto& r_ = (expr);                                                                   \
        QVERIFY2(r_.ok(), r_ ? "" : r_.error().message.c_str());                                   \
    } while (false)

QString refused(QSqlDatabase& c, const QString& sql) {
    QSqlQuery q(c);
    return q.exec(sql) ? QString() : q.lastError().databaseText();
}

} // namespace

class TestRepositories : public QObject {
    Q_OBJECT
private slots:
    void laboratory_round_trip() {
        Fixture f;
        QVERIFY(f.db);
        auto none = get_laboratory(*f.db);
        REQUIRE_OK(none);
        QVERIFY(!*none);
        REQUIRE_OK(save_laboratory(*f.db, tester(),
                                   Laboratory{"Vibration Lab", "Strada delle Cacce 91, Torino",
                                              "LAT N° 000", "lab@example.org", ""}));
        REQUIRE_OK(
            save_laboratory(*f.db, tester("new address"),
                            Laboratory{"Vibration Lab", "Via Nuova 1", "LAT N° 000", "", ""}));
        auto lab = get_laboratory(*f.db);
        REQUIRE_OK(lab);
        QVERIFY(*lab);
        QCOMPARE(QString::fromStdString((*lab)->address), QStringLiteral("Via Nuova 1"));
        QCOMPARE(QString::fromStdString((*lab)->contact), QString());
        QVERIFY(!(*lab)->updated_at.empty());
        auto audit = list_audit(*f.db, AuditFilter{std::string("laboratory"), 1, {}, 0, false});
        REQUIRE_OK(audit);
        QCOMPARE(audit->size(), std::size_t(2));
        QCOMPARE(QString::fromStdString(audit->back().action), QStringLiteral("update"));
        QVERIFY(audit->back().old_value->find("Strada delle Cacce") != std::string::npos);
        QVERIFY(!save_laboratory(*f.db, tester(), Laboratory{}).ok());
    }

    void settings_and_budget_defaults() {
        Fixture f;
        QVERIFY(f.db);
        auto defaults = get_budget_defaults(*f.db);
        REQUIRE_OK(defaults);
        QCOMPARE(defaults->tilt_halfwidth_deg, engine::BudgetDefaults{}.tilt_halfwidth_deg);
        engine::BudgetDefaults b;
        b.reference_U_rel_percent = 0.45;
        b.tilt_halfwidth_deg = 0.05;
        b.rotation_halfwidth_deg = 1.0 / 3.0; // not a short decimal: must come back bit for bit
        b.spurious_phase_dof = 9.0;
        b.thd_model = engine::ThdModel::fundamental_bound;
        REQUIRE_OK(set_budget_defaults(*f.db, tester("lab policy 2026"), b));
        auto back = get_budget_defaults(*f.db);
        REQUIRE_OK(back);
        QCOMPARE(back->reference_U_rel_percent, 0.45);
        QCOMPARE(back->tilt_halfwidth_deg, 0.05);
        QCOMPARE(back->rotation_halfwidth_deg, 1.0 / 3.0);
        QCOMPARE(back->spurious_phase_dof, 9.0);
        QCOMPARE(back->thd_model, engine::ThdModel::fundamental_bound);
        QCOMPARE(back->daq_gain_halfwidth_rel, engine::BudgetDefaults{}.daq_gain_halfwidth_rel);
        b.tilt_halfwidth_deg = -1.0;
        auto negative = set_budget_defaults(*f.db, tester(), b);
        QVERIFY(!negative.ok());
        QVERIFY(negative.error().message.find("tilt_halfwidth_deg") != std::string::npos);
        auto wrong = budget_defaults_from_json(R"({"thd_model":"loud"})", "test");
        QVERIFY(!wrong.ok());
        QVERIFY(!budget_defaults_from_json(R"({"reference_k":"two"})", "test").ok());
        REQUIRE_OK(set_setting(*f.db, tester(), "lockout_attempts", "5"));
        auto five = get_setting(*f.db, "lockout_attempts");
        REQUIRE_OK(five);
        QCOMPARE(QString::fromStdString(**five), QStringLiteral("5"));
        QVERIFY(!set_setting(*f.db, tester(), "x", "{not json").ok());
        auto audit = list_audit(*f.db, AuditFilter{std::string("settings"), {}, {}, 0, false});
        REQUIRE_OK(audit);
        QCOMPARE(audit->size(), std::size_t(2));
        QVERIFY(audit->front().new_value->find("\"reference_U_rel_percent\":0.45") !=
                std::string::npos);
        auto report = check(*f.db);
        REQUIRE_OK(report);
        QVERIFY(report->ok());
    }

    void users_round_trip() {
        Fixture f;
        QVERIFY(f.db);
        User u;
        u.username = "Mario";
        u.full_name = "Mario Rossi";
        u.role = Role::metrologist;
        auto id = insert_user(*f.db, tester(), u);
        REQUIRE_OK(id);
        auto found = find_user(*f.db, "mario"); // case-insensitive
        REQUIRE_OK(found);
        QVERIFY(*found);
        QCOMPARE((*found)->id, *id);
        QCOMPARE((*found)->role, Role::metrologist);
        QVERIFY((*found)->active);
        QVERIFY(!(*found)->password_hash);
        QCOMPARE((*found)->failed_attempts, 0);
        REQUIRE_OK(set_password_hash(*f.db, tester("first password"), *id, "$argon2id$v=19$hash"));
        REQUIRE_OK(
            set_login_state(*f.db, tester("failed login"), *id,
                            LoginState{3, std::string("2026-12-13T10:00:00.000Z"), std::nullopt}));
        auto locked = get_user(*f.db, *id);
        REQUIRE_OK(locked);
        QCOMPARE(QString::fromStdString(*locked->password_hash),
                 QStringLiteral("$argon2id$v=19$hash"));
        QVERIFY(locked->password_changed_at);
        QCOMPARE(locked->failed_attempts, 3);
        QCOMPARE(QString::fromStdString(*locked->locked_until),
                 QStringLiteral("2026-12-13T10:00:00.000Z"));
        REQUIRE_OK(set_password_hash(*f.db, tester("reset by admin"), *id, "$argon2id$v=19$new"));
        auto reset = get_user(*f.db, *id);
        REQUIRE_OK(reset);
        QCOMPARE(reset->failed_attempts, 0);
        QVERIFY(!reset->locked_until);
        u.id = *id;
        u.active = false;
        u.role = Role::administrator;
        REQUIRE_OK(update_user(*f.db, tester("left the lab"), u));
        auto changed = get_user(*f.db, *id);
        REQUIRE_OK(changed);
        QVERIFY(!changed->active);
        QCOMPARE(changed->role, Role::administrator);
        QCOMPARE(QString::fromStdString(*changed->password_hash),
                 QStringLiteral("$argon2id$v=19$new"));
        User twin;
        twin.username = "MARIO";
        QVERIFY(!insert_user(*f.db, tester(), twin).ok());
        QVERIFY(!set_login_state(*f.db, tester(), *id, LoginState{0, std::string("tomorrow"), {}})
                     .ok());
        QVERIFY(!refused(f.db->connection(), QStringLiteral("DELETE FROM users")).isEmpty());
        QVERIFY(!parse_role("boss").ok());
        QCOMPARE(*parse_role("operator"), Role::operator_);
        auto users = list_users(*f.db);
        REQUIRE_OK(users);
        QCOMPARE(users->size(), std::size_t(1));
    }

    void customers_and_devices_round_trip() {
        Fixture f;
        QVERIFY(f.db);
        auto cid =
            insert_customer(*f.db, tester(), Customer{0, "ACME", "Via Po 1", "ops@acme", ""});
        REQUIRE_OK(cid);
        Device d;
        d.customer_id = *cid;
        d.manufacturer = "Bosch";
        d.model = "BMI270";
        d.serial = "0042";
        d.lsb_per_g = 16384;
        d.range_g = 2;
        d.odr_hz = 1600;
        d.notes = "board rev B";
        auto did = insert_device(*f.db, tester(), d);
        REQUIRE_OK(did);
        auto back = get_device(*f.db, *did);
        REQUIRE_OK(back);
        QCOMPARE(back->customer_id, std::optional<std::int64_t>(*cid));
        QCOMPARE(QString::fromStdString(back->model), QStringLiteral("BMI270"));
        QCOMPARE(back->lsb_per_g, 16384.0);
        QCOMPARE(back->odr_hz, 1600.0);
        QCOMPARE(QString::fromStdString(back->notes), QStringLiteral("board rev B"));
        auto found = find_device(*f.db, "Bosch", "BMI270", "0042");
        REQUIRE_OK(found);
        QVERIFY(*found && (*found)->id == *did);
        auto duplicate = insert_device(*f.db, tester(), d);
        QVERIFY(!duplicate.ok());
        QVERIFY2(duplicate.error().message.find("already exists") != std::string::npos,
                 duplicate.error().message.c_str());
        d.id = *did;
        d.odr_hz = 3200;
        d.customer_id.reset();
        REQUIRE_OK(update_device(*f.db, tester("wrong ODR"), d));
        back = get_device(*f.db, *did);
        REQUIRE_OK(back);
        QCOMPARE(back->odr_hz, 3200.0);
        QVERIFY(!back->customer_id);
        d.lsb_per_g = 0.0;
        QVERIFY(!update_device(*f.db, tester(), d).ok());
        d.lsb_per_g = 1.0;
        d.customer_id = 999; // no such customer
        auto dangling = update_device(*f.db, tester(), d);
        QVERIFY(!dangling.ok());
        QVERIFY2(dangling.error().message.find("does not exist") != std::string::npos,
                 dangling.error().message.c_str());
        REQUIRE_OK(
            update_customer(*f.db, tester("renamed"), Customer{*cid, "ACME srl", "", "", ""}));
        auto c = get_customer(*f.db, *cid);
        REQUIRE_OK(c);
        QCOMPARE(QString::fromStdString(c->name), QStringLiteral("ACME srl"));
        QVERIFY(!get_customer(*f.db, 77).ok());
        QVERIFY(!update_customer(*f.db, tester(), Customer{77, "x", "", "", ""}).ok());
        auto devices = list_devices(*f.db);
        REQUIRE_OK(devices);
        QCOMPARE(devices->size(), std::size_t(1));
    }

    void reference_sensors_and_calibrations() {
        Fixture f;
        QVERIFY(f.db);
        auto sid = insert_reference_sensor(*f.db, tester(),
                                           ReferenceSensor{0, "B&K", "8305", "123456", true, ""});
        REQUIRE_OK(sid);
        ReferenceCalibration c;
        c.sensor_id = *sid;
        c.certificate_number = "INRIM 25-0001";
        c.calibrated_by = "INRiM";
        c.calibrated_on = "2025-03-01";
        c.due_on = "2026-03-01";
        c.points = {{160.0, 0.0100217, -0.12, 0.3, 2.0}, {80.0, 0.010021, -0.1, 0.3, 2.0}};
        auto old_id = add_reference_calibration(*f.db, tester(), c);
        REQUIRE_OK(old_id);
        c.calibrated_on = "2026-02-20";
        c.due_on = "2027-02-20";
        c.points[0].sensitivity_v_per_ms2 = 0.0100231;
        auto new_id = add_reference_calibration(*f.db, tester(), c);
        REQUIRE_OK(new_id);
        auto current = current_reference_calibration(*f.db, *sid);
        REQUIRE_OK(current);
        QVERIFY(*current);
        QCOMPARE((*current)->id, *new_id);
        QCOMPARE((*current)->points.size(), std::size_t(2));
        QCOMPARE((*current)->points[0].frequency_hz, 80.0); // read back by frequency
        QCOMPARE((*current)->points[1].sensitivity_v_per_ms2, 0.0100231);
        QCOMPARE(QString::fromStdString((*current)->certificate_number),
                 QStringLiteral("INRIM 25-0001"));

        auto due = list_reference_sensors_due(*f.db, "2027-01-31", 30);
        REQUIRE_OK(due);
        QCOMPARE(due->size(), std::size_t(1));
        QCOMPARE(due->front().days_left, std::optional<int>(20));
        auto not_yet = list_reference_sensors_due(*f.db, "2026-06-01", 30);
        REQUIRE_OK(not_yet);
        QVERIFY(not_yet->empty());

        // A wrong entry is withdrawn with its reason, never edited; the older one is current again.
        REQUIRE_OK(withdraw_reference_calibration(*f.db, tester("certificate number typed wrong"),
                                                  *new_id));
        current = current_reference_calibration(*f.db, *sid);
        REQUIRE_OK(current);
        QCOMPARE((*current)->id, *old_id);
        auto withdrawn = get_reference_calibration(*f.db, *new_id);
        REQUIRE_OK(withdrawn);
        QCOMPARE(withdrawn->status, RecordStatus::withdrawn);
        QCOMPARE(QString::fromStdString(withdrawn->withdrawn_reason),
                 QStringLiteral("certificate number typed wrong"));
        auto overdue = list_reference_sensors_due(*f.db, "2026-06-01", 30);
        REQUIRE_OK(overdue);
        QCOMPARE(overdue->size(), std::size_t(1));
        QVERIFY(*overdue->front().days_left < 0);
        QVERIFY(!withdraw_reference_calibration(*f.db, tester(), *new_id).ok()); // once only
        QSqlDatabase& db = f.db->connection();
        QVERIFY(!refused(db, QStringLiteral("UPDATE reference_calibration_points SET k = 3"))
                     .isEmpty());
        QVERIFY(!refused(db, QStringLiteral("DELETE FROM reference_calibration_points")).isEmpty());
        QVERIFY(
            !refused(db, QStringLiteral("UPDATE reference_calibrations SET due_on = '2030-01-01'"))
                 .isEmpty());
        QVERIFY(!refused(db, QStringLiteral("DELETE FROM reference_calibrations")).isEmpty());

        ReferenceCalibration bad = c;
        bad.due_on = "2026-01-01";
        QVERIFY(!add_reference_calibration(*f.db, tester(), bad).ok());
        bad = c;
        bad.points.push_back(bad.points[0]);
        QVERIFY(!add_reference_calibration(*f.db, tester(), bad).ok());
        bad = c;
        bad.calibrated_on = "2026-02-30";
        QVERIFY(!add_reference_calibration(*f.db, tester(), bad).ok());
        QVERIFY(!insert_reference_sensor(*f.db, tester(),
                                         ReferenceSensor{0, "B&K", "8305", "123456", true, ""})
                     .ok());
        auto without = insert_reference_sensor(*f.db, tester(),
                                               ReferenceSensor{0, "PCB", "301A", "9", true, ""});
        REQUIRE_OK(without);
        auto all_due = list_reference_sensors_due(*f.db, "2026-06-01", 30);
        REQUIRE_OK(all_due);
        QCOMPARE(all_due->size(), std::size_t(2));
        QVERIFY(!all_due->front().calibration_id); // never calibrated comes first
        auto report = check(*f.db);
        REQUIRE_OK(report);
        QVERIFY2(report->ok(),
                 report->findings.empty() ? "" : report->findings.front().message.c_str());
    }

    void plane_characterisations_round_trip_exactly() {
        Fixture f;
        QVERIFY(f.db);
        auto pid = insert_plane(*f.db, tester(), Plane{0, "P35", 35.0, "35° aluminium", true, ""});
        REQUIRE_OK(pid);
        PlaneCharacterisationRecord r;
        r.plane_id = *pid;
        r.measured_at = "2026-11-02T08:30:00.000Z";
        r.characterisation = sample_characterisation(35.0);
        r.characterisation.points[1].phasors.x = Complex(0.1 / 3.0, -std::sqrt(2.0) * 1e-3);
        r.notes = "after re-gluing the target";
        auto ldv =
            store_raw_record(*f.db, pseudo_bytes("ldv x 80", 2048), "float64le", R"({"axis":"x"})");
        REQUIRE_OK(ldv);
        r.raw.resize(r.characterisation.points.size());
        r.raw[1].x = *ldv;
        auto cid = add_plane_characterisation(*f.db, tester(), r);
        REQUIRE_OK(cid);
        auto back = get_plane_characterisation(*f.db, *cid);
        REQUIRE_OK(back);
        QCOMPARE(QString::fromStdString(back->characterisation.id), QStringLiteral("P35"));
        QCOMPARE(back->characterisation.tilt_deg, 35.0);
        QCOMPARE(back->characterisation.a_ref_rms, 10.0);
        QCOMPARE(back->characterisation.points.size(), r.characterisation.points.size());
        for (std::size_t i = 0; i < r.characterisation.points.size(); ++i) {
            const auto& a = r.characterisation.points[i];
            const auto& b = back->characterisation.points[i];
            QCOMPARE(b.frequency_hz, a.frequency_hz);
            QVERIFY(b.phasors.x == a.phasors.x && b.phasors.y == a.phasors.y &&
                    b.phasors.z == a.phasors.z);
            QCOMPARE(b.u_amplitude_ms2, a.u_amplitude_ms2);
            QCOMPARE(b.u_phase_deg, a.u_phase_deg);
        }
        QCOMPARE(back->raw.size(), r.characterisation.points.size());
        QVERIFY(back->raw[1].x && back->raw[1].x->sha256 == ldv->sha256);
        QCOMPARE(QString::fromStdString(back->raw[1].x->format), QStringLiteral("float64le"));
        QVERIFY(!back->raw[0].x && !back->raw[1].y);
        QCOMPARE(QString::fromStdString(back->notes), QStringLiteral("after re-gluing the target"));
        // The engine interpolates what the store gives back.
        auto at = engine::interpolate_plane(back->characterisation, 80.0);
        REQUIRE_OK(at);
        QVERIFY(at->phasors.x == r.characterisation.points[1].phasors.x);

        auto status = list_plane_status(*f.db);
        REQUIRE_OK(status);
        QCOMPARE(status->size(), std::size_t(1));
        QCOMPARE(status->front().characterisation_id, std::optional<std::int64_t>(*cid));
        QCOMPARE(QString::fromStdString(*status->front().measured_at),
                 QStringLiteral("2026-11-02T08:30:00.000Z"));

        PlaneCharacterisationRecord wrong = r;
        wrong.characterisation.id = "P55";
        QVERIFY(!add_plane_characterisation(*f.db, tester(), wrong).ok());
        wrong = r;
        wrong.characterisation.points.push_back(wrong.characterisation.points.back());
        wrong.raw.clear();
        QVERIFY(!add_plane_characterisation(*f.db, tester(), wrong).ok());
        wrong = r;
        wrong.raw.pop_back();
        QVERIFY(!add_plane_characterisation(*f.db, tester(), wrong).ok());

        REQUIRE_OK(withdraw_plane_characterisation(*f.db, tester("target came loose"), *cid));
        auto current = current_plane_characterisation(*f.db, *pid);
        REQUIRE_OK(current);
        QVERIFY(!*current);
        QSqlDatabase& db = f.db->connection();
        QVERIFY(!refused(db, QStringLiteral("UPDATE plane_characterisation_points SET x_re = 0"))
                     .isEmpty());
        QVERIFY(!refused(db, QStringLiteral("UPDATE plane_characterisations SET a_ref_rms = 9"))
                     .isEmpty());
        QVERIFY(!refused(db, QStringLiteral("DELETE FROM raw_records")).isEmpty());
        QVERIFY(!refused(db, QStringLiteral("UPDATE raw_records SET size_bytes = 1")).isEmpty());
        QVERIFY(!insert_plane(*f.db, tester(), Plane{0, "P35", 35.0, "", true, ""}).ok());
        QVERIFY(!insert_plane(*f.db, tester(), Plane{0, "P95", 95.0, "", true, ""}).ok());
        REQUIRE_OK(
            update_plane(*f.db, tester("retired"), Plane{*pid, "P35", 35.0, "retired", false, ""}));
        auto planes = list_planes(*f.db);
        REQUIRE_OK(planes);
        QCOMPARE(planes->size(), std::size_t(1));
        QVERIFY(!planes->front().active);
        auto report = check(*f.db);
        REQUIRE_OK(report);
        QVERIFY2(report->ok(),
                 report->findings.empty() ? "" : report->findings.front().message.c_str());
    }
};

QTEST_GUILESS_MAIN(TestRepositories)
#include "test_repositories.moc"
