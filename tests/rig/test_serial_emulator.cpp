// The serial path end to end, in real time: socat makes a pseudo-terminal pair, the board
// emulator program (triaxcal-txb-emulator, the simulated rig's MEMS as its signal) serves TXB/1
// on one end, and SerialMemsBoard over QSerialPort, or `triaxcal-cli mems record`, records on
// the other. The reference is what the emulator says it sent: the samples of every frame it
// sent intact (--sent, a raw file) and its counts (--log). A SIGINT or SIGTERM sent to the CLI
// mid-record must leave the samples received so far in the file, and say so.
//
// No sleeps: the test waits on the processes' output lines and on the recording thread, each
// with a timeout.
#include <triaxcal/rig/mems_raw.hpp>
#include <triaxcal/rig/serial_mems_board.hpp>

#include <QDeadlineTimer>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <atomic>
#include <csignal>
#include <memory>
#include <optional>
#include <sys/types.h>

using namespace triaxcal;
using namespace triaxcal::rig;

namespace {

/// Reads a process's output (one channel) line by line and waits for a line with a prefix.
class Lines {
public:
    Lines(QProcess& process, QProcess::ProcessChannel channel)
        : process_(process), channel_(channel) {}

    /// The first line (from the start of the output) containing `text`, waiting up to `ms`.
    std::optional<QString> wait_for(const QString& text, int ms) {
        QDeadlineTimer deadline(ms);
        while (true) {
            pull();
            for (const QString& line : lines_) {
                if (line.contains(text)) {
                    return line;
                }
            }
            if (deadline.hasExpired() || process_.state() == QProcess::NotRunning) {
                pull();
                for (const QString& line : lines_) {
                    if (line.contains(text)) {
                        return line;
                    }
                }
                return std::nullopt;
            }
            process_.setReadChannel(channel_);
            process_.waitForReadyRead(
                static_cast<int>(std::max<qint64>(1, deadline.remainingTime())));
        }
    }
    QString all() {
        pull();
        return lines_.join(QLatin1Char('\n'));
    }

private:
    void pull() {
        process_.setReadChannel(channel_);
        buffer_ += channel_ == QProcess::StandardOutput ? process_.readAllStandardOutput()
                                                        : process_.readAllStandardError();
        qsizetype nl = 0;
        while ((nl = buffer_.indexOf('\n')) >= 0) {
            lines_ << QString::fromUtf8(buffer_.left(nl));
            buffer_.remove(0, nl + 1);
        }
    }

    QProcess& process_;
    QProcess::ProcessChannel channel_;
    QByteArray buffer_;
    QStringList lines_;
};

void stop_process(QProcess& p) {
    if (p.state() != QProcess::NotRunning) {
        p.kill();
        p.waitForFinished(5000);
    }
}

/// A socat pty pair with the emulator on its first end.
struct PtyBench {
    QProcess socat;
    QProcess emulator;
    Lines socat_log{socat, QProcess::StandardError};
    Lines emulator_out{emulator, QProcess::StandardOutput};
    QString board_end; ///< the emulator's end
    QString host_end;  ///< the end to record from
    QString log_path;
    QString sent_path;

    ~PtyBench() {
        stop_process(emulator);
        stop_process(socat);
    }

    /// Starts both; an empty string on success, else what failed.
    QString start(const QTemporaryDir& dir, const QStringList& emulator_args) {
        socat.start(QStringLiteral("socat"),
                    {QStringLiteral("-d"), QStringLiteral("-d"), QStringLiteral("pty,raw,echo=0"),
                     QStringLiteral("pty,raw,echo=0")});
        if (!socat.waitForStarted(10000)) {
            return QStringLiteral("cannot start socat: ") + socat.errorString();
        }
        if (!socat_log.wait_for(QStringLiteral("starting data transfer loop"), 10000)) {
            return QStringLiteral("socat did not set up the pty pair: ") + socat_log.all();
        }
        static const QRegularExpression pty(QStringLiteral("PTY is (\\S+)"));
        QStringList ends;
        for (const QString& line : socat_log.all().split(QLatin1Char('\n'))) {
            if (const auto m = pty.match(line); m.hasMatch()) {
                ends << m.captured(1);
            }
        }
        if (ends.size() != 2) {
            return QStringLiteral("expected two pty names from socat: ") + socat_log.all();
        }
        board_end = ends[0];
        host_end = ends[1];
        log_path = dir.filePath(QStringLiteral("emulator-%1.json").arg(board_end.section('/', -1)));
        sent_path = dir.filePath(QStringLiteral("sent-%1.bin").arg(board_end.section('/', -1)));
        QStringList args{QStringLiteral("--port"), board_end, QStringLiteral("--log"), log_path,
                         QStringLiteral("--sent"), sent_path};
        args += emulator_args;
        emulator.start(QStringLiteral(TRIAXCAL_TXB_EMULATOR), args);
        if (!emulator.waitForStarted(10000) ||
            !emulator_out.wait_for(QStringLiteral("ready"), 20000)) {
            return QStringLiteral("the emulator did not start: ") +
                   QString::fromUtf8(emulator.readAllStandardError());
        }
        return {};
    }

