// SimConfig ↔ JSON ("triaxcal-sim/1"), so that a rig configuration in the database can hold a
// simulated bench. Complex numbers are [re, im], vectors [x, y, z], matrices rows of rows.
#include <triaxcal/rig/sim/sim_config.hpp>

#include <QJsonArray>
#include <QJsonValue>

#include <cmath>
#include <functional>
#include <limits>

namespace triaxcal::rig::sim {

namespace {

constexpr double max_exact_integer = 9007199254740992.0; // 2^53

QJsonArray to_array(const std::vector<double>& v) {
    QJsonArray a;
    for (double x : v) {
        a.append(x);
    }
    return a;
}
QJsonArray to_array(Complex c) {
    return QJsonArray{c.real(), c.imag()};
}
QJsonArray to_array(const Eigen::Vector3d& v) {
    return QJsonArray{v(0), v(1), v(2)};
}
QJsonArray to_array(const Eigen::Matrix3d& m) {
    QJsonArray rows;
    for (int r = 0; r < 3; ++r) {
        rows.append(QJsonArray{m(r, 0), m(r, 1), m(r, 2)});
    }
    return rows;
}
QJsonValue optional_number(const std::optional<double>& v) {
    return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}
QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

std::string join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
}

/// Reads fields that are present into their targets; the first type error is kept with its
/// path and everything after it is ignored.
class Reader {
public:
    std::optional<Error> error;

    void fail(const std::string& path, const char* expected) {
        if (!error) {
            error =
                make_error("simulated rig configuration (JSON): " + path + " must be " + expected);
        }
    }
    bool has(const QJsonObject& o, const char* key) const { return !error && o.contains(key); }

