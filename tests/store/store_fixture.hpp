// Shared by the store tests and the crash-test writer: a database in a temporary folder, a
// seeded laboratory (operator, device, planes with characterisations, a session) and points
// whose content is a deterministic function of (position, frequency, attempt), so that a writer
// killed and restarted writes exactly the same bytes again.
#pragma once

#include <triaxcal/store/results.hpp>

#include <triaxcal/store/certificates.hpp>
#include <triaxcal/store/database.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/store/raw_records.hpp>
#include <triaxcal/store/raw_store.hpp>
#include <triaxcal/store/sessions.hpp>
#include <triaxcal/store/users.hpp>

#include <QByteArray>
#include <QSqlQuery>
#include <QString>
#include <QVariant>

#include <complex>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace triaxcal::store::testing {

inline Actor tester(std::string reason = "test") {
    return Actor{std::nullopt, "tester", std::move(reason)};
}

/// A single value of a SQL query on a connection (for assertions about the raw database).
/// What issuing needs besides the draft: a content and two files (stand-ins: the store only
/// keeps them; core/report makes the real ones).
inline IssuedCertificate sample_issue(const std::string& number) {
    IssuedCertificate i;
    i.content_json = "{\"number\":\"" + number + "\"}";
    i.content_sha256 = RawStore::sha256_hex(QByteArray::fromStdString(i.content_json));
    i.pdf = QByteArray::fromStdString("%PDF-1.4 certificate " + number);
    i.xml = QByteArray::fromStdString("<dcc number=\"" + number + "\"/>");
    return i;
}

inline QVariant sql_value(QSqlDatabase& c, const QString& sql) {
    QSqlQuery q(c);
    if (!q.exec(sql) || !q.next()) {
        return {};
    }
    return q.value(0);
}
inline qint64 sql_count(QSqlDatabase& c, const QString& table) {
    return sql_value(c, QStringLiteral("SELECT count(*) FROM ") + table).toLongLong();
}

/// Deterministic bytes for a key (xorshift64 seeded by FNV-1a of the key).
inline QByteArray pseudo_bytes(const std::string& key, int size) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : key) {
        h = (h ^ c) * 1099511628211ull;
    }
    QByteArray out(size, '\0');
    for (int i = 0; i < size; ++i) {
        h ^= h << 13;
        h ^= h >> 7;
        h ^= h << 17;
        out[i] = static_cast<char>(h & 0xff);
    }
    return out;
}

struct Seeded {
    std::int64_t operator_id = 0;
    std::int64_t device_id = 0;
    std::vector<std::int64_t> plane_ids;
    std::vector<std::int64_t> characterisation_ids;
    std::int64_t session_id = 0;
};

inline engine::PlaneCharacterisation sample_characterisation(double tilt_deg) {
    engine::PlaneCharacterisation c;
    c.tilt_deg = tilt_deg;
    c.a_ref_rms = 10.0;
    for (double f : {20.0, 80.0, 160.0, 640.0}) {
        engine::PlanePoint p;
        p.frequency_hz = f;
        p.phasors.x = std::polar(0.0123 * f / 80.0, 0.61);
        p.phasors.y = std::polar(0.0041, -1.047 + f * 1e-3);
        p.phasors.z = Complex(1.0012, 0.0031);
        p.u_amplitude_ms2 = 0.00144;
        p.u_phase_deg = 2.0;
        c.points.push_back(p);
    }
    return c;
}

/// An operator, a device, `planes` planes (tilts 0, 35, 55, 75, 15, 90, …) each with one
/// characterisation, and a session with `rotations` positions per plane over `frequencies`,
/// left in state planned (uuid as given).
inline Result<Seeded> seed(Database& db, const std::string& uuid, int planes, int rotations,
                           const std::vector<double>& frequencies, int max_attempts = 3) {
    Seeded s;
    const Actor a = tester("seeding the test laboratory");
    User op;
    op.username = "operator-" + uuid;
    op.full_name = "Olga Operator";
    auto uid = insert_user(db, a, op);
    if (!uid) {
        return uid.error();
    }
    s.operator_id = *uid;
    Device d;
    d.manufacturer = "ST";
    d.model = "LSM6DSO";
    d.serial = "SN-" + uuid;
    d.lsb_per_g = 16384;
    d.range_g = 2;
    d.odr_hz = 6660;
    auto did = insert_device(db, a, d);
    if (!did) {
        return did.error();
    }
    s.device_id = *did;
    const double tilts[] = {0.0, 35.0, 55.0, 75.0, 15.0, 90.0};
    NewSession n;
    n.uuid = uuid;
    n.device_id = s.device_id;
    n.operator_id = s.operator_id;
    n.model = engine::CorrectionModel::rotation;
    n.seed = 0xfedcba9876543210ull; // above 2^63: the signed column must keep it bit for bit
    n.max_attempts = max_attempts;
    n.plan_json = R"({"levels_ms2":10,"note":"test plan"})";
    n.frequencies_hz = frequencies;
    for (int i = 0; i < planes; ++i) {
        Plane p;
        p.code = "P" + std::to_string(static_cast<int>(tilts[i % 6])) + "-" + uuid + "-" +
                 std::to_string(i);
        p.tilt_deg = tilts[i % 6];
        auto pid = insert_plane(db, a, p);
        if (!pid) {
            return pid.error();
        }
        s.plane_ids.push_back(*pid);
        PlaneCharacterisationRecord r;
        r.plane_id = *pid;
        r.measured_at = "2026-11-02";
        r.characterisation = sample_characterisation(p.tilt_deg);
        auto cid = add_plane_characterisation(db, a, r);
        if (!cid) {
            return cid.error();
        }
        s.characterisation_ids.push_back(*cid);
        for (int k = 0; k < rotations; ++k) {
            PositionPlan pos;
            pos.plane_id = *pid;
            pos.rotation_deg = 45.0 * k;
            pos.characterisation_id = *cid;
            if (k % 2 == 1) {
                pos.axes << 1, 0, 0, 0, -1, 0, 0, 0, -1; // upside down: "x,-y,-z"
            }
            n.positions.push_back(pos);
        }
    }
    auto sid = create_session(db, a, n);
    if (!sid) {
        return sid.error();
    }
    s.session_id = *sid;
    return s;
}

