// Recorded run directories (FORMATS.md §2, `triaxcal-run/1`): run.json at the root naming the
// DUT, the reference accelerometer and its sensitivity table, the DAQ, the planes with their
// characterisation tables and, per measured point, a reference signal file (§3) and a MEMS raw
// file (§4). This is what `triaxcal-cli analyze` evaluates and `demo --export-run` writes.
//
// Every path in run.json is relative to the directory and must stay inside it: absolute paths,
// `..` components and backslashes are refused (a manifest must not reach other files on the
// machine, and must mean the same on every system). Unknown JSON keys are ignored, for forward
// compatibility. Errors name run.json and the JSON path of the field, e.g.
//   /data/run7/run.json: points[3].mems.format: expected "int16le" or "int32le", got "int8"
#pragma once

#include <triaxcal/engine/result.hpp>
#include <triaxcal/rig/mems_raw.hpp>
#include <triaxcal/rig/plane_table.hpp>
#include <triaxcal/rig/reference_table.hpp>

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace triaxcal::rig {

inline constexpr std::string_view run_manifest_format = "triaxcal-run/1";

// ---------------------------------------------------------------------------- the manifest

struct RunDut {
    std::string manufacturer;
    std::string model;
    std::string serial;
    double lsb_per_g = 0.0; ///< > 0
    double range_g = 0.0;   ///< > 0, full scale ±g
    double odr_hz = 0.0;    ///< > 0, nominal output data rate
};

struct RunReference {
    std::string model;
    std::string serial;            ///< must match the table's serial
    std::string sensitivity_table; ///< relative path of a triaxcal-reference/1 table
};

struct RunDaq {
    double sample_rate_hz = 0.0; ///< > 0; every reference signal file must have this rate
};

struct RunPlane {
    std::string id;               ///< unique; the table's `plane` key must equal it
    double tilt_deg = 0.0;        ///< 0 to 90; the table's `tilt_deg` must equal it
    std::string characterisation; ///< relative path of a triaxcal-plane/1 table
};

struct RunSignalFile {
    std::string file; ///< relative path of a WAV or .csv signal file
    int channel = 0;  ///< 0-based channel (CSV: the first column after time is 0)
    std::optional<double> volts_full_scale; ///< > 0; required for integer-PCM WAV files
};

struct RunMemsFile {
    std::string file; ///< relative path of a MEMS raw file
    MemsSampleFormat format = MemsSampleFormat::int16le;
};

struct RunPoint {
    std::string plane; ///< the id of one of the manifest's planes
    double rotation_deg = 0.0;
    double frequency_hz = 0.0; ///< > 0
    RunSignalFile reference;
    RunMemsFile mems;
};

struct RunManifest {
    RunDut dut;
    RunReference reference;
    RunDaq daq;
    std::vector<RunPlane> planes; ///< at least one
    std::vector<RunPoint> points; ///< at least one
};

/// Parses run.json. Checks JSON syntax (line and column), types, required fields and values
/// (validate_run_manifest). `source` names the file in messages.
Result<RunManifest> parse_run_manifest(QByteArrayView json, const QString& source);

/// The value checks of parse_run_manifest, for a manifest built in memory: positive rates and
/// frequencies, tilts 0 to 90, unique plane ids, points naming known planes, safe paths.
Result<bool> validate_run_manifest(const RunManifest& manifest, const QString& source);

/// run.json text (UTF-8, fields in the order of FORMATS.md §2, numbers that read back exactly).
/// Refuses a manifest that validate_run_manifest refuses.
Result<QByteArray> format_run_manifest(const RunManifest& manifest);

/// A relative path that stays inside its directory: not empty, not absolute, no `..`
/// component, no backslash, no NUL, and naming something other than the directory itself.
bool is_safe_relative_path(std::string_view path);

// --------------------------------------------------------------------- reading a directory

/// A run directory whose manifest is valid, whose every referenced file exists, and whose
/// tables are loaded and consistent with the manifest. Signals and MEMS data are loaded per
/// point on demand (they can be large).
struct RunDirectory {
    QString root; ///< absolute path of the directory
    RunManifest manifest;
    std::vector<PlaneTable> planes; ///< planes[i] is the table of manifest.planes[i]
    ReferenceTable reference;

    QString manifest_path() const;                      ///< root/run.json
    QString path_of(const std::string& relative) const; ///< root/relative
    const PlaneTable* plane(std::string_view id) const; ///< nullptr if unknown
};

/// Reads and checks a run directory: run.json, that every file it names exists, the plane
/// tables (their plane id and tilt must match the manifest) and the reference table (its serial
/// must match reference.serial).
Result<RunDirectory> read_run_directory(const QString& dir);

/// The measured data of one point, in physical units of the files.
struct RunPointData {
    double sample_rate_hz = 0.0;     ///< of the reference signal (= daq.sample_rate_hz)
    std::vector<double> reference_v; ///< the point's reference channel, volts
    MemsRawData mems;                ///< interleaved x, y, z in LSB, at dut.odr_hz nominal
};

/// Loads point `index` (0-based, as in manifest.points): its reference channel (which must
/// exist, be in volts, i.e. float WAV, CSV or integer PCM with volts_full_scale, and have the
/// DAQ's sample rate) and its MEMS samples. Errors name the file or the run.json field.
Result<RunPointData> load_run_point(const RunDirectory& run, std::size_t index);

// --------------------------------------------------------------------- writing a directory

/// The data of one point for write_run_directory.
struct RunPointContents {
    /// Every channel of the point's reference file (point.reference.channel selects one),
    /// volts, sampled at manifest.daq.sample_rate_hz. Written as 64-bit float WAV, so the
    /// point's reference.file must end in .wav.
    std::vector<std::vector<double>> reference_channels;
    std::vector<std::int32_t> mems_samples; ///< interleaved x, y, z, LSB, in point.mems.format
};

struct RunDirectoryContents {
    RunManifest manifest;
    std::vector<PlaneTable> planes;       ///< planes[i] for manifest.planes[i]
    ReferenceTable reference;             ///< for manifest.reference
    std::vector<RunPointContents> points; ///< points[i] for manifest.points[i]
};

/// Lays out a run directory at `dir` (created if needed): every table, signal and MEMS file at
/// the manifest's relative paths (sub-directories created), each written atomically, and
/// run.json last, so a directory without run.json is an incomplete write. Points may share a
/// file only with identical contents. Files already in `dir` that the manifest does not name
/// are left alone. What it writes, read_run_directory reads back identically.
Result<bool> write_run_directory(const QString& dir, const RunDirectoryContents& contents);

} // namespace triaxcal::rig
