// Exporting a stored session as a run directory (run_export.hpp).
#include "json_numbers.hpp"

#include <triaxcal/engine/frames.hpp>
#include <triaxcal/rig/run_directory.hpp>
#include <triaxcal/session/point_record.hpp>
#include <triaxcal/session/run_export.hpp>
#include <triaxcal/session/sequencer.hpp>
#include <triaxcal/store/devices.hpp>
#include <triaxcal/store/planes.hpp>
#include <triaxcal/store/points.hpp>
#include <triaxcal/store/reference_sensors.hpp>
#include <triaxcal/store/sessions.hpp>

#include <QDate>

#include <algorithm>
#include <map>
#include <optional>

namespace triaxcal::session {

using detail::number;

namespace {

/// A plane code as part of a file name: letters, digits, '-' and '_' kept, the rest '_'.
std::string file_safe(const std::string& code) {
    std::string out;
    for (const char c : code) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '-' || c == '_';
        out += ok ? c : '_';
    }
    return out.empty() ? std::string("plane") : out;
}

std::string two_digits(int v) {
    return (v < 10 ? "0" : "") + std::to_string(v);
}

/// The settings a run directory states once for all points (dut and daq of §2).
struct RecordSettings {
    double sample_rate_hz = 0.0;
    double odr_hz = 0.0;
    double lsb_per_g = 0.0;
    double range_g = 0.0;
    bool operator==(const RecordSettings&) const = default;
};

std::string describe(const RecordSettings& s) {
    return "DAQ " + number(s.sample_rate_hz) + " Hz, ODR " + number(s.odr_hz) + " Hz, " +
           number(s.lsb_per_g) + " LSB/g, ±" + number(s.range_g) + " g";
}

} // namespace

