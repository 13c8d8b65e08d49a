// Recorded run directories (FORMATS.md §2, triaxcal-run/1): the fixture in tests/data/formats,
// write-then-read round trips, manifests that break the contract (errors name run.json and the
// JSON path of the field), directories whose files are missing or disagree with the manifest,
// and paths that would escape the directory.
#include "near.hpp"

#include <triaxcal/rig/run_directory.hpp>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <sndfile.h>

#include <cmath>
#include <numbers>

using namespace triaxcal::rig;

namespace {

const QString fixture = QStringLiteral(TRIAXCAL_TEST_DATA "/formats/run_csv");

QString message_of(const triaxcal::Error& e) {
    return QString::fromStdString(e.message);
}

#define VERIFY_OK(r) QVERIFY2((r).ok(), (r).ok() ? "" : (r).error().message.c_str())

#define VERIFY_ERROR_HAS(r, ...)                                                                   \
    do {                                                                                           \
        QVERIFY2(!(r).ok(), "expected an error");                                                  \
        const QString m_ = message_of((r).error());                                                \
        for (const QString& n_ : QStringList{__VA_ARGS__}) {                                       \
            QVERIFY2(m_.contains(n_), qPrintable(QStringLiteral("'%1' not in: %2").arg(n_, m_)));  \
        }                                                                                          \
    } while (false)

PlaneTable plane_table(const std::string& id, double tilt, int n) {
    PlaneTable t;
    t.plane.id = id;
    t.plane.tilt_deg = tilt;
    t.plane.a_ref_rms = 10.0 / 3.0;
    t.measured = QDate(2026, 11, 30);
    for (int i = 0; i < n; ++i) {
        triaxcal::engine::PlanePoint p;
        p.frequency_hz = 20.0 * (i + 1);
        p.phasors.x = std::polar(0.01 * (i + 1), 0.3);
        p.phasors.y = std::polar(0.003, -1.0 - i);
        p.phasors.z = std::polar(1.0 + 1e-3 * i, 0.01);
        t.plane.points.push_back(p);
    }
    return t;
}

std::vector<double> sine(std::size_t n, double f, double fs, double amplitude) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) {
        v[i] = amplitude * std::sin(2 * std::numbers::pi * f * static_cast<double>(i) / fs);
    }
    return v;
}

RunDirectoryContents example_contents() {
    RunDirectoryContents c;
    RunManifest& m = c.manifest;
    m.dut = {"Example Sensors \"E\"", "XYZ-2", "SN-0001/ä", 16384, 2, 6660.5};
    m.reference = {"8305", "123456", "certs/reference.csv"};
    m.daq.sample_rate_hz = 50000;
    m.planes = {{"P35", 35.0, "planes/P35.csv"}, {"P55", 55.0, "planes/P55.csv"}};
    c.planes = {plane_table("P35", 35.0, 3), plane_table("P55", 55.0, 2)};
    c.reference.model = "B&K 8305";
    c.reference.serial = "123456";
    c.reference.calibrated = QDate(2026, 3, 1);
    c.reference.due = QDate(2027, 3, 1);
    c.reference.points = {{10, 0.01003, -0.05, 0.5, 2}, {1000, 0.0100021, -0.6, 0.3, 2}};
    for (int i = 0; i < 3; ++i) {
        RunPoint p;
        p.plane = i < 2 ? "P35" : "P55";
        p.rotation_deg = 30.0 * i + 0.1;
        p.frequency_hz = 80.0 / 3.0 * (i + 1);
        p.reference.file = "data/ref_" + std::to_string(i) + ".wav";
        p.reference.channel = i % 2;
        p.mems.file = "data/mems_" + std::to_string(i) + ".bin";
        p.mems.format = i == 1 ? MemsSampleFormat::int32le : MemsSampleFormat::int16le;
        RunPointContents d;
        d.reference_channels = {sine(500, p.frequency_hz, 50000, 0.1),
                                sine(500, p.frequency_hz, 50000, 0.2 + i)};
        for (int n = 0; n < 40; ++n) {
            d.mems_samples.insert(d.mems_samples.end(),
                                  {n - 20, -n * 7, i == 1 ? 100000 + n : 16384 - n});
        }
        m.points.push_back(p);
        c.points.push_back(d);
    }
    m.points[2].reference.volts_full_scale = 10.0;
    return c;
}

