// The default simulated bench, the reference certificate and the configuration's validation.
#include <triaxcal/engine/distributions.hpp>
#include <triaxcal/rig/sim/physics.hpp>
#include <triaxcal/rig/sim/sim_config.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

namespace triaxcal::rig::sim {

namespace {

std::string num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

/// ISO 266 R10 preferred frequencies, 5 Hz to 3.15 kHz.
const std::vector<double>& certificate_frequencies() {
    static const std::vector<double> f{5,   6.3, 8,   10,   12.5, 16,   20,   25,   31.5, 40,
                                       50,  63,  80,  100,  125,  160,  200,  250,  315,  400,
                                       500, 630, 800, 1000, 1250, 1600, 2000, 2500, 3150};
    return f;
}

PlaneMode mode(double fn, double q, double px, double py, double pz) {
    return PlaneMode{fn, q, Eigen::Vector3d(px, py, pz)};
}

Error field_error(const std::string& field, const std::string& what) {
    return make_error("simulated rig configuration: " + field + " " + what);
}

} // namespace

std::optional<Complex> ReferenceCertificate::sensitivity_at(double f) const {
    if (rows.empty() || !(f >= rows.front().frequency_hz) || !(f <= rows.back().frequency_hz)) {
        return std::nullopt;
    }
    std::size_t i = 1;
    while (i + 1 < rows.size() && rows[i].frequency_hz < f) {
        ++i;
    }
    if (rows.size() == 1) {
        return std::polar(rows[0].sensitivity_v_per_ms2,
                          rows[0].phase_deg * std::numbers::pi / 180.0);
    }
    // Linear in log(frequency), as certificates tabulate on the ISO 266 series (and as
    // rig::interpolate_reference does).
    const CertificateRow& lo = rows[i - 1];
    const CertificateRow& hi = rows[i];
    const double w = std::log(f / lo.frequency_hz) / std::log(hi.frequency_hz / lo.frequency_hz);
    const double mag =
        lo.sensitivity_v_per_ms2 + w * (hi.sensitivity_v_per_ms2 - lo.sensitivity_v_per_ms2);
    const double phase = lo.phase_deg + w * (hi.phase_deg - lo.phase_deg);
    return std::polar(mag, phase * std::numbers::pi / 180.0);
}

std::string ReferenceCertificate::to_csv() const {
    const auto value = [](const std::string& v) {
        return v.find(' ') == std::string::npos ? v : "\"" + v + "\"";
    };
    std::string out = "# triaxcal-reference/1 model=" + value(model) + " serial=" + value(serial) +
                      " calibrated=" + calibrated + " due=" + due + "\n";
    out += "frequency_hz,sensitivity_v_per_ms2,phase_deg,U_rel_percent,k\n";
    for (const CertificateRow& r : rows) {
        out += num(r.frequency_hz) + "," + num(r.sensitivity_v_per_ms2) + "," + num(r.phase_deg) +
               "," + num(r.u_rel_percent) + "," + num(r.k) + "\n";
    }
    return out;
}

ReferenceCertificate make_certificate(const ReferenceModel& model, std::uint64_t seed,
                                      double u_rel_percent, double error_fraction) {
    engine::Rng rng(seed ^ 0x5EF0CE27u);
    ReferenceCertificate c;
    c.model = model.model;
    c.serial = model.serial;
    const double k = 2.0;
    const double u_rel = u_rel_percent / 100.0 / k;
    // The lab's phase uncertainty: 0.2° (k = 1), a typical ISO 16063-11 figure.
    const double u_phase_deg = 0.2;
    for (double f : certificate_frequencies()) {
        const Complex s = reference_sensitivity(model, f);
        CertificateRow r;
        r.frequency_hz = f;
        r.sensitivity_v_per_ms2 = std::abs(s) * (1.0 + error_fraction * u_rel * rng.normal());
        r.phase_deg =
            std::arg(s) * 180.0 / std::numbers::pi + error_fraction * u_phase_deg * rng.normal();
        r.u_rel_percent = u_rel_percent;
        r.k = k;
        c.rows.push_back(r);
    }
    return c;
}

SimConfig default_sim_config(std::uint64_t seed) {
    SimConfig c;
    c.seed = seed;
    engine::Rng rng(seed);
    const auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * rng.uniform();
    };
    const auto sign = [&] {
        return rng.uniform() < 0.5 ? -1.0 : 1.0;
    };

