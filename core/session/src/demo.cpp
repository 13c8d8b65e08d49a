// The demonstration calibration on the simulated rig (demo.hpp).
#include "sequencer_common.hpp"

#include <triaxcal/rig/sim/physics.hpp>
#include <triaxcal/session/calibration_setup.hpp>
#include <triaxcal/session/demo.hpp>
#include <triaxcal/session/auth.hpp>
#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/settings.hpp>
#include <triaxcal/store/users.hpp>

#include <QDate>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace triaxcal::session {

namespace {

const store::Actor demo_setup = {std::nullopt, "demo", "demonstration laboratory set-up"};

template <class T>
Result<std::int64_t> id_or_insert(Result<std::optional<T>> found, auto&& insert) {
    if (!found) {
        return found.error();
    }
    if (*found) {
        return (*found)->id;
    }
    return insert();
}

Result<std::int64_t> demo_user(store::Database& db, const std::string& name,
                               const std::string& full_name, store::Role role) {
    auto found = store::find_user(db, name);
    if (!found) {
        return found.error();
    }
    if (*found && (*found)->password_hash) {
        return (*found)->id;
    }
    // The demo signs its certificates with these users, so they have the documented demo
    // password (a database made by an older version has them without one).
    auto hash = hash_password(demo_password);
    if (!hash) {
        return hash.error();
    }
    if (*found) {
        auto set = store::set_password_hash(db, demo_setup, (*found)->id, *hash);
        return set ? Result<std::int64_t>((*found)->id) : Result<std::int64_t>(set.error());
    }
    store::User u;
    u.username = name;
    u.full_name = full_name;
    u.role = role;
    u.password_hash = *hash;
    return store::insert_user(db, demo_setup, u);
}

Result<std::int64_t> demo_customer(store::Database& db) {
    auto customers = store::list_customers(db);
    if (!customers) {
        return customers.error();
    }
    for (const store::Customer& c : *customers) {
        if (c.name == demo_customer_name) {
            return c.id;
        }
    }
    store::Customer c;
    c.name = demo_customer_name;
    c.address = "Simulated customer, 10135 Torino, Italy";
    c.contact = "customer@triaxcal.invalid";
    return store::insert_customer(db, demo_setup, c);
}

Result<std::int64_t> demo_reference(store::Database& db, const rig::sim::SimConfig& sim) {
    const auto& cert = sim.reference.certificate;
    auto sensors = store::list_reference_sensors(db);
    if (!sensors) {
        return sensors.error();
    }
    std::int64_t sensor_id = 0;
    for (const auto& s : *sensors) {
        if (s.model == sim.reference.model && s.serial == sim.reference.serial) {
            sensor_id = s.id;
        }
    }
    if (sensor_id == 0) {
        store::ReferenceSensor s;
        s.manufacturer = "TriaxCal simulator";
        s.model = sim.reference.model;
        s.serial = sim.reference.serial;
        auto id = store::insert_reference_sensor(db, demo_setup, s);
        if (!id) {
            return id.error();
        }
        sensor_id = *id;
    }
    auto current = store::current_reference_calibration(db, sensor_id);
    if (!current) {
        return current.error();
    }
    if (*current && (*current)->calibrated_on == cert.calibrated &&
        (*current)->due_on == cert.due) {
        return (*current)->id;
    }
    store::ReferenceCalibration c;
    c.sensor_id = sensor_id;
    c.certificate_number = "SIM-" + sim.reference.serial + "-" + cert.calibrated;
    c.calibrated_by = "TriaxCal simulator (simulated certificate)";
    c.calibrated_on = cert.calibrated;
    c.due_on = cert.due;
    for (const auto& row : cert.rows) {
        c.points.push_back(
            {row.frequency_hz, row.sensitivity_v_per_ms2, row.phase_deg, row.u_rel_percent, 2.0});
    }
    return store::add_reference_calibration(db, demo_setup, c);
}

QJsonObject demo_tag(const DemoOptions& o) {
    return {{"tag", QString::fromStdString(o.tag)},
            {"seed", QString::number(o.seed)},
            {"fast", o.fast},
            {"model", QString::fromUtf8(engine::to_string(o.model).data())}};
}

Result<std::optional<std::int64_t>> find_demo_session(store::Database& db, const DemoOptions& o) {
    using store::SessionState;
    store::SessionFilter filter{
        {SessionState::planned, SessionState::running, SessionState::paused, SessionState::failed},
        0};
    if (o.reuse_completed) {
        filter.states.push_back(SessionState::completed);
    }
    auto sessions = store::list_sessions(db, filter);
    if (!sessions) {
        return sessions.error();
    }
    const QJsonObject tag = demo_tag(o);
    for (const auto& s : *sessions) {
        const QJsonObject plan =
            QJsonDocument::fromJson(QByteArray::fromStdString(s.session.plan_json)).object();
        if (plan.value(QStringLiteral("demo")).toObject() == tag) {
            return std::optional<std::int64_t>(s.session.id);
        }
    }
    return std::optional<std::int64_t>();
}

/// Whether a plane's current characterisation covers every frequency of the plan.
Result<std::optional<std::int64_t>> usable_characterisation(store::Database& db,
                                                            std::int64_t plane_id,
                                                            const std::vector<double>& freqs) {
    auto ch = store::current_plane_characterisation(db, plane_id);
    if (!ch) {
        return ch.error();
    }
    if (!*ch) {
        return std::optional<std::int64_t>();
    }
    for (double f : freqs) {
        const auto& pts = (*ch)->characterisation.points;
        if (std::none_of(pts.begin(), pts.end(), [f](const auto& p) {
                return std::abs(p.frequency_hz / f - 1.0) < 1e-9;
            })) {
            return std::optional<std::int64_t>();
        }
    }
    return std::optional<std::int64_t>((*ch)->id);
}

/// What the demo records as the laboratory's conditions: the simulated bench's room.
store::ConditionsReading simulated_room(store::ConditionsStage stage) {
    store::ConditionsReading r;
    r.stage = stage;
    r.temperature_c = 23.0;
    r.relative_humidity_percent = 45.0;
    r.pressure_hpa = 1013.0;
    r.notes = "the simulated bench's room (demonstration)";
    return r;
}

} // namespace

