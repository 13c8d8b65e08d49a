// Plane characterisation (sequencer.hpp, METHOD.md §7.1): the vibrometer aimed along x', y', z'
// in turn, a sweep per axis, the phasors and their uncertainties stored as one characterisation.
#include <triaxcal/session/sequencer.hpp>

#include "sequencer_common.hpp"

#include <triaxcal/session/acquisition.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/raw_records.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtEndian>

#include <array>
#include <cmath>
#include <cstring>
#include <numbers>

namespace triaxcal::session {

namespace {

using detail::hz;

/// Reference and vibrometer channels interleaved as little-endian doubles.
QByteArray interleave(const std::vector<double>& a, const std::vector<double>& b) {
    const std::size_t n = std::min(a.size(), b.size());
    QByteArray bytes(static_cast<qsizetype>(2 * n * sizeof(double)), Qt::Uninitialized);
    auto* out = reinterpret_cast<uchar*>(bytes.data());
    for (std::size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 2; ++c) {
            const double v = c == 0 ? a[i] : b[i];
            std::uint64_t bits = 0;
            std::memcpy(&bits, &v, sizeof bits);
            qToLittleEndian(bits, out + (2 * i + static_cast<std::size_t>(c)) * sizeof bits);
        }
    }
    return bytes;
}

struct AxisPoint {
    engine::PlaneAxisAnalysis analysis;
    store::RawRecord raw;
};

} // namespace

