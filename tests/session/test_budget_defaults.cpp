// The laboratory's budget defaults (budget_defaults.hpp, METHOD.md §6: "all editable, stored with
// each calibration"): an active metrologist changes them with a reason, every change is in the
// audit trail with its user, reason and old and new values; anyone else, a blank reason or a
// value out of range is refused, naming why, and changes nothing; a calibration session keeps
// the defaults in force when it was created, so a change applies to later calibrations only.
#include "result_checks.hpp"

#include <triaxcal/session/budget_defaults.hpp>
#include <triaxcal/session/calibration_setup.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/store/audit.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/settings.hpp>
#include <triaxcal/store/users.hpp>

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

using namespace triaxcal;

namespace {

using triaxcal::test::contains;

const store::Actor setup_actor{std::nullopt, "tester", "budget defaults test"};

// Every field of engine::BudgetDefaults, exactly (the JSON round trip keeps doubles bit for bit).
bool same(const engine::BudgetDefaults& a, const engine::BudgetDefaults& b) {
    return a.reference_sensitivity == b.reference_sensitivity &&
           a.reference_U_rel_percent == b.reference_U_rel_percent &&
           a.reference_k == b.reference_k && a.daq_gain_halfwidth_rel == b.daq_gain_halfwidth_rel &&
           a.tilt_halfwidth_deg == b.tilt_halfwidth_deg &&
           a.rotation_halfwidth_deg == b.rotation_halfwidth_deg &&
           a.spurious_amplitude_halfwidth_ms2 == b.spurious_amplitude_halfwidth_ms2 &&
           a.spurious_phase_u_deg == b.spurious_phase_u_deg &&
           a.spurious_phase_dof == b.spurious_phase_dof && a.thd_model == b.thd_model;
}

std::string describe(const engine::BudgetDefaults& d) { return store::budget_defaults_to_json(d); }

#define SAME_DEFAULTS(actual, expected)                                                           \
    do {                                                                                          \
        const engine::BudgetDefaults a_ = (actual);                                               \
        const engine::BudgetDefaults e_ = (expected);                                             \
        QVERIFY2(same(a_, e_), ("got " + describe(a_) + ", expected " + describe(e_)).c_str());   \
    } while (false)

// The budget defaults inside an audit row's settings value (what set_setting writes: the
// settings row, {"key": …, "value_json": {…}, "updated_at": …}, its JSON column embedded as
// JSON; a JSON text in a string is read too).
std::optional<engine::BudgetDefaults> defaults_in_audit_value(const std::string& value) {
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(value));
    if (!doc.isObject()) {
        return std::nullopt;
    }
    const QJsonObject row = doc.object();
    if (row.value(QStringLiteral("key")).toString() != QLatin1String("budget_defaults")) {
        return std::nullopt;
    }
    const QJsonValue value_json = row.value(QStringLiteral("value_json"));
    std::string text;
    if (value_json.isObject()) {
        text = QJsonDocument(value_json.toObject()).toJson(QJsonDocument::Compact).toStdString();
    } else if (value_json.isString()) {
        text = value_json.toString().toStdString();
    } else {
        return std::nullopt;
    }
    auto d = store::budget_defaults_from_json(text, "audit row");
    if (!d) {
        return std::nullopt;
    }
    return *d;
}

// The demonstration laboratory (its operator and metrologist, the simulated MEMS, the reference
// and the six planes) in a database of its own, plus an administrator.
struct Lab {
    QTemporaryDir dir;
    std::optional<store::Database> db;
    session::DemoLab demo;
    std::int64_t administrator_id = 0;
};