std::vector<double> fast_demo_frequencies() {
    return {10.0, 80.0, 630.0, 2500.0};
}

CalibrationPlan demo_plan(const DemoOptions& options) {
    CalibrationPlan plan = default_calibration_plan();
    if (options.fast) {
        plan.frequencies_hz = fast_demo_frequencies();
    }
    return plan;
}

rig::sim::SimConfig demo_sim_config(std::uint64_t seed, const std::string& today) {
    rig::sim::SimConfig c = rig::sim::default_sim_config(seed);
    const QDate day = QDate::fromString(QString::fromStdString(today), Qt::ISODate);
    if (day.isValid()) {
        const QDate calibrated = day.addDays(-90);
        c.reference.certificate.calibrated = calibrated.toString(Qt::ISODate).toStdString();
        c.reference.certificate.due = calibrated.addYears(1).toString(Qt::ISODate).toStdString();
    }
    return c;
}

Result<DemoLab> prepare_demo_lab(store::Database& db, const rig::sim::SimConfig& sim) {
    return db.transaction([&]() -> Result<DemoLab> {
        DemoLab lab;
        auto existing = store::get_laboratory(db);
        if (!existing) {
            return existing.error();
        }
        if (!*existing) {
            store::Laboratory l;
            l.name = "TriaxCal demonstration laboratory";
            l.address = "Simulated bench";
            if (auto ok = store::save_laboratory(db, demo_setup, l); !ok) {
                return ok.error();
            }
        }
        auto op = demo_user(db, "demo-operator", "Demo Operator", store::Role::operator_);
        auto met = demo_user(db, "demo-metrologist", "Demo Metrologist", store::Role::metrologist);
        if (!op || !met) {
            return !op ? op.error() : met.error();
        }
        lab.operator_id = *op;
        lab.metrologist_id = *met;
        auto customer = demo_customer(db);
        if (!customer) {
            return customer.error();
        }
        lab.customer_id = *customer;
        const auto& id = sim.mems.identity;
        auto device = id_or_insert(store::find_device(db, id.vendor, id.part, id.serial), [&] {
            store::Device d;
            d.manufacturer = id.vendor;
            d.model = id.part;
            d.serial = id.serial;
            d.range_g = sim.mems.range_g;
            d.lsb_per_g = rig::sim::mems_lsb_per_g(sim.mems.range_g);
            d.odr_hz = sim.mems.odr_hz;
            d.notes = "the simulated MEMS of the demonstration bench";
            return store::insert_device(db, demo_setup, d);
        });
        if (!device) {
            return device.error();
        }
        lab.device_id = *device;
        auto ref = demo_reference(db, sim);
        if (!ref) {
            return ref.error();
        }
        lab.reference_calibration_id = *ref;
        for (const auto& p : sim.planes) {
            auto plane = id_or_insert(store::find_plane(db, p.id), [&] {
                store::Plane pl;
                pl.code = p.id;
                pl.tilt_deg = p.tilt_deg;
                pl.description = "simulated plane";
                return store::insert_plane(db, demo_setup, pl);
            });
            if (!plane) {
                return plane.error();
            }
            lab.planes[p.id] = *plane;
        }
        return lab;
    });
}