void copy_tree(const QString& from, const QString& to) {
    QDir().mkpath(to);
    const QDir src(from);
    for (const QFileInfo& e : src.entryInfoList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot)) {
        if (e.isDir()) {
            copy_tree(e.filePath(), to + "/" + e.fileName());
        } else {
            QFile::copy(e.filePath(), to + "/" + e.fileName());
        }
    }
}

void write_text(const QString& path, const QByteArray& text) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        qFatal("cannot write %s", qPrintable(path));
    }
    f.write(text);
}

QByteArray read_text(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        qFatal("cannot read %s", qPrintable(path));
    }
    return f.readAll();
}

} // namespace

class TestRunDirectory : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    int serial_ = 0;

    QString fresh_dir() { return tmp_.filePath(QStringLiteral("run%1").arg(++serial_)); }

private slots:
    void reads_the_fixture_run() {
        const auto run = read_run_directory(fixture);
        VERIFY_OK(run);
        const RunManifest& m = run->manifest;
        QCOMPARE(m.dut.manufacturer, std::string("Example Sensors"));
        QCOMPARE(m.dut.serial, std::string("SN-0001"));
        QCOMPARE(m.dut.lsb_per_g, 16384.0);
        QCOMPARE(m.dut.range_g, 2.0);
        QCOMPARE(m.dut.odr_hz, 6660.0);
        QCOMPARE(m.reference.serial, std::string("123456"));
        QCOMPARE(m.daq.sample_rate_hz, 1000.0);
        QCOMPARE(m.planes.size(), std::size_t{2});
        QCOMPARE(m.points.size(), std::size_t{2});
        QCOMPARE(m.points[0].rotation_deg, 30.0);
        QCOMPARE(m.points[0].reference.channel, 1);
        QVERIFY(!m.points[0].reference.volts_full_scale);
        QCOMPARE(*m.points[1].reference.volts_full_scale, 10.0);
        QCOMPARE(m.points[1].mems.format, MemsSampleFormat::int32le);
        QVERIFY(run->root.endsWith(QStringLiteral("formats/run_csv")));
        QVERIFY(QDir::isAbsolutePath(run->root));

        QCOMPARE(run->planes.size(), std::size_t{2});
        const PlaneTable* p35 = run->plane("P35");
        QVERIFY(p35 != nullptr);
        QCOMPARE(p35->plane.points.size(), std::size_t{3});
        QCOMPARE(*p35->measured, QDate(2026, 11, 2));
        QCOMPARE(run->plane("table")->plane.tilt_deg, 0.0);
        QVERIFY(run->plane("P99") == nullptr);
        QCOMPARE(run->reference.points.size(), std::size_t{3});
        QCOMPARE(run->reference.due, QDate(2027, 3, 1));

        const auto p0 = load_run_point(*run, 0);
        VERIFY_OK(p0);
        TC_COMPARE_REL(p0->sample_rate_hz, 1000.0, 1e-9);
        const std::vector<double> ref = {0.0, 0.141, 0.2, 0.141, 0.0, -0.141};
        QCOMPARE(p0->reference_v, ref);
        const std::vector<std::int32_t> mems16 = {100, -200, 16384, -1, 0, 32767};
        QCOMPARE(p0->mems.samples, mems16);

        const auto p1 = load_run_point(*run, 1);
        VERIFY_OK(p1);
        QCOMPARE(p1->reference_v, std::vector<double>(6, 0.5));
        // The same 12 bytes as one int32le sample, assembled by hand.
        const std::vector<std::int32_t> mems32 = {-13107100, -49152, 2147418112};
        QCOMPARE(p1->mems.samples, mems32);

        const auto none = load_run_point(*run, 2);
        VERIFY_ERROR_HAS(none, "run.json", "2 points", "no point 2");
    }

    void write_then_read_is_identical() {
        const RunDirectoryContents c = example_contents();
        const QString dir = fresh_dir();
        const auto w = write_run_directory(dir, c);
        VERIFY_OK(w);
        const auto run = read_run_directory(dir);
        VERIFY_OK(run);
        const RunManifest& a = c.manifest;
        const RunManifest& b = run->manifest;
        QCOMPARE(b.dut.manufacturer, a.dut.manufacturer);
        QCOMPARE(b.dut.model, a.dut.model);
        QCOMPARE(b.dut.serial, a.dut.serial);
        QCOMPARE(b.dut.lsb_per_g, a.dut.lsb_per_g);
        QCOMPARE(b.dut.range_g, a.dut.range_g);
        QCOMPARE(b.dut.odr_hz, a.dut.odr_hz);
        QCOMPARE(b.reference.model, a.reference.model);
        QCOMPARE(b.reference.serial, a.reference.serial);
        QCOMPARE(b.reference.sensitivity_table, a.reference.sensitivity_table);
        QCOMPARE(b.daq.sample_rate_hz, a.daq.sample_rate_hz);
        QCOMPARE(b.planes.size(), a.planes.size());
        for (std::size_t i = 0; i < a.planes.size(); ++i) {
            QCOMPARE(b.planes[i].id, a.planes[i].id);
            QCOMPARE(b.planes[i].tilt_deg, a.planes[i].tilt_deg);
            QCOMPARE(b.planes[i].characterisation, a.planes[i].characterisation);
            const PlaneTable& t = run->planes[i];
            QCOMPARE(t.plane.id, c.planes[i].plane.id);
            QCOMPARE(t.plane.a_ref_rms, c.planes[i].plane.a_ref_rms);
            QCOMPARE(t.measured, c.planes[i].measured);
            QCOMPARE(t.plane.points.size(), c.planes[i].plane.points.size());
            for (std::size_t k = 0; k < t.plane.points.size(); ++k) {
                const auto& x = t.plane.points[k];
                const auto& y = c.planes[i].plane.points[k];
                QCOMPARE(x.frequency_hz, y.frequency_hz);
                QVERIFY(std::abs(x.phasors.x - y.phasors.x) < 1e-14);
                QVERIFY(std::abs(x.phasors.y - y.phasors.y) < 1e-14);
                QVERIFY(std::abs(x.phasors.z - y.phasors.z) < 1e-14);
            }
        }
        QCOMPARE(run->reference.model, c.reference.model);
        QCOMPARE(run->reference.points.size(), c.reference.points.size());
        QCOMPARE(run->reference.points[1].sensitivity_v_per_ms2,
                 c.reference.points[1].sensitivity_v_per_ms2);
        QCOMPARE(b.points.size(), a.points.size());
        for (std::size_t i = 0; i < a.points.size(); ++i) {
            QCOMPARE(b.points[i].plane, a.points[i].plane);
            QCOMPARE(b.points[i].rotation_deg, a.points[i].rotation_deg);
            QCOMPARE(b.points[i].frequency_hz, a.points[i].frequency_hz);
            QCOMPARE(b.points[i].reference.file, a.points[i].reference.file);
            QCOMPARE(b.points[i].reference.channel, a.points[i].reference.channel);
            QCOMPARE(b.points[i].reference.volts_full_scale,
                     a.points[i].reference.volts_full_scale);
            QCOMPARE(b.points[i].mems.file, a.points[i].mems.file);
            QCOMPARE(b.points[i].mems.format, a.points[i].mems.format);
            const auto data = load_run_point(*run, i);
            VERIFY_OK(data);
            QCOMPARE(data->sample_rate_hz, 50000.0);
            const auto channel = static_cast<std::size_t>(a.points[i].reference.channel);
            QCOMPARE(data->reference_v, c.points[i].reference_channels[channel]);
            QCOMPARE(data->mems.samples, c.points[i].mems_samples);
        }
        // run.json is what format_run_manifest writes, and writing what was read changes nothing.
        const QByteArray json = read_text(dir + "/run.json");
        const auto again = format_run_manifest(b);
        VERIFY_OK(again);
        QCOMPARE(*again, json);
        QVERIFY(json.startsWith("{\n  \"format\": \"triaxcal-run/1\""));
    }

    void points_may_share_a_file_with_the_same_contents() {
        RunDirectoryContents c = example_contents();
        c.manifest.points[1].reference.file = c.manifest.points[0].reference.file;
        c.points[1].reference_channels = c.points[0].reference_channels;
        const QString dir = fresh_dir();
        VERIFY_OK(write_run_directory(dir, c));
        VERIFY_OK(read_run_directory(dir));

        c.points[1].reference_channels[0][3] += 1e-9;
        const QString other = fresh_dir();
        const auto w = write_run_directory(other, c);
        VERIFY_ERROR_HAS(w, "run.json", "points[1].reference.file", "points[0].reference.file",
                         "other contents");
        QVERIFY(!QFile::exists(other + "/run.json"));
    }

    void bad_manifests_name_the_json_path_data() {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QStringList>("needles");
        auto row = [](const char* name, const char* from, const char* to, QStringList needles) {
            QTest::newRow(name) << QString::fromUtf8(from) << QString::fromUtf8(to) << needles;
        };
        row("not JSON", "\"dut\": {", "\"dut\" {", {"run.json: line 3, column", "not valid JSON"});
        row("wrong format", "triaxcal-run/1", "triaxcal-run/2",
            {"run.json: format: expected \"triaxcal-run/1\", got \"triaxcal-run/2\""});
        row("missing format", "\"format\": \"triaxcal-run/1\",", "",
            {"run.json: format: missing; expected \"triaxcal-run/1\""});
        row("dut not an object", "\"dut\": {\"manufacturer\": \"M\",",
            "\"dut\": 3, \"x\": {\"manufacturer\": \"M\",",
            {"run.json: dut: expected an object, got 3"});
        row("lsb_per_g a string", "\"lsb_per_g\": 16384", "\"lsb_per_g\": \"16384\"",
            {"run.json: dut.lsb_per_g: expected the scale in LSB/g", "got \"16384\""});
        row("lsb_per_g negative", "\"lsb_per_g\": 16384", "\"lsb_per_g\": -1",
            {"run.json: dut.lsb_per_g: expected", "> 0", "got -1"});
        row("odr missing", ", \"odr_hz\": 6660", "", {"run.json: dut.odr_hz: missing"});
        row("model null", "\"model\": \"XYZ\"", "\"model\": null",
            {"run.json: dut.model: expected a string, got null"});
        row("sample rate zero", "\"sample_rate_hz\": 50000", "\"sample_rate_hz\": 0",
            {"run.json: daq.sample_rate_hz: expected", "got 0"});
        row("table path absolute", "\"reference.csv\"", "\"/etc/passwd\"",
            {"run.json: reference.sensitivity_table: expected a relative path",
             "got \"/etc/passwd\""});
        row("planes not an array", "\"planes\": [", "\"planes\": {}, \"old\": [",
            {"run.json: planes: expected an array, got an object"});
        row("no planes",
            "{\"id\": \"P35\", \"tilt_deg\": 35.0, \"characterisation\": \"planes/P35.csv\"},\n"
            "    {\"id\": \"P55\", \"tilt_deg\": 55, \"characterisation\": \"planes/P55.csv\"}",
            "", {"run.json: planes: expected at least one plane"});
        row("plane tilt 100", "\"tilt_deg\": 55", "\"tilt_deg\": 100",
            {"run.json: planes[1].tilt_deg: expected the tilt in degrees, 0 to 90, got 100"});
        row("plane id twice", "\"id\": \"P55\"", "\"id\": \"P35\"",
            {"run.json: planes[1].id: expected an id no other plane has, got \"P35\""});
        row("plane element a string",
            "{\"id\": \"P55\", \"tilt_deg\": 55, \"characterisation\": "
            "\"planes/P55.csv\"}",
            "\"P55\"", {"run.json: planes[1]: expected an object", "got \"P55\""});
        row("plane path escapes", "\"planes/P55.csv\"", "\"planes/../../P55.csv\"",
            {"run.json: planes[1].characterisation: expected a relative path inside the run "
             "directory",
             "no '..'", "got \"planes/../../P55.csv\""});
        row("unknown plane", "\"plane\": \"P55\"", "\"plane\": \"P75\"",
            {"run.json: points[1].plane: expected one of the planes' ids (\"P35\", \"P55\"), got "
             "\"P75\""});
        row("frequency negative", "\"frequency_hz\": 160", "\"frequency_hz\": -160",
            {"run.json: points[1].frequency_hz: expected a frequency in Hz (> 0), got -160"});
        row("rotation text", "\"rotation_deg\": 90", "\"rotation_deg\": \"90\"",
            {"run.json: points[1].rotation_deg: expected the rotation in degrees (a number), got "
             "\"90\""});
        row("mems format int8", "\"format\": \"int32le\"", "\"format\": \"int8\"",
            {"run.json: points[1].mems.format: expected \"int16le\" or \"int32le\", got \"int8\""});
        row("mems format missing", ", \"format\": \"int32le\"", "",
            {"run.json: points[1].mems.format: missing; expected \"int16le\" or \"int32le\""});
        row("mems file backslash", "\"data\\/b.bin\"", "\"data\\\\b.bin\"",
            {"run.json: points[1].mems.file: expected a relative path", "got \"data\\b.bin\""});
        row("channel negative", "\"channel\": 1", "\"channel\": -1",
            {"run.json: points[1].reference.channel: expected a channel number", "got -1"});
        row("channel fraction", "\"channel\": 1", "\"channel\": 1.5",
            {"run.json: points[1].reference.channel:", "whole number", "got 1.5"});
        row("channel missing", ", \"channel\": 1", "",
            {"run.json: points[1].reference.channel: missing"});
        row("reference not an object", "\"reference\": {\"file\": \"data/b.wav\"",
            "\"reference\": [], \"x\": {\"file\": \"data/b.wav\"",
            {"run.json: points[1].reference: expected an object, got an array"});
        row("volts_full_scale zero", "\"volts_full_scale\": 10", "\"volts_full_scale\": 0",
            {"run.json: points[1].reference.volts_full_scale: expected", "got 0"});
        row("reference file dotdot", "\"data/b.wav\"", "\"..\"",
            {"run.json: points[1].reference.file: expected a relative path", "got \"..\""});
        row("no points", "\"points\": [", "\"points\": [], \"old\": [",
            {"run.json: points: expected at least one measured point"});
        row("point not an object", "\"points\": [", "\"points\": [true, ",
            {"run.json: points[0]: expected an object", "got true"});
    }

    void bad_manifests_name_the_json_path() {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QStringList, needles);
        QString json = QStringLiteral(R"({
  "format": "triaxcal-run/1",
  "dut": {"manufacturer": "M", "model": "XYZ", "serial": "1",
          "lsb_per_g": 16384, "range_g": 2, "odr_hz": 6660},
  "reference": {"model": "8305", "serial": "1", "sensitivity_table": "reference.csv"},
  "daq": {"sample_rate_hz": 50000},
  "planes": [
    {"id": "P35", "tilt_deg": 35.0, "characterisation": "planes/P35.csv"},
    {"id": "P55", "tilt_deg": 55, "characterisation": "planes/P55.csv"}
  ],
  "points": [
    {"plane": "P35", "rotation_deg": 0.0, "frequency_hz": 80.0,
     "reference": {"file": "data/a.wav", "channel": 0},
     "mems": {"file": "data/a.bin", "format": "int16le"}},
    {"plane": "P55", "rotation_deg": 90, "frequency_hz": 160,
     "reference": {"file": "data/b.wav", "channel": 1, "volts_full_scale": 10},
     "mems": {"file": "data\/b.bin", "format": "int32le"}}
  ]
})");
        QVERIFY2(parse_run_manifest(json.toUtf8(), QStringLiteral("run.json")).ok(),
                 "the base manifest must be valid");
        QVERIFY2(json.contains(from), qPrintable(from));
        json.replace(json.indexOf(from), from.size(), to);
        const auto m = parse_run_manifest(json.toUtf8(), QStringLiteral("run.json"));
        QVERIFY2(!m.ok(), qPrintable(QStringLiteral("accepted:\n") + json));
        const QString message = message_of(m.error());
        for (const QString& needle : needles) {
            QVERIFY2(message.contains(needle),
                     qPrintable(QStringLiteral("'%1' not in: %2").arg(needle, message)));
        }
    }

    void top_level_must_be_an_object() {
        for (const char* text : {"[]", "[{\"format\": \"triaxcal-run/1\"}]"}) {
            const auto m = parse_run_manifest(QByteArray(text), QStringLiteral("run.json"));
            VERIFY_ERROR_HAS(m, "run.json: expected a JSON object at the top level");
        }
        VERIFY_ERROR_HAS(parse_run_manifest(QByteArray(), QStringLiteral("run.json")),
                         "run.json: line 1, column 1: not valid JSON");
    }

    void safe_relative_paths() {
        for (const char* ok : {"a.wav", "data/a.wav", "./a.wav", "a/./b/c.bin", "a//b", "..a",
                               "a..", "a/...", "dir with space/ä.csv"}) {
            QVERIFY2(is_safe_relative_path(ok), ok);
        }
        for (const char* bad :
             {"", "/a.wav", "..", "../a", "a/../b", "a/..", "a\\b", ".", "./", "./.", "//a"}) {
            QVERIFY2(!is_safe_relative_path(bad), bad);
        }
        QVERIFY(!is_safe_relative_path(std::string_view("a\0b", 3)));
    }

    void directory_errors_name_run_json_and_the_file() {
        const QString dir = fresh_dir();
        copy_tree(fixture, dir);
        VERIFY_OK(read_run_directory(dir));
        const QString manifest = dir + "/run.json";

        QFile::remove(dir + "/planes/table.csv");
        const auto missing = read_run_directory(dir);
        VERIFY_ERROR_HAS(missing, manifest + ": planes[1].characterisation",
                         "\"./planes//table.csv\" does not exist");
        QFile::copy(fixture + "/planes/table.csv", dir + "/planes/table.csv");
        VERIFY_OK(read_run_directory(dir));

        QFile::remove(dir + "/data/P35_r30_80.bin");
        QDir().mkpath(dir + "/data/P35_r30_80.bin");
        VERIFY_ERROR_HAS(read_run_directory(dir), manifest + ": points[0].mems.file",
                         "is not a file");
        QDir().rmdir(dir + "/data/P35_r30_80.bin");
        write_text(dir + "/data/P35_r30_80.bin", QByteArray(7, '\0'));
        const auto truncated = read_run_directory(dir);
        VERIFY_OK(truncated);
        VERIFY_ERROR_HAS(load_run_point(*truncated, 0), dir + "/data/P35_r30_80.bin: 7 bytes");

        const QByteArray p35 = read_text(dir + "/planes/P35.csv");
        write_text(dir + "/planes/P35.csv",
                   QByteArray(p35).replace("plane=P35 tilt_deg=35", "plane=P15 tilt_deg=35"));
        VERIFY_ERROR_HAS(read_run_directory(dir), manifest + ": planes[0]",
                         "characterises plane \"P15\", not \"P35\"");
        write_text(dir + "/planes/P35.csv",
                   QByteArray(p35).replace("tilt_deg=35", "tilt_deg=35.5"));
        VERIFY_ERROR_HAS(read_run_directory(dir), manifest + ": planes[0].tilt_deg",
                         "tilt_deg=35.5");
        write_text(dir + "/planes/P35.csv", QByteArray(p35).replace("0.0123", "-0.0123"));
        VERIFY_ERROR_HAS(read_run_directory(dir),
                         dir + "/planes/P35.csv: line 4, column \"x_rel\"");
        write_text(dir + "/planes/P35.csv", p35);

        const QByteArray ref = read_text(dir + "/reference.csv");
        write_text(dir + "/reference.csv", QByteArray(ref).replace("serial=123456", "serial=999"));
        VERIFY_ERROR_HAS(read_run_directory(dir), manifest + ": reference.serial",
                         "serial \"999\"");
        write_text(dir + "/reference.csv", ref);

        const QByteArray json = read_text(manifest);
        write_text(manifest, QByteArray(json).replace("\"channel\": 1", "\"channel\": 2"));
        const auto channel = read_run_directory(dir);
        VERIFY_OK(channel);
        VERIFY_ERROR_HAS(load_run_point(*channel, 0), manifest + ": points[0].reference.channel",
                         "(0 to 1), got 2");
        write_text(manifest, QByteArray(json).replace("\"sample_rate_hz\": 1000",
                                                      "\"sample_rate_hz\": 1024"));
        const auto rate = read_run_directory(dir);
        VERIFY_OK(rate);
        VERIFY_ERROR_HAS(load_run_point(*rate, 0), manifest + ": points[0].reference.file",
                         "daq.sample_rate_hz is 1024");
        write_text(manifest, json);

        QFile::remove(manifest);
        VERIFY_ERROR_HAS(read_run_directory(dir), manifest + ": no such file");
        VERIFY_ERROR_HAS(read_run_directory(dir + "/nowhere"), "no such directory");
        VERIFY_ERROR_HAS(read_run_directory(dir + "/reference.csv"), "not a directory");
    }

    void integer_pcm_needs_volts_full_scale() {
        RunDirectoryContents c = example_contents();
        const QString dir = fresh_dir();
        VERIFY_OK(write_run_directory(dir, c));
        // Replace point 0's reference by 16-bit PCM written with libsndfile directly.
        SF_INFO info{};
        info.samplerate = 50000;
        info.channels = 1;
        info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
        const QString wav = dir + "/data/ref_0.wav";
        SNDFILE* f = sf_open(QFile::encodeName(wav).constData(), SFM_WRITE, &info);
        QVERIFY(f != nullptr);
        const std::vector<short> pcm = {16384, -8192, 0, 32767};
        sf_write_short(f, pcm.data(), static_cast<sf_count_t>(pcm.size()));
        sf_close(f);
        c.manifest.points[0].reference.channel = 0;
        const auto without = format_run_manifest(c.manifest);
        VERIFY_OK(without);
        write_text(dir + "/run.json", *without);
        const auto run = read_run_directory(dir);
        VERIFY_OK(run);
        VERIFY_ERROR_HAS(load_run_point(*run, 0), "run.json: points[0].reference", "integer PCM",
                         "volts_full_scale");

        c.manifest.points[0].reference.volts_full_scale = 4.0;
        write_text(dir + "/run.json", *format_run_manifest(c.manifest));
        const auto scaled = read_run_directory(dir);
        VERIFY_OK(scaled);
        const auto data = load_run_point(*scaled, 0);
        VERIFY_OK(data);
        const std::vector<double> volts = {2.0, -1.0, 0.0, 4.0 * 32767.0 / 32768.0};
        QCOMPARE(data->reference_v.size(), volts.size());
        for (std::size_t i = 0; i < volts.size(); ++i) {
            TC_COMPARE_ABS(data->reference_v[i], volts[i], 1e-12);
        }
    }

    void writer_refuses_inconsistent_contents() {
        auto refused = [&](RunDirectoryContents c, QStringList needles) {
            const QString dir = fresh_dir();
            const auto w = write_run_directory(dir, c);
            QVERIFY2(!w.ok(), qPrintable(needles.join(", ")));
            const QString m = message_of(w.error());
            for (const QString& n : needles) {
                QVERIFY2(m.contains(n), qPrintable(QStringLiteral("'%1' not in: %2").arg(n, m)));
            }
            QVERIFY2(!QFile::exists(dir + "/run.json"), "a refused run left a run.json");
        };
        RunDirectoryContents c = example_contents();
        c.manifest.points[2].mems.file = "../outside.bin";
        refused(c, {"run.json: points[2].mems.file", "relative path", "\"../outside.bin\""});
        c = example_contents();
        c.manifest.planes[1].characterisation = "/tmp/P55.csv";
        refused(c, {"run.json: planes[1].characterisation"});
        c = example_contents();
        c.manifest.points[0].plane = "P99";
        refused(c, {"run.json: points[0].plane", "got \"P99\""});
        c = example_contents();
        c.points.pop_back();
        refused(c, {"3 points", "2 points"});
        c = example_contents();
        c.planes[1].plane.id = "P56";
        refused(c, {"run.json: planes[1]", "\"P56\""});
        c = example_contents();
        c.reference.serial = "other";
        refused(c, {"run.json: reference.serial"});
        c = example_contents();
        c.manifest.points[1].reference.file = "data/ref_1.csv";
        refused(c, {"run.json: points[1].reference.file", ".wav"});
        c = example_contents();
        c.manifest.points[1].reference.channel = 2;
        refused(c, {"run.json: points[1].reference.channel", "2 channels"});
        c = example_contents();
        c.points[0].reference_channels[1].pop_back();
        refused(c, {"run.json: points[0]", "different lengths"});
        c = example_contents();
        c.points[0].reference_channels[0][5] = std::nan("");
        refused(c, {"run.json: points[0]", "finite"});
        c = example_contents();
        c.points[0].mems_samples.pop_back();
        refused(c, {"run.json: points[0]", "x, y, z"});
        c = example_contents();
        c.manifest.daq.sample_rate_hz = 50000.5;
        refused(c, {"run.json: daq.sample_rate_hz", "whole number"});
        c = example_contents();
        c.manifest.points[2].mems.file = "run.json";
        refused(c, {"run.json: points[2].mems.file", "run.json itself"});
        c = example_contents();
        c.manifest.points[2].mems.file = c.manifest.planes[0].characterisation;
        refused(c, {"run.json: points[2].mems.file", "planes[0].characterisation"});
        c = example_contents();
        c.points[0].mems_samples[1] = 40000; // point 0 is int16le
        refused(c, {"mems_0.bin", "40000 of sample 0 (y)"});
    }
};

QTEST_GUILESS_MAIN(TestRunDirectory)
#include "test_run_directory.moc"