bool open_lab(Lab& lab) {
    if (!lab.dir.isValid()) {
        qWarning("no temporary folder");
        return false;
    }
    auto db = store::Database::open(lab.dir.filePath(QStringLiteral("lab.sqlite")));
    if (!db) {
        qWarning("%s", db.error().message.c_str());
        return false;
    }
    lab.db.emplace(std::move(*db));
    auto demo = session::prepare_demo_lab(*lab.db, session::demo_sim_config(1, lab.db->today()));
    if (!demo) {
        qWarning("%s", demo.error().message.c_str());
        return false;
    }
    lab.demo = *demo;
    store::User admin;
    admin.username = "ada";
    admin.full_name = "Ada Administrator";
    admin.role = store::Role::administrator;
    auto id = store::insert_user(*lab.db, setup_actor, admin);
    if (!id) {
        qWarning("%s", id.error().message.c_str());
        return false;
    }
    lab.administrator_id = *id;
    return true;
}

std::size_t audit_rows(store::Database& db) {
    auto trail = store::list_audit(db, {});
    return trail ? trail->size() : 0;
}

std::vector<store::AuditEntry> settings_rows(store::Database& db) {
    store::AuditFilter f;
    f.table_name = "settings";
    auto trail = store::list_audit(db, f);
    return trail ? *trail : std::vector<store::AuditEntry>{};
}

// A small plan: the demo's positions (every plane) at two frequencies.
session::CalibrationPlan small_plan() {
    session::DemoOptions o;
    o.fast = true;
    session::CalibrationPlan plan = session::demo_plan(o);
    plan.frequencies_hz = {80.0, 630.0};
    return plan;
}

// An ideal characterisation (z' = 1, no lateral motion, small uncertainties) of every plane the
// plan mounts, at its frequencies: plane code → characterisation id.
std::map<std::string, std::int64_t> characterise(Lab& lab, const session::CalibrationPlan& plan) {
    std::map<std::string, std::int64_t> ids;
    for (const session::PlannedPosition& p : plan.positions) {
        if (ids.count(p.plane_id) != 0) {
            continue;
        }
        store::PlaneCharacterisationRecord r;
        r.plane_id = lab.demo.planes.at(p.plane_id);
        r.measured_at = lab.db->today();
        r.operator_id = lab.demo.operator_id;
        r.characterisation.id = p.plane_id;
        r.characterisation.a_ref_rms = 10.0;
        for (double f : plan.frequencies_hz) {
            engine::PlanePoint point;
            point.frequency_hz = f;
            point.phasors = {{0.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}};
            point.u_amplitude_ms2 = 0.001;
            point.u_phase_deg = 0.5;
            r.characterisation.points.push_back(point);
        }
        r.notes = "ideal plane for the budget defaults test";
        auto id = store::add_plane_characterisation(*lab.db, setup_actor, r);
        if (!id) {
            qWarning("%s", id.error().message.c_str());
            return {};
        }
        ids[p.plane_id] = *id;
    }
    return ids;
}

Result<std::int64_t> new_calibration(Lab& lab, const session::CalibrationPlan& plan,
                                     const std::map<std::string, std::int64_t>& planes,
                                     std::uint64_t seed) {
    session::CalibrationRequest request;
    request.device_id = lab.demo.device_id;
    request.customer_id = lab.demo.customer_id;
    request.reference_calibration_id = lab.demo.reference_calibration_id;
    request.operator_id = lab.demo.operator_id;
    request.plan = plan;
    request.seed = seed;
    request.characterisations = planes;
    const store::Actor op{lab.demo.operator_id, "demo-operator", "budget defaults test session"};
    return session::create_calibration_session(*lab.db, op, request);
}

Result<engine::BudgetDefaults> stored_with_session(store::Database& db, std::int64_t session_id) {
    auto s = store::get_session(db, session_id);
    if (!s) {
        return s.error();
    }
    return store::budget_defaults_from_json(s->budget_defaults_json, "the stored session");
}

} // namespace

class TestBudgetDefaults : public QObject {
    Q_OBJECT

private slots:
    void the_engine_defaults_until_changed() {
        Lab lab;
        QVERIFY(open_lab(lab));
        auto d = session::budget_defaults(*lab.db);
        OK(d);
        SAME_DEFAULTS(*d, engine::BudgetDefaults{});
        QCOMPARE(d->tilt_halfwidth_deg, 0.1);
        QVERIFY(settings_rows(*lab.db).empty());
    }