    void num(const QJsonObject& o, const char* key, const std::string& path, double& out) {
        if (!has(o, key)) {
            return;
        }
        const QJsonValue v = o.value(key);
        if (!v.isDouble() || !std::isfinite(v.toDouble())) {
            return fail(join(path, key), "a number");
        }
        out = v.toDouble();
    }
    template <class Int>
    void integer(const QJsonObject& o, const char* key, const std::string& path, Int& out) {
        double d = static_cast<double>(out);
        num(o, key, path, d);
        if (!error && (d != std::floor(d) || d < 0.0 || d > max_exact_integer ||
                       d > static_cast<double>(std::numeric_limits<Int>::max()))) {
            return fail(join(path, key), "a non-negative whole number");
        }
        out = static_cast<Int>(d);
    }
    void boolean(const QJsonObject& o, const char* key, const std::string& path, bool& out) {
        if (!has(o, key)) {
            return;
        }
        if (!o.value(key).isBool()) {
            return fail(join(path, key), "true or false");
        }
        out = o.value(key).toBool();
    }
    void text(const QJsonObject& o, const char* key, const std::string& path, std::string& out) {
        if (!has(o, key)) {
            return;
        }
        if (!o.value(key).isString()) {
            return fail(join(path, key), "a string");
        }
        out = o.value(key).toString().toStdString();
    }
    void optional_num(const QJsonObject& o, const char* key, const std::string& path,
                      std::optional<double>& out) {
        if (!has(o, key)) {
            return;
        }
        if (o.value(key).isNull()) {
            out.reset();
            return;
        }
        double d = 0.0;
        num(o, key, path, d);
        out = d;
    }
    /// An array of exactly `n` numbers (n = 0: any length).
    std::vector<double> numbers(const QJsonValue& v, const std::string& path, std::size_t n) {
        std::vector<double> out;
        if (error) {
            return out;
        }
        if (!v.isArray() || (n > 0 && static_cast<std::size_t>(v.toArray().size()) != n)) {
            fail(path, n == 2   ? "an array [re, im]"
                       : n == 3 ? "an array of 3 numbers"
                                : "an array of numbers");
            return out;
        }
        const QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (!a[i].isDouble() || !std::isfinite(a[i].toDouble())) {
                fail(path + "[" + std::to_string(i) + "]", "a number");
                return {};
            }
            out.push_back(a[i].toDouble());
        }
        return out;
    }
    void list(const QJsonObject& o, const char* key, const std::string& path,
              std::vector<double>& out) {
        if (has(o, key)) {
            auto v = numbers(o.value(key), join(path, key), 0);
            if (!error) {
                out = std::move(v);
            }
        }
    }
    void complex(const QJsonObject& o, const char* key, const std::string& path, Complex& out) {
        if (has(o, key)) {
            const auto v = numbers(o.value(key), join(path, key), 2);
            if (!error) {
                out = Complex(v[0], v[1]);
            }
        }
    }
    void vec3(const QJsonObject& o, const char* key, const std::string& path,
              Eigen::Vector3d& out) {
        if (has(o, key)) {
            const auto v = numbers(o.value(key), join(path, key), 3);
            if (!error) {
                out = Eigen::Vector3d(v[0], v[1], v[2]);
            }
        }
    }
    void mat3(const QJsonObject& o, const char* key, const std::string& path,
              Eigen::Matrix3d& out) {
        if (!has(o, key)) {
            return;
        }
        const QJsonValue v = o.value(key);
        if (!v.isArray() || v.toArray().size() != 3) {
            return fail(join(path, key), "three rows of three numbers");
        }
        Eigen::Matrix3d m;
        for (int r = 0; r < 3; ++r) {
            const auto row =
                numbers(v.toArray()[r], join(path, key) + "[" + std::to_string(r) + "]", 3);
            if (error) {
                return;
            }
            m.row(r) << row[0], row[1], row[2];
        }
        out = m;
    }
    /// Calls read(element object, element path) for each element of an array of objects.
    void objects(const QJsonObject& o, const char* key, const std::string& path,
                 const std::function<void(const QJsonObject&, const std::string&)>& read) {
        if (!has(o, key)) {
            return;
        }
        if (!o.value(key).isArray()) {
            return fail(join(path, key), "an array");
        }
        const QJsonArray a = o.value(key).toArray();
        for (qsizetype i = 0; i < a.size() && !error; ++i) {
            const std::string p = join(path, key) + "[" + std::to_string(i) + "]";
            if (!a[i].isObject()) {
                return fail(p, "an object");
            }
            read(a[i].toObject(), p);
        }
    }
    std::optional<QJsonObject> object(const QJsonObject& o, const char* key,
                                      const std::string& path) {
        if (!has(o, key)) {
            return std::nullopt;
        }
        if (!o.value(key).isObject()) {
            fail(join(path, key), "an object");
            return std::nullopt;
        }
        return o.value(key).toObject();
    }
};

} // namespace