Result<ExportResult> export_run(store::Database& db, std::int64_t session_id, const QString& dir) {
    const std::string where = "exporting session " + std::to_string(session_id);
    auto session = store::get_session(db, session_id);
    if (!session) {
        return session.error();
    }
    if (!session->reference_calibration_id) {
        return make_error(where + ": the session has no reference calibration, and a run "
                                  "directory needs the reference's table");
    }
    auto calibration = store::get_reference_calibration(db, *session->reference_calibration_id);
    if (!calibration) {
        return calibration.error();
    }
    auto sensor = store::get_reference_sensor(db, calibration->sensor_id);
    if (!sensor) {
        return sensor.error();
    }
    auto device = store::get_device(db, session->device_id);
    if (!device) {
        return device.error();
    }
    auto positions = store::list_positions(db, session_id);
    if (!positions) {
        return positions.error();
    }
    auto points = store::list_points(db, session_id);
    if (!points) {
        return points.error();
    }

    rig::RunDirectoryContents contents;
    rig::RunManifest& m = contents.manifest;
    m.dut = {device->manufacturer, device->model, device->serial, 0.0, 0.0, 0.0};
    m.reference = {sensor->model, sensor->serial, "reference.csv"};
    contents.reference = reference_table(*sensor, *calibration);

    std::map<std::int64_t, const store::Position*> position_of;
    for (const store::Position& pos : *positions) {
        position_of[pos.id] = &pos;
    }
    std::map<std::string, std::int64_t> characterisation_of; // plane code -> characterisation
    ExportResult out;
    std::optional<RecordSettings> settings;
    std::string settings_from;
    for (const store::Point& p : *points) {
        const store::Position& pos = *position_of.at(p.position_id);
        const std::string label = "point " + std::to_string(p.id) + " (" + pos.plane_code +
                                  " ω=" + number(pos.rotation_deg) + "° at " +
                                  number(p.frequency_hz) + " Hz, attempt " +
                                  std::to_string(p.attempt) + ")";
        if (!p.reference_raw || !p.mems_raw) {
            out.skipped.push_back(label + ": it has no raw records");
            continue;
        }
        if (!pos.axes.isIdentity()) {
            return make_error(where + ": " + label + " was mounted with the axes " +
                              engine::format_axis_permutation(pos.axes) +
                              ", and a run directory (triaxcal-run/1) has no field for an axis "
                              "permutation");
        }
        if (!pos.characterisation_id) {
            if (p.status == store::PointStatus::rejected) {
                out.skipped.push_back(label + ": its position has no plane characterisation");
                continue;
            }
            return make_error(where + ": " + label +
                              " is accepted but its position has no plane characterisation");
        }
        const auto [known, fresh] =
            characterisation_of.emplace(pos.plane_code, *pos.characterisation_id);
        if (!fresh && known->second != *pos.characterisation_id) {
            return make_error(
                where + ": plane " + pos.plane_code + " is used with two characterisations (" +
                std::to_string(known->second) + " and " + std::to_string(*pos.characterisation_id) +
                "); a run directory holds one table per plane");
        }
        auto records = load_point_signals(db, p);
        if (!records) {
            return make_error(where + ": " + label + ": " + records.error().message);
        }
        if (records->missing_samples > 0 || records->gaps > 0 || records->mems_fault ||
            records->reference_overload) {
            out.skipped.push_back(label +
                                  ": its records have missing samples, an early end or a DAQ "
                                  "overload, which a run directory cannot state");
            continue;
        }
        const RecordSettings s{records->sample_rate_hz, records->odr_nominal_hz, records->lsb_per_g,
                               records->range_g};
        if (!settings) {
            settings = s;
            settings_from = label;
        } else if (!(*settings == s)) {
            return make_error(where + ": " + label + " was recorded with " + describe(s) + " but " +
                              settings_from + " with " + describe(*settings) +
                              "; a run directory states one setting for all points");
        }
        const std::string base = "data/p" + two_digits(pos.order_index + 1) + "_" +
                                 file_safe(pos.plane_code) + "_r" + number(pos.rotation_deg) + "_" +
                                 number(p.frequency_hz) + "Hz_a" + std::to_string(p.attempt);
        rig::RunPoint rp;
        rp.plane = pos.plane_code;
        rp.rotation_deg = pos.rotation_deg;
        rp.frequency_hz = p.frequency_hz;
        rp.reference.file = base + ".wav";
        rp.reference.channel = 0;
        rp.mems.file = base + ".bin";
        rp.mems.format = records->mems_format;
        m.points.push_back(rp);
        contents.points.push_back(
            {{std::move(records->reference_volts)}, std::move(records->mems_samples)});
        ++out.points_written;
    }
    if (!settings) {
        return make_error(where + ": the session has no points with records to export");
    }
    m.dut.lsb_per_g = settings->lsb_per_g;
    m.dut.range_g = settings->range_g;
    m.dut.odr_hz = settings->odr_hz;
    m.daq.sample_rate_hz = settings->sample_rate_hz;

    for (const store::Position& pos : *positions) { // the planes in mounting order
        const auto it = characterisation_of.find(pos.plane_code);
        if (it == characterisation_of.end() ||
            std::any_of(m.planes.begin(), m.planes.end(),
                        [&](const rig::RunPlane& p) { return p.id == pos.plane_code; })) {
            continue;
        }
        auto record = store::get_plane_characterisation(db, it->second);
        if (!record) {
            return record.error();
        }
        rig::PlaneTable table;
        table.plane = record->characterisation;
        table.plane.id = pos.plane_code;
        table.plane.tilt_deg = pos.tilt_deg;
        const QDate measured = QDate::fromString(
            QString::fromStdString(record->measured_at.substr(0, 10)), Qt::ISODate);
        if (measured.isValid()) {
            table.measured = measured;
        }
        m.planes.push_back(
            {pos.plane_code, pos.tilt_deg, "planes/" + file_safe(pos.plane_code) + ".csv"});
        contents.planes.push_back(std::move(table));
    }
    if (auto written = rig::write_run_directory(dir, contents); !written) {
        return make_error(where + ": " + written.error().message);
    }
    return out;
}

} // namespace triaxcal::session