    void a_metrologist_changes_them_audited() {
        Lab lab;
        QVERIFY(open_lab(lab));
        store::Database& db = *lab.db;
        auto metrologist = store::get_user(db, lab.demo.metrologist_id);
        OK(metrologist);
        QVERIFY(session::may_change_budget_defaults(*metrologist));

        // 0.1° → 0.2° tilt, and the THD as a bound on the fundamental.
        engine::BudgetDefaults first;
        first.tilt_halfwidth_deg = 0.2;
        first.thd_model = engine::ThdModel::fundamental_bound;
        const std::size_t before = audit_rows(db);
        OK(session::change_budget_defaults(db, *metrologist, first,
                                           "new levelling procedure LP-7"));
        auto now = session::budget_defaults(db);
        OK(now);
        SAME_DEFAULTS(*now, first);
        QCOMPARE(audit_rows(db), before + 1);

        std::vector<store::AuditEntry> rows = settings_rows(db);
        QCOMPARE(rows.size(), std::size_t{1});
        const store::AuditEntry& inserted = rows.back();
        QCOMPARE(inserted.user_id, std::optional<std::int64_t>(lab.demo.metrologist_id));
        QCOMPARE(inserted.user_name, std::string("demo-metrologist"));
        QVERIFY2(contains(inserted.reason, "new levelling procedure LP-7"),
                 inserted.reason.c_str());
        QVERIFY2(contains(inserted.reason, "budget defaults"), inserted.reason.c_str());
        // Nothing was stored before (the engine's defaults were in force): an insert.
        QCOMPARE(inserted.action, std::string("insert"));
        QVERIFY(!inserted.old_value.has_value());
        QVERIFY(inserted.new_value.has_value());
        auto inserted_new = defaults_in_audit_value(*inserted.new_value);
        QVERIFY2(inserted_new.has_value(), inserted.new_value->c_str());
        SAME_DEFAULTS(*inserted_new, first);

        // A second change: the row shows the values before and after.
        engine::BudgetDefaults second = first;
        second.tilt_halfwidth_deg = 0.3;
        second.thd_model = engine::ThdModel::rms_difference;
        second.reference_U_rel_percent = 0.5;
        OK(session::change_budget_defaults(db, *metrologist, second,
                                           "reference recalibrated: U = 0.5 %"));
        now = session::budget_defaults(db);
        OK(now);
        SAME_DEFAULTS(*now, second);
        QCOMPARE(audit_rows(db), before + 2);
        rows = settings_rows(db);
        QCOMPARE(rows.size(), std::size_t{2});
        const store::AuditEntry& updated = rows.back();
        QCOMPARE(updated.action, std::string("update"));
        QCOMPARE(updated.user_id, std::optional<std::int64_t>(lab.demo.metrologist_id));
        QVERIFY2(contains(updated.reason, "reference recalibrated: U = 0.5 %"),
                 updated.reason.c_str());
        QVERIFY(updated.old_value.has_value() && updated.new_value.has_value());
        auto old_values = defaults_in_audit_value(*updated.old_value);
        auto new_values = defaults_in_audit_value(*updated.new_value);
        QVERIFY2(old_values.has_value(), updated.old_value->c_str());
        QVERIFY2(new_values.has_value(), updated.new_value->c_str());
        SAME_DEFAULTS(*old_values, first);
        SAME_DEFAULTS(*new_values, second);
        QCOMPARE(old_values->tilt_halfwidth_deg, 0.2);
        QCOMPARE(new_values->tilt_halfwidth_deg, 0.3);

        // The chain still verifies with the new rows.
        auto chain = store::verify_audit_chain(db.connection());
        OK(chain);
        QVERIFY(chain->problems.empty());
    }

