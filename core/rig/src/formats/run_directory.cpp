// Reading and writing recorded run directories (FORMATS.md §2).
#include "file_io.hpp"
#include "table_text.hpp"

#include <triaxcal/rig/run_directory.hpp>
#include <triaxcal/rig/signal_file.hpp>

#include <QDir>
#include <QFileInfo>

#include <cmath>
#include <filesystem>
#include <map>
#include <system_error>

namespace triaxcal::rig {
namespace {

using namespace formats;

// Sample rates that differ by less than this (relative) are the same: a CSV file's rate comes
// from a least-squares fit of its printed time column.
constexpr double same_rate_rel = 1e-6;

std::string point_path(std::size_t i) {
    return "points[" + std::to_string(i) + "]";
}
std::string plane_path(std::size_t i) {
    return "planes[" + std::to_string(i) + "]";
}
std::string quoted(const std::string& s) {
    return "\"" + for_message(s) + "\"";
}

// Every file run.json names, with the JSON path that names it.
struct FileRef {
    enum class Kind { table, reference_signal, mems };
    std::string json_path;
    const std::string* relative = nullptr;
    Kind kind = Kind::table;
    std::size_t point = 0; ///< for point data
};

std::vector<FileRef> referenced_files(const RunManifest& m) {
    using Kind = FileRef::Kind;
    std::vector<FileRef> files;
    files.push_back({"reference.sensitivity_table", &m.reference.sensitivity_table, Kind::table});
    for (std::size_t i = 0; i < m.planes.size(); ++i) {
        files.push_back(
            {plane_path(i) + ".characterisation", &m.planes[i].characterisation, Kind::table});
    }
    for (std::size_t i = 0; i < m.points.size(); ++i) {
        files.push_back({point_path(i) + ".reference.file", &m.points[i].reference.file,
                         Kind::reference_signal, i});
        files.push_back({point_path(i) + ".mems.file", &m.points[i].mems.file, Kind::mems, i});
    }
    return files;
}

// Whether two manifest entries naming the same file would write the same bytes to it.
bool same_contents(const FileRef& a, const FileRef& b, const RunDirectoryContents& c) {
    if (a.kind != b.kind || a.kind == FileRef::Kind::table) {
        return false;
    }
    const RunPointContents& x = c.points[a.point];
    const RunPointContents& y = c.points[b.point];
    if (a.kind == FileRef::Kind::reference_signal) {
        return x.reference_channels == y.reference_channels;
    }
    return c.manifest.points[a.point].mems.format == c.manifest.points[b.point].mems.format &&
           x.mems_samples == y.mems_samples;
}

// Channels write_wav_file can write and read_signal_file reads back as they are.
std::optional<std::string> bad_channels(const std::vector<std::vector<double>>& channels) {
    if (channels.empty() || channels.front().empty()) {
        return "has no samples";
    }
    for (const auto& c : channels) {
        if (c.size() != channels.front().size()) {
            return "has channels of different lengths";
        }
        for (const double v : c) {
            if (!std::isfinite(v)) {
                return "has a sample that is not a finite number";
            }
        }
    }
    return std::nullopt;
}

// Normalised relative path ("./a//b" -> "a/b"), to find two names of the same file.
std::string normalised(const std::string& relative) {
    return QDir::cleanPath(QString::fromStdString(relative)).toStdString();
}

// The consistency of a plane table with the manifest entry that names it.
std::optional<Error> check_plane(const std::string& manifest, std::size_t i, const RunPlane& entry,
                                 const PlaneTable& table) {
    if (table.plane.id != entry.id) {
        return make_error(manifest + ": " + plane_path(i) + ": " + entry.characterisation +
                          " characterises plane " + quoted(table.plane.id) + ", not " +
                          quoted(entry.id) + "; name the right table or correct the id");
    }
    if (std::abs(table.plane.tilt_deg - entry.tilt_deg) > 1e-9) {
        return make_error(
            manifest + ": " + plane_path(i) + ".tilt_deg: " + format_number(entry.tilt_deg) +
            " degrees, but " + entry.characterisation +
            " says tilt_deg=" + format_number(table.plane.tilt_deg) + "; they must agree");
    }
    return std::nullopt;
}

std::optional<Error> check_reference(const std::string& manifest, const RunReference& entry,
                                     const ReferenceTable& table) {
    if (table.serial != entry.serial) {
        return make_error(manifest + ": reference.serial: " + quoted(entry.serial) + ", but " +
                          entry.sensitivity_table + " is the table of serial " +
                          quoted(table.serial) + "; name the reference that was used");
    }
    return std::nullopt;
}

// A float WAV written beside its destination and renamed over it, so the destination is
// either the old file or the whole new one (write_wav_file itself writes in place).
Result<bool> write_wav_atomically(const QString& path, double rate,
                                  const std::vector<std::vector<double>>& channels) {
    const QString partial = path + QStringLiteral(".partial");
    const auto written = write_wav_file(partial, rate, channels);
    if (!written) {
        QFile::remove(partial);
        return written.error();
    }
    std::error_code ec;
    std::filesystem::rename(QFile::encodeName(partial).toStdString(),
                            QFile::encodeName(path).toStdString(), ec);
    if (ec) {
        QFile::remove(partial);
        return make_error(to_std(path) + ": cannot write the signal file (" + ec.message() + ")");
    }
    return true;
}

} // namespace

QString RunDirectory::manifest_path() const {
    return root + QStringLiteral("/run.json");
}

QString RunDirectory::path_of(const std::string& relative) const {
    return root + QLatin1Char('/') + QString::fromStdString(relative);
}

const PlaneTable* RunDirectory::plane(std::string_view id) const {
    for (const PlaneTable& t : planes) {
        if (t.plane.id == id) {
            return &t;
        }
    }
    return nullptr;
}

Result<RunDirectory> read_run_directory(const QString& dir) {
    const QFileInfo info(dir);
    if (!info.isDir()) {
        const char* what = info.exists() ? "not a directory" : "no such directory";
        return make_error(to_std(dir) + ": " + what +
                          "; expected a run directory with run.json (triaxcal-run/1)");
    }
    RunDirectory run;
    run.root = QDir(dir).absolutePath();
    const QString manifest_file = run.manifest_path();
    const std::string manifest = to_std(manifest_file);
    const auto bytes = read_whole_file(manifest_file, "the run manifest run.json (triaxcal-run/1)");
    if (!bytes) {
        return bytes.error();
    }
    auto parsed = parse_run_manifest(*bytes, manifest_file);
    if (!parsed) {
        return parsed.error();
    }
    run.manifest = std::move(*parsed);

    for (const FileRef& ref : referenced_files(run.manifest)) {
        const QFileInfo file(run.path_of(*ref.relative));
        if (!file.exists()) {
            return make_error(manifest + ": " + ref.json_path + ": " + quoted(*ref.relative) +
                              " does not exist in " + to_std(run.root));
        }
        if (!file.isFile()) {
            return make_error(manifest + ": " + ref.json_path + ": " + quoted(*ref.relative) +
                              " is not a file");
        }
    }
    for (std::size_t i = 0; i < run.manifest.planes.size(); ++i) {
        const RunPlane& entry = run.manifest.planes[i];
        auto table = read_plane_table(run.path_of(entry.characterisation));
        if (!table) {
            return table.error();
        }
        if (const auto e = check_plane(manifest, i, entry, *table)) {
            return *e;
        }
        run.planes.push_back(std::move(*table));
    }
    auto reference = read_reference_table(run.path_of(run.manifest.reference.sensitivity_table));
    if (!reference) {
        return reference.error();
    }
    if (const auto e = check_reference(manifest, run.manifest.reference, *reference)) {
        return *e;
    }
    run.reference = std::move(*reference);
    return run;
}

Result<RunPointData> load_run_point(const RunDirectory& run, std::size_t index) {
    const std::string manifest = to_std(run.manifest_path());
    if (index >= run.manifest.points.size()) {
        return make_error(manifest + ": has " + std::to_string(run.manifest.points.size()) +
                          " points; there is no point " + std::to_string(index));
    }
    const RunPoint& point = run.manifest.points[index];
    const std::string at = manifest + ": " + point_path(index) + ".reference";
    SignalReadOptions options;
    options.volts_full_scale = point.reference.volts_full_scale;
    auto signal = read_signal_file(run.path_of(point.reference.file), options);
    if (!signal) {
        return signal.error();
    }
    const auto channels = signal->channels.size();
    if (static_cast<std::size_t>(point.reference.channel) >= channels) {
        return make_error(at + ".channel: expected a channel of " + point.reference.file +
                          " (0 to " + std::to_string(channels - 1) + "), got " +
                          std::to_string(point.reference.channel));
    }
    if (!signal->in_volts) {
        return make_error(at + ": " + point.reference.file +
                          " holds integer PCM samples; give \"volts_full_scale\" (the volts of "
                          "full scale) next to \"file\" so they can be turned into volts");
    }
    const double rate = run.manifest.daq.sample_rate_hz;
    if (!(std::abs(signal->sample_rate_hz - rate) <= same_rate_rel * rate)) {
        return make_error(at + ".file: " + point.reference.file + " is sampled at " +
                          format_number(signal->sample_rate_hz) +
                          " Hz, but daq.sample_rate_hz is " + format_number(rate) +
                          "; they must agree");
    }
    RunPointData data;
    data.sample_rate_hz = signal->sample_rate_hz;
    data.reference_v =
        std::move(signal->channels[static_cast<std::size_t>(point.reference.channel)]);
    auto mems = read_mems_raw(run.path_of(point.mems.file), point.mems.format);
    if (!mems) {
        return mems.error();
    }
    data.mems = std::move(*mems);
    return data;
}

Result<bool> write_run_directory(const QString& dir, const RunDirectoryContents& contents) {
    const QString root = QDir(dir).absolutePath();
    const std::string manifest = to_std(root) + "/run.json";
    const RunManifest& m = contents.manifest;
    const auto valid = validate_run_manifest(m, QString::fromStdString(manifest));
    if (!valid) {
        return valid.error();
    }
    if (contents.planes.size() != m.planes.size() || contents.points.size() != m.points.size()) {
        return make_error(manifest + ": the manifest has " + std::to_string(m.planes.size()) +
                          " planes and " + std::to_string(m.points.size()) +
                          " points, but the data " + std::to_string(contents.planes.size()) +
                          " plane tables and " + std::to_string(contents.points.size()) +
                          " points; give one of each per manifest entry");
    }
    for (std::size_t i = 0; i < m.planes.size(); ++i) {
        if (const auto e = check_plane(manifest, i, m.planes[i], contents.planes[i])) {
            return *e;
        }
    }
    if (const auto e = check_reference(manifest, m.reference, contents.reference)) {
        return *e;
    }
    // Each file once: two entries may name the same file only if it is the same data.
    std::map<std::string, FileRef> owner; // normalised path -> the first entry naming it
    for (const FileRef& ref : referenced_files(m)) {
        const std::string key = normalised(*ref.relative);
        if (key == "run.json") {
            return make_error(manifest + ": " + ref.json_path + ": cannot name run.json itself");
        }
        const auto [it, fresh] = owner.emplace(key, ref);
        if (!fresh && !same_contents(it->second, ref, contents)) {
            return make_error(manifest + ": " + ref.json_path + ": " + quoted(*ref.relative) +
                              " is also " + it->second.json_path +
                              " with other contents; give each its own file");
        }
    }
    const double rate = m.daq.sample_rate_hz;
    if (rate != std::round(rate) || rate > 2.0e9) {
        return make_error(manifest +
                          ": daq.sample_rate_hz: expected a whole number of Hz (a WAV "
                          "file stores its rate as an integer), got " +
                          format_number(rate));
    }
    for (std::size_t i = 0; i < m.points.size(); ++i) {
        const RunPoint& p = m.points[i];
        const RunPointContents& data = contents.points[i];
        if (!QString::fromStdString(p.reference.file)
                 .endsWith(QLatin1String(".wav"), Qt::CaseInsensitive)) {
            return make_error(manifest + ": " + point_path(i) +
                              ".reference.file: expected a "
                              "name ending in .wav (the writer writes float WAV), got " +
                              quoted(p.reference.file));
        }
        if (const auto bad = bad_channels(data.reference_channels)) {
            return make_error(manifest + ": " + point_path(i) + ": the reference signal " + *bad);
        }
        if (data.mems_samples.size() % 3 != 0) {
            return make_error(manifest + ": " + point_path(i) + ": " +
                              std::to_string(data.mems_samples.size()) +
                              " MEMS values are not whole x, y, z samples");
        }
        if (static_cast<std::size_t>(p.reference.channel) >= data.reference_channels.size()) {
            return make_error(manifest + ": " + point_path(i) + ".reference.channel: " +
                              std::to_string(p.reference.channel) + " but the point's data has " +
                              std::to_string(data.reference_channels.size()) + " channels");
        }
    }

    if (!QDir().mkpath(root)) {
        return make_error(to_std(root) + ": cannot create the run directory");
    }
    const QDir base(root);
    auto prepare = [&](const std::string& relative) -> Result<QString> {
        const QString path = base.filePath(QString::fromStdString(relative));
        if (!QDir().mkpath(QFileInfo(path).absolutePath())) {
            return make_error(to_std(path) + ": cannot create its directory");
        }
        return path;
    };
    for (std::size_t i = 0; i < m.planes.size(); ++i) {
        const auto path = prepare(m.planes[i].characterisation);
        if (!path) {
            return path.error();
        }
        if (const auto w = write_plane_table(*path, contents.planes[i]); !w) {
            return w.error();
        }
    }
    const auto ref_path = prepare(m.reference.sensitivity_table);
    if (!ref_path) {
        return ref_path.error();
    }
    if (const auto w = write_reference_table(*ref_path, contents.reference); !w) {
        return w.error();
    }
    for (std::size_t i = 0; i < m.points.size(); ++i) {
        const RunPoint& p = m.points[i];
        const RunPointContents& data = contents.points[i];
        const auto wav = prepare(p.reference.file);
        if (!wav) {
            return wav.error();
        }
        if (const auto w = write_wav_atomically(*wav, rate, data.reference_channels); !w) {
            return w.error();
        }
        const auto bin = prepare(p.mems.file);
        if (!bin) {
            return bin.error();
        }
        if (const auto w = write_mems_raw(*bin, data.mems_samples, p.mems.format); !w) {
            return w.error();
        }
    }
    const auto json = format_run_manifest(m);
    if (!json) {
        return json.error();
    }
    return write_file_atomically(QString::fromStdString(manifest), *json,
                                 "the run manifest run.json");
}

} // namespace triaxcal::rig
