// Reference accelerometer tables (FORMATS.md §8, triaxcal-reference/1): the example, quoted
// values, exact round trips, log-frequency interpolation against an analytic case, refusal to
// extrapolate, the due date, and broken files whose errors name the file, line and field.
#include "near.hpp"

#include <triaxcal/rig/reference_table.hpp>

#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using triaxcal::rig::interpolate_reference;
using triaxcal::rig::parse_reference_table;
using triaxcal::rig::ReferencePoint;
using triaxcal::rig::ReferenceTable;

namespace {

const QString source = QStringLiteral("reference.csv");

ReferenceTable three_points() {
    ReferenceTable t;
    t.model = "8305";
    t.serial = "S1";
    t.calibrated = QDate(2026, 3, 1);
    t.due = QDate(2027, 3, 1);
    // Sensitivity a + b·log10(f) and U, k linear in log10(f) as well: log-linear interpolation
    // must reproduce them exactly between the points (phase: see the wrap test).
    for (double f : {10.0, 100.0, 1000.0}) {
        const double l = std::log10(f);
        t.points.push_back({f, 0.0100 + 0.0002 * l, -0.5 * l, 0.3 + 0.1 * l, 2.0 + 0.05 * l});
    }
    return t;
}

} // namespace

class TestReferenceTable : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void parses_the_example_of_the_format() {
        const auto t = parse_reference_table(
            "# triaxcal-reference/1 model=\"B&K 8305\" serial=123456 calibrated=2026-03-01 "
            "due=2027-03-01 lab=INRiM\n"
            "frequency_hz,sensitivity_v_per_ms2,phase_deg,U_rel_percent,k\n"
            "80,0.010021,-0.1,0.3,2\n"
            "160,0.010018,-0.2,0.35,2.1\n",
            source);
        QVERIFY2(t.ok(), t.ok() ? "" : t.error().message.c_str());
        QCOMPARE(t->model, std::string("B&K 8305"));
        QCOMPARE(t->serial, std::string("123456"));
        QCOMPARE(t->calibrated, QDate(2026, 3, 1));
        QCOMPARE(t->due, QDate(2027, 3, 1));
        QCOMPARE(t->other_keys.at("lab"), std::string("INRiM"));
        QCOMPARE(t->points.size(), std::size_t{2});
        QCOMPARE(t->points[0].frequency_hz, 80.0);
        QCOMPARE(t->points[0].sensitivity_v_per_ms2, 0.010021);
        QCOMPARE(t->points[0].phase_deg, -0.1);
        QCOMPARE(t->points[0].U_rel_percent, 0.3);
        QCOMPARE(t->points[0].k, 2.0);
        QCOMPARE(t->points[1].k, 2.1);
        TC_COMPARE_REL(t->points[1].u_rel(), 0.0035 / 2.1, 1e-15);
    }

    void columns_in_any_order() {
        const auto t = parse_reference_table(
            "# triaxcal-reference/1 due=2027-03-01 calibrated=2026-03-01 serial=1 model=m\n"
            "k,U_rel_percent,extra,phase_deg,sensitivity_v_per_ms2,frequency_hz\n"
            "2,0.5,x,-1,0.0099,1000\n",
            source);
        QVERIFY2(t.ok(), t.ok() ? "" : t.error().message.c_str());
        QCOMPARE(t->points[0].frequency_hz, 1000.0);
        QCOMPARE(t->points[0].sensitivity_v_per_ms2, 0.0099);
        QCOMPARE(t->points[0].phase_deg, -1.0);
        QCOMPARE(t->points[0].U_rel_percent, 0.5);
        QCOMPARE(t->points[0].k, 2.0);
    }

    void round_trip_is_exact() {
        ReferenceTable t = three_points();
        t.model = "Brüel & Kjær 8305 \"WH\"";
        t.other_keys = {{"lab", "INRiM"}, {"certificate", "no. 17/2026"}};
        t.points[1].sensitivity_v_per_ms2 = 1.0 / 97.0; // not exactly printable in decimal
        t.points[2].phase_deg = -0.0;
        const QString path = dir_.filePath(QStringLiteral("ref.csv"));
        const auto w = triaxcal::rig::write_reference_table(path, t);
        QVERIFY2(w.ok(), w.ok() ? "" : w.error().message.c_str());
        const auto r = triaxcal::rig::read_reference_table(path);
        QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
        QCOMPARE(r->model, t.model);
        QCOMPARE(r->serial, t.serial);
        QCOMPARE(r->calibrated, t.calibrated);
        QCOMPARE(r->due, t.due);
        QCOMPARE(r->other_keys, t.other_keys);
        QCOMPARE(r->points.size(), t.points.size());
        for (std::size_t i = 0; i < t.points.size(); ++i) {
            QCOMPARE(r->points[i].frequency_hz, t.points[i].frequency_hz);
            QCOMPARE(r->points[i].sensitivity_v_per_ms2, t.points[i].sensitivity_v_per_ms2);
            QCOMPARE(r->points[i].phase_deg, t.points[i].phase_deg);
            QCOMPARE(r->points[i].U_rel_percent, t.points[i].U_rel_percent);
            QCOMPARE(r->points[i].k, t.points[i].k);
        }
        // And the text itself is a fixed point.
        const auto once = triaxcal::rig::format_reference_table(*r);
        const auto twice = triaxcal::rig::format_reference_table(t);
        QVERIFY(once.ok() && twice.ok());
        QCOMPARE(*once, *twice);
    }

    void interpolates_linearly_in_log_frequency() {
        const ReferenceTable t = three_points();
        for (double f : {10.0, 12.5, 31.6, 80.0, 100.0, 450.0, 999.0, 1000.0}) {
            const auto p = interpolate_reference(t, f, source);
            QVERIFY2(p.ok(), p.ok() ? "" : p.error().message.c_str());
            const double l = std::log10(f);
            QCOMPARE(p->frequency_hz, f);
            TC_COMPARE_ABS(p->sensitivity_v_per_ms2, 0.0100 + 0.0002 * l, 1e-15);
            TC_COMPARE_ABS(p->phase_deg, -0.5 * l, 1e-13);
            TC_COMPARE_ABS(p->U_rel_percent, 0.3 + 0.1 * l, 1e-14);
            TC_COMPARE_ABS(p->k, 2.0 + 0.05 * l, 1e-14);
        }
        // At a tabulated frequency, or within 1e-9 of it (a frequency computed as 2·50), the row
        // itself, exactly.
        for (double f : {100.0, 100.0 * (1 + 5e-10), 100.0 * (1 - 5e-10)}) {
            const auto exact = interpolate_reference(t, f);
            QVERIFY(exact.ok());
            QCOMPARE(exact->frequency_hz, f);
            QCOMPARE(exact->sensitivity_v_per_ms2, t.points[1].sensitivity_v_per_ms2);
            QCOMPARE(exact->phase_deg, t.points[1].phase_deg);
        }
    }

    void phase_is_interpolated_the_short_way_round() {
        ReferenceTable t = three_points();
        t.points = {{100, 0.01, 179.0, 0.3, 2}, {400, 0.01, -179.0, 0.3, 2}};
        const auto mid = interpolate_reference(t, 200.0); // the log-midpoint
        QVERIFY(mid.ok());
        TC_COMPARE_ABS(std::abs(mid->phase_deg), 180.0, 1e-12);
    }

    void refuses_to_extrapolate_naming_the_table_and_range() {
        const ReferenceTable t = three_points();
        for (double f : {9.99, 1000.1, 0.0, -5.0, std::nan("")}) {
            const auto p = interpolate_reference(t, f, source);
            QVERIFY(!p.ok());
            const QString message = QString::fromStdString(p.error().message);
            QVERIFY2(message.startsWith(source), qPrintable(message));
            if (f > 0) {
                QVERIFY2(message.contains(QStringLiteral("from 10 Hz to 1000 Hz")),
                         qPrintable(message));
                QVERIFY2(message.contains(QStringLiteral("not extrapolated")), qPrintable(message));
            }
        }
        // Without a source, the model and serial name it.
        const auto unnamed = interpolate_reference(t, 5.0);
        QVERIFY(!unnamed.ok());
        QVERIFY2(unnamed.error().message.find("8305 S1") != std::string::npos,
                 unnamed.error().message.c_str());
    }

    void is_due_from_the_due_date_on() {
        const ReferenceTable t = three_points();
        QVERIFY(!triaxcal::rig::is_due(t, QDate(2026, 3, 1)));
        QVERIFY(!triaxcal::rig::is_due(t, QDate(2027, 2, 28)));
        QVERIFY(triaxcal::rig::is_due(t, QDate(2027, 3, 1)));
        QVERIFY(triaxcal::rig::is_due(t, QDate(2030, 1, 1)));
        QVERIFY(triaxcal::rig::is_due(t, QDate()));
    }

    void writer_refuses_what_the_reader_refuses() {
        auto refused = [](const ReferenceTable& bad) {
            return !triaxcal::rig::format_reference_table(bad).ok();
        };
        ReferenceTable t = three_points();
        QVERIFY(!refused(t));
        ReferenceTable a = t;
        a.due = QDate(2025, 1, 1);
        QVERIFY(refused(a));
        ReferenceTable b = t;
        b.points[1].sensitivity_v_per_ms2 = 0;
        QVERIFY(refused(b));
        ReferenceTable c = t;
        c.points[1].k = 0;
        QVERIFY(refused(c));
        ReferenceTable d = t;
        std::swap(d.points[0], d.points[1]);
        QVERIFY(refused(d));
        ReferenceTable e = t;
        e.serial.clear();
        QVERIFY(refused(e));
        ReferenceTable f = t;
        f.other_keys = {{"due", "2030-01-01"}};
        QVERIFY(refused(f));
    }

    void rejects_broken_files_naming_line_and_field_data() {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QStringList>("needles");
        const QByteArray cols = "frequency_hz,sensitivity_v_per_ms2,phase_deg,U_rel_percent,k\n";
        auto head = [&](const char* keys) {
            return QByteArray("# triaxcal-reference/1 ") + keys + "\n" + cols;
        };
        const char* good = "model=8305 serial=1 calibrated=2026-03-01 due=2027-03-01";
        const QByteArray row = "80,0.010021,-0.1,0.3,2\n";
        QTest::newRow("plane table instead")
            << QByteArray("# triaxcal-plane/1 plane=P35 tilt_deg=35 a_ref_rms=10\n" + cols + row)
            << QStringList{"line 1", "triaxcal-reference/1", "got \"triaxcal-plane/1\""};
        QTest::newRow("missing model")
            << QByteArray(head("serial=1 calibrated=2026-03-01 due=2027-03-01") + row)
            << QStringList{"line 1", "required key \"model\""};
        QTest::newRow("empty serial")
            << QByteArray(head("model=8305 serial=\"\" calibrated=2026-03-01 due=2027-03-01") + row)
            << QStringList{"line 1", "key \"serial\"", "an empty value"};
        QTest::newRow("missing due")
            << QByteArray(head("model=8305 serial=1 calibrated=2026-03-01") + row)
            << QStringList{"line 1", "required key \"due\""};
        QTest::newRow("bad calibrated")
            << QByteArray(head("model=8305 serial=1 calibrated=2026-13-01 due=2027-03-01") + row)
            << QStringList{"line 1", "key \"calibrated\"", "YYYY-MM-DD", "got \"2026-13-01\""};
        QTest::newRow("due before calibrated")
            << QByteArray(head("model=8305 serial=1 calibrated=2026-03-01 due=2026-02-28") + row)
            << QStringList{"line 1", "key \"due\"", "on or after calibrated=2026-03-01",
                           "got \"2026-02-28\""};
        QTest::newRow("missing column k")
            << QByteArray(QByteArray("# triaxcal-reference/1 ") + good +
                          "\nfrequency_hz,sensitivity_v_per_ms2,phase_deg,U_rel_percent\n"
                          "80,0.01,0,0.3\n")
            << QStringList{"line 2", "no column \"k\""};
        QTest::newRow("zero sensitivity")
            << QByteArray(head(good) + "80,0,-0.1,0.3,2\n")
            << QStringList{"line 3", "column \"sensitivity_v_per_ms2\"", "> 0", "got \"0\""};
        QTest::newRow("negative sensitivity")
            << QByteArray(head(good) + "80,-0.01,-0.1,0.3,2\n")
            << QStringList{"line 3", "column \"sensitivity_v_per_ms2\"", "got \"-0.01\""};
        QTest::newRow("zero k") << QByteArray(head(good) + "80,0.01,-0.1,0.3,0\n")
                                << QStringList{"line 3", "column \"k\"", "> 0", "got \"0\""};
        QTest::newRow("negative U")
            << QByteArray(head(good) + "80,0.01,-0.1,-0.3,2\n")
            << QStringList{"line 3", "column \"U_rel_percent\"", ">= 0", "got \"-0.3\""};
        QTest::newRow("phase text") << QByteArray(head(good) + "80,0.01,lag,0.3,2\n")
                                    << QStringList{"line 3", "column \"phase_deg\"", "got \"lag\""};
        QTest::newRow("repeated frequency")
            << QByteArray(head(good) + row + row)
            << QStringList{"line 4", "column \"frequency_hz\"", "above 80 Hz of line 3"};
        QTest::newRow("wrong field count") << QByteArray(head(good) + "80,0.01,0,0.3\n")
                                           << QStringList{"line 3", "4 fields", "expected 5"};
        QTest::newRow("no rows") << QByteArray(head(good)) << QStringList{"no rows"};
    }

    void rejects_broken_files_naming_line_and_field() {
        QFETCH(QByteArray, text);
        QFETCH(QStringList, needles);
        const auto t =
            parse_reference_table(std::string_view(text.constData(), text.size()), source);
        QVERIFY2(!t.ok(), "a broken table was accepted");
        const QString message = QString::fromStdString(t.error().message);
        QVERIFY2(message.startsWith(source + QStringLiteral(": ")), qPrintable(message));
        for (const QString& needle : needles) {
            QVERIFY2(message.contains(needle),
                     qPrintable(QStringLiteral("'%1' not in: %2").arg(needle, message)));
        }
    }
};

QTEST_GUILESS_MAIN(TestReferenceTable)
#include "test_reference_table.moc"
