// MEMS raw files (FORMATS.md §4): little-endian decoding checked against hand-assembled bytes
// (negative values, the extremes), the remainder error, the int16 range error of the writer,
// and round trips through files in both formats.
#include <triaxcal/rig/mems_raw.hpp>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cstdint>
#include <limits>
#include <random>

using triaxcal::rig::MemsSampleFormat;
using triaxcal::rig::parse_mems_raw;

Q_DECLARE_METATYPE(MemsSampleFormat)

class TestMemsRaw : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void format_names() {
        QCOMPARE(triaxcal::rig::parse_mems_sample_format("int16le"), MemsSampleFormat::int16le);
        QCOMPARE(triaxcal::rig::parse_mems_sample_format("int32le"), MemsSampleFormat::int32le);
        for (const char* bad : {"int8", "INT16LE", "int16be", "", "int16le "}) {
            QVERIFY2(!triaxcal::rig::parse_mems_sample_format(bad), bad);
        }
        QCOMPARE(std::string(to_string(MemsSampleFormat::int32le)), std::string("int32le"));
        QCOMPARE(triaxcal::rig::sample_size(MemsSampleFormat::int16le), std::size_t{2});
        QCOMPARE(triaxcal::rig::sample_size(MemsSampleFormat::int32le), std::size_t{4});
    }

    void decodes_int16le_including_negative_values() {
        // Two samples x, y, z: 1, -1, 256 / -32768, 32767, -2, low byte first.
        const QByteArray bytes("\x01\x00\xFF\xFF\x00\x01"
                               "\x00\x80\xFF\x7F\xFE\xFF",
                               12);
        const auto d = parse_mems_raw(bytes, MemsSampleFormat::int16le, QStringLiteral("a.bin"));
        QVERIFY2(d.ok(), d.ok() ? "" : d.error().message.c_str());
        QCOMPARE(d->sample_count(), std::size_t{2});
        const std::vector<std::int32_t> expected = {1, -1, 256, -32768, 32767, -2};
        QCOMPARE(d->samples, expected);
    }

    void decodes_int32le_including_the_extremes() {
        const QByteArray bytes("\x00\x00\x00\x80"  // INT32_MIN
                               "\xFF\xFF\xFF\x7F"  // INT32_MAX
                               "\x78\x56\x34\x12", // 0x12345678
                               12);
        const auto d = parse_mems_raw(bytes, MemsSampleFormat::int32le, QStringLiteral("a.bin"));
        QVERIFY(d.ok());
        const std::vector<std::int32_t> expected = {std::numeric_limits<std::int32_t>::min(),
                                                    std::numeric_limits<std::int32_t>::max(),
                                                    0x12345678};
        QCOMPARE(d->samples, expected);
    }

    void an_empty_file_has_no_samples() {
        const auto d =
            parse_mems_raw(QByteArrayView(), MemsSampleFormat::int16le, QStringLiteral("a.bin"));
        QVERIFY(d.ok());
        QCOMPARE(d->sample_count(), std::size_t{0});
    }

    void a_remainder_is_an_error_naming_the_file_data() {
        QTest::addColumn<MemsSampleFormat>("format");
        QTest::addColumn<int>("bytes");
        QTest::addColumn<QString>("needle");
        QTest::newRow("int16 one byte") << MemsSampleFormat::int16le << 1 << "6 bytes each";
        QTest::newRow("int16 seven bytes") << MemsSampleFormat::int16le << 7 << "7 bytes";
        QTest::newRow("int16 two samples and a value") << MemsSampleFormat::int16le << 14 << "14";
        QTest::newRow("int32 six bytes") << MemsSampleFormat::int32le << 6 << "12 bytes each";
        QTest::newRow("int32 thirteen bytes") << MemsSampleFormat::int32le << 13 << "13 bytes";
    }

    void a_remainder_is_an_error_naming_the_file() {
        QFETCH(MemsSampleFormat, format);
        QFETCH(int, bytes);
        QFETCH(QString, needle);
        const QString source = QStringLiteral("data/P35_r0_80.bin");
        const auto d = parse_mems_raw(QByteArray(bytes, '\x01'), format, source);
        QVERIFY(!d.ok());
        const QString message = QString::fromStdString(d.error().message);
        QVERIFY2(message.startsWith(source + QStringLiteral(": ")), qPrintable(message));
        QVERIFY2(message.contains(needle), qPrintable(message));
        QVERIFY2(message.contains(QLatin1String(to_string(format))), qPrintable(message));
    }

    void int16_writer_refuses_values_out_of_range_naming_sample_and_axis() {
        std::vector<std::int32_t> ok = {-32768, 32767, 0};
        QVERIFY(triaxcal::rig::encode_mems_raw(ok, MemsSampleFormat::int16le).ok());
        const std::vector<std::int32_t> high = {0, 0, 0, 1, 32768, 2};
        const auto h = triaxcal::rig::encode_mems_raw(high, MemsSampleFormat::int16le);
        QVERIFY(!h.ok());
        QVERIFY2(h.error().message.find("32768 of sample 1 (y)") != std::string::npos,
                 h.error().message.c_str());
        QVERIFY(h.error().message.find("int32le") != std::string::npos);
        const std::vector<std::int32_t> low = {0, 0, -32769};
        const auto l = triaxcal::rig::encode_mems_raw(low, MemsSampleFormat::int16le);
        QVERIFY(!l.ok());
        QVERIFY2(l.error().message.find("-32769 of sample 0 (z)") != std::string::npos,
                 l.error().message.c_str());
        // int32le takes them all.
        QVERIFY(triaxcal::rig::encode_mems_raw(high, MemsSampleFormat::int32le).ok());

        const QString path = dir_.filePath(QStringLiteral("refused.bin"));
        const auto w = triaxcal::rig::write_mems_raw(path, high, MemsSampleFormat::int16le);
        QVERIFY(!w.ok());
        QVERIFY2(w.error().message.find(path.toStdString()) != std::string::npos,
                 w.error().message.c_str());
        QVERIFY2(!QFile::exists(path), "a refused write left a file behind");
    }

    void writer_refuses_partial_samples() {
        const QString path = dir_.filePath(QStringLiteral("partial.bin"));
        const auto w = triaxcal::rig::write_mems_raw(path, {1, 2, 3, 4}, MemsSampleFormat::int32le);
        QVERIFY(!w.ok());
        QVERIFY2(w.error().message.find("4 values") != std::string::npos,
                 w.error().message.c_str());
        QVERIFY(w.error().message.find(path.toStdString()) != std::string::npos);
    }

    void round_trip_through_files_data() {
        QTest::addColumn<MemsSampleFormat>("format");
        QTest::newRow("int16le") << MemsSampleFormat::int16le;
        QTest::newRow("int32le") << MemsSampleFormat::int32le;
    }

    void round_trip_through_files() {
        QFETCH(MemsSampleFormat, format);
        const bool narrow = format == MemsSampleFormat::int16le;
        std::mt19937 rng(7);
        std::uniform_int_distribution<std::int32_t> value(
            narrow ? -32768 : std::numeric_limits<std::int32_t>::min(),
            narrow ? 32767 : std::numeric_limits<std::int32_t>::max());
        std::vector<std::int32_t> samples(3 * 1001);
        for (auto& s : samples) {
            s = value(rng);
        }
        const QString path = dir_.filePath(QStringLiteral("rt.bin"));
        const auto w = triaxcal::rig::write_mems_raw(path, samples, format);
        QVERIFY2(w.ok(), w.ok() ? "" : w.error().message.c_str());
        QCOMPARE(QFileInfo(path).size(),
                 qint64(samples.size() * triaxcal::rig::sample_size(format)));
        const auto r = triaxcal::rig::read_mems_raw(path, format);
        QVERIFY2(r.ok(), r.ok() ? "" : r.error().message.c_str());
        QCOMPARE(r->samples, samples);
    }

    void reading_a_missing_file_or_a_directory_names_it() {
        const QString missing = dir_.filePath(QStringLiteral("none.bin"));
        const auto m = triaxcal::rig::read_mems_raw(missing, MemsSampleFormat::int16le);
        QVERIFY(!m.ok());
        QVERIFY2(m.error().message.find(missing.toStdString() + ": no such file") == 0,
                 m.error().message.c_str());
        const auto d = triaxcal::rig::read_mems_raw(dir_.path(), MemsSampleFormat::int16le);
        QVERIFY(!d.ok());
        QVERIFY2(d.error().message.find("directory") != std::string::npos,
                 d.error().message.c_str());
    }
};

QTEST_GUILESS_MAIN(TestMemsRaw)
#include "test_mems_raw.moc"
