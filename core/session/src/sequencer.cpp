// The calibration sequencer (sequencer.hpp): the calibration session's loop. The plane
// characterisation is in characterisation.cpp.
#include "sequencer_common.hpp"

#include <triaxcal/engine/frames.hpp>
#include <triaxcal/session/acquisition.hpp>
#include <triaxcal/session/sequencer.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/points.hpp>

#include <QDate>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <map>

namespace triaxcal::session {

rig::ReferenceTable reference_table(const store::ReferenceSensor& sensor,
                                    const store::ReferenceCalibration& calibration) {
    rig::ReferenceTable t;
    t.model = sensor.model;
    t.serial = sensor.serial;
    t.calibrated =
        QDate::fromString(QString::fromStdString(calibration.calibrated_on), Qt::ISODate);
    t.due = QDate::fromString(QString::fromStdString(calibration.due_on), Qt::ISODate);
    for (const auto& p : calibration.points) {
        t.points.push_back(
            {p.frequency_hz, p.sensitivity_v_per_ms2, p.phase_deg, p.U_rel_percent, p.k});
    }
    std::sort(t.points.begin(), t.points.end(),
              [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
    if (!calibration.certificate_number.empty()) {
        t.other_keys["certificate"] = calibration.certificate_number;
    }
    if (!calibration.calibrated_by.empty()) {
        t.other_keys["calibrated_by"] = calibration.calibrated_by;
    }
    return t;
}

namespace detail {

Result<ReferenceContext> load_reference(store::Database& db, std::int64_t calibration_id) {
    auto cal = store::get_reference_calibration(db, calibration_id);
    if (!cal) {
        return cal.error();
    }
    auto sensor = store::get_reference_sensor(db, cal->sensor_id);
    if (!sensor) {
        return sensor.error();
    }
    ReferenceContext r;
    r.label = sensor->model + " " + sensor->serial;
    r.calibration = *cal;
    r.table = reference_table(*sensor, *cal);
    return r;
}

Result<ReferenceAtFrequency> reference_at(const rig::ReferenceTable& table, double frequency_hz) {
    auto p = rig::interpolate_reference(table, frequency_hz);
    if (!p) {
        return p.error();
    }
    return ReferenceAtFrequency{p->sensitivity_v_per_ms2, p->phase_deg};
}

std::string hz(double f) {
    return QString::number(f, 'g', 6).toStdString() + " Hz";
}

void report(const SequencerHooks& hooks, const std::string& line) {
    if (hooks.message) {
        hooks.message(line);
    }
}

bool confirm(const SequencerHooks& hooks, const Prompt& prompt) {
    return hooks.confirm ? hooks.confirm(prompt) : true;
}

std::optional<double> Eta::remaining(int left) const {
    if (points_ == 0) {
        return std::nullopt;
    }
    return seconds_ / points_ * left;
}

void Eta::add(double seconds) {
    seconds_ += seconds;
    ++points_;
}

} // namespace detail

namespace {

using detail::hz;

Prompt mount_prompt(const store::Position& pos) {
    Prompt p;
    p.kind = Prompt::Kind::mount_position;
    p.plane_id = pos.plane_code;
    p.tilt_deg = pos.tilt_deg;
    p.rotation_deg = pos.rotation_deg;
    p.axes = engine::format_axis_permutation(pos.axes);
    p.text = "Mount plane " + pos.plane_code + " (" + QString::number(pos.tilt_deg).toStdString() +
             "°) on the exciter and the MEMS on it at ω = " +
             QString::number(pos.rotation_deg).toStdString() + "°, axes " + p.axes;
    return p;
}

Result<bool> set_state(store::Database& db, const store::Actor& actor, std::int64_t session_id,
                       store::SessionState state, const std::string& reason) {
    store::Actor a = actor;
    a.reason = reason;
    return store::set_session_state(db, a, session_id, state);
}

/// The rig key of a calibration point: after every characterisation key, increasing in
/// measuring order.
std::uint64_t point_key(const store::NextPoint& np, std::size_t frequencies, int max_attempts) {
    constexpr std::uint64_t calibration_keys = 1'000'000;
    return calibration_keys +
           (static_cast<std::uint64_t>(np.position_index) * frequencies +
            static_cast<std::uint64_t>(np.frequency_index)) *
               static_cast<std::uint64_t>(max_attempts) +
           static_cast<std::uint64_t>(np.attempt - 1);
}

double drive_of(const std::string& extra_json) {
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(extra_json)).object();
    return o.value(QStringLiteral("drive")).toDouble(0.0);
}

} // namespace

Result<bool> check_session_can_run(store::Database& db, std::int64_t session_id,
                                   const std::string& today) {
    auto session = store::get_session(db, session_id);
    if (!session) {
        return session.error();
    }
    if (!session->reference_calibration_id) {
        return make_error("session " + session->uuid +
                          " names no reference sensor calibration: choose the reference sensor");
    }
    auto ref = detail::load_reference(db, *session->reference_calibration_id);
    if (!ref) {
        return ref.error();
    }
    if (ref->calibration.status != store::RecordStatus::valid) {
        return make_error("the reference calibration " + ref->calibration.certificate_number +
                          " of " + ref->label + " was withdrawn (" +
                          ref->calibration.withdrawn_reason + "): enter its valid calibration");
    }
    if (ref->calibration.due_on <= today) {
        return make_error("the reference sensor " + ref->label + " was due for calibration on " +
                          ref->calibration.due_on + " (certificate " +
                          ref->calibration.certificate_number +
                          "): recalibrate it and enter the new certificate, or use another "
                          "reference sensor");
    }
    auto positions = store::list_positions(db, session_id);
    if (!positions) {
        return positions.error();
    }
    for (const auto& pos : *positions) {
        const std::string where = "position " + pos.plane_code +
                                  " at ω = " + QString::number(pos.rotation_deg).toStdString() +
                                  "°";
        if (!pos.characterisation_id) {
            return make_error(where + ": plane " + pos.plane_code +
                              " has no characterisation: characterise the plane first");
        }
        auto ch = store::get_plane_characterisation(db, *pos.characterisation_id);
        if (!ch) {
            return ch.error();
        }
        if (ch->status != store::RecordStatus::valid) {
            return make_error(where + ": the characterisation of plane " + pos.plane_code + " of " +
                              ch->measured_at +
                              " was withdrawn: characterise the "
                              "plane again");
        }
        const auto& pts = ch->characterisation.points;
        const auto [lo, hi] =
            std::minmax_element(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
                return a.frequency_hz < b.frequency_hz;
            });
        for (double f : session->frequencies_hz) {
            if (pts.empty() || f < lo->frequency_hz * (1 - 1e-9) ||
                f > hi->frequency_hz * (1 + 1e-9)) {
                return make_error(where + ": the characterisation of plane " + pos.plane_code +
                                  " (" + ch->measured_at + ") does not cover " + hz(f) +
                                  ": characterise the plane over every planned frequency");
            }
        }
    }
    auto plan = calibration_plan_from_json(
        QJsonDocument::fromJson(QByteArray::fromStdString(session->plan_json)).object(),
        QStringLiteral("session plan"));
    if (!plan) {
        return plan.error();
    }
    return check_plan(*plan);
}

Result<RunReport> run_calibration(rig::Rig& rig, store::Database& db, const store::Actor& actor,
                                  std::int64_t session_id, const SequencerHooks& hooks,
                                  SequencerControl& control) {
    auto session = store::get_session(db, session_id);
    if (!session) {
        return session.error();
    }
    using store::SessionState;
    if (session->state == SessionState::completed || session->state == SessionState::aborted) {
        return make_error("session " + session->uuid + " is " +
                          std::string(store::to_string(session->state)) + ": nothing to resume");
    }
    if (auto ok = check_session_can_run(db, session_id, db.today()); !ok) {
        return ok.error();
    }
    auto plan = calibration_plan_from_json(
        QJsonDocument::fromJson(QByteArray::fromStdString(session->plan_json)).object(),
        QStringLiteral("session plan"));
    if (!plan) {
        return plan.error();
    }
    const MeasurementRules& rules = plan->rules;
    auto positions = store::list_positions(db, session_id);
    auto device = store::get_device(db, session->device_id);
    auto ref = detail::load_reference(db, *session->reference_calibration_id);
    if (!positions || !device || !ref) {
        return !positions ? positions.error() : !device ? device.error() : ref.error();
    }

    const bool resuming = session->state != SessionState::planned;
    if (auto ok = set_state(db, actor, session_id, SessionState::running,
                            resuming ? "resumed" : "started");
        !ok) {
        return ok.error();
    }
    const auto fail = [&](const std::string& message) -> Result<RunReport> {
        set_state(db, actor, session_id, SessionState::failed, message);
        return make_error(message);
    };
    RunReport report;
    const auto pause = [&](const std::string& reason) -> Result<RunReport> {
        if (auto ok = set_state(db, actor, session_id, SessionState::paused, reason); !ok) {
            return ok.error();
        }
        detail::report(hooks, "paused: " + reason);
        report.outcome = RunOutcome::paused;
        report.reason = reason;
        return report;
    };
    const auto abort = [&]() -> Result<RunReport> {
        set_state(db, actor, session_id, SessionState::aborted, "aborted by the operator");
        report.outcome = RunOutcome::aborted;
        report.reason = "aborted by the operator";
        return report;
    };

    // The MEMS board as the device says: its range and ODR. A board that is not there pauses
    // the session (connect it and resume).
    auto board =
        rig.mems_board().call([range = device->range_g, odr = device->odr_hz](
                                  rig::MemsBoard& b, std::stop_token) -> Result<rig::MemsSettings> {
            if (auto r = b.set_range(range); !r) {
                return r.error();
            }
            if (auto o = b.set_odr(odr); !o) {
                return o.error();
            }
            return b.settings();
        });
    if (!board) {
        return pause("MEMS board: " + board.error().message);
    }

    // Drive levels that worked, per position (the amplitude loop's starting point), from what is
    // committed, so a resumed session starts each point where an uninterrupted one would.
    std::map<std::int64_t, double> drive_hint;
    auto done_points = store::list_points(db, session_id);
    if (!done_points) {
        return done_points.error();
    }
    int rejected = 0;
    for (const auto& p : *done_points) {
        drive_hint[p.position_id] = drive_of(p.extra_json);
        rejected += p.status == store::PointStatus::rejected ? 1 : 0;
    }

    std::optional<std::int64_t> mounted;
    detail::Eta eta;
    const std::stop_token stop = control.abort.get_token();
    for (;;) {
        if (stop.stop_requested()) {
            return abort();
        }
        if (control.pause_requested.exchange(false)) {
            return pause("paused by the operator");
        }
        auto next = store::next_point(db, session_id);
        if (!next) {
            return next.error();
        }
        auto progress = store::session_progress(db, session_id);
        if (!progress) {
            return progress.error();
        }
        if (!*next) {
            if (auto ok = set_state(db, actor, session_id, SessionState::completed,
                                    "every planned point measured");
                !ok) {
                return ok.error();
            }
            detail::report(hooks, "calibration complete: " + std::to_string(progress->accepted) +
                                      " points accepted, " + std::to_string(progress->given_up) +
                                      " given up");
            report.outcome = RunOutcome::completed;
            return report;
        }
        const store::NextPoint np = **next;
        const auto pos_it = std::find_if(positions->begin(), positions->end(),
                                         [&](const auto& p) { return p.id == np.position_id; });
        const store::Position& pos = *pos_it;
        const double f = np.frequency_hz;
        const std::string point_name = pos.plane_code + "_r" +
                                       QString::number(pos.rotation_deg).toStdString() + " at " +
                                       hz(f) + ", attempt " + std::to_string(np.attempt);
        if (hooks.progress) {
            hooks.progress({"calibrating", progress->accepted + progress->given_up,
                            progress->planned, rejected, point_name,
                            eta.remaining(progress->remaining())});
        }

        if (mounted != pos.id) {
            const Prompt prompt = mount_prompt(pos);
            if (!detail::confirm(hooks, prompt)) {
                return pause("the operator did not confirm: " + prompt.text);
            }
            rig::MountingState m{pos.plane_code, pos.tilt_deg, pos.rotation_deg, prompt.axes, true};
            auto ok = rig.fixture().call(
                [m](rig::Fixture& fx, std::stop_token) { return fx.set_mounting(m); });
            if (!ok) {
                return fail("mounting " + pos.plane_code + ": " + ok.error().message);
            }
            mounted = pos.id;
        }

        const auto started = std::chrono::steady_clock::now();
        rig.begin_point(point_key(np, session->frequencies_hz.size(), session->max_attempts));
        auto s_ref = detail::reference_at(ref->table, f);
        if (!s_ref) {
            return fail(s_ref.error().message);
        }
        const double hint = drive_hint.count(pos.id) ? drive_hint[pos.id] : 0.0;
        auto level = settle_level(rig, f, s_ref->sensitivity_v_per_ms2, rules, hint, stop);
        if (stop.stop_requested()) {
            return abort();
        }
        if (!level) {
            return fail(pos.plane_code + " at " + hz(f) + ": " + level.error().message);
        }
        auto records = record_point(rig, rules.record_seconds(f), true, stop);
        if (stop.stop_requested()) {
            return abort();
        }
        if (!records) {
            // Nothing recorded: the instrument that failed says why. A MEMS board that is gone
            // pauses the session (reconnect it and resume); anything else fails it.
            const std::string& m = records.error().message;
            if (m.rfind("MEMS board", 0) == 0) {
                return pause(m + " — reconnect the MEMS board and resume");
            }
            return fail(point_name + ": " + m);
        }
        const rig::MemsRecord& mems = *records->mems;
        if (mems.fault) {
            // The board went silent or its port went away mid-record: not the point's fault, so
            // no attempt is used up; the session waits for the board.
            return pause("MEMS board during " + point_name + ": " + mems.fault->message +
                         " — reconnect the MEMS board and resume");
        }

        PointSignals recs;
        recs.reference_volts = std::move(records->daq.channels[records->reference_channel]);
        recs.sample_rate_hz = records->daq.sample_rate_hz;
        recs.reference_range_v = records->reference_range_v;
        recs.reference_overload = records->daq.overload[records->reference_channel];
        recs.mems_samples = mems.samples;
        recs.odr_nominal_hz = mems.settings.odr_hz > 0 ? mems.settings.odr_hz : board->odr_hz;
        recs.lsb_per_g = mems.settings.lsb_per_g > 0 ? mems.settings.lsb_per_g : board->lsb_per_g;
        recs.range_g = mems.settings.range_g > 0 ? mems.settings.range_g : board->range_g;
        recs.missing_samples = mems.missing_samples();
        recs.gaps = mems.gaps.size();
        engine::PositionSpec spec{pos.plane_code, pos.rotation_deg, pos.axes, {}};
        auto analysed = analyse_point(recs, *s_ref, f, spec, rules.limits);
        if (!analysed) {
            return fail(point_name + ": " + analysed.error().message);
        }
        const QJsonObject extra{{"drive", level->drive},
                                {"level_tries", level->tries},
                                {"target_a_ref_rms", level->target_rms},
                                {"a_ref_level_check", level->a_ref_rms}};
        auto id = commit_point(db, actor, {session_id, pos.id, f, np.attempt}, *analysed,
                               QJsonDocument(extra).toJson(QJsonDocument::Compact).toStdString());
        if (!id) {
            return fail(point_name + ": the point could not be stored: " + id.error().message);
        }
        ++report.points_measured;
        drive_hint[pos.id] = level->drive;
        if (hooks.point_recorded) {
            RecordedPoint shown;
            shown.plane_id = pos.plane_code;
            shown.rotation_deg = pos.rotation_deg;
            shown.frequency_hz = f;
            shown.attempt = np.attempt;
            shown.accepted = analysed->accepted();
            shown.reject_reason = analysed->point.reject_reason;
            shown.reference_volts = std::move(recs.reference_volts);
            shown.sample_rate_hz = recs.sample_rate_hz;
            shown.mems_samples = std::move(recs.mems_samples);
            shown.odr_hz = recs.odr_nominal_hz;
            shown.a_ref_rms = analysed->point.measurement.a_ref_rms;
            shown.outputs_rms_lsb = analysed->point.measurement.outputs_rms.cwiseAbs();
            hooks.point_recorded(shown);
        }
        if (!analysed->accepted()) {
            ++rejected;
            detail::report(hooks, point_name + " rejected: " + analysed->point.reject_reason +
                                      (np.attempt < session->max_attempts ? " (measuring it again)"
                                                                          : " (given up)"));
        }
        eta.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    }
}

} // namespace triaxcal::session
