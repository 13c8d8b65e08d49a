// The body of a session's certificate, assembled from the records (certificate_issue.hpp).
#include <triaxcal/session/certificate_issue.hpp>

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/rig/rig_config.hpp>
#include <triaxcal/store/conditions.hpp>
#include <triaxcal/store/customers.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/laboratory.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/results.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <map>

namespace triaxcal::session {

namespace {

constexpr double standard_gravity = 9.80665; // m/s² per g (CGPM 1901)

std::string date_of(const std::string& timestamp) { return timestamp.substr(0, 10); }

std::string format_number(double v, int decimals) {
    return QString::number(v, 'f', decimals).toStdString();
}

/// "(23.3 ± 0.2) °C" over the readings' range, or "23.3 °C" for a single value.
std::string range_text(double lo, double hi, int decimals, const char* unit) {
    if (hi - lo < std::pow(10.0, -decimals) / 2) {
        return format_number(lo, decimals) + " " + unit;
    }
    return "(" + format_number((lo + hi) / 2, decimals) + " ± " +
           format_number((hi - lo) / 2, decimals) + ") " + unit;
}

std::string method_text() {
    return "Simultaneous comparison calibration of the three axes on a single-axis vibration "
           "exciter: the item is mounted on aluminium inclined planes (tilts 0° to 90°) at "
           "several rotations, so that one vertical sinusoidal vibration excites all three axes; "
           "the reference accelerometer measures the excitation. At each frequency the signals "
           "are evaluated by sine approximation and the full 3×3 sensitivity matrix is the "
           "least-squares solution over all positions, with one clock phase per position "
           "(TriaxCal method after Prato, Mazzoleni, Schiavi, ACTA IMEKO 2020).";
}

std::string correction_text(engine::CorrectionModel model) {
    const std::string name(engine::to_string(model));
    if (model == engine::CorrectionModel::imeko2020) {
        return name + ": each plane's spurious motion (amplitude and phase along x', y', z', "
                      "measured by laser vibrometry) corrects the projected reference "
                      "acceleration with the first-order model of ACTA IMEKO 2020";
    }
    return name + ": each plane's spurious motion (amplitude and phase along x', y', z', "
                  "measured by laser vibrometry) is added to the reference acceleration and "
                  "projected onto the item's axes through the full rotation of each mounting";
}

std::string uncertainty_text(double p) {
    return "The expanded uncertainty U is the standard uncertainty multiplied by the coverage "
           "factor k, which for the effective degrees of freedom (Welch-Satterthwaite) gives a "
           "coverage probability of about " +
           format_number(p * 100, p * 100 == std::round(p * 100) ? 0 : 2) +
           " %. It was evaluated per JCGM 100:2008 (GUM) with every input of the measurement "
           "model (reference, data acquisition, sine fits, quantisation, tilt, rotation, "
           "spurious motion, distortion) and validated by a Monte Carlo simulation per JCGM "
           "101:2008; results the validation did not confirm are marked. Transverse "
           "uncertainties are those of the transverse elements relative to the main "
           "sensitivity.";
}

} // namespace

Result<report::CertificateContent> certificate_body(store::Database& db, std::int64_t session_id,
                                                    const CertificateDetails& details) {
    auto session = store::get_session(db, session_id);
    if (!session) {
        return session.error();
    }
    report::CertificateContent c;
    c.software = std::string("TriaxCal ") + TRIAXCAL_VERSION;
    c.session_uuid = session->uuid;

    auto lab = store::get_laboratory(db);
    if (!lab) {
        return lab.error();
    }
    if (*lab) {
        c.laboratory = {(*lab)->name, (*lab)->address, (*lab)->contact, (*lab)->accreditation};
    }
    c.place = !details.place.empty() ? details.place
              : c.laboratory.address.empty()
                  ? std::string("At the laboratory")
                  : "At the laboratory, " + c.laboratory.address;

    auto device = store::get_device(db, session->device_id);
    if (!device) {
        return device.error();
    }
    c.item.manufacturer = device->manufacturer;
    c.item.model = device->model;
    c.item.serial = device->serial;
    c.item.nominal_lsb_per_g = device->lsb_per_g;
    c.item.range_g = device->range_g;
    c.item.odr_hz = device->odr_hz;
    c.item.condition = details.item_condition;
    const std::optional<std::int64_t> customer_id =
        session->customer_id ? session->customer_id : device->customer_id;
    if (customer_id) {
        auto customer = store::get_customer(db, *customer_id);
        if (!customer) {
            return customer.error();
        }
        c.customer = {customer->name, customer->address, customer->contact, {}};
    }

    c.method = method_text();
    c.correction_model = correction_text(session->model);
    auto positions = store::list_positions(db, session_id);
    if (!positions) {
        return positions.error();
    }
    std::map<std::string, std::size_t> plane_index;
    for (const store::Position& p : *positions) {
        auto [it, fresh] = plane_index.try_emplace(p.plane_code, c.planes.size());
        if (fresh) {
            report::PlaneUsed plane{p.plane_code, p.tilt_deg, {}, {}};
            if (p.characterisation_id) {
                auto ch = store::get_plane_characterisation(db, *p.characterisation_id);
                if (!ch) {
                    return ch.error();
                }
                plane.characterised_on = date_of(ch->measured_at);
            }
            c.planes.push_back(std::move(plane));
        }
        c.planes[it->second].rotations_deg.push_back(p.rotation_deg);
    }

    c.received_on = details.received_on;
    c.calibrated_from = date_of(session->started_at.value_or(session->created_at));
    c.calibrated_to = date_of(session->finished_at.value_or(session->created_at));

    auto revision = store::latest_result_revision(db, session_id);
    if (!revision) {
        return revision.error();
    }
    if (!*revision) {
        return make_error("calibration " + session->uuid +
                          " has no evaluated result: evaluate it before its certificate");
    }
    c.result_revision = **revision;
    auto results = store::get_results(db, session_id, **revision);
    if (!results) {
        return results.error();
    }
    const double nominal = device->lsb_per_g > 0 ? device->lsb_per_g / standard_gravity : 0.0;
    double coverage_probability = 0.0;
    for (const store::FrequencyResult& r : *results) {
        const QJsonObject detail =
            QJsonDocument::fromJson(QByteArray::fromStdString(r.detail_json)).object();
        const QJsonArray k_S = detail.value("k_S").toArray();
        const QJsonObject transverse = detail.value("transverse").toObject();
        const QJsonObject max = transverse.value("max_percent").toObject();
        report::FrequencyResult f;
        f.frequency_hz = r.frequency_hz;
        static constexpr const char* axis[3] = {"x", "y", "z"};
        for (int k = 0; k < 3; ++k) {
            const auto K = static_cast<std::size_t>(k);
            f.S[K] = r.S(k, k);
            f.U[K] = r.U_S(k, k);
            const QJsonValue kk = k_S.at(k).toArray().at(k);
            f.k[K] = kk.isDouble() ? kk.toDouble() : r.k;
            int j = 0;
            for (int other = 0; other < 3; ++other) {
                if (other == k) {
                    continue;
                }
                const auto J = static_cast<std::size_t>(j++);
                f.transverse_percent[K][J] = 100.0 * r.S(k, other) / r.S(k, k);
                f.transverse_U_percent[K][J] = 100.0 * r.U_S(k, other) / std::abs(r.S(k, k));
            }
            const QJsonValue m = max.value(QLatin1String(axis[k]));
            f.max_transverse_percent[K] =
                m.isDouble() ? m.toDouble()
                             : 100.0 * std::hypot(f.transverse_percent[K][0] / 100.0,
                                                  f.transverse_percent[K][1] / 100.0);
        }
        if (nominal > 0) {
            std::array<double, 3> deviation{};
            for (std::size_t k = 0; k < 3; ++k) {
                deviation[k] = 100.0 * (f.S[k] / nominal - 1.0);
            }
            f.deviation_from_nominal_percent = deviation;
        }
        f.gum_validated = r.gum_validated;
        for (const QJsonValue& name : detail.value("gum_not_validated").toArray()) {
            f.gum_not_validated.push_back(name.toString().toStdString());
        }
        if (!r.gum_validated && f.gum_not_validated.empty()) {
            // Saved without the list (or Monte Carlo not run): the whole result is unconfirmed.
            f.gum_not_validated.push_back(r.mc_u_S ? "S" : "S (no Monte Carlo run)");
        }
        coverage_probability = r.coverage_probability;
        c.results.push_back(std::move(f));
    }
    c.coverage_probability = coverage_probability > 0 ? coverage_probability : 0.9545;
    c.uncertainty_statement = uncertainty_text(c.coverage_probability);

    // Deviations found in the records first, then the person's.
    for (double planned : session->frequencies_hz) {
        bool evaluated = false;
        for (const store::FrequencyResult& r : *results) {
            evaluated = evaluated || r.frequency_hz == planned;
        }
        if (!evaluated) {
            c.deviations.push_back(QString::number(planned).toStdString() +
                                   " Hz of the plan was not evaluated (too few accepted "
                                   "positions): it is excluded from the results.");
        }
    }
    c.deviations.insert(c.deviations.end(), details.deviations.begin(), details.deviations.end());
    c.remarks = details.remarks;
    auto rig = rig::rig_config_from_json(
        QJsonDocument::fromJson(QByteArray::fromStdString(session->rig_config_json)).object(),
        QStringLiteral("the session's bench"));
    if (rig && rig->fully_simulated()) {
        const std::string note =
            "Demonstration: measured on TriaxCal's simulated bench. The results describe a "
            "simulated sensor and are not a calibration of a real item.";
        c.remarks = c.remarks.empty() ? note : note + " " + c.remarks;
    }

    auto readings = store::list_conditions(db, session_id);
    if (!readings) {
        return readings.error();
    }
    if (auto range = store::conditions_range(*readings)) {
        c.conditions.temperature =
            range_text(range->temperature_min_c, range->temperature_max_c, 1, "°C");
        if (range->humidity_min_percent) {
            c.conditions.humidity = range_text(*range->humidity_min_percent,
                                               *range->humidity_max_percent, 0, "%rh");
        }
        if (range->pressure_min_hpa) {
            c.conditions.pressure =
                range_text(*range->pressure_min_hpa, *range->pressure_max_hpa, 0, "hPa");
        }
    }

    if (session->reference_calibration_id) {
        auto cal = store::get_reference_calibration(db, *session->reference_calibration_id);
        if (!cal) {
            return cal.error();
        }
        auto sensor = store::get_reference_sensor(db, cal->sensor_id);
        if (!sensor) {
            return sensor.error();
        }
        report::Traceability& t = c.traceability;
        t.reference_description = (sensor->manufacturer.empty() ? "" : sensor->manufacturer + " ") +
                                  sensor->model + " s/n " + sensor->serial;
        t.certificate_number = cal->certificate_number;
        t.calibrated_by = cal->calibrated_by;
        t.calibrated_on = cal->calibrated_on;
        t.due_on = cal->due_on;
        t.statement = "The results are traceable to the International System of Units (SI) "
                      "through the reference accelerometer " +
                      t.reference_description + ", calibrated by " + t.calibrated_by +
                      " (certificate " + t.certificate_number + " of " + t.calibrated_on +
                      "), and through the calibrated instruments of the laboratory.";
    }
    return c;
}

} // namespace triaxcal::session