QJsonObject to_json(const SimConfig& c) {
    const ExciterModel& e = c.exciter;
    QJsonObject exciter{
        {"identity", qs(e.identity)},
        {"limits", QJsonObject{{"min_frequency_hz", e.limits.min_frequency_hz},
                               {"max_frequency_hz", e.limits.max_frequency_hz},
                               {"max_drive", e.limits.max_drive},
                               {"max_acceleration_rms_ms2", e.limits.max_acceleration_rms_ms2},
                               {"max_displacement_pp_m", e.limits.max_displacement_pp_m}}},
        {"gain_ms2_per_v", e.gain_ms2_per_v},
        {"suspension_hz", e.suspension_hz},
        {"suspension_q", e.suspension_q},
        {"coil_rolloff_hz", e.coil_rolloff_hz},
        {"armature_mode_hz", e.armature_mode_hz},
        {"armature_participation", e.armature_participation},
        {"lateral_mode_hz", e.lateral_mode_hz},
        {"lateral_q", e.lateral_q},
        {"lateral_coupling", e.lateral_coupling},
        {"lateral_direction_deg", e.lateral_direction_deg},
        {"armature_mass_kg", e.armature_mass_kg},
        {"cross_axis_x", to_array(e.cross_axis_x)},
        {"cross_axis_y", to_array(e.cross_axis_y)},
        {"distortion_h2", to_array(e.distortion_h2)},
        {"distortion_h3", to_array(e.distortion_h3)},
        {"settle_time_constant_s", e.settle_time_constant_s}};
    QJsonArray planes;
    for (const PlaneModel& p : c.planes) {
        QJsonArray modes;
        for (const PlaneMode& m : p.modes) {
            modes.append(QJsonObject{{"frequency_hz", m.frequency_hz},
                                     {"q", m.q},
                                     {"participation", to_array(m.participation)}});
        }
        planes.append(QJsonObject{{"id", qs(p.id)},
                                  {"tilt_deg", p.tilt_deg},
                                  {"tilt_error_deg", p.tilt_error_deg},
                                  {"mass_kg", p.mass_kg},
                                  {"azimuth_deg", p.azimuth_deg},
                                  {"modes", modes}});
    }
    const ReferenceModel& r = c.reference;
    QJsonArray rows;
    for (const CertificateRow& row : r.certificate.rows) {
        rows.append(QJsonArray{row.frequency_hz, row.sensitivity_v_per_ms2, row.phase_deg,
                               row.u_rel_percent, row.k});
    }
    QJsonObject reference{{"model", qs(r.model)},
                          {"serial", qs(r.serial)},
                          {"sensitivity_v_per_ms2", r.sensitivity_v_per_ms2},
                          {"highpass_hz", r.highpass_hz},
                          {"resonance_hz", r.resonance_hz},
                          {"resonance_q", r.resonance_q},
                          {"certificate", QJsonObject{{"model", qs(r.certificate.model)},
                                                      {"serial", qs(r.certificate.serial)},
                                                      {"calibrated", qs(r.certificate.calibrated)},
                                                      {"due", qs(r.certificate.due)},
                                                      {"rows", rows}}}};
    const DaqModel& d = c.daq;
    QJsonObject daq{
        {"identity", qs(d.identity)},         {"sample_rates_hz", to_array(d.sample_rates_hz)},
        {"ranges_v", to_array(d.ranges_v)},   {"resolution_bits", d.resolution_bits},
        {"noise_floor_v", d.noise_floor_v},   {"noise_range_fraction", d.noise_range_fraction},
        {"sample_rate_hz", d.sample_rate_hz}, {"channel_ranges_v", to_array(d.channel_ranges_v)}};
    QJsonArray vranges;
    for (const VibrometerRangeModel& vr : c.vibrometer.ranges) {
        vranges.append(QJsonObject{{"scale_mps_per_v", vr.scale_mps_per_v},
                                   {"max_velocity_mps", vr.max_velocity_mps},
                                   {"noise_mps_rms", vr.noise_mps_rms}});
    }
    QJsonObject vibrometer{{"identity", qs(c.vibrometer.identity)},
                           {"ranges", vranges},
                           {"range_index", static_cast<double>(c.vibrometer.range_index)},
                           {"decoder_delay_s", c.vibrometer.decoder_delay_s}};
    const MemsModel& m = c.mems;
    QJsonObject mems{{"identity", QJsonObject{{"vendor", qs(m.identity.vendor)},
                                              {"part", qs(m.identity.part)},
                                              {"serial", qs(m.identity.serial)},
                                              {"firmware", qs(m.identity.firmware)}}},
                     {"ranges_g", to_array(m.ranges_g)},
                     {"odrs_hz", to_array(m.odrs_hz)},
                     {"range_g", m.range_g},
                     {"odr_hz", m.odr_hz},
                     {"gain", to_array(m.gain)},
                     {"bias_g", to_array(m.bias_g)},
                     {"odr_error", m.odr_error},
                     {"lowpass_fraction", m.lowpass_fraction},
                     {"oversampling", m.oversampling},
                     {"noise_ug_per_rthz", m.noise_ug_per_rthz},
                     {"sample_offset_s", m.sample_offset_s},
                     {"mcu_clock_ppm", m.mcu_clock_ppm},
                     {"tick_offset_us", static_cast<double>(m.tick_offset_us)},
                     {"frame_samples", m.frame_samples}};
    const SimFaults& f = c.faults;
    QJsonObject faults{{"frame_drop_probability", f.frame_drop_probability},
                       {"frame_corrupt_probability", f.frame_corrupt_probability},
                       {"stall_at_s", optional_number(f.stall_at_s)},
                       {"stall_duration_s", f.stall_duration_s},
                       {"disconnect_at_s", optional_number(f.disconnect_at_s)},
                       {"reference_gain", f.reference_gain},
                       {"amplitude_modulation", f.amplitude_modulation},
                       {"amplitude_modulation_period_s", f.amplitude_modulation_period_s}};
    QJsonObject mounting{{"plane_id", qs(c.mounting.plane_id)},
                         {"tilt_deg", c.mounting.tilt_deg},
                         {"rotation_deg", c.mounting.rotation_deg},
                         {"axes", qs(c.mounting.axes)},
                         {"mems_mounted", c.mounting.mems_mounted}};
    // A seed beyond 2^53 would lose digits as a JSON number: it is written as a string then.
    const QJsonValue seed = static_cast<double>(c.seed) < max_exact_integer
                                ? QJsonValue(static_cast<double>(c.seed))
                                : QJsonValue(QString::number(c.seed));
    return QJsonObject{{"format", "triaxcal-sim/1"},
                       {"seed", seed},
                       {"realtime", c.realtime},
                       {"exciter", exciter},
                       {"planes", planes},
                       {"reference", reference},
                       {"daq", daq},
                       {"vibrometer", vibrometer},
                       {"mems", mems},
                       {"faults", faults},
                       {"mounting", mounting}};
}

