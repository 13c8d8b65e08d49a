// Signal-file readers (FORMATS.md §3): WAV float and integer PCM through libsndfile, CSV with a
// time column, and errors that name the file, line and column.
#include <triaxcal/rig/signal_file.hpp>

#include "near.hpp"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <sndfile.h>

#include <cmath>
#include <numbers>

using triaxcal::rig::read_signal_file;
using triaxcal::rig::SignalReadOptions;

class TestSignalFile : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

    QString write_text(const QString& name, const QByteArray& text) {
        const QString path = dir_.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly)) {
            qFatal("cannot write %s", qPrintable(path));
        }
        f.write(text);
        return path;
    }

    // A 16-bit PCM WAV written with libsndfile directly, independent of the code under test.
    QString write_pcm16(const QString& name, const std::vector<short>& samples, int rate) {
        const QString path = dir_.filePath(name);
        SF_INFO info{};
        info.samplerate = rate;
        info.channels = 1;
        info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
        SNDFILE* f = sf_open(QFile::encodeName(path).constData(), SFM_WRITE, &info);
        if (f == nullptr) {
            qFatal("cannot write %s", qPrintable(path));
        }
        sf_write_short(f, samples.data(), static_cast<sf_count_t>(samples.size()));
        sf_close(f);
        return path;
    }

private slots:
    void float_wav_round_trip_keeps_volts_exactly() {
        const double fs = 50000;
        std::vector<std::vector<double>> ch(2, std::vector<double>(1000));
        for (std::size_t n = 0; n < 1000; ++n) {
            ch[0][n] = 0.1234567890123 * std::sin(2 * std::numbers::pi * 80 * n / fs);
            ch[1][n] = -3.0e-3 * static_cast<double>(n);
        }
        const QString path = dir_.filePath(QStringLiteral("two.wav"));
        QVERIFY(triaxcal::rig::write_wav_file(path, fs, ch).ok());
        const auto data = read_signal_file(path);
        QVERIFY2(data.ok(), data.ok() ? "" : data.error().message.c_str());
        QCOMPARE(data->sample_rate_hz, fs);
        QCOMPARE(data->channels.size(), std::size_t{2});
        QVERIFY(data->in_volts);
        for (std::size_t n = 0; n < 1000; ++n) {
            QCOMPARE(data->channels[0][n], ch[0][n]);
            QCOMPARE(data->channels[1][n], ch[1][n]);
        }
    }

    void integer_pcm_is_scaled_by_volts_full_scale() {
        const QString path = write_pcm16(QStringLiteral("pcm.wav"), {16384, -32768, 0, 8192}, 8000);
        SignalReadOptions options;
        options.volts_full_scale = 10.0;
        const auto scaled = read_signal_file(path, options);
        QVERIFY(scaled.ok());
        QVERIFY(scaled->in_volts);
        TC_COMPARE_ABS(scaled->channels[0][0], 5.0, 1e-12);
        TC_COMPARE_ABS(scaled->channels[0][1], -10.0, 1e-12);
        TC_COMPARE_ABS(scaled->channels[0][3], 2.5, 1e-12);
        const auto unscaled = read_signal_file(path);
        QVERIFY(unscaled.ok());
        QVERIFY(!unscaled->in_volts);
        TC_COMPARE_ABS(unscaled->channels[0][0], 0.5, 1e-12);
    }

    void csv_gives_channels_and_rate_from_the_time_column() {
        QByteArray text = "# comment line\ntime_s,ref_v,ldv_v\n";
        for (int n = 0; n < 200; ++n) {
            // Times printed with 6 decimals only: rounding must not disturb the rate.
            text += QByteArray::number(n / 3000.0, 'f', 6) + ',' + QByteArray::number(n) + ',' +
                    QByteArray::number(-n * 0.5) + '\n';
        }
        const auto data = read_signal_file(write_text(QStringLiteral("ok.csv"), text));
        QVERIFY2(data.ok(), data.ok() ? "" : data.error().message.c_str());
        TC_COMPARE_REL(data->sample_rate_hz, 3000.0, 1e-6);
        QCOMPARE(data->channels.size(), std::size_t{2});
        QCOMPARE(data->channel_names[1], QStringLiteral("ldv_v"));
        QCOMPARE(data->channels[1][10], -5.0);
    }

    void bad_files_are_named_with_line_and_field_data() {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no header") << QByteArray("0,1\n0.1,2\n") << "line 1: expected a header";
        QTest::newRow("one column") << QByteArray("t\n0\n") << "line 1: the header names 1";
        QTest::newRow("short row") << QByteArray("t,a\n0,1\n0.1\n") << "line 3 has 1 fields";
        QTest::newRow("not a number")
            << QByteArray("t,a\n0,1\n0.1,x1\n") << "line 3, column 2 (a): 'x1' is not a number";
        QTest::newRow("time goes back")
            << QByteArray("t,a\n0,1\n0.1,1\n0.05,1\n") << "line 4, column 1 (t): time 0.05";
        QTest::newRow("missing sample")
            << QByteArray("t,a\n0,1\n1,1\n2,1\n3,1\n5,1\n6,1\n7,1\n") << "off the uniform grid";
        QTest::newRow("empty") << QByteArray("\n\n") << "is empty";
        QTest::newRow("one sample") << QByteArray("t,a\n0,1\n") << "holds 1 sample";
    }
    void bad_files_are_named_with_line_and_field() {
        QFETCH(QByteArray, text);
        QFETCH(QString, expected);
        const QString path = write_text(QStringLiteral("bad.csv"), text);
        const auto data = read_signal_file(path);
        QVERIFY(!data.ok());
        const QString message = QString::fromStdString(data.error().message);
        QVERIFY2(message.startsWith(path), qPrintable(message));
        QVERIFY2(message.contains(expected), qPrintable(message));
    }

    void missing_and_unreadable_files_are_errors() {
        const auto missing = read_signal_file(dir_.filePath(QStringLiteral("nope.wav")));
        QVERIFY(!missing.ok());
        QVERIFY(QString::fromStdString(missing.error().message).contains(QStringLiteral("no such file")));
        const auto garbage = read_signal_file(write_text(QStringLiteral("junk.wav"), "not audio"));
        QVERIFY(!garbage.ok());
        QVERIFY(QString::fromStdString(garbage.error().message).contains(QStringLiteral("not a readable sound file")));
    }
};

QTEST_GUILESS_MAIN(TestSignalFile)
#include "test_signal_file.moc"