    // Planes: bending modes fall as the planes get taller; the bracket is the softest. The
    // participations make the spurious motion at the MEMS position peak near 5-10 % of a_ref.
    const auto tilt_error = [&] {
        return uniform(-0.05, 0.05);
    };
    c.planes = {
        {"P00", 0.0, 0.0, 0.0, 0.0, {mode(5200.0, 40.0, 0.0002, -0.0001, 0.004)}},
        {"P15",
         15.0,
         tilt_error(),
         0.18,
         0.0,
         {mode(1850.0, 25.0, 0.0030, 0.0006, 0.0012), mode(2650.0, 30.0, -0.0008, 0.0032, 0.0005)}},
        {"P35",
         35.0,
         tilt_error(),
         0.22,
         10.0,
         {mode(1420.0, 22.0, 0.0040, -0.0008, 0.0018),
          mode(2380.0, 28.0, 0.0010, 0.0030, -0.0008)}},
        {"P55",
         55.0,
         tilt_error(),
         0.26,
         -15.0,
         {mode(1080.0, 20.0, 0.0045, 0.0010, 0.0025), mode(2150.0, 26.0, -0.0012, 0.0035, 0.0010)}},
        {"P75",
         75.0,
         tilt_error(),
         0.30,
         5.0,
         {mode(860.0, 18.0, 0.0050, -0.0012, 0.0030), mode(1900.0, 24.0, 0.0015, 0.0040, -0.0012)}},
        {"P90",
         90.0,
         tilt_error(),
         0.40,
         0.0,
         {mode(620.0, 15.0, 0.0060, 0.0015, 0.0020), mode(1650.0, 22.0, -0.0020, 0.0045, 0.0015)}},
    };

    c.reference.sensitivity_v_per_ms2 = 0.01002 * (1.0 + uniform(-0.003, 0.003));
    c.reference.serial = "SR-" + std::to_string(1000 + seed % 9000);
    c.reference.certificate = make_certificate(c.reference, seed);

    MemsModel& m = c.mems;
    m.identity.serial = "SIM-" + std::to_string(10000000 + seed % 90000000);
    for (int r = 0; r < 3; ++r) {
        for (int col = 0; col < 3; ++col) {
            m.gain(r, col) = r == col ? 1.0 + 0.01 * rng.normal() : sign() * uniform(0.005, 0.03);
        }
    }
    for (int r = 0; r < 3; ++r) {
        for (int col = 0; col < 3; ++col) {
            if (r != col) {
                m.gain(r, col) *= m.gain(r, r);
            }
        }
    }
    m.bias_g = Eigen::Vector3d(uniform(-0.04, 0.04), uniform(-0.04, 0.04), uniform(-0.06, 0.06));
    m.odr_error = uniform(-0.02, 0.02);
    m.sample_offset_s = uniform(0.0, 1.0 / 6660.0);
    m.tick_offset_us = static_cast<std::uint32_t>(rng.next() & 0xFFFFFFFFu);
    m.mcu_clock_ppm = uniform(-50.0, 50.0);
    return c;
}

const PlaneModel* find_plane(const SimConfig& config, std::string_view id) {
    for (const PlaneModel& p : config.planes) {
        if (p.id == id) {
            return &p;
        }
    }
    if (id == "table") {
        for (const PlaneModel& p : config.planes) {
            if (p.tilt_deg == 0.0) {
                return &p;
            }
        }
    }
    return nullptr;
}

