// Importing a recorded run directory as a session (run_import.hpp).
#include <triaxcal/session/run_import.hpp>

#include "json_numbers.hpp"

#include <triaxcal/rig/mems_raw.hpp>
#include <triaxcal/session/plan.hpp>
#include <triaxcal/session/point_record.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/settings.hpp>
#include <triaxcal/store/users.hpp>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <map>
#include <utility>

namespace triaxcal::session {

using detail::number;
using detail::qstr;

namespace {

/// Where an import is: the manifest's name for messages, and what it found or made.
struct Importer {
    store::Database& db;
    const store::Actor& actor;
    const rig::RunDirectory& run;
    const ImportOptions& options;
    std::string manifest; ///< the path of run.json
    ImportResult result;

    std::string field(const std::string& path) const { return manifest + ": " + path; }
    std::string point_field(std::size_t i, const std::string& rest = {}) const {
        return field("points[" + std::to_string(i) + "]" + rest);
    }

    Result<std::int64_t> device();
    Result<std::int64_t> reference_calibration();
    Result<std::int64_t> operator_id();
    Result<std::int64_t> characterisation(std::size_t plane_index);
};

Result<std::int64_t> Importer::device() {
    const rig::RunDut& dut = run.manifest.dut;
    auto found = store::find_device(db, dut.manufacturer, dut.model, dut.serial);
    if (!found) {
        return found.error();
    }
    if (*found) {
        return (*found)->id;
    }
    store::Device d;
    d.manufacturer = dut.manufacturer;
    d.model = dut.model;
    d.serial = dut.serial;
    d.lsb_per_g = dut.lsb_per_g;
    d.range_g = dut.range_g;
    d.odr_hz = dut.odr_hz;
    d.notes = "entered from the run directory " + run.root.toStdString();
    auto id = store::insert_device(db, actor, d);
    if (!id) {
        return make_error(field("dut") + ": " + id.error().message);
    }
    result.device_created = true;
    return *id;
}

bool same_table(const std::vector<store::ReferenceCalibrationPoint>& stored,
                const std::vector<rig::ReferencePoint>& table) {
    if (stored.size() != table.size()) {
        return false;
    }
    for (std::size_t i = 0; i < table.size(); ++i) {
        const auto& s = stored[i];
        const auto& t = table[i];
        if (s.frequency_hz != t.frequency_hz || s.sensitivity_v_per_ms2 != t.sensitivity_v_per_ms2 ||
            s.phase_deg != t.phase_deg || s.U_rel_percent != t.U_rel_percent || s.k != t.k) {
            return false;
        }
    }
    return true;
}

std::string other_key(const std::map<std::string, std::string>& keys, const std::string& key) {
    const auto it = keys.find(key);
    return it == keys.end() ? std::string() : it->second;
}

Result<std::int64_t> Importer::reference_calibration() {
    const rig::ReferenceTable& table = run.reference;
    auto sensors = store::list_reference_sensors(db);
    if (!sensors) {
        return sensors.error();
    }
    std::optional<std::int64_t> sensor_id;
    for (const store::ReferenceSensor& s : *sensors) {
        if (s.model == table.model && s.serial == table.serial) {
            sensor_id = s.id;
        }
    }
    if (!sensor_id) {
        store::ReferenceSensor s;
        s.model = table.model;
        s.serial = table.serial;
        auto id = store::insert_reference_sensor(db, actor, s);
        if (!id) {
            return make_error(field("reference") + ": " + id.error().message);
        }
        sensor_id = *id;
    }
    const std::string calibrated = table.calibrated.toString(Qt::ISODate).toStdString();
    const std::string due = table.due.toString(Qt::ISODate).toStdString();
    auto calibrations = store::list_reference_calibrations(db, *sensor_id);
    if (!calibrations) {
        return calibrations.error();
    }
    for (const store::ReferenceCalibration& c : *calibrations) {
        if (c.status == store::RecordStatus::valid && c.calibrated_on == calibrated &&
            c.due_on == due && same_table(c.points, table.points)) {
            return c.id;
        }
    }
    store::ReferenceCalibration c;
    c.sensor_id = *sensor_id;
    c.certificate_number = other_key(table.other_keys, "certificate");
    c.calibrated_by = other_key(table.other_keys, "calibrated_by");
    c.calibrated_on = calibrated;
    c.due_on = due;
    for (const rig::ReferencePoint& p : table.points) {
        c.points.push_back({p.frequency_hz, p.sensitivity_v_per_ms2, p.phase_deg, p.U_rel_percent, p.k});
    }
    auto id = store::add_reference_calibration(db, actor, c);
    if (!id) {
        return make_error(field("reference.sensitivity_table") + ": " + id.error().message);
    }
    result.reference_calibration_created = true;
    return *id;
}

Result<std::int64_t> Importer::operator_id() {
    if (options.operator_id) {
        return *options.operator_id;
    }
    if (actor.user_id) {
        return *actor.user_id;
    }
    auto user = store::find_user(db, actor.user_name);
    if (!user) {
        return user.error();
    }
    if (*user) {
        return (*user)->id;
    }
    store::User u;
    u.username = actor.user_name;
    u.full_name = actor.user_name;
    u.role = store::Role::operator_;
    return store::insert_user(db, actor, u);
}

bool same_points(const engine::PlaneCharacterisation& a, const engine::PlaneCharacterisation& b) {
    if (a.a_ref_rms != b.a_ref_rms || a.points.size() != b.points.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        const engine::PlanePoint& p = a.points[i];
        const engine::PlanePoint& q = b.points[i];
        if (p.frequency_hz != q.frequency_hz || p.phasors.x != q.phasors.x ||
            p.phasors.y != q.phasors.y || p.phasors.z != q.phasors.z ||
            p.u_amplitude_ms2 != q.u_amplitude_ms2 || p.u_phase_deg != q.u_phase_deg) {
            return false;
        }
    }
    return true;
}

Result<std::int64_t> Importer::characterisation(std::size_t i) {
    const rig::RunPlane& entry = run.manifest.planes[i];
    const rig::PlaneTable& table = run.planes[i];
    const std::string at = field("planes[" + std::to_string(i) + "]");
    auto plane = store::find_plane(db, entry.id);
    if (!plane) {
        return plane.error();
    }
    std::int64_t plane_id = 0;
    if (*plane) {
        if (std::abs((*plane)->tilt_deg - entry.tilt_deg) > 1e-9) {
            return make_error(at + ".tilt_deg: plane " + entry.id + " is " + number(entry.tilt_deg) +
                              "° here (and in " + entry.characterisation + ") but " +
                              number((*plane)->tilt_deg) + "° in the database " +
                              db.path().toStdString() +
                              "; correct the run's tilt, or give this plane another id");
        }
        plane_id = (*plane)->id;
    } else {
        store::Plane p;
        p.code = entry.id;
        p.tilt_deg = entry.tilt_deg;
        p.description = "entered from the run directory " + run.root.toStdString();
        auto id = store::insert_plane(db, actor, p);
        if (!id) {
            return make_error(at + ": " + id.error().message);
        }
        plane_id = *id;
        ++result.planes_created;
    }
    const std::optional<std::string> measured =
        table.measured ? std::optional(table.measured->toString(Qt::ISODate).toStdString())
                       : std::nullopt;
    auto current = store::current_plane_characterisation(db, plane_id);
    if (!current) {
        return current.error();
    }
    if (*current && same_points((*current)->characterisation, table.plane) &&
        (!measured || (*current)->measured_at.substr(0, 10) == *measured)) {
        return (*current)->id;
    }
    store::PlaneCharacterisationRecord record;
    record.plane_id = plane_id;
    record.measured_at = measured.value_or(db.today());
    record.characterisation = table.plane;
    record.characterisation.id = entry.id;
    record.notes = "from " + entry.characterisation + " of the run directory " +
                   run.root.toStdString() + (measured ? "" : " (the table has no measured date)");
    auto id = store::add_plane_characterisation(db, actor, record);
    if (!id) {
        return make_error(at + ".characterisation: " + id.error().message);
    }
    ++result.characterisations_created;
    return *id;
}

/// The MEMS file's size must be whole x, y, z samples; checked here to name the field.
std::optional<std::string> mems_size_problem(const rig::RunDirectory& run, std::size_t i) {
    const rig::RunMemsFile& mems = run.manifest.points[i].mems;
    const QFileInfo file(run.path_of(mems.file));
    const auto triple = static_cast<qint64>(3 * rig::sample_size(mems.format));
    if (file.size() % triple == 0 && file.size() > 0) {
        return std::nullopt;
    }
    return mems.file + " has " + std::to_string(file.size()) + " bytes, not a whole number of " +
           rig::to_string(mems.format) + " x, y, z samples (" + std::to_string(triple) +
           " bytes each): the file is truncated or the format is wrong";
}

std::string point_label(const rig::RunPoint& p) {
    return p.plane + " ω=" + number(p.rotation_deg) + "° at " + number(p.frequency_hz) + " Hz";
}

} // namespace

Result<ImportResult> import_run(store::Database& db, const store::Actor& actor,
                                const rig::RunDirectory& run, const ImportOptions& options) {
    Importer im{db, actor, run, options, run.manifest_path().toStdString(), {}};
    const rig::RunManifest& m = run.manifest;
    if (run.planes.size() != m.planes.size()) {
        return make_error(im.field("planes") + ": the run directory was not read completely "
                                               "(read it with read_run_directory)");
    }
    // The plan: positions and frequencies in the order the manifest first names them.
    std::vector<std::pair<std::string, double>> positions; // (plane, rotation)
    std::vector<double> frequencies;
    std::vector<std::pair<std::size_t, std::size_t>> slot_of_point; // (position, frequency)
    std::map<std::pair<std::size_t, std::size_t>, int> records_per_slot;
    std::vector<rig::ReferencePoint> reference_at; // per manifest point
    const QString reference_table = run.path_of(m.reference.sensitivity_table);
    for (std::size_t i = 0; i < m.points.size(); ++i) {
        const rig::RunPoint& p = m.points[i];
        std::size_t pi = 0;
        while (pi < positions.size() &&
               !(positions[pi].first == p.plane && positions[pi].second == p.rotation_deg)) {
            ++pi;
        }
        if (pi == positions.size()) {
            positions.emplace_back(p.plane, p.rotation_deg);
        }
        std::size_t fi = 0;
        while (fi < frequencies.size() && frequencies[fi] != p.frequency_hz) {
            ++fi;
        }
        if (fi == frequencies.size()) {
            frequencies.push_back(p.frequency_hz);
        }
        slot_of_point.emplace_back(pi, fi);
        ++records_per_slot[{pi, fi}];
        auto ref = rig::interpolate_reference(run.reference, p.frequency_hz, reference_table);
        if (!ref) {
            return make_error(im.point_field(i, ".frequency_hz") + ": " + ref.error().message);
        }
        reference_at.push_back(*ref);
        if (const auto problem = mems_size_problem(run, i)) {
            return make_error(im.point_field(i, ".mems.file") + ": " + *problem);
        }
    }
    int max_attempts = 3;
    for (const auto& [slot, count] : records_per_slot) {
        max_attempts = std::max(max_attempts, count);
    }

    return db.transaction([&]() -> Result<ImportResult> {
        auto device_id = im.device();
        if (!device_id) {
            return device_id.error();
        }
        auto calibration_id = im.reference_calibration();
        if (!calibration_id) {
            return calibration_id.error();
        }
        auto operator_id = im.operator_id();
        if (!operator_id) {
            return operator_id.error();
        }
        std::map<std::string, std::int64_t> characterisation_of; // plane code -> id
        std::map<std::string, std::int64_t> plane_of;            // plane code -> plane id
        for (std::size_t i = 0; i < m.planes.size(); ++i) {
            auto c = im.characterisation(i);
            if (!c) {
                return c.error();
            }
            characterisation_of[m.planes[i].id] = *c;
            auto plane = store::find_plane(db, m.planes[i].id);
            if (!plane || !*plane) {
                return plane ? make_error(im.field("planes") + ": plane " + m.planes[i].id + " vanished")
                             : plane.error();
            }
            plane_of[m.planes[i].id] = (*plane)->id;
        }
        auto budget = options.budget ? Result<engine::BudgetDefaults>(*options.budget)
                                     : store::get_budget_defaults(db);
        if (!budget) {
            return budget.error();
        }

        CalibrationPlan plan;
        plan.frequencies_hz = frequencies;
        plan.rules.max_attempts = max_attempts;
        plan.rules.limits = options.limits;
        store::NewSession ns;
        ns.device_id = *device_id;
        ns.reference_calibration_id = *calibration_id;
        ns.operator_id = *operator_id;
        ns.model = options.model;
        ns.seed = options.seed;
        ns.max_attempts = max_attempts;
        ns.frequencies_hz = frequencies;
        ns.budget_defaults_json = store::budget_defaults_to_json(*budget);
        for (const auto& [plane, rotation] : positions) {
            const rig::PlaneTable* table = run.plane(plane);
            plan.positions.push_back({plane, table->plane.tilt_deg, rotation, "x,y,z"});
            store::PositionPlan pp;
            pp.plane_id = plane_of.at(plane);
            pp.rotation_deg = rotation;
            pp.characterisation_id = characterisation_of.at(plane);
            ns.positions.push_back(pp);
        }
        QJsonObject plan_json = to_json(plan);
        plan_json.insert("run_directory", run.root);
        ns.plan_json = detail::compact(plan_json);
        ns.rig_config_json = detail::compact(
            QJsonObject{{"run_directory", run.root},
                        {"daq", QJsonObject{{"sample_rate_hz", m.daq.sample_rate_hz}}}});
        auto session_id = store::create_session(db, actor, ns);
        if (!session_id) {
            return session_id.error();
        }
        im.result.session_id = *session_id;
        if (auto ok = store::set_session_state(db, actor, *session_id, store::SessionState::running);
            !ok) {
            return ok.error();
        }
        auto stored_positions = store::list_positions(db, *session_id);
        if (!stored_positions) {
            return stored_positions.error();
        }

        std::map<std::pair<std::size_t, std::size_t>, int> attempts;
        std::map<std::pair<std::size_t, std::size_t>, std::size_t> accepted_from;
        for (std::size_t i = 0; i < m.points.size(); ++i) {
            const rig::RunPoint& rp = m.points[i];
            const auto slot = slot_of_point[i];
            if (const auto it = accepted_from.find(slot); it != accepted_from.end()) {
                return make_error(im.point_field(i) + ": " + point_label(rp) +
                                  " is already accepted from points[" + std::to_string(it->second) +
                                  "]; a point is measured again only after a rejected record. "
                                  "Remove one of the two records from run.json");
            }
            auto data = rig::load_run_point(run, i);
            if (!data) {
                return make_error(im.point_field(i) + " (" + point_label(rp) +
                                  "): " + data.error().message);
            }
            PointSignals record;
            record.reference_volts = std::move(data->reference_v);
            record.sample_rate_hz = data->sample_rate_hz;
            record.mems_samples = std::move(data->mems.samples);
            record.mems_format = rp.mems.format;
            record.odr_nominal_hz = m.dut.odr_hz;
            record.lsb_per_g = m.dut.lsb_per_g;
            record.range_g = m.dut.range_g;
            const ReferenceAtFrequency reference{reference_at[i].sensitivity_v_per_ms2,
                                                 reference_at[i].phase_deg};
            engine::PositionSpec spec;
            spec.plane_id = rp.plane;
            spec.rotation_deg = rp.rotation_deg;
            auto analysed = analyse_point(record, reference, rp.frequency_hz, spec, options.limits);
            if (!analysed) {
                return make_error(im.point_field(i) + " (" + point_label(rp) +
                                  "): " + analysed.error().message);
            }
            const int attempt = ++attempts[slot];
            const PointSlot where{*session_id, (*stored_positions)[slot.first].id, rp.frequency_hz,
                                  attempt};
            const std::string extra = detail::compact(
                QJsonObject{{"run_point", static_cast<qint64>(i)},
                            {"reference_file", qstr(rp.reference.file)},
                            {"mems_file", qstr(rp.mems.file)}});
            auto committed = commit_point(db, actor, where, *analysed, extra);
            if (!committed) {
                return make_error(im.point_field(i) + " (" + point_label(rp) +
                                  "): " + committed.error().message);
            }
            if (analysed->accepted()) {
                accepted_from[slot] = i;
                ++im.result.points_accepted;
            } else {
                ++im.result.points_rejected;
            }
        }
        if (auto ok = store::set_session_state(db, actor, *session_id, store::SessionState::completed);
            !ok) {
            return ok.error();
        }
        return im.result;
    });
}

} // namespace triaxcal::session
