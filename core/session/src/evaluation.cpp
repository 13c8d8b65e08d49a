// Evaluating a stored calibration session (evaluation.hpp).
#include <triaxcal/session/evaluation.hpp>

#include "json_numbers.hpp"

#include <triaxcal/engine/correction.hpp>
#include <triaxcal/engine/frames.hpp>
#include <triaxcal/engine/sensitivity.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/settings.hpp>

#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <map>

namespace triaxcal::session {

using detail::compact;
using detail::number;
using detail::qstr;

Result<ReferenceUncertainty> reference_uncertainty_at(const store::ReferenceCalibration& calibration,
                                                      double frequency_hz) {
    std::vector<store::ReferenceCalibrationPoint> rows = calibration.points;
    std::sort(rows.begin(), rows.end(),
              [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
    const std::string name = "the reference calibration " + std::to_string(calibration.id) +
                             (calibration.certificate_number.empty()
                                  ? std::string()
                                  : " (certificate " + calibration.certificate_number + ")");
    if (rows.empty()) {
        return make_error(name + " has no table");
    }
    for (const auto& row : rows) {
        if (row.frequency_hz == frequency_hz) {
            return ReferenceUncertainty{row.sensitivity_v_per_ms2, row.U_rel_percent, row.k,
                                        "tabulated"};
        }
    }
    if (!(frequency_hz > rows.front().frequency_hz && frequency_hz < rows.back().frequency_hz)) {
        return make_error(name + " covers " + number(rows.front().frequency_hz) + " Hz to " +
                          number(rows.back().frequency_hz) + " Hz; " + number(frequency_hz) +
                          " Hz is outside it (the reference is not calibrated there: use a "
                          "reference calibrated at this frequency)");
    }
    const auto hi = std::find_if(rows.begin(), rows.end(),
                                 [&](const auto& r) { return r.frequency_hz > frequency_hz; });
    const auto& b = *hi;
    const auto& a = *(hi - 1);
    // The sensitivity itself only enters as a ratio; interpolated like the certificate's axis
    // (linear in log f), as rig::interpolate_reference does for the records.
    const double t = std::log(frequency_hz / a.frequency_hz) / std::log(b.frequency_hz / a.frequency_hz);
    const double s = a.sensitivity_v_per_ms2 + t * (b.sensitivity_v_per_ms2 - a.sensitivity_v_per_ms2);
    // The certificate says nothing about the uncertainty between its rows: take the row with the
    // larger standard uncertainty.
    const auto& worse = (a.U_rel_percent / a.k >= b.U_rel_percent / b.k) ? a : b;
    return ReferenceUncertainty{s, worse.U_rel_percent, worse.k, "larger neighbour"};
}

std::uint64_t frequency_seed(std::uint64_t session_seed, int frequency_index) {
    // SplitMix64 (Steele, Lea, Flood 2014) of the seed stepped by the frequency's index.
    std::uint64_t z = session_seed +
                      0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(frequency_index) + 1U);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
}

namespace {

std::string position_label(const store::Position& p) {
    return "position " + std::to_string(p.order_index + 1) + " (" + p.plane_code + " ω=" +
           number(p.rotation_deg) + "°)";
}

QJsonObject per_axis(const std::array<double, 3>& v) {
    QJsonObject o;
    for (int k = 0; k < 3; ++k) {
        o.insert(detail::axis_name(k), detail::number_or_null(v[static_cast<std::size_t>(k)]));
    }
    return o;
}

QJsonArray budget_json(const engine::CalibrationResult& r) {
    QJsonArray lines;
    for (const engine::GumOutput& g : r.gum) {
        for (const engine::BudgetLine& b : g.budget) {
            lines.append(QJsonObject{{"quantity", qstr(g.name)},
                                     {"input", qstr(b.input)},
                                     {"value", detail::number_or_null(b.value)},
                                     {"u", detail::number_or_null(b.u)},
                                     {"c", detail::number_or_null(b.c)},
                                     {"contribution", detail::number_or_null(b.contribution)},
                                     {"share", detail::number_or_null(b.share)}});
        }
    }
    return lines;
}

QJsonObject detail_json(const engine::CalibrationResult& r, const FrequencyEvaluation& fe,
                        const engine::BudgetDefaults& budget) {
    QJsonObject transverse;
    QJsonObject ratio;
    for (int k = 0; k < 3; ++k) {
        const auto& pair = r.transverse.ratio_percent[static_cast<std::size_t>(k)];
        ratio.insert(detail::axis_name(k),
                     QJsonArray{detail::number_or_null(pair[0]), detail::number_or_null(pair[1])});
    }
    transverse.insert("ratio_percent", ratio);
    transverse.insert("max_percent", per_axis(r.transverse.max_percent));
    transverse.insert("direction_deg", per_axis(r.transverse.direction_deg));

    QJsonArray gum_intervals;
    for (const engine::GumOutput& g : r.gum) {
        gum_intervals.append(QJsonArray{detail::number_or_null(g.interval_low),
                                        detail::number_or_null(g.interval_high)});
    }
    QJsonObject mc{{"run", r.mc_run},
                   {"seed", QString::number(fe.mc_seed)}, // a string: 64 bits exactly
                   {"trials", static_cast<qint64>(r.mc_trials)},
                   {"converged", r.mc_converged}};
    QJsonArray not_validated;
    if (r.mc_run) {
        QJsonArray symmetric;
        QJsonArray shortest;
        Eigen::Matrix3d mean;
        QJsonArray validation;
        for (std::size_t i = 0; i < r.mc.size(); ++i) {
            const engine::McOutput& m = r.mc[i];
            mean(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) = m.mean;
            symmetric.append(QJsonArray{detail::number_or_null(m.interval_symmetric_low),
                                        detail::number_or_null(m.interval_symmetric_high)});
            shortest.append(QJsonArray{detail::number_or_null(m.interval_shortest_low),
                                       detail::number_or_null(m.interval_shortest_high)});
            const engine::GumValidation& v = r.validation[i];
            validation.append(QJsonObject{{"quantity", qstr(r.gum[i].name)},
                                          {"validated", v.validated},
                                          {"delta", detail::number_or_null(v.delta)},
                                          {"d_low", detail::number_or_null(v.d_low)},
                                          {"d_high", detail::number_or_null(v.d_high)},
                                          {"note", qstr(v.note)}});
            if (!v.validated) {
                not_validated.append(qstr(r.gum[i].name));
            }
        }
        mc.insert("mean", detail::matrix_json(mean));
        mc.insert("interval_symmetric", symmetric);
        mc.insert("interval_shortest", shortest);
        mc.insert("validation", validation);
    }
    QJsonArray positions;
    for (std::size_t p = 0; p < r.positions.size(); ++p) {
        const engine::PositionResult& pr = r.positions[p];
        positions.append(
            QJsonObject{{"point_id", static_cast<qint64>(fe.point_ids[p])},
                        {"name", qstr(pr.name)},
                        {"theta_rad", detail::number_or_null(pr.theta_rad)},
                        {"A", detail::complex_vector_json(pr.A_relative)},
                        {"apparent_sensitivity", detail::vector_json(pr.apparent_sensitivity)}});
    }
    const QJsonObject defaults =
        QJsonDocument::fromJson(QByteArray::fromStdString(store::budget_defaults_to_json(budget)))
            .object();
    return QJsonObject{
        {"model", qstr(std::string(engine::to_string(r.model)))},
        {"k_S", detail::matrix_json(r.k_S)},
        {"nu_eff", detail::matrix_json(r.nu_eff)},
        {"transverse", transverse},
        {"gum_interval", gum_intervals},
        {"mc", mc},
        {"gum_not_validated", not_validated},
        {"residual_rms", detail::number_or_null(r.residual_rms)},
        {"reference",
         QJsonObject{{"U_rel_percent", fe.reference.U_rel_percent},
                     {"k", fe.reference.k},
                     {"source", qstr(fe.reference.source)}}},
        {"budget_defaults", defaults},
        {"positions", positions},
    };
}


/// What the evaluation needs of a session, read once.
struct SessionData {
    store::Session session;
    std::vector<store::Position> positions;
    std::map<std::int64_t, std::size_t> position_index; ///< position id -> index in positions
    std::map<std::int64_t, engine::PlaneCharacterisation> characterisations; ///< by id
    std::optional<store::ReferenceCalibration> reference;
    engine::BudgetDefaults budget;
    std::vector<store::Point> accepted;
    std::vector<store::Point> rejected;
};

Result<SessionData> load_session(store::Database& db, std::int64_t session_id) {
    SessionData d;
    auto session = store::get_session(db, session_id);
    if (!session) {
        return session.error();
    }
    d.session = std::move(*session);
    const std::string where = "session " + std::to_string(session_id);
    auto positions = store::list_positions(db, session_id);
    if (!positions) {
        return positions.error();
    }
    d.positions = std::move(*positions);
    for (std::size_t i = 0; i < d.positions.size(); ++i) {
        d.position_index[d.positions[i].id] = i;
    }
    auto budget = store::budget_defaults_from_json(d.session.budget_defaults_json,
                                                   where + " budget_defaults_json");
    if (!budget) {
        return budget.error();
    }
    d.budget = *budget;
    if (d.session.reference_calibration_id) {
        auto reference = store::get_reference_calibration(db, *d.session.reference_calibration_id);
        if (!reference) {
            return reference.error();
        }
        d.reference = std::move(*reference);
    }
    // The accepted points are what store::accepted_measurements returns per frequency, read
    // once for the whole sweep and with their position ids (which select the planes).
    auto points = store::list_points(db, session_id);
    if (!points) {
        return points.error();
    }
    for (store::Point& p : *points) {
        (p.status == store::PointStatus::accepted ? d.accepted : d.rejected).push_back(std::move(p));
    }
    for (const store::Point& p : d.accepted) {
        const store::Position& pos = d.positions[d.position_index.at(p.position_id)];
        if (!pos.characterisation_id) {
            return make_error(where + ": " + position_label(pos) +
                              " has accepted points but no plane characterisation; set the "
                              "characterisation of plane " +
                              pos.plane_code + " it was measured with, then evaluate again");
        }
        if (d.characterisations.count(*pos.characterisation_id) == 0) {
            auto record = store::get_plane_characterisation(db, *pos.characterisation_id);
            if (!record) {
                return record.error();
            }
            d.characterisations.emplace(*pos.characterisation_id, record->characterisation);
        }
    }
    return d;
}

/// The engine's name of a position's plane: its code, or code@characterisation when another
/// position of the same plane uses another characterisation at this frequency (each then gets
/// its own inputs).
std::string engine_plane_id(const store::Position& pos,
                            std::map<std::string, std::int64_t>& first_characterisation) {
    const auto [it, fresh] = first_characterisation.emplace(pos.plane_code, *pos.characterisation_id);
    if (fresh || it->second == *pos.characterisation_id) {
        return pos.plane_code;
    }
    return pos.plane_code + "@" + std::to_string(*pos.characterisation_id);
}

store::FrequencyResult frequency_result(const engine::CalibrationResult& r,
                                        const FrequencyEvaluation& fe,
                                        const engine::BudgetDefaults& budget) {
    store::FrequencyResult out;
    out.frequency_hz = r.frequency_hz;
    out.S = r.S;
    out.u_S = r.u_S;
    out.U_S = r.U_S;
    // One k for the matrix: the largest of the elements' (each U_S element is k_S·u_S with its
    // own Student t factor, kept in detail_json as k_S).
    out.k = r.k_S.maxCoeff();
    out.coverage_probability = r.coverage_probability;
    if (r.mc_run) {
        out.mc_u_S = r.mc_u_S;
    }
    out.mc_trials = static_cast<std::int64_t>(r.mc_trials);
    out.gum_validated = r.mc_run && r.gum_validated;
    out.positions_used = static_cast<int>(r.positions.size());
    out.condition_number = r.condition_number;
    out.budget_json = compact(budget_json(r));
    out.detail_json = compact(detail_json(r, fe, budget));
    return out;
}

/// A and |o|/|A| of an accepted point at a frequency that was not evaluated, from its plane.
void fill_from_plane(EvaluatedPoint& ep, const store::Position& pos,
                     const engine::PlaneCharacterisation& plane, engine::CorrectionModel model) {
    auto at = engine::plane_at_frequency(plane, ep.point.frequency_hz);
    if (!at) {
        return;
    }
    const engine::Mounting mounting{pos.tilt_deg, pos.rotation_deg, pos.axes};
    const Vector3c A = engine::corrected_axis_accelerations(mounting, at->phasors, model);
    engine::PositionObservation obs;
    obs.A = A * ep.point.measurement.a_ref_rms;
    obs.outputs = ep.point.measurement.outputs_rms;
    ep.A_relative = A;
    ep.apparent_sensitivity = engine::apparent_sensitivity(obs);
}

} // namespace

Result<SessionEvaluation> evaluate_session(store::Database& db, const store::Actor& actor,
                                           std::int64_t session_id,
                                           const EvaluationOptions& options) {
    auto loaded = load_session(db, session_id);
    if (!loaded) {
        return loaded.error();
    }
    SessionData& d = *loaded;
    const std::string where = "session " + std::to_string(session_id);
    SessionEvaluation out;
    out.options_used = options;
    out.options_used.progress = nullptr;
    out.options_used.cancel = nullptr;

    const int n = static_cast<int>(d.session.frequencies_hz.size());
    std::vector<store::FrequencyResult> to_save;
    // Accepted point index -> (frequency evaluation, engine position) that used it.
    std::map<std::size_t, std::pair<std::size_t, std::size_t>> used_by;
    for (int fi = 0; fi < n; ++fi) {
        const double f = d.session.frequencies_hz[static_cast<std::size_t>(fi)];
        if (options.cancel && options.cancel->load()) {
            return make_error(where + ": evaluation cancelled before " + number(f) +
                              " Hz; nothing was saved");
        }
        if (options.progress) {
            options.progress(EvaluationProgress{fi, n, f});
        }
        std::vector<std::size_t> here; // indices into d.accepted, position order
        for (std::size_t i = 0; i < d.accepted.size(); ++i) {
            if (d.accepted[i].frequency_hz == f) {
                here.push_back(i);
            }
        }
        auto skip = [&](std::string reason) {
            out.not_evaluated.push_back(
                NotEvaluated{f, fi, static_cast<int>(here.size()), std::move(reason)});
        };
        if (here.size() < 3) {
            skip("only " + std::to_string(here.size()) + " accepted position" +
                 (here.size() == 1 ? "" : "s") + " at " + number(f) +
                 " Hz; the 3×3 sensitivity matrix needs at least 3 with independent excitation "
                 "directions: measure the missing positions at this frequency");
            continue;
        }
        engine::CalibrationPoint point;
        point.frequency_hz = f;
        point.model = d.session.model;
        point.budget = d.budget;
        FrequencyEvaluation fe;
        fe.frequency_index = fi;
        if (d.reference) {
            auto ref = reference_uncertainty_at(*d.reference, f);
            if (!ref) {
                skip(ref.error().message);
                continue;
            }
            fe.reference = *ref;
            point.budget.reference_sensitivity = ref->sensitivity_v_per_ms2;
            point.budget.reference_U_rel_percent = ref->U_rel_percent;
            point.budget.reference_k = ref->k;
        } else {
            fe.reference = ReferenceUncertainty{d.budget.reference_sensitivity,
                                                d.budget.reference_U_rel_percent,
                                                d.budget.reference_k, "budget defaults"};
        }
        std::map<std::string, std::int64_t> first_characterisation;
        std::map<std::string, bool> plane_added;
        std::optional<std::string> plane_problem;
        for (std::size_t i : here) {
            const store::Point& p = d.accepted[i];
            const store::Position& pos = d.positions[d.position_index.at(p.position_id)];
            const std::string id = engine_plane_id(pos, first_characterisation);
            if (!plane_added[id]) {
                auto at = engine::plane_at_frequency(
                    d.characterisations.at(*pos.characterisation_id), f);
                if (!at) {
                    plane_problem = "plane " + pos.plane_code + " (characterisation " +
                                    std::to_string(*pos.characterisation_id) +
                                    "): " + at.error().message;
                    break;
                }
                at->id = id;
                at->tilt_deg = pos.tilt_deg;
                point.planes.push_back(std::move(*at));
                plane_added[id] = true;
            }
            engine::PositionMeasurement m = p.measurement;
            m.plane_id = id;
            point.positions.push_back(std::move(m));
            fe.point_ids.push_back(p.id);
        }
        if (plane_problem) {
            skip(*plane_problem);
            continue;
        }
        engine::CalibrationOptions co;
        co.coverage_probability = options.coverage_probability;
        co.run_mc = options.run_mc;
        co.trials = options.trials;
        co.adaptive = options.adaptive;
        co.seed = frequency_seed(d.session.seed, fi);
        co.cancel = options.cancel;
        fe.mc_seed = co.seed;
        auto result = engine::evaluate_calibration(point, co);
        if (!result) {
            if (options.cancel && options.cancel->load()) {
                return make_error(where + ": evaluation cancelled at " + number(f) +
                                  " Hz; nothing was saved");
            }
            skip(result.error().message);
            continue;
        }
        fe.result = std::move(*result);
        fe.stored = frequency_result(fe.result, fe, point.budget);
        to_save.push_back(fe.stored);
        for (std::size_t k = 0; k < here.size(); ++k) {
            used_by[here[k]] = {out.frequencies.size(), k};
        }
        out.frequencies.push_back(std::move(fe));
    }

    if (out.frequencies.empty()) {
        std::string reasons;
        for (const NotEvaluated& ne : out.not_evaluated) {
            reasons += "\n  " + number(ne.frequency_hz) + " Hz: " + ne.reason;
        }
        return make_error(where + ": no frequency could be evaluated" +
                          (reasons.empty() ? std::string(" (the session has no frequencies)")
                                           : ":" + reasons));
    }
    if (options.save) {
        auto revision = store::save_results(db, actor, session_id, to_save);
        if (!revision) {
            return revision.error();
        }
        out.revision = *revision;
        // The store sets ids, revision and computed_at: return what it holds.
        auto saved = store::get_results(db, session_id, *revision);
        if (!saved) {
            return saved.error();
        }
        for (FrequencyEvaluation& fe : out.frequencies) {
            for (const store::FrequencyResult& s : *saved) {
                if (s.frequency_hz == fe.stored.frequency_hz) {
                    fe.stored = s;
                }
            }
        }
    }

    for (std::size_t i = 0; i < d.accepted.size(); ++i) {
        const store::Position& pos = d.positions[d.position_index.at(d.accepted[i].position_id)];
        EvaluatedPoint ep;
        ep.point = std::move(d.accepted[i]);
        ep.plane_code = pos.plane_code;
        ep.tilt_deg = pos.tilt_deg;
        if (const auto it = used_by.find(i); it != used_by.end()) {
            const engine::PositionResult& pr =
                out.frequencies[it->second.first].result.positions[it->second.second];
            ep.used = true;
            ep.name = pr.name;
            ep.A_relative = pr.A_relative;
            ep.apparent_sensitivity = pr.apparent_sensitivity;
        } else {
            fill_from_plane(ep, pos, d.characterisations.at(*pos.characterisation_id),
                            d.session.model);
        }
        out.points.push_back(std::move(ep));
    }
    out.rejected = std::move(d.rejected);
    out.session = std::move(d.session);
    out.positions = std::move(d.positions);
    return out;
}

} // namespace triaxcal::session