Result<DemoRun> run_demo(store::Database& db, const DemoOptions& options,
                         const SequencerHooks& hooks, SequencerControl& control, rig::Rig* bench) {
    const rig::sim::SimConfig sim = demo_sim_config(options.seed, db.today());
    auto lab = prepare_demo_lab(db, sim);
    if (!lab) {
        return lab.error();
    }
    const store::Actor operator_actor =
        options.actor ? *options.actor
                      : store::Actor{lab->operator_id, "demo-operator", "demo calibration"};
    rig::RigConfig rig_config; // every instrument simulated
    rig_config.simulation = rig::sim::to_json(sim);
    std::unique_ptr<rig::Rig> own;
    if (!bench) {
        auto made = rig::Rig::create(rig_config, QStringLiteral("demo rig"));
        if (!made) {
            return made.error();
        }
        own = std::move(*made);
        bench = own.get();
    }

    DemoRun run;
    auto found = find_demo_session(db, options);
    if (!found) {
        return found.error();
    }
    const CalibrationPlan plan = options.plan ? *options.plan : demo_plan(options);
    if (*found) {
        run.session_id = **found;
        run.resumed = true;
        auto state = store::get_session(db, run.session_id);
        if (!state) {
            return state.error();
        }
        if (state->state == store::SessionState::completed) {
            detail::report(hooks, "the demo session is complete; evaluating it");
            run.report.outcome = RunOutcome::completed;
            return run;
        }
        detail::report(hooks, "resuming the demo session");
    } else {
        if (auto ok = check_plan(plan); !ok) {
            return ok.error();
        }
        for (const auto& p : plan.positions) {
            if (lab->planes.count(p.plane_id) == 0) {
                std::string known;
                for (const auto& [code, id] : lab->planes) {
                    known += (known.empty() ? "" : ", ") + code;
                }
                return make_error("the plan mounts plane " + p.plane_id +
                                  ", which the simulated bench does not have (it has " + known +
                                  "): choose positions on those planes");
            }
        }
        const std::int64_t reference_calibration_id =
            options.reference_calibration_id.value_or(lab->reference_calibration_id);
        // Each plane the plan mounts once, characterised unless it already has a usable
        // characterisation. The rig keys follow the bench's plane order whichever planes the
        // plan uses, so that a plane's records do not depend on the plan.
        std::map<std::string, std::int64_t> characterisation;
        std::uint64_t plane_index = 0;
        for (const auto& p : sim.planes) {
            const bool mounted =
                std::any_of(plan.positions.begin(), plan.positions.end(),
                            [&](const PlannedPosition& pos) { return pos.plane_id == p.id; });
            if (!mounted) {
                ++plane_index;
                continue;
            }
            const std::int64_t plane_id = lab->planes.at(p.id);
            auto usable = usable_characterisation(db, plane_id, plan.frequencies_hz);
            if (!usable) {
                return usable.error();
            }
            if (!*usable) {
                CharacterisationPlan cp{p.id, p.tilt_deg, plan.frequencies_hz, plan.rules};
                auto ref = detail::load_reference(db, reference_calibration_id);
                if (!ref) {
                    return ref.error();
                }
                const std::uint64_t per_plane = 3 * plan.frequencies_hz.size() *
                                                static_cast<std::uint64_t>(plan.rules.max_attempts);
                auto ch = characterise_plane(*bench, db, operator_actor, cp, plane_id, ref->table,
                                             1 + plane_index * per_plane, hooks, control);
                if (!ch) {
                    return ch.error();
                }
                *usable = ch->characterisation_id;
                ++run.planes_characterised;
            }
            characterisation[p.id] = **usable;
            ++plane_index;
        }
        CalibrationRequest request;
        request.device_id = options.device_id.value_or(lab->device_id);
        request.customer_id = options.customer_id ? options.customer_id
                                                  : std::optional<std::int64_t>(lab->customer_id);
        request.reference_calibration_id = reference_calibration_id;
        request.operator_id = operator_actor.user_id.value_or(lab->operator_id);
        request.plan = plan;
        request.model = options.model;
        request.seed = options.seed;
        request.rig_config = rig_config;
        request.characterisations = characterisation;
        request.plan_extra.insert(QStringLiteral("demo"), demo_tag(options));
        // The simulated bench's room when nobody read real instruments (the CLI's demo).
        request.conditions = options.conditions ? options.conditions
                                                : std::optional(simulated_room(store::ConditionsStage::start));
        auto id = create_calibration_session(db, operator_actor, request);
        if (!id) {
            return id.error();
        }
        run.session_id = *id;
    }
    auto report = run_calibration(*bench, db, operator_actor, run.session_id, hooks, control);
    if (!report) {
        return report.error();
    }
    run.report = *report;
    if (!options.conditions && report->outcome == RunOutcome::completed) {
        auto readings = store::list_conditions(db, run.session_id);
        if (!readings) {
            return readings.error();
        }
        const bool ended = std::any_of(readings->begin(), readings->end(), [](const auto& r) {
            return r.stage == store::ConditionsStage::end;
        });
        if (!ended) {
            store::ConditionsReading end = simulated_room(store::ConditionsStage::end);
            end.session_id = run.session_id;
            if (auto ok = store::record_conditions(db, operator_actor, end); !ok) {
                return ok.error();
            }
        }
    }
    return run;
}

} // namespace triaxcal::session