    QJsonObject log() const {
        QFile f(log_path);
        if (!f.open(QIODevice::ReadOnly)) {
            return {};
        }
        return QJsonDocument::fromJson(f.readAll()).object();
    }

    std::vector<std::int32_t> sent() const {
        const auto data = read_mems_raw(sent_path, MemsSampleFormat::int16le);
        return data ? data->samples : std::vector<std::int32_t>{};
    }
};

/// A record on its own QThread (QSerialPort needs a Qt thread), the board made and destroyed
/// there.
struct Recording {
    std::unique_ptr<QThread> thread;
    std::optional<Result<MemsRecord>> result;
    std::stop_source stop;
    std::atomic<bool> done{false};

    void start(const QString& port, double seconds) {
        thread.reset(QThread::create([this, port, seconds] {
            SerialBoardSettings s;
            s.port = port.toStdString();
            auto board = make_serial_mems_board(s);
            result.emplace(board->record(seconds, stop.get_token()));
            board.reset();
            done = true;
        }));
        thread->start();
    }
    ~Recording() {
        if (thread) {
            stop.request_stop();
            thread->wait();
        }
    }
};

double number(const QJsonObject& o, const char* key) {
    return o.value(QLatin1String(key)).toDouble(-1);
}

} // namespace

class TestSerialEmulator : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    void clean_record_matches_what_was_sent() {
        PtyBench bench;
        const QString started = bench.start(dir_, {QStringLiteral("--seed"), QStringLiteral("7")});
        QVERIFY2(started.isEmpty(), qPrintable(started));
        Recording rec;
        rec.start(bench.host_end, 10.0);
        QTRY_VERIFY_WITH_TIMEOUT(rec.done, 40000);
        QVERIFY(rec.result && rec.result->ok());
        const MemsRecord& r = rec.result->value();
        QVERIFY2(r.complete(), r.fault ? r.fault->message.c_str() : "gaps");
        QVERIFY(bench.emulator_out.wait_for(QStringLiteral("stop"), 10000));
        const std::vector<std::int32_t> sent = bench.sent();
        QVERIFY(r.sample_count() >= 66600);
        QCOMPARE(r.samples.size(), sent.size());
        QVERIFY(r.samples == sent); // sample for sample
        const QJsonObject log = bench.log();
        QCOMPARE(static_cast<double>(r.frames.size()), number(log, "frames_intact"));
        QCOMPARE(number(log, "frames_generated"), number(log, "frames_intact"));
        QCOMPARE(r.crc_errors, std::size_t{0});
        QCOMPARE(r.resyncs, std::size_t{0});
        QCOMPARE(r.settings.odr_hz, number(log, "odr_hz"));
        QCOMPARE(r.settings.lsb_per_g, number(log, "lsb_per_g"));
        QCOMPARE(QString::fromStdString(r.identity.vendor), QStringLiteral("TriaxCal"));
    }

    void faults_are_counted_exactly_by_the_cli() {
        PtyBench bench;
        // 3 s at 6660 Hz nominal: about 620 frames of 32. The first seq is 65400, so the seq
        // wraps at frame 136, inside the first gap (135-137). Garbage is never right after a
        // corrupted frame, so each insertion is one resync.
        const QString started =
            bench.start(dir_, {QStringLiteral("--first-seq"), QStringLiteral("65400"),
                               QStringLiteral("--drop"), QStringLiteral("135,136,400"),
                               QStringLiteral("--corrupt"), QStringLiteral("137,250,251,500"),
                               QStringLiteral("--garbage"), QStringLiteral("20,300,301"),
                               QStringLiteral("--garbage-bytes"), QStringLiteral("41")});
        QVERIFY2(started.isEmpty(), qPrintable(started));
        const QString out = dir_.filePath(QStringLiteral("faults.bin"));
        QProcess cli;
        cli.start(QStringLiteral(TRIAXCAL_CLI),
                  {QStringLiteral("--json"), QStringLiteral("mems"), QStringLiteral("record"),
                   QStringLiteral("--port"), bench.host_end, QStringLiteral("--seconds"),
                   QStringLiteral("3"), QStringLiteral("--out"), out});
        QVERIFY(cli.waitForFinished(30000));
        const QByteArray stdout_bytes = cli.readAllStandardOutput();
        const QString stderr_text = QString::fromUtf8(cli.readAllStandardError());
        QCOMPARE(cli.exitCode(), 1); // gaps: not whole
        QVERIFY2(stderr_text.contains(QStringLiteral("4 gap(s), 224 missing samples")),
                 qPrintable(stderr_text));
        const QJsonObject j = QJsonDocument::fromJson(stdout_bytes).object();
        // By hand from the lists: lost runs {135,136,137} {250,251} {400} {500}.
        QCOMPARE(number(j, "gaps"), 4.0);
        QCOMPARE(number(j, "missing_samples"), 7.0 * 32);
        QCOMPARE(number(j, "crc_errors"), 4.0);
        QCOMPARE(number(j, "resyncs"), 3.0);
        QVERIFY(bench.emulator_out.wait_for(QStringLiteral("stop"), 10000));
        const QJsonObject log = bench.log();
        QCOMPARE(number(j, "frames"), number(log, "frames_intact"));
        QCOMPARE(number(j, "samples"), number(log, "samples_intact"));
        QCOMPARE(number(log, "garbage_insertions"), 3.0);
        QCOMPARE(number(j, "odr_hz"), number(log, "odr_hz"));
        QCOMPARE(number(j, "lsb_per_g"), number(log, "lsb_per_g"));
        const auto written = read_mems_raw(out, MemsSampleFormat::int16le);
        QVERIFY(written.ok());
        QVERIFY(written->samples == bench.sent());
    }

    void killed_emulator_is_a_clear_error_within_2_s() {
        PtyBench bench;
        const QString started = bench.start(dir_, {});
        QVERIFY2(started.isEmpty(), qPrintable(started));
        Recording rec;
        rec.start(bench.host_end, 10.0);
        QVERIFY(bench.emulator_out.wait_for(QStringLiteral("streaming 2 s"), 20000));
        bench.emulator.kill();
        QElapsedTimer since_kill;
        since_kill.start();
        QTRY_VERIFY_WITH_TIMEOUT(rec.done, 2000);
        qInfo("record returned %lld ms after the emulator was killed", since_kill.elapsed());
        QVERIFY(rec.result && rec.result->ok());
        const MemsRecord& r = rec.result->value();
        QVERIFY(r.fault.has_value());
        const QString message = QString::fromStdString(r.fault->message);
        QVERIFY2(message.contains(bench.host_end) && message.contains(QStringLiteral("no frame")) &&
                     message.contains(QStringLiteral("are kept")),
                 qPrintable(message));
        // Everything received is intact: the first samples the emulator sent, in order.
        const std::vector<std::int32_t> sent = bench.sent();
        QVERIFY(r.sample_count() >= 2 * 6000);
        QVERIFY(r.samples.size() <= sent.size());
        QVERIFY(std::equal(r.samples.begin(), r.samples.end(), sent.begin()));
        QVERIFY(r.gaps.empty());
    }

    void vanished_port_is_a_clear_error_within_2_s() {
        PtyBench bench;
        const QString started = bench.start(dir_, {});
        QVERIFY2(started.isEmpty(), qPrintable(started));
        Recording rec;
        rec.start(bench.host_end, 10.0);
        QVERIFY(bench.emulator_out.wait_for(QStringLiteral("streaming 1 s"), 20000));
        bench.socat.kill(); // both ptys disappear, as a USB port does when unplugged
        QTRY_VERIFY_WITH_TIMEOUT(rec.done, 2000);
        QVERIFY(rec.result && rec.result->ok());
        const MemsRecord& r = rec.result->value();
        QVERIFY(r.fault.has_value());
        QVERIFY2(QString::fromStdString(r.fault->message)
                     .contains(QStringLiteral("the port disappeared")),
                 r.fault->message.c_str());
        const std::vector<std::int32_t> sent = bench.sent();
        QVERIFY(r.sample_count() >= 6000);
        QVERIFY(r.samples.size() <= sent.size());
        QVERIFY(std::equal(r.samples.begin(), r.samples.end(), sent.begin()));
    }

    void stalled_board_trips_the_watchdog() {
        PtyBench bench;
        const QString started =
            bench.start(dir_, {QStringLiteral("--stall-at"), QStringLiteral("1.5")});
        QVERIFY2(started.isEmpty(), qPrintable(started));
        Recording rec;
        rec.start(bench.host_end, 10.0);
        QVERIFY(bench.emulator_out.wait_for(QStringLiteral("stall"), 20000));
        QTRY_VERIFY_WITH_TIMEOUT(rec.done, 5000);
        QVERIFY(rec.result && rec.result->ok());
        const MemsRecord& r = rec.result->value();
        QVERIFY(r.fault.has_value());
        QVERIFY2(QString::fromStdString(r.fault->message).contains(QStringLiteral("no frame for")),
                 r.fault->message.c_str());
        QVERIFY(r.samples == bench.sent()); // all that was sent before the stall
        QVERIFY(r.sample_count() > 9000);
        QVERIFY(bench.log().value(QStringLiteral("stalled")).toBool());
    }

    void cli_text_output_and_usage_errors() {
        PtyBench bench;
        const QString started =
            bench.start(dir_, {QStringLiteral("--signal"), QStringLiteral("sine")});
        QVERIFY2(started.isEmpty(), qPrintable(started));
        const QString out = dir_.filePath(QStringLiteral("text.bin"));
        QProcess cli;
        cli.start(QStringLiteral(TRIAXCAL_CLI),
                  {QStringLiteral("mems"), QStringLiteral("record"), QStringLiteral("--port"),
                   bench.host_end, QStringLiteral("--seconds"), QStringLiteral("1"),
                   QStringLiteral("--out"), out, QStringLiteral("--format"),
                   QStringLiteral("int32le")});
        QVERIFY(cli.waitForFinished(30000));
        const QString text = QString::fromUtf8(cli.readAllStandardOutput());
        QCOMPARE(cli.exitCode(), 0);
        QVERIFY2(text.contains(QStringLiteral("TriaxCal SINE-EMU")) &&
                     text.contains(QStringLiteral("CRC errors 0, gaps 0 (0 missing samples), "
                                                  "resyncs 0")),
                 qPrintable(text));
        const auto written = read_mems_raw(out, MemsSampleFormat::int32le);
        QVERIFY(written.ok());
        QVERIFY(written->sample_count() >= 6660);
        QVERIFY(bench.emulator_out.wait_for(QStringLiteral("stop"), 10000));
        QVERIFY(written->samples == bench.sent());

        const auto usage = [](const QStringList& args) {
            QProcess p;
            p.start(QStringLiteral(TRIAXCAL_CLI), args);
            p.waitForFinished(30000);
            return std::make_pair(p.exitCode(), QString::fromUtf8(p.readAllStandardError()));
        };
        const auto no_port =
            usage({QStringLiteral("mems"), QStringLiteral("record"), QStringLiteral("--seconds"),
                   QStringLiteral("1"), QStringLiteral("--out"), out});
        QCOMPARE(no_port.first, 2);
        QVERIFY2(no_port.second.contains(QStringLiteral("needs --port")),
                 qPrintable(no_port.second));
        const auto bad_format = usage(
            {QStringLiteral("mems"), QStringLiteral("record"), QStringLiteral("--port"),
             bench.host_end, QStringLiteral("--seconds"), QStringLiteral("1"),
             QStringLiteral("--out"), out, QStringLiteral("--format"), QStringLiteral("float")});
        QCOMPARE(bad_format.first, 2);
        QVERIFY(bad_format.second.contains(QStringLiteral("--format")));
        QCOMPARE(usage({QStringLiteral("mems"), QStringLiteral("play")}).first, 2);
        const auto no_board =
            usage({QStringLiteral("mems"), QStringLiteral("record"), QStringLiteral("--port"),
                   QStringLiteral("/dev/triaxcal-none"), QStringLiteral("--seconds"),
                   QStringLiteral("1"), QStringLiteral("--out"), out});
        QCOMPARE(no_board.first, 1);
        QVERIFY(no_board.second.contains(QStringLiteral("cannot open serial port")));
    }

    void cli_interrupted_record_is_kept_data() {
        QTest::addColumn<int>("signal_number");
        QTest::addColumn<QString>("name");
        QTest::newRow("Ctrl-C") << int{SIGINT} << QStringLiteral("SIGINT");
        QTest::newRow("SIGTERM") << int{SIGTERM} << QStringLiteral("SIGTERM");
    }
    // A signal during `mems record` stops the record through its stop token: the board gets
    // its STOP, what was received is written, the JSON says interrupted, the exit status is 1.
    void cli_interrupted_record_is_kept() {
        QFETCH(int, signal_number);
        QFETCH(QString, name);
        PtyBench bench;
        const QString started = bench.start(dir_, {QStringLiteral("--seed"), QStringLiteral("3")});
        QVERIFY2(started.isEmpty(), qPrintable(started));
        const QString out = dir_.filePath(QStringLiteral("interrupted-%1.bin").arg(name));
        QProcess cli;
        cli.start(QStringLiteral(TRIAXCAL_CLI),
                  {QStringLiteral("--json"), QStringLiteral("mems"), QStringLiteral("record"),
                   QStringLiteral("--port"), bench.host_end, QStringLiteral("--seconds"),
                   QStringLiteral("60"), QStringLiteral("--out"), out});
        QVERIFY(cli.waitForStarted(10000));
        QVERIFY(bench.emulator_out.wait_for(QStringLiteral("streaming 2 s"), 20000));
        QCOMPARE(::kill(static_cast<pid_t>(cli.processId()), signal_number), 0);
        // Well before the 60 s: the stop token ends the record at the next poll.
        QVERIFY(cli.waitForFinished(10000));
        QCOMPARE(cli.exitStatus(), QProcess::NormalExit); // not killed by the signal
        QCOMPARE(cli.exitCode(), 1);
        const QString stderr_text = QString::fromUtf8(cli.readAllStandardError());
        QVERIFY2(stderr_text.contains(QStringLiteral("interrupted by ") + name) &&
                     stderr_text.contains(out),
                 qPrintable(stderr_text));
        const QJsonObject j = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
        QCOMPARE(j.value(QLatin1String("interrupted")).toBool(false), true);
        QCOMPARE(j.value(QLatin1String("signal")).toString(), name);
        QCOMPARE(j.value(QLatin1String("cancelled")).toBool(false), true);
        QCOMPARE(j.value(QLatin1String("complete")).toBool(true), false);
        // The file holds whole samples (x, y, z of int16), as many as the JSON says, and they
        // are the emulator's: after STOP, exactly what it sent.
        const qint64 bytes = QFileInfo(out).size();
        QVERIFY2(bytes > 0 && bytes % 6 == 0, qPrintable(QString::number(bytes)));
        const auto written = read_mems_raw(out, MemsSampleFormat::int16le);
        QVERIFY2(written.ok(), written ? "" : written.error().message.c_str());
        QCOMPARE(static_cast<double>(written->sample_count()), number(j, "samples"));
        QVERIFY(written->sample_count() >= 2 * 6000);
        QVERIFY(written->sample_count() < 30 * 6660);
        QVERIFY(bench.emulator_out.wait_for(QStringLiteral("stop"), 10000));
        QVERIFY(written->samples == bench.sent());
    }

    void missing_port_is_an_error() {
        SerialBoardSettings s;
        s.port = "/dev/triaxcal-no-such-port";
        auto board = make_serial_mems_board(s);
        const auto r = board->record(1.0, {});
        QVERIFY(!r.ok());
        QVERIFY2(
            QString::fromStdString(r.error().message)
                .contains(QStringLiteral("cannot open serial port /dev/triaxcal-no-such-port")),
            r.error().message.c_str());
    }
};

QTEST_GUILESS_MAIN(TestSerialEmulator)
#include "test_serial_emulator.moc"
