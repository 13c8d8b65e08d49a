// Plane characterisation tables (FORMATS.md §8, triaxcal-plane/1): the example of the format,
// columns by name, optional columns and keys, exact round trips, and a table of broken files
// whose errors must name the file, the line and the field.
#include "near.hpp"

#include <triaxcal/rig/plane_table.hpp>

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using triaxcal::Complex;
using triaxcal::engine::PlanePoint;
using triaxcal::rig::format_plane_table;
using triaxcal::rig::parse_plane_table;
using triaxcal::rig::PlaneTable;

namespace {

const QString source = QStringLiteral("planes/P35.csv");

// The phasor of a relative amplitude and a phase in degrees, written out by hand.
Complex phasor(double rel, double phase_deg) {
    const double rad = phase_deg * std::numbers::pi / 180.0;
    return {rel * std::cos(rad), rel * std::sin(rad)};
}

void verify_phasor(const Complex& actual, double rel, double phase_deg) {
    const Complex expected = phasor(rel, phase_deg);
    TC_COMPARE_ABS(actual.real(), expected.real(), 1e-15);
    TC_COMPARE_ABS(actual.imag(), expected.imag(), 1e-15);
}

} // namespace

class TestPlaneTable : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void parses_the_example_of_the_format() {
        const auto t = parse_plane_table(
            "# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10\n"
            "frequency_hz,x_rel,x_phase_deg,y_rel,y_phase_deg,z_rel,z_phase_deg,u_amp_ms2,"
            "u_phase_deg\n"
            "80,0.0123,35.0,0.0041,-60.0,1.0012,0.2,0.00144,2.0\n",
            source);
        QVERIFY2(t.ok(), t.ok() ? "" : t.error().message.c_str());
        QCOMPARE(t->plane.id, std::string("P35"));
        QCOMPARE(t->plane.tilt_deg, 35.0);
        QCOMPARE(t->plane.a_ref_rms, 10.0);
        QVERIFY(!t->measured);
        QVERIFY(t->other_keys.empty());
        QCOMPARE(t->plane.points.size(), std::size_t{1});
        const PlanePoint& p = t->plane.points[0];
        QCOMPARE(p.frequency_hz, 80.0);
        verify_phasor(p.phasors.x, 0.0123, 35.0);
        verify_phasor(p.phasors.y, 0.0041, -60.0);
        verify_phasor(p.phasors.z, 1.0012, 0.2);
        QCOMPARE(p.u_amplitude_ms2, 0.00144);
        QCOMPARE(p.u_phase_deg, 2.0);
    }

    void columns_by_name_in_any_order_unknown_ones_ignored() {
        const auto t = parse_plane_table(
            "\xEF\xBB\xBF# triaxcal-plane/1  tilt_deg=15 plane=P15 a_ref_rms=5 measured=2026-11-02 "
            "operator=\"J. Doe\" ldv=OFV-505\r\n"
            "\r\n"
            "z_phase_deg, frequency_hz ,note,z_rel,y_phase_deg,y_rel,x_phase_deg,x_rel\r\n"
            "# a comment line\r\n"
            "0.5,40,first,1.002,10,0.003,-20,0.01\r\n"
            "-0.5,160,second,0.998,-10,0.004,20,0.02\r\n",
            source);
        QVERIFY2(t.ok(), t.ok() ? "" : t.error().message.c_str());
        QCOMPARE(t->plane.id, std::string("P15"));
        QCOMPARE(t->plane.tilt_deg, 15.0);
        QCOMPARE(t->plane.a_ref_rms, 5.0);
        QVERIFY(t->measured);
        QCOMPARE(*t->measured, QDate(2026, 11, 2));
        QCOMPARE(t->other_keys.size(), std::size_t{2});
        QCOMPARE(t->other_keys.at("operator"), std::string("J. Doe"));
        QCOMPARE(t->other_keys.at("ldv"), std::string("OFV-505"));
        QCOMPARE(t->plane.points.size(), std::size_t{2});
        const PlanePoint& a = t->plane.points[0];
        const PlanePoint& b = t->plane.points[1];
        QCOMPARE(a.frequency_hz, 40.0);
        verify_phasor(a.phasors.x, 0.01, -20);
        verify_phasor(a.phasors.y, 0.003, 10);
        verify_phasor(a.phasors.z, 1.002, 0.5);
        QCOMPARE(b.frequency_hz, 160.0);
        verify_phasor(b.phasors.x, 0.02, 20);
        verify_phasor(b.phasors.z, 0.998, -0.5);
        // Without u columns, the engine's defaults.
        const PlanePoint defaults;
        QCOMPARE(a.u_amplitude_ms2, defaults.u_amplitude_ms2);
        QCOMPARE(a.u_phase_deg, defaults.u_phase_deg);
    }

    void writes_a_hand_typed_table_back_character_for_character() {
        const std::string text =
            "# triaxcal-plane/1 plane=P55 tilt_deg=55 a_ref_rms=10 measured=2026-12-01 "
            "operator=\"A. \\\"Q\\\" Smith\" site=lab-2\n"
            "frequency_hz,x_rel,x_phase_deg,y_rel,y_phase_deg,z_rel,z_phase_deg,u_amp_ms2,"
            "u_phase_deg\n"
            "20,0.0123,35,0.0041,-60,1.0012,0.2,0.00144,2\n"
            "80,0.00987654321,-179.5,0,0,0.99999,180,0.0025,1.5\n"
            "1250.5,1.5e-05,90,0.25,-90,1.1,-0.001,1e-05,0.25\n";
        const auto t = parse_plane_table(text, source);
        QVERIFY2(t.ok(), t.ok() ? "" : t.error().message.c_str());
        QCOMPARE(t->other_keys.at("operator"), std::string("A. \"Q\" Smith"));
        const auto written = format_plane_table(*t);
        QVERIFY2(written.ok(), written.ok() ? "" : written.error().message.c_str());
        QCOMPARE(QString::fromStdString(*written), QString::fromStdString(text));
    }

    void round_trip_through_a_file_keeps_every_value() {
        PlaneTable t;
        t.plane.id = "P 75 (spare)";
        t.plane.tilt_deg = 74.98765432101234;
        t.plane.a_ref_rms = 9.80665;
        t.measured = QDate(2027, 1, 31);
        t.other_keys = {{"note", ""}, {"x.y-z_1", "a=b"}};
        for (int i = 0; i < 7; ++i) {
            PlanePoint p;
            p.frequency_hz = 10.0 * std::pow(2.0, i) / 3.0; // not exactly printable in decimal
            p.phasors.x = std::polar(0.01 + 1e-3 * i, 0.1 + i);
            p.phasors.y = std::polar(0.002 / (i + 1), -0.3 * i);
            p.phasors.z = std::polar(1.0 + 1e-4 * i, 1e-3 * i);
            p.u_amplitude_ms2 = 1.0 / (3.0 + i);
            p.u_phase_deg = 0.1 * (i + 1) / 7.0;
            t.plane.points.push_back(p);
        }
        const QString path = dir_.filePath(QStringLiteral("P75.csv"));
        const auto w = triaxcal::rig::write_plane_table(path, t);
        QVERIFY2(w.ok(), w.ok() ? "" : w.error().message.c_str());
        const auto r = triaxcal::rig::read_plane_table(path);
        QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
        QCOMPARE(r->plane.id, t.plane.id);
        QCOMPARE(r->plane.tilt_deg, t.plane.tilt_deg);
        QCOMPARE(r->plane.a_ref_rms, t.plane.a_ref_rms);
        QCOMPARE(r->measured, t.measured);
        QCOMPARE(r->other_keys, t.other_keys);
        QCOMPARE(r->plane.points.size(), t.plane.points.size());
        for (std::size_t i = 0; i < t.plane.points.size(); ++i) {
            const PlanePoint& a = t.plane.points[i];
            const PlanePoint& b = r->plane.points[i];
            QCOMPARE(b.frequency_hz, a.frequency_hz);
            QCOMPARE(b.u_amplitude_ms2, a.u_amplitude_ms2);
            QCOMPARE(b.u_phase_deg, a.u_phase_deg);
            // 15 significant digits of amplitude and phase: within 1e-14 of the phasor.
            QVERIFY(std::abs(b.phasors.x - a.phasors.x) < 1e-14 * std::abs(a.phasors.x));
            QVERIFY(std::abs(b.phasors.y - a.phasors.y) < 1e-14 * std::abs(a.phasors.y));
            QVERIFY(std::abs(b.phasors.z - a.phasors.z) < 1e-14 * std::abs(a.phasors.z));
        }
    }

    void writer_sorts_points_and_refuses_what_the_reader_refuses() {
        PlaneTable t;
        t.plane.id = "P35";
        t.plane.tilt_deg = 35;
        PlanePoint hi, lo;
        hi.frequency_hz = 160;
        lo.frequency_hz = 40;
        t.plane.points = {hi, lo};
        const auto sorted = format_plane_table(t);
        QVERIFY(sorted.ok());
        const auto back = parse_plane_table(*sorted, source);
        QVERIFY(back.ok());
        QCOMPARE(back->plane.points.front().frequency_hz, 40.0);

        auto refused = [](PlaneTable bad, const char* needle) {
            const auto r = format_plane_table(bad);
            QVERIFY2(!r.ok(), needle);
            QVERIFY2(r.error().message.find(needle) != std::string::npos,
                     r.error().message.c_str());
        };
        PlaneTable no_id = t;
        no_id.plane.id.clear();
        refused(no_id, "plane id");
        PlaneTable twice = t;
        twice.plane.points = {lo, lo};
        refused(twice, "twice");
        PlaneTable nan = t;
        nan.plane.points[0].phasors.x = Complex(std::nan(""), 0.0);
        refused(nan, "finite");
        PlaneTable tilt = t;
        tilt.plane.tilt_deg = 91;
        refused(tilt, "tilt_deg");
        PlaneTable clash = t;
        clash.other_keys = {{"plane", "P99"}};
        refused(clash, "extra key");
        PlaneTable control = t;
        control.other_keys = {{"note", "line\nbreak"}};
        refused(control, "extra key");
    }

    void reading_a_missing_file_names_it() {
        const QString path = dir_.filePath(QStringLiteral("nope.csv"));
        const auto r = triaxcal::rig::read_plane_table(path);
        QVERIFY(!r.ok());
        QVERIFY2(r.error().message.find(path.toStdString()) != std::string::npos,
                 r.error().message.c_str());
        QVERIFY(r.error().message.find("no such file") != std::string::npos);
    }

    void rejects_broken_files_naming_line_and_field_data() {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QStringList>("needles");
        const QByteArray cols =
            "frequency_hz,x_rel,x_phase_deg,y_rel,y_phase_deg,z_rel,z_phase_deg\n";
        const QByteArray head = "# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10\n" + cols;
        const QByteArray row = "80,0.01,35,0.004,-60,1.001,0.2\n";
        auto row_with = [](int field, const char* value) {
            QList<QByteArray> f = QByteArray("80,0.01,35,0.004,-60,1.001,0.2").split(',');
            f[field] = value;
            return f.join(',') + "\n";
        };
        QTest::newRow("empty") << QByteArray("\n\n") << QStringList{"is empty", "format line"};
        QTest::newRow("no format line")
            << QByteArray(cols + row) << QStringList{"line 1", "# triaxcal-plane/1"};
        QTest::newRow("reference table instead")
            << QByteArray("# triaxcal-reference/1 model=a serial=b calibrated=2026-01-01 "
                          "due=2027-01-01\n" +
                          cols + row)
            << QStringList{"line 1", "expected the format tag triaxcal-plane/1",
                           "triaxcal-reference/1"};
        QTest::newRow("newer version")
            << QByteArray("# triaxcal-plane/2 plane=P35 tilt_deg=35 a_ref_rms=10\n" + cols + row)
            << QStringList{"line 1", "triaxcal-plane/2"};
        QTest::newRow("missing plane")
            << QByteArray("# triaxcal-plane/1 tilt_deg=35 a_ref_rms=10\n" + cols + row)
            << QStringList{"line 1", "required key \"plane\""};
        QTest::newRow("missing tilt")
            << QByteArray("# triaxcal-plane/1 plane=P35 a_ref_rms=10\n" + cols + row)
            << QStringList{"line 1", "required key \"tilt_deg\""};
        QTest::newRow("missing a_ref")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35\n" + cols + row)
            << QStringList{"line 1", "required key \"a_ref_rms\""};
        QTest::newRow("tilt not a number")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=thirty a_ref_rms=10\n" + cols)
            << QStringList{"line 1", "key \"tilt_deg\"", "0 to 90", "got \"thirty\""};
        QTest::newRow("tilt out of range")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=95 a_ref_rms=10\n" + cols)
            << QStringList{"line 1", "key \"tilt_deg\"", "got \"95\""};
        QTest::newRow("a_ref zero")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=0\n" + cols)
            << QStringList{"line 1", "key \"a_ref_rms\"", "> 0", "got \"0\""};
        QTest::newRow("impossible date")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10 "
                          "measured=2026-02-30\n" +
                          cols + row)
            << QStringList{"line 1", "key \"measured\"", "YYYY-MM-DD", "got \"2026-02-30\""};
        QTest::newRow("date not ISO")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10 "
                          "measured=02/11/2026\n" +
                          cols + row)
            << QStringList{"line 1", "key \"measured\"", "got \"02/11/2026\""};
        QTest::newRow("not key=value")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10 oops\n" + cols)
            << QStringList{"line 1", "key=value", "got \"oops\""};
        QTest::newRow("key twice")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10 plane=P15\n" +
                          cols)
            << QStringList{"line 1", "key \"plane\"", "twice"};
        QTest::newRow("unclosed quote")
            << QByteArray("# triaxcal-plane/1 plane=\"P35 tilt_deg=35 a_ref_rms=10\n" + cols)
            << QStringList{"line 1", "key \"plane\"", "closing"};
        QTest::newRow("control character") << QByteArray("# triaxcal-plane/1 plane=P\x01"
                                                         "35 tilt_deg=35 a_ref_rms=10\n" +
                                                         cols)
                                           << QStringList{"line 1", "control character 0x01"};
        QTest::newRow("no header line")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10\n")
            << QStringList{"ends after the format line", "column header"};
        QTest::newRow("numbers instead of header")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10\n" + row)
            << QStringList{"line 2", "column header", "\"80\""};
        QTest::newRow("missing column")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10\n"
                          "frequency_hz,x_rel,x_phase_deg,y_rel,y_phase_deg,z_rel\n"
                          "80,0.01,35,0.004,-60,1.001\n")
            << QStringList{"line 2", "no column \"z_phase_deg\"", "frequency_hz, x_rel"};
        QTest::newRow("column twice")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10\n"
                          "frequency_hz,x_rel,x_rel\n")
            << QStringList{"line 2", "column \"x_rel\"", "twice"};
        QTest::newRow("empty column name")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10\n"
                          "frequency_hz,,x_rel\n")
            << QStringList{"line 2", "column 2", "empty column name"};
        QTest::newRow("no rows") << QByteArray(head) << QStringList{"no rows", "line 2"};
        QTest::newRow("too few fields")
            << QByteArray(head + row + "160,0.01,35\n")
            << QStringList{"line 4", "3 fields", "expected 7", "line 2"};
        QTest::newRow("too many fields") << QByteArray(head + "80,0.01,35,0.004,-60,1.001,0.2,9\n")
                                         << QStringList{"line 3", "8 fields", "expected 7"};
        QTest::newRow("not a number")
            << QByteArray(head + row_with(1, "abc"))
            << QStringList{"line 3", "column \"x_rel\"", "finite number", "got \"abc\""};
        QTest::newRow("empty field")
            << QByteArray(head + row_with(4, ""))
            << QStringList{"line 3", "column \"y_phase_deg\"", "an empty field"};
        QTest::newRow("nan") << QByteArray(head + row_with(3, "nan"))
                             << QStringList{"line 3", "column \"y_rel\"", "got \"nan\""};
        QTest::newRow("inf") << QByteArray(head + row_with(6, "inf"))
                             << QStringList{"line 3", "column \"z_phase_deg\"", "got \"inf\""};
        QTest::newRow("overflow") << QByteArray(head + row_with(2, "1e999"))
                                  << QStringList{"line 3", "column \"x_phase_deg\"", "1e999"};
        QTest::newRow("trailing garbage")
            << QByteArray(head + row_with(5, "1.0x"))
            << QStringList{"line 3", "column \"z_rel\"", "got \"1.0x\""};
        QTest::newRow("decimal comma")
            << QByteArray(head + "80;0,01;35\n") << QStringList{"line 3", "fields", "expected 7"};
        QTest::newRow("negative amplitude")
            << QByteArray(head + row_with(3, "-0.004"))
            << QStringList{"line 3", "column \"y_rel\"", ">= 0", "got \"-0.004\""};
        QTest::newRow("zero frequency")
            << QByteArray(head + row_with(0, "0"))
            << QStringList{"line 3", "column \"frequency_hz\"", "> 0", "got \"0\""};
        QTest::newRow("negative frequency")
            << QByteArray(head + row_with(0, "-80"))
            << QStringList{"line 3", "column \"frequency_hz\"", "got \"-80\""};
        QTest::newRow("repeated frequency") << QByteArray(head + row + "# gap\n" + row)
                                            << QStringList{"line 5", "column \"frequency_hz\"",
                                                           "above 80 Hz of line 3", "got \"80\""};
        QTest::newRow("decreasing frequency") << QByteArray(head + row + row_with(0, "40"))
                                              << QStringList{"line 4", "column \"frequency_hz\"",
                                                             "increasing frequency", "got \"40\""};
        QTest::newRow("negative uncertainty")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10\n"
                          "frequency_hz,x_rel,x_phase_deg,y_rel,y_phase_deg,z_rel,z_phase_deg,"
                          "u_amp_ms2\n"
                          "80,0.01,35,0.004,-60,1.001,0.2,-1e-3\n")
            << QStringList{"line 3", "column \"u_amp_ms2\"", ">= 0", "got \"-1e-3\""};
    }

    void rejects_broken_files_naming_line_and_field() {
        QFETCH(QByteArray, text);
        QFETCH(QStringList, needles);
        const auto t = parse_plane_table(std::string_view(text.constData(), text.size()), source);
        QVERIFY2(!t.ok(), "a broken table was accepted");
        const QString message = QString::fromStdString(t.error().message);
        QVERIFY2(message.startsWith(source + QStringLiteral(": ")), qPrintable(message));
        for (const QString& needle : needles) {
            QVERIFY2(message.contains(needle),
                     qPrintable(QStringLiteral("'%1' not in: %2").arg(needle, message)));
        }
    }
};

QTEST_GUILESS_MAIN(TestPlaneTable)
#include "test_plane_table.moc"