    void refused_naming_why_and_nothing_changes() {
        Lab lab;
        QVERIFY(open_lab(lab));
        store::Database& db = *lab.db;
        auto metrologist = store::get_user(db, lab.demo.metrologist_id);
        auto op = store::get_user(db, lab.demo.operator_id);
        auto admin = store::get_user(db, lab.administrator_id);
        OK(metrologist);
        OK(op);
        OK(admin);
        QVERIFY(!session::may_change_budget_defaults(*op));
        QVERIFY(!session::may_change_budget_defaults(*admin));

        // Some stored defaults, so that a refusal has something to leave alone.
        engine::BudgetDefaults stored;
        stored.tilt_halfwidth_deg = 0.2;
        OK(session::change_budget_defaults(db, *metrologist, stored, "initial laboratory budget"));
        engine::BudgetDefaults wanted = stored;
        wanted.rotation_halfwidth_deg = 1.0;
        wanted.thd_model = engine::ThdModel::fundamental_bound;

        const std::size_t rows = audit_rows(db);
        const auto unchanged = [&]() {
            auto d = session::budget_defaults(db);
            return d && same(*d, stored) && audit_rows(db) == rows;
        };

        // Not a metrologist: the operator, the administrator. The message says who may and
        // what this user is.
        auto r = session::change_budget_defaults(db, *op, wanted, "operator's wish");
        REFUSED_WITH(r, "active metrologist");
        REFUSED_WITH(r, "demo-operator");
        REFUSED_WITH(r, "operator");
        QVERIFY(unchanged());
        r = session::change_budget_defaults(db, *admin, wanted, "administrator's wish");
        REFUSED_WITH(r, "active metrologist");
        REFUSED_WITH(r, "ada");
        REFUSED_WITH(r, "administrator");
        QVERIFY(unchanged());

        // A metrologist deactivated after the User was read: the stored account counts.
        store::User deactivated = *metrologist;
        deactivated.active = false;
        OK(store::update_user(db, setup_actor, deactivated));
        const std::size_t rows_after_deactivation = audit_rows(db);
        QVERIFY(metrologist->active); // the stale copy still says active
        r = session::change_budget_defaults(db, *metrologist, wanted, "signed in before");
        REFUSED_WITH(r, "inactive");
        REFUSED_WITH(r, "demo-metrologist");
        {
            auto d = session::budget_defaults(db);
            OK(d);
            SAME_DEFAULTS(*d, stored);
            QCOMPARE(audit_rows(db), rows_after_deactivation);
        }
        store::User reactivated = *metrologist;
        reactivated.active = true;
        OK(store::update_user(db, setup_actor, reactivated));

        // A metrologist whose role became operator since the User was read.
        store::User demoted = *metrologist;
        demoted.role = store::Role::operator_;
        OK(store::update_user(db, setup_actor, demoted));
        const std::size_t rows_after_demotion = audit_rows(db);
        r = session::change_budget_defaults(db, *metrologist, wanted, "signed in before");
        REFUSED_WITH(r, "active metrologist");
        REFUSED_WITH(r, "operator");
        {
            auto d = session::budget_defaults(db);
            OK(d);
            SAME_DEFAULTS(*d, stored);
            QCOMPARE(audit_rows(db), rows_after_demotion);
        }
        OK(store::update_user(db, setup_actor, *metrologist)); // a metrologist again

        // A user the store does not have.
        store::User ghost = *metrologist;
        ghost.id = 987654;
        const std::size_t rows_now = audit_rows(db);
        r = session::change_budget_defaults(db, ghost, wanted, "who am I");
        QVERIFY(!r.ok());
        QVERIFY(!r.error().message.empty());
        {
            auto d = session::budget_defaults(db);
            OK(d);
            SAME_DEFAULTS(*d, stored);
            QCOMPARE(audit_rows(db), rows_now);
        }

        // No reason, or only blanks.
        const auto unchanged_now = [&]() {
            auto d = session::budget_defaults(db);
            return d && same(*d, stored) && audit_rows(db) == rows_now;
        };
        for (const char* reason : {"", " ", "  \t\n "}) {
            r = session::change_budget_defaults(db, *metrologist, wanted, reason);
            REFUSED_WITH(r, "say why");
            QVERIFY(unchanged_now());
        }

        // Values out of range: the message names the field.
        struct OutOfRange {
            const char* field;
            double engine::BudgetDefaults::*member;
            double value;
        };
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        const OutOfRange bad[] = {
            {"tilt_halfwidth_deg", &engine::BudgetDefaults::tilt_halfwidth_deg, -0.1},
            {"rotation_halfwidth_deg", &engine::BudgetDefaults::rotation_halfwidth_deg, -1.0},
            {"reference_k", &engine::BudgetDefaults::reference_k, 0.0},
            {"reference_sensitivity", &engine::BudgetDefaults::reference_sensitivity, nan},
            {"spurious_phase_u_deg", &engine::BudgetDefaults::spurious_phase_u_deg, inf},
            {"daq_gain_halfwidth_rel", &engine::BudgetDefaults::daq_gain_halfwidth_rel, -1e-4},
        };
        for (const OutOfRange& b : bad) {
            engine::BudgetDefaults d = wanted;
            d.*(b.member) = b.value;
            r = session::change_budget_defaults(db, *metrologist, d, "a typing error");
            REFUSED_WITH(r, b.field);
            QVERIFY2(unchanged_now(), b.field);
        }

        // After all that, the metrologist's change still goes through.
        OK(session::change_budget_defaults(db, *metrologist, wanted, "rotation stage replaced"));
        auto d = session::budget_defaults(db);
        OK(d);
        SAME_DEFAULTS(*d, wanted);
        QCOMPARE(audit_rows(db), rows_now + 1);
    }