Result<bool> validate(const SimConfig& c) {
    const auto positive = [](double v) {
        return std::isfinite(v) && v > 0.0;
    };
    const ExciterModel& e = c.exciter;
    if (!(positive(e.limits.min_frequency_hz) &&
          e.limits.max_frequency_hz > e.limits.min_frequency_hz && positive(e.limits.max_drive) &&
          positive(e.limits.max_acceleration_rms_ms2) &&
          positive(e.limits.max_displacement_pp_m))) {
        return field_error("exciter.limits",
                           "must be positive with min_frequency below max_frequency");
    }
    if (!(positive(e.gain_ms2_per_v) && positive(e.suspension_hz) && positive(e.suspension_q) &&
          positive(e.coil_rolloff_hz) && positive(e.armature_mode_hz) &&
          positive(e.lateral_mode_hz) && positive(e.lateral_q) && positive(e.armature_mass_kg) &&
          positive(e.settle_time_constant_s))) {
        return field_error("exciter", "has a gain, frequency, Q, mass or time constant that is not "
                                      "a positive number: correct it");
    }
    if (c.planes.empty()) {
        return field_error("planes", "is empty: describe at least the bare table (tilt 0)");
    }
    std::set<std::string> ids;
    for (std::size_t i = 0; i < c.planes.size(); ++i) {
        const PlaneModel& p = c.planes[i];
        const std::string where = "planes[" + std::to_string(i) + "]";
        if (p.id.empty() || !ids.insert(p.id).second) {
            return field_error(where + ".id",
                               "\"" + p.id +
                                   "\" is empty or used twice: give each plane its own id");
        }
        if (!(std::isfinite(p.tilt_deg) && p.tilt_deg >= 0.0 && p.tilt_deg <= 90.0)) {
            return field_error(where + ".tilt_deg", "must be between 0 and 90");
        }
        if (!(p.mass_kg >= 0.0) || !std::isfinite(p.tilt_error_deg) ||
            !std::isfinite(p.azimuth_deg)) {
            return field_error(
                where, "has a negative mass or a tilt error or azimuth that is not a number");
        }
        for (std::size_t m = 0; m < p.modes.size(); ++m) {
            if (!(positive(p.modes[m].frequency_hz) && positive(p.modes[m].q) &&
                  p.modes[m].participation.allFinite())) {
                return field_error(where + ".modes[" + std::to_string(m) + "]",
                                   "needs a positive frequency and Q and finite participations");
            }
        }
    }
    const ReferenceModel& r = c.reference;
    if (!(positive(r.sensitivity_v_per_ms2) && positive(r.highpass_hz) &&
          positive(r.resonance_hz) && positive(r.resonance_q))) {
        return field_error("reference", "sensitivity, high-pass, resonance and Q must be positive");
    }
    if (r.certificate.rows.size() < 2) {
        return field_error("reference.certificate", "needs at least two rows");
    }
    for (std::size_t i = 0; i < r.certificate.rows.size(); ++i) {
        const CertificateRow& row = r.certificate.rows[i];
        if (!(positive(row.frequency_hz) && positive(row.sensitivity_v_per_ms2)) ||
            (i > 0 && !(row.frequency_hz > r.certificate.rows[i - 1].frequency_hz))) {
            return field_error("reference.certificate.rows[" + std::to_string(i) + "]",
                               "needs a positive sensitivity and a frequency above the row before");
        }
    }
    const DaqModel& d = c.daq;
    const auto listed = [](const std::vector<double>& list, double v) {
        return std::find(list.begin(), list.end(), v) != list.end();
    };
    if (d.resolution_bits < 8 || d.resolution_bits > 32 ||
        !listed(d.sample_rates_hz, d.sample_rate_hz) || d.channel_ranges_v.size() != 2 ||
        !listed(d.ranges_v, d.channel_ranges_v[0]) || !listed(d.ranges_v, d.channel_ranges_v[1]) ||
        !(d.noise_floor_v >= 0.0) || !(d.noise_range_fraction >= 0.0)) {
        return field_error("daq", "needs 8-32 bits, a sample rate and two channel ranges from its "
                                  "lists, and non-negative noise");
    }
    const VibrometerModel& v = c.vibrometer;
    if (v.ranges.empty() || v.range_index >= v.ranges.size() || !(v.decoder_delay_s >= 0.0)) {
        return field_error("vibrometer", "needs at least one range, a valid range_index and a "
                                         "non-negative decoder delay");
    }
    for (const VibrometerRangeModel& vr : v.ranges) {
        if (!(positive(vr.scale_mps_per_v) && positive(vr.max_velocity_mps) &&
              vr.noise_mps_rms >= 0.0)) {
            return field_error("vibrometer.ranges", "need a positive scale and maximum velocity");
        }
    }
    const MemsModel& m = c.mems;
    if (!listed(m.ranges_g, m.range_g) || !listed(m.odrs_hz, m.odr_hz)) {
        return field_error("mems", "range_g and odr_hz must be in ranges_g and odrs_hz");
    }
    for (double g : m.ranges_g) {
        if (!positive(g)) {
            return field_error("mems.ranges_g", "must be positive");
        }
    }
    for (double o : m.odrs_hz) {
        if (!positive(o)) {
            return field_error("mems.odrs_hz", "must be positive");
        }
    }
    if (!m.gain.allFinite() || std::abs(m.gain.determinant()) < 1e-3 || !m.bias_g.allFinite()) {
        return field_error("mems.gain", "must be a finite, invertible matrix (and bias_g finite)");
    }
    if (!(std::abs(m.odr_error) < 0.2)) {
        return field_error("mems.odr_error", "must be a small relative error (below 0.2)");
    }
    if (!(m.lowpass_fraction >= 0.0 && m.lowpass_fraction < 0.5) || m.oversampling < 1 ||
        m.oversampling > 64 || !(m.noise_ug_per_rthz >= 0.0) || m.frame_samples < 1 ||
        m.frame_samples > 64 || !(m.sample_offset_s >= 0.0) || !std::isfinite(m.mcu_clock_ppm)) {
        return field_error("mems", "needs lowpass_fraction in [0, 0.5), oversampling 1-64, "
                                   "frame_samples 1-64 and non-negative noise and offsets");
    }
    const SimFaults& f = c.faults;
    if (!(f.frame_drop_probability >= 0.0 && f.frame_drop_probability <= 1.0 &&
          f.frame_corrupt_probability >= 0.0 && f.frame_corrupt_probability <= 1.0 &&
          positive(f.stall_duration_s) && positive(f.reference_gain) &&
          f.amplitude_modulation >= 0.0 && f.amplitude_modulation < 1.0 &&
          positive(f.amplitude_modulation_period_s))) {
        return field_error("faults", "probabilities must be in [0, 1], durations, periods and the "
                                     "reference gain positive, the modulation depth in [0, 1)");
    }
    const PlaneModel* mounted = find_plane(c, c.mounting.plane_id);
    if (!mounted) {
        return field_error("mounting.plane_id",
                           "\"" + c.mounting.plane_id + "\" is not one of the planes");
    }
    if (!(std::abs(c.mounting.tilt_deg - mounted->tilt_deg) <= 0.5) ||
        !std::isfinite(c.mounting.rotation_deg)) {
        return field_error("mounting.tilt_deg", "must be the tilt of plane " + mounted->id + " (" +
                                                    num(mounted->tilt_deg) +
                                                    "°), and rotation_deg a number");
    }
    if (!parse_axes(c.mounting.axes)) {
        return field_error("mounting.axes",
                           "\"" + c.mounting.axes +
                               "\" is not a signed permutation such as \"x,-y,-z\"");
    }
    return true;
}

} // namespace triaxcal::rig::sim
