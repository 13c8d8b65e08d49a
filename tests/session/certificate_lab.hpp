// A laboratory with an evaluated calibration, ready for review: the laboratory, a customer, an
// operator, two metrologists and an administrator (all with passwords), an analytic run
// (synthetic_run.hpp) imported as the operator's completed session, its conditions recorded and
// its result evaluated (a small Monte Carlo). Built once per test case in its own database.
#pragma once

#include "synthetic_run.hpp"

#include <triaxcal/rig/run_directory.hpp>
#include <triaxcal/session/auth.hpp>
#include <triaxcal/session/certificate_issue.hpp>
#include <triaxcal/session/evaluation.hpp>
#include <triaxcal/session/lab_identity.hpp>
#include <triaxcal/session/run_import.hpp>
#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/users.hpp>

#include <QDateTime>
#include <QDir>
#include <QTemporaryDir>

#include <optional>
#include <string>

namespace triaxcal::test {

inline constexpr std::string_view lab_password = "correct horse battery";

struct CertificateLab {
    std::optional<store::Database> db;
    std::int64_t session_id = 0;
    std::int64_t operator_id = 0;
    std::int64_t metrologist_id = 0;
    std::int64_t second_metrologist_id = 0;
    std::int64_t administrator_id = 0;
    std::int64_t device_id = 0;
    std::int64_t customer_id = 0;
};

inline const store::Actor lab_actor{std::nullopt, "tester", "certificate test laboratory"};

/// The synthetic run, written once under `dir` (2 frequencies, short records).
inline rig::RunDirectory certificate_run(const QString& dir) {
    SyntheticRunPlan plan;
    plan.frequencies_hz = {80.0, 315.0};
    plan.record_seconds = 0.25;
    if (!QDir(dir).exists(QStringLiteral("run.json"))) {
        rig::RunDirectoryContents contents = make_synthetic_run(plan);
        // The reference's certificate, which the calibration certificate's traceability names.
        contents.reference.other_keys = {{"certificate", "INRIM-26-0042"},
                                         {"calibrated_by", "INRiM"}};
        if (auto w = rig::write_run_directory(dir, contents); !w) {
            qFatal("%s", w.error().message.c_str());
        }
    }
    auto run = rig::read_run_directory(dir);
    if (!run) {
        qFatal("%s", run.error().message.c_str());
    }
    return std::move(*run);
}

inline std::int64_t lab_user(store::Database& db, const std::string& name, store::Role role) {
    auto hash = session::hash_password(lab_password);
    if (!hash) {
        qFatal("%s", hash.error().message.c_str());
    }
    store::User u;
    u.username = name;
    u.full_name = "Full " + name;
    u.role = role;
    u.password_hash = *hash;
    auto id = store::insert_user(db, lab_actor, u);
    if (!id) {
        qFatal("%s", id.error().message.c_str());
    }
    return *id;
}

/// Evaluates the session again (a new result revision); Monte Carlo small, for speed.
inline void evaluate(store::Database& db, std::int64_t session_id) {
    session::EvaluationOptions eval;
    eval.trials = 2000;
    auto e = session::evaluate_session(db, lab_actor, session_id, eval);
    if (!e) {
        qFatal("%s", e.error().message.c_str());
    }
}

inline CertificateLab make_certificate_lab(const QString& db_path, const rig::RunDirectory& run,
                                           bool with_customer = true) {
    CertificateLab lab;
    auto db = store::Database::open(db_path);
    if (!db) {
        qFatal("%s", db.error().message.c_str());
    }
    lab.db.emplace(std::move(*db));
    store::Database& d = *lab.db;
    store::Laboratory l{"Test vibration laboratory", "Strada delle Cacce 91, Torino",
                        "ACCREDIA LAT N° 999", "lab@example.org", {}};
    if (!store::save_laboratory(d, lab_actor, l)) {
        qFatal("laboratory");
    }
    lab.operator_id = lab_user(d, "olivia", store::Role::operator_);
    lab.metrologist_id = lab_user(d, "marco", store::Role::metrologist);
    lab.second_metrologist_id = lab_user(d, "giulia", store::Role::metrologist);
    lab.administrator_id = lab_user(d, "ada", store::Role::administrator);
    session::ImportOptions o;
    o.operator_id = lab.operator_id;
    auto imported = session::import_run(d, lab_actor, run, o);
    if (!imported) {
        qFatal("%s", imported.error().message.c_str());
    }
    lab.session_id = imported->session_id;
    auto session = store::get_session(d, lab.session_id);
    lab.device_id = session->device_id;
    if (with_customer) {
        auto customer = store::insert_customer(
            d, lab_actor, {0, "Acme Sensors S.r.l.", "Via Roma 1, Milano", "qa@acme.example", {}});
        lab.customer_id = *customer;
        auto device = store::get_device(d, lab.device_id);
        device->customer_id = lab.customer_id;
        if (!store::update_device(d, lab_actor, *device)) {
            qFatal("device");
        }
    }
    store::ConditionsReading reading;
    reading.session_id = lab.session_id;
    reading.temperature_c = 23.1;
    reading.relative_humidity_percent = 45.0;
    reading.pressure_hpa = 1012.0;
    if (!store::record_conditions(d, lab_actor, reading)) {
        qFatal("conditions");
    }
    reading.stage = store::ConditionsStage::end;
    reading.temperature_c = 23.5;
    if (!store::record_conditions(d, lab_actor, reading)) {
        qFatal("conditions");
    }
    evaluate(d, lab.session_id);
    return lab;
}

/// The details a reviewer states on a draft (date of receipt, condition of the item).
inline session::DraftRequest lab_draft_request(std::int64_t session_id) {
    session::DraftRequest r;
    r.session_id = session_id;
    r.details.received_on = "2026-12-01";
    r.details.item_condition = "no visible damage";
    return r;
}

/// Laboratories made one after another in a temporary folder, from one run directory (written
/// once). Call init() in initTestCase.
class CertificateLabs {
public:
    bool init() {
        if (!tmp_.isValid()) {
            return false;
        }
        run_ = certificate_run(tmp_.filePath(QStringLiteral("run")));
        return true;
    }
    CertificateLab make(bool with_customer = true) {
        return make_certificate_lab(tmp_.filePath(QStringLiteral("lab%1.db").arg(++made_)), *run_,
                                    with_customer);
    }
    QString path(const QString& name) const { return tmp_.filePath(name); }

private:
    QTemporaryDir tmp_;
    std::optional<rig::RunDirectory> run_;
    int made_ = 0;
};

} // namespace triaxcal::test