Result<SimConfig> sim_config_from_json(const QJsonObject& json) {
    if (json.contains("format") && json.value("format").toString() != "triaxcal-sim/1") {
        return make_error("simulated rig configuration (JSON): format \"" +
                          json.value("format").toString().toStdString() +
                          "\" is not \"triaxcal-sim/1\"");
    }
    std::uint64_t seed = 1;
    if (json.contains("seed")) {
        const QJsonValue v = json.value("seed");
        bool ok = false;
        if (v.isString()) {
            seed = v.toString().toULongLong(&ok);
        } else if (v.isDouble() && v.toDouble() >= 0.0 && v.toDouble() < max_exact_integer &&
                   v.toDouble() == std::floor(v.toDouble())) {
            seed = static_cast<std::uint64_t>(v.toDouble());
            ok = true;
        }
        if (!ok) {
            return make_error("simulated rig configuration (JSON): seed must be a non-negative "
                              "whole number");
        }
    }
    SimConfig c = default_sim_config(seed);
    Reader rd;
    rd.boolean(json, "realtime", "", c.realtime);

    if (auto o = rd.object(json, "exciter", "")) {
        ExciterModel& e = c.exciter;
        const std::string p = "exciter";
        rd.text(*o, "identity", p, e.identity);
        if (auto l = rd.object(*o, "limits", p)) {
            rd.num(*l, "min_frequency_hz", p + ".limits", e.limits.min_frequency_hz);
            rd.num(*l, "max_frequency_hz", p + ".limits", e.limits.max_frequency_hz);
            rd.num(*l, "max_drive", p + ".limits", e.limits.max_drive);
            rd.num(*l, "max_acceleration_rms_ms2", p + ".limits",
                   e.limits.max_acceleration_rms_ms2);
            rd.num(*l, "max_displacement_pp_m", p + ".limits", e.limits.max_displacement_pp_m);
        }
        rd.num(*o, "gain_ms2_per_v", p, e.gain_ms2_per_v);
        rd.num(*o, "suspension_hz", p, e.suspension_hz);
        rd.num(*o, "suspension_q", p, e.suspension_q);
        rd.num(*o, "coil_rolloff_hz", p, e.coil_rolloff_hz);
        rd.num(*o, "armature_mode_hz", p, e.armature_mode_hz);
        rd.num(*o, "armature_participation", p, e.armature_participation);
        rd.num(*o, "lateral_mode_hz", p, e.lateral_mode_hz);
        rd.num(*o, "lateral_q", p, e.lateral_q);
        rd.num(*o, "lateral_coupling", p, e.lateral_coupling);
        rd.num(*o, "lateral_direction_deg", p, e.lateral_direction_deg);
        rd.num(*o, "armature_mass_kg", p, e.armature_mass_kg);
        rd.complex(*o, "cross_axis_x", p, e.cross_axis_x);
        rd.complex(*o, "cross_axis_y", p, e.cross_axis_y);
        rd.complex(*o, "distortion_h2", p, e.distortion_h2);
        rd.complex(*o, "distortion_h3", p, e.distortion_h3);
        rd.num(*o, "settle_time_constant_s", p, e.settle_time_constant_s);
    }
    if (json.contains("planes")) {
        c.planes.clear();
        rd.objects(json, "planes", "", [&](const QJsonObject& o, const std::string& p) {
            PlaneModel plane;
            rd.text(o, "id", p, plane.id);
            rd.num(o, "tilt_deg", p, plane.tilt_deg);
            rd.num(o, "tilt_error_deg", p, plane.tilt_error_deg);
            rd.num(o, "mass_kg", p, plane.mass_kg);
            rd.num(o, "azimuth_deg", p, plane.azimuth_deg);
            rd.objects(o, "modes", p, [&](const QJsonObject& mo, const std::string& mp) {
                PlaneMode mode;
                rd.num(mo, "frequency_hz", mp, mode.frequency_hz);
                rd.num(mo, "q", mp, mode.q);
                rd.vec3(mo, "participation", mp, mode.participation);
                plane.modes.push_back(mode);
            });
            c.planes.push_back(plane);
        });
    }
    if (auto o = rd.object(json, "reference", "")) {
        ReferenceModel& r = c.reference;
        const std::string p = "reference";
        rd.text(*o, "model", p, r.model);
        rd.text(*o, "serial", p, r.serial);
        rd.num(*o, "sensitivity_v_per_ms2", p, r.sensitivity_v_per_ms2);
        rd.num(*o, "highpass_hz", p, r.highpass_hz);
        rd.num(*o, "resonance_hz", p, r.resonance_hz);
        rd.num(*o, "resonance_q", p, r.resonance_q);
        if (auto co = rd.object(*o, "certificate", p)) {
            const std::string cp = p + ".certificate";
            rd.text(*co, "model", cp, r.certificate.model);
            rd.text(*co, "serial", cp, r.certificate.serial);
            rd.text(*co, "calibrated", cp, r.certificate.calibrated);
            rd.text(*co, "due", cp, r.certificate.due);
            if (rd.has(*co, "rows")) {
                if (!co->value("rows").isArray()) {
                    rd.fail(cp + ".rows", "an array of [frequency_hz, sensitivity, phase_deg, "
                                          "U_rel_percent, k]");
                } else {
                    r.certificate.rows.clear();
                    const QJsonArray rows = co->value("rows").toArray();
                    for (qsizetype i = 0; i < rows.size() && !rd.error; ++i) {
                        const auto v =
                            rd.numbers(rows[i], cp + ".rows[" + std::to_string(i) + "]", 5);
                        if (!rd.error) {
                            r.certificate.rows.push_back({v[0], v[1], v[2], v[3], v[4]});
                        }
                    }
                }
            }
        }
    }
    if (auto o = rd.object(json, "daq", "")) {
        DaqModel& d = c.daq;
        rd.text(*o, "identity", "daq", d.identity);
        rd.list(*o, "sample_rates_hz", "daq", d.sample_rates_hz);
        rd.list(*o, "ranges_v", "daq", d.ranges_v);
        rd.integer(*o, "resolution_bits", "daq", d.resolution_bits);
        rd.num(*o, "noise_floor_v", "daq", d.noise_floor_v);
        rd.num(*o, "noise_range_fraction", "daq", d.noise_range_fraction);
        rd.num(*o, "sample_rate_hz", "daq", d.sample_rate_hz);
        rd.list(*o, "channel_ranges_v", "daq", d.channel_ranges_v);
    }
    if (auto o = rd.object(json, "vibrometer", "")) {
        VibrometerModel& v = c.vibrometer;
        rd.text(*o, "identity", "vibrometer", v.identity);
        if (o->contains("ranges")) {
            v.ranges.clear();
            rd.objects(*o, "ranges", "vibrometer",
                       [&](const QJsonObject& ro, const std::string& p) {
                           VibrometerRangeModel r;
                           rd.num(ro, "scale_mps_per_v", p, r.scale_mps_per_v);
                           rd.num(ro, "max_velocity_mps", p, r.max_velocity_mps);
                           rd.num(ro, "noise_mps_rms", p, r.noise_mps_rms);
                           v.ranges.push_back(r);
                       });
        }
        rd.integer(*o, "range_index", "vibrometer", v.range_index);
        rd.num(*o, "decoder_delay_s", "vibrometer", v.decoder_delay_s);
    }
    if (auto o = rd.object(json, "mems", "")) {
        MemsModel& m = c.mems;
        const std::string p = "mems";
        if (auto id = rd.object(*o, "identity", p)) {
            rd.text(*id, "vendor", p + ".identity", m.identity.vendor);
            rd.text(*id, "part", p + ".identity", m.identity.part);
            rd.text(*id, "serial", p + ".identity", m.identity.serial);
            rd.text(*id, "firmware", p + ".identity", m.identity.firmware);
        }
        rd.list(*o, "ranges_g", p, m.ranges_g);
        rd.list(*o, "odrs_hz", p, m.odrs_hz);
        rd.num(*o, "range_g", p, m.range_g);
        rd.num(*o, "odr_hz", p, m.odr_hz);
        rd.mat3(*o, "gain", p, m.gain);
        rd.vec3(*o, "bias_g", p, m.bias_g);
        rd.num(*o, "odr_error", p, m.odr_error);
        rd.num(*o, "lowpass_fraction", p, m.lowpass_fraction);
        rd.integer(*o, "oversampling", p, m.oversampling);
        rd.num(*o, "noise_ug_per_rthz", p, m.noise_ug_per_rthz);
        rd.num(*o, "sample_offset_s", p, m.sample_offset_s);
        rd.num(*o, "mcu_clock_ppm", p, m.mcu_clock_ppm);
        rd.integer(*o, "tick_offset_us", p, m.tick_offset_us);
        rd.integer(*o, "frame_samples", p, m.frame_samples);
    }
    if (auto o = rd.object(json, "faults", "")) {
        SimFaults& f = c.faults;
        rd.num(*o, "frame_drop_probability", "faults", f.frame_drop_probability);
        rd.num(*o, "frame_corrupt_probability", "faults", f.frame_corrupt_probability);
        rd.optional_num(*o, "stall_at_s", "faults", f.stall_at_s);
        rd.num(*o, "stall_duration_s", "faults", f.stall_duration_s);
        rd.optional_num(*o, "disconnect_at_s", "faults", f.disconnect_at_s);
        rd.num(*o, "reference_gain", "faults", f.reference_gain);
        rd.num(*o, "amplitude_modulation", "faults", f.amplitude_modulation);
        rd.num(*o, "amplitude_modulation_period_s", "faults", f.amplitude_modulation_period_s);
    }
    if (auto o = rd.object(json, "mounting", "")) {
        rd.text(*o, "plane_id", "mounting", c.mounting.plane_id);
        rd.num(*o, "tilt_deg", "mounting", c.mounting.tilt_deg);
        rd.num(*o, "rotation_deg", "mounting", c.mounting.rotation_deg);
        rd.text(*o, "axes", "mounting", c.mounting.axes);
        rd.boolean(*o, "mems_mounted", "mounting", c.mounting.mems_mounted);
    }
    if (rd.error) {
        return *rd.error;
    }
    if (auto ok = validate(c); !ok) {
        return ok.error();
    }
    return c;
}

} // namespace triaxcal::rig::sim