/// Whether attempt `attempt` at (position index, frequency index) is rejected in the
/// deterministic plan of the tests: the first attempt of every fifth point.
inline bool planned_rejection(int position_index, int frequency_index, int attempt) {
    return attempt == 1 && (position_index * 7 + frequency_index) % 5 == 2;
}

/// A point for `next`, with raw records stored (durably) and fit results derived from the key.
inline Result<Point> make_point(Database& db, std::int64_t session_id, const NextPoint& next,
                                int raw_bytes = 4096) {
    const std::string key = std::to_string(session_id) + "/" + std::to_string(next.position_index) +
                            "/" + std::to_string(next.frequency_index) + "/" +
                            std::to_string(next.attempt);
    auto ref = store_raw_record(db, pseudo_bytes("ref " + key, raw_bytes), "float64le",
                                R"({"sample_rate_hz":50000})");
    if (!ref) {
        return ref.error();
    }
    auto mems = store_raw_record(db, pseudo_bytes("mems " + key, raw_bytes), "int16le",
                                 R"({"odr_hz":6660})");
    if (!mems) {
        return mems.error();
    }
    Point p;
    p.session_id = session_id;
    p.position_id = next.position_id;
    p.frequency_hz = next.frequency_hz;
    p.attempt = next.attempt;
    const bool reject = planned_rejection(next.position_index, next.frequency_index, next.attempt);
    p.status = reject ? PointStatus::rejected : PointStatus::accepted;
    p.reject_reason = reject ? "THD 6.1 % above the 5 % limit" : "";
    auto& m = p.measurement;
    m.a_ref_rms = 10.0 + 0.001 * next.position_index + 1e-6 * next.frequency_hz;
    m.u_a_ref_fit_rel = 1.5e-5;
    m.dof_fit = next.frequency_index == 0 ? std::numeric_limits<double>::infinity() : 49997.0;
    m.thd_ref_percent = 0.02;
    m.outputs_rms << Complex(1600.25, -3.5 * next.position_index), Complex(-12.5, 0.125),
        Complex(13400.0 + next.attempt, 1.0 / 3.0);
    m.u_outputs_fit << 0.01, 0.02, 0.03;
    m.u_phase_fit_rad << 1e-5, 2e-5, 3e-5;
    m.u_quantisation = Eigen::Vector3d::Constant(0.0041);
    m.thd_outputs_percent << 0.1, 0.2, 0.3;
    if (next.position_index % 3 == 0) {
        m.u_mounting_rel = 2e-4;
        m.mounting_dof = 4.0;
    }
    p.odr_hz_measured = 6661.25;
    p.quality.reference.thd_percent = 0.02;
    p.quality.reference.snr_db = std::numeric_limits<double>::infinity();
    p.quality.mems[2].clipped = true;
    p.quality.mems[2].clipped_samples = 3;
    p.quality.mems[1].gaps = 7;
    p.quality.mems[0].amplitude_variation_percent = 0.25;
    p.reference_raw = *ref;
    p.mems_raw = *mems;
    p.extra_json = R"({"drive_v":0.125})";
    return p;
}

/// A plausible result of one frequency (S near 1670 LSB/(m/s²), u 0.1 %), scaled.
inline FrequencyResult sample_result(double f, double scale) {
    FrequencyResult r;
    r.frequency_hz = f;
    r.S << 1670.1 * scale, 3.2, -1.1, 2.5, 1668.9, 0.7, -0.4, 1.9, 1671.3;
    r.u_S = r.S.cwiseAbs() * 1e-3;
    r.U_S = 2.0 * r.u_S;
    r.mc_u_S = r.u_S * 1.01;
    r.mc_trials = 100000;
    r.gum_validated = true;
    r.positions_used = 8;
    r.condition_number = 3.1;
    r.budget_json =
        R"([{"quantity":"Sxx","input":"alpha_P35","u":0.1,"c":2.0,"contribution":0.2}])";
    r.detail_json = R"({"transverse_percent":{"x":[0.19,-0.07]}})";
    return r;
}

} // namespace triaxcal::store::testing