    void used_by_later_calibrations_only() {
        Lab lab;
        QVERIFY(open_lab(lab));
        store::Database& db = *lab.db;
        auto metrologist = store::get_user(db, lab.demo.metrologist_id);
        OK(metrologist);
        const session::CalibrationPlan plan = small_plan();
        const std::map<std::string, std::int64_t> planes = characterise(lab, plan);
        QVERIFY(!planes.empty());

        // Before any change: the engine's defaults are stored with the session.
        auto s0 = new_calibration(lab, plan, planes, 1);
        OK(s0);
        auto b0 = stored_with_session(db, *s0);
        OK(b0);
        SAME_DEFAULTS(*b0, engine::BudgetDefaults{});

        engine::BudgetDefaults first;
        first.tilt_halfwidth_deg = 0.2;
        first.thd_model = engine::ThdModel::fundamental_bound;
        OK(session::change_budget_defaults(db, *metrologist, first, "new levelling procedure"));
        auto s1 = new_calibration(lab, plan, planes, 2);
        OK(s1);
        auto b1 = stored_with_session(db, *s1);
        OK(b1);
        SAME_DEFAULTS(*b1, first);

        engine::BudgetDefaults second = first;
        second.tilt_halfwidth_deg = 0.05;
        second.spurious_phase_u_deg = 1.0;
        second.thd_model = engine::ThdModel::rms_difference;
        OK(session::change_budget_defaults(db, *metrologist, second, "better inclinometer"));

        // The sessions already created keep theirs …
        b0 = stored_with_session(db, *s0);
        OK(b0);
        SAME_DEFAULTS(*b0, engine::BudgetDefaults{});
        b1 = stored_with_session(db, *s1);
        OK(b1);
        SAME_DEFAULTS(*b1, first);
        QCOMPARE(b1->tilt_halfwidth_deg, 0.2);

        // … and a later one has the new values.
        auto s2 = new_calibration(lab, plan, planes, 3);
        OK(s2);
        auto b2 = stored_with_session(db, *s2);
        OK(b2);
        SAME_DEFAULTS(*b2, second);
        QCOMPARE(b2->tilt_halfwidth_deg, 0.05);
        QCOMPARE(b2->thd_model, engine::ThdModel::rms_difference);
    }
};

QTEST_GUILESS_MAIN(TestBudgetDefaults)
#include "test_budget_defaults.moc"