Result<CharacterisationReport>
characterise_plane(rig::Rig& rig, store::Database& db, const store::Actor& actor,
                   const CharacterisationPlan& plan, std::int64_t plane_db_id,
                   const rig::ReferenceTable& reference, std::uint64_t key_base,
                   const SequencerHooks& hooks, SequencerControl& control) {
    const MeasurementRules& rules = plan.rules;
    if (plan.frequencies_hz.empty()) {
        return make_error("characterisation of " + plan.plane_id + ": no frequencies planned");
    }
    const std::stop_token stop = control.abort.get_token();
    const std::size_t nf = plan.frequencies_hz.size();
    const auto attempts = static_cast<std::uint64_t>(std::max(1, rules.max_attempts));
    // results[axis][frequency]
    std::array<std::vector<std::optional<AxisPoint>>, 3> results;
    CharacterisationReport report;
    detail::Eta eta;

    const rig::MountingState bare{plan.plane_id, plan.tilt_deg, 0.0, "x,y,z", false};
    if (auto ok = rig.fixture().call(
            [bare](rig::Fixture& f, std::stop_token) { return f.set_mounting(bare); });
        !ok) {
        return make_error("mounting " + plan.plane_id + ": " + ok.error().message);
    }
    const rig::TableAxis axes[] = {rig::TableAxis::x, rig::TableAxis::y, rig::TableAxis::z};
    for (int a = 0; a < 3; ++a) {
        const rig::TableAxis axis = axes[a];
        Prompt prompt;
        prompt.kind = Prompt::Kind::aim_laser;
        prompt.plane_id = plan.plane_id;
        prompt.tilt_deg = plan.tilt_deg;
        prompt.aim = axis;
        prompt.text = "Aim the laser vibrometer at plane " + plan.plane_id + " along " +
                      rig::to_string(axis) + " (the reference accelerometer stays on the table)";
        if (!detail::confirm(hooks, prompt)) {
            return make_error("characterisation of " + plan.plane_id +
                              " stopped: the operator did not confirm: " + prompt.text);
        }
        auto aimed = rig.vibrometer().call(
            [axis](rig::Vibrometer& v, std::stop_token) { return v.set_aim(axis); });
        if (!aimed) {
            return make_error("vibrometer: " + aimed.error().message);
        }
        const rig::VibrometerSettings vib =
            rig.vibrometer().call([](rig::Vibrometer& v, std::stop_token) { return v.settings(); });
        results[static_cast<std::size_t>(a)].resize(nf);
        double drive = 0.0;
        for (std::size_t fi = 0; fi < nf; ++fi) {
            const double f = plan.frequencies_hz[fi];
            auto s_ref = detail::reference_at(reference, f);
            if (!s_ref) {
                return s_ref.error();
            }
            for (std::uint64_t attempt = 0; attempt < attempts; ++attempt) {
                if (stop.stop_requested()) {
                    return make_error("characterisation of " + plan.plane_id + " aborted");
                }
                const std::string point = plan.plane_id + " along " + rig::to_string(axis) +
                                          " at " + hz(f);
                if (hooks.progress) {
                    const int done = a * static_cast<int>(nf) + static_cast<int>(fi);
                    hooks.progress({"characterising " + plan.plane_id, done,
                                    3 * static_cast<int>(nf), report.rejected, point,
                                    eta.remaining(3 * static_cast<int>(nf) - done)});
                }
                const auto started = std::chrono::steady_clock::now();
                rig.begin_point(key_base +
                                ((static_cast<std::uint64_t>(a) * nf + fi) * attempts + attempt));
                auto level = settle_level(rig, f, s_ref->sensitivity_v_per_ms2, rules, drive, stop);
                if (!level) {
                    return make_error("characterisation of " + plan.plane_id + ": " +
                                      level.error().message);
                }
                drive = level->drive;
                auto rec = record_point(rig, rules.record_seconds(f), false, stop);
                if (!rec) {
                    return make_error("characterisation of " + point + ": " + rec.error().message);
                }
                ++report.records;
                const auto& d = rec->daq;
                engine::ReferenceRecord r{d.channels[rec->reference_channel], d.sample_rate_hz,
                                          s_ref->sensitivity_v_per_ms2, s_ref->phase_deg,
                                          rec->reference_range_v, d.overload[rec->reference_channel]};
                engine::VibrometerRecord v{d.channels[rec->vibrometer_channel], d.sample_rate_hz,
                                           vib.scale_mps_per_v, vib.decoder_delay_s,
                                           rec->vibrometer_range_v,
                                           d.overload[rec->vibrometer_channel]};
                auto analysis = engine::analyse_plane_axis(r, v, f, rules.limits);
                const std::string why = !analysis ? analysis.error().message
                                        : analysis->rejection ? *analysis->rejection
                                                              : std::string();
                eta.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - started)
                            .count());
                if (!why.empty()) {
                    ++report.rejected;
                    detail::report(hooks, point + " rejected: " + why);
                    continue;
                }
                const QJsonObject meta{{"sample_rate_hz", d.sample_rate_hz},
                                       {"channels", QJsonArray{"reference", "vibrometer"}},
                                       {"aim", rig::to_string(axis)},
                                       {"vibrometer_scale_mps_per_v", vib.scale_mps_per_v},
                                       {"decoder_delay_s", vib.decoder_delay_s}};
                auto raw = store::store_raw_record(
                    db, interleave(d.channels[rec->reference_channel], d.channels[rec->vibrometer_channel]),
                    "float64le", QJsonDocument(meta).toJson(QJsonDocument::Compact).toStdString());
                if (!raw) {
                    return make_error("storing the vibrometer record: " + raw.error().message);
                }
                results[static_cast<std::size_t>(a)][fi] = AxisPoint{std::move(*analysis), *raw};
                break;
            }
            if (!results[static_cast<std::size_t>(a)][fi]) {
                return make_error("characterisation of " + plan.plane_id + ": no acceptable "
                                  "record along " + rig::to_string(axis) + " at " + hz(f) +
                                  " after " + std::to_string(attempts) +
                                  " attempts (see the log): check the laser's aim and signal, "
                                  "then characterise the plane again");
            }
        }
    }

    store::PlaneCharacterisationRecord record;
    record.plane_id = plane_db_id;
    record.measured_at = db.now();
    record.operator_id = actor.user_id;
    record.characterisation.id = plan.plane_id;
    record.characterisation.a_ref_rms = rules.target_a_ref_rms;
    for (std::size_t fi = 0; fi < nf; ++fi) {
        const AxisPoint& x = *results[0][fi];
        const AxisPoint& y = *results[1][fi];
        const AxisPoint& z = *results[2][fi];
        engine::PlanePoint p;
        p.frequency_hz = plan.frequencies_hz[fi];
        p.phasors = {x.analysis.relative, y.analysis.relative, z.analysis.relative};
        // One u per frequency for every amplitude and phase (FORMATS.md §8): the largest of the
        // three axes' (each already combined with the floors of METHOD.md §6).
        p.u_amplitude_ms2 = std::max({x.analysis.u_amplitude_ms2, y.analysis.u_amplitude_ms2,
                                      z.analysis.u_amplitude_ms2});
        p.u_phase_deg = std::max({x.analysis.u_phase_deg, y.analysis.u_phase_deg,
                                  z.analysis.u_phase_deg});
        record.characterisation.points.push_back(p);
        record.raw.push_back({x.raw, y.raw, z.raw});
    }
    record.notes = "measured by the sequencer: " + std::to_string(report.records) + " records, " +
                   std::to_string(report.rejected) + " rejected";
    auto id = store::add_plane_characterisation(db, actor, record);
    if (!id) {
        return make_error("storing the characterisation of " + plan.plane_id + ": " +
                          id.error().message);
    }
    report.characterisation_id = *id;
    detail::report(hooks, "plane " + plan.plane_id + " characterised at " + std::to_string(nf) +
                              " frequencies");
    return report;
}

} // namespace triaxcal::session
