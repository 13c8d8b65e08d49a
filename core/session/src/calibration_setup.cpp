// A new calibration session (calibration_setup.hpp).
#include <triaxcal/session/calibration_setup.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/settings.hpp>

#include <QJsonDocument>

namespace triaxcal::session {

Result<std::int64_t> create_calibration_session(store::Database& db, const store::Actor& actor,
                                                const CalibrationRequest& r) {
    if (auto ok = check_plan(r.plan); !ok) {
        return ok.error();
    }
    store::NewSession s;
    s.device_id = r.device_id;
    s.customer_id = r.customer_id;
    s.reference_calibration_id = r.reference_calibration_id;
    s.operator_id = r.operator_id;
    s.model = r.model;
    s.seed = r.seed;
    s.max_attempts = r.plan.rules.max_attempts;
    QJsonObject plan_json = to_json(r.plan);
    for (auto it = r.plan_extra.begin(); it != r.plan_extra.end(); ++it) {
        plan_json.insert(it.key(), it.value());
    }
    s.plan_json = QJsonDocument(plan_json).toJson(QJsonDocument::Compact).toStdString();
    s.rig_config_json =
        QJsonDocument(rig::to_json(r.rig_config)).toJson(QJsonDocument::Compact).toStdString();
    auto budget = store::get_budget_defaults(db);
    if (!budget) {
        return budget.error();
    }
    s.budget_defaults_json = store::budget_defaults_to_json(*budget);
    s.frequencies_hz = r.plan.frequencies_hz;
    for (const auto& p : r.plan.positions) {
        auto axes = engine::parse_axis_permutation(p.axes);
        if (!axes) {
            return axes.error();
        }
        auto plane = store::find_plane(db, p.plane_id);
        if (!plane) {
            return plane.error();
        }
        if (!*plane) {
            return make_error("the plan mounts plane " + p.plane_id +
                              ", which is not in the laboratory's planes: enter it under Planes "
                              "or choose positions on the planes there are");
        }
        std::int64_t characterisation = 0;
        if (auto chosen = r.characterisations.find(p.plane_id);
            chosen != r.characterisations.end()) {
            characterisation = chosen->second;
        } else {
            auto current = store::current_plane_characterisation(db, (*plane)->id);
            if (!current) {
                return current.error();
            }
            if (!*current) {
                return make_error("plane " + p.plane_id +
                                  " has no valid characterisation: characterise it under Planes "
                                  "before calibrating on it");
            }
            characterisation = (*current)->id;
        }
        s.positions.push_back({(*plane)->id, p.rotation_deg, *axes, characterisation});
    }
    auto id = store::create_session(db, actor, s);
    if (!id) {
        return id.error();
    }
    if (r.conditions) {
        store::ConditionsReading reading = *r.conditions;
        reading.session_id = *id;
        reading.stage = store::ConditionsStage::start;
        if (auto recorded = store::record_conditions(db, actor, reading); !recorded) {
            return recorded.error();
        }
    }
    return *id;
}

} // namespace triaxcal::session
