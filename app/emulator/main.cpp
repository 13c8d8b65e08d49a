// triaxcal-txb-emulator: a TXB/1 MEMS board (FORMATS.md §5) on a serial port, in real time. It
// opens one end of a pseudo-terminal pair (socat -d -d pty,raw,echo=0 pty,raw,echo=0) or any
// serial port, and serves the protocol with the simulated rig's MEMS as its signal and the faults
// a reader must survive as options. What it did is written to --log (JSON, after every STOP and
// at exit) and the samples of every frame it sent intact to --sent (FORMATS.md §4, int16le,
// written as they go, so they survive the program being killed).
//
// Lines on stdout say what happens, for scripts and tests to wait on: "ready <port>", "start",
// "streaming <k> s" at every whole second after START, "stop <frames>", "stall", "exit".
#include "emulator_signal.hpp"

#include <triaxcal/rig/byte_transport.hpp>
#include <triaxcal/rig/sim/txb_board_emulator.hpp>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QTextStream>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace {

using namespace triaxcal;
using rig::sim::TxbBoardEmulator;

struct Options {
    rig::SerialPortSettings port;
    emulator::SignalOptions signal;
    rig::sim::TxbEmulatorOptions board;
    QString log_path;
    QString sent_path;
};

bool parse_list(const QString& text, std::vector<std::uint64_t>& out) {
    for (const QString& item : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const qulonglong v = item.trimmed().toULongLong(&ok);
        if (!ok) {
            return false;
        }
        out.push_back(v);
    }
    return true;
}

/// Parses the command line; on an error prints it and returns nothing.
std::optional<Options> parse_options(QCommandLineParser& p, QTextStream& err) {
    const auto opt = [&](const char* name, const char* help, const char* value = nullptr,
                         const char* def = nullptr) {
        QCommandLineOption o(QString::fromLatin1(name), QString::fromUtf8(help));
        if (value != nullptr) {
            o.setValueName(QString::fromUtf8(value));
        }
        if (def != nullptr) {
            o.setDefaultValue(QString::fromLatin1(def));
        }
        p.addOption(o);
    };
    p.setApplicationDescription(QStringLiteral(
        "A TXB/1 MEMS board (FORMATS.md §5) on a serial port or one end of a socat pty pair, "
        "with the simulated rig's MEMS as its signal. Frame indices count from 0 at each START."));
    p.addHelpOption();
    opt("port", "Serial port or pty to serve, e.g. /dev/pts/3 (required).", "DEV");
    opt("baud", "Baud rate.", "N", "921600");
    opt("signal", "sim (the simulated rig) or sine (a clean sine).", "KIND", "sim");
    opt("seed", "Seed of the simulated rig.", "N", "1");
    opt("freq", "Excitation frequency.", "HZ", "80");
    opt("accel", "RMS armature acceleration (sine: RMS along z).", "MS2", "10");
    opt("plane", "Plane the sensor is mounted on (sim).", "ID", "P35");
    opt("rotation", "Rotation of the sensor on the plane (sim).", "DEG", "0");
    opt("range", "Full scale at power on.", "G");
    opt("odr", "Nominal ODR at power on.", "HZ");
    opt("frame-samples", "Samples per frame, 1..64.", "N", "32");
    opt("first-seq", "Sequence number of the first frame.", "N", "0");
    opt("drop", "Frames lost on the link (seq advances, nothing sent).", "I,J,…");
    opt("drop-every", "Also drop every k-th frame.", "K", "0");
    opt("corrupt", "Frames sent with a wrong CRC.", "I,J,…");
    opt("corrupt-every", "Also corrupt every k-th frame.", "K", "0");
    opt("garbage", "Frames before which garbage bytes (never 0xA5) are sent.", "I,J,…");
    opt("garbage-every", "Also garbage before every k-th frame.", "K", "0");
    opt("garbage-bytes", "Bytes of each garbage insertion.", "N", "16");
    opt("stall-at", "Seconds after START when the board falls silent for good.", "S");
    opt("exit-at", "Seconds after START when the board disconnects: the program exits.", "S");
    opt("refuse-start", "Answer START with ERR 3.");
    opt("log", "Write what the board did to this JSON file.", "FILE");
    opt("sent", "Write the samples of every frame sent intact to this int16le raw file.", "FILE");
    p.process(QCoreApplication::arguments());

    Options o;
    QString error;
    const auto number = [&](const char* name, double& out) {
        bool ok = false;
        const double v = p.value(QString::fromLatin1(name)).toDouble(&ok);
        if (!ok || !std::isfinite(v)) {
            error = QStringLiteral("--%1: expected a number, got '%2'")
                        .arg(QString::fromLatin1(name), p.value(QString::fromLatin1(name)));
        }
        out = v;
    };
    const auto integer = [&](const char* name, std::uint64_t& out) {
        bool ok = false;
        out = p.value(QString::fromLatin1(name)).toULongLong(&ok);
        if (!ok) {
            error = QStringLiteral("--%1: expected a whole number, got '%2'")
                        .arg(QString::fromLatin1(name), p.value(QString::fromLatin1(name)));
        }
    };
    const auto optional_number = [&](const char* name, std::optional<double>& out) {
        if (p.isSet(QString::fromLatin1(name))) {
            double v = 0.0;
            number(name, v);
            out = v;
        }
    };
    const auto list = [&](const char* name, std::vector<std::uint64_t>& out) {
        if (p.isSet(QString::fromLatin1(name)) &&
            !parse_list(p.value(QString::fromLatin1(name)), out)) {
            error = QStringLiteral("--%1: expected frame indices like 10,11,250").arg(name);
        }
    };
    o.port.port = p.value(QStringLiteral("port")).toStdString();
    std::uint64_t u = 0;
    integer("baud", u);
    o.port.baud = static_cast<int>(u);
    o.signal.signal = p.value(QStringLiteral("signal")).toStdString();
    integer("seed", o.signal.seed);
    number("freq", o.signal.frequency_hz);
    number("accel", o.signal.acceleration_ms2);
    o.signal.plane = p.value(QStringLiteral("plane")).toStdString();
    number("rotation", o.signal.rotation_deg);
    optional_number("range", o.signal.range_g);
    optional_number("odr", o.signal.odr_hz);
    integer("frame-samples", u);
    o.board.frame_samples = static_cast<std::size_t>(u);
    integer("first-seq", u);
    o.board.first_seq = static_cast<std::uint16_t>(u);
    o.board.seed = o.signal.seed;
    rig::sim::TxbFaults& f = o.board.faults;
    list("drop", f.drop);
    integer("drop-every", f.drop_every);
    list("corrupt", f.corrupt);
    integer("corrupt-every", f.corrupt_every);
    list("garbage", f.garbage_before);
    integer("garbage-every", f.garbage_every);
    integer("garbage-bytes", u);
    f.garbage_bytes = static_cast<std::size_t>(u);
    optional_number("stall-at", f.stall_at_s);
    optional_number("exit-at", f.disconnect_at_s);
    f.refuse_start = p.isSet(QStringLiteral("refuse-start"));
    o.log_path = p.value(QStringLiteral("log"));
    o.sent_path = p.value(QStringLiteral("sent"));
    if (o.port.port.empty() && error.isEmpty()) {
        error = QStringLiteral("--port is required (see --help)");
    }
    if ((o.board.frame_samples < 1 || o.board.frame_samples > 64) && error.isEmpty()) {
        error = QStringLiteral("--frame-samples: 1 to 64 samples per frame (FORMATS.md §5)");
    }
    if (!error.isEmpty()) {
        err << "triaxcal-txb-emulator: " << error << Qt::endl;
        return std::nullopt;
    }
    return o;
}

QJsonObject log_json(const TxbBoardEmulator& board, const Options& o) {
    const rig::sim::TxbEmulatorLog& l = board.log();
    const auto n = [](std::uint64_t v) {
        return static_cast<double>(v);
    };
    QJsonObject j;
    j[QStringLiteral("format")] = QStringLiteral("triaxcal-txb-emulator-log/1");
    j[QStringLiteral("port")] = QString::fromStdString(o.port.port);
    j[QStringLiteral("frame_samples")] = n(o.board.frame_samples);
    j[QStringLiteral("odr_hz")] = board.info().settings.odr_hz;
    j[QStringLiteral("odr_true_hz")] = board.info().odr_true_hz;
    j[QStringLiteral("lsb_per_g")] = board.info().settings.lsb_per_g;
    j[QStringLiteral("frames_generated")] = n(l.frames_generated);
    j[QStringLiteral("frames_intact")] = n(l.frames_intact);
    j[QStringLiteral("frames_corrupted")] = n(l.frames_corrupted);
    j[QStringLiteral("frames_dropped")] = n(l.frames_dropped);
    j[QStringLiteral("samples_generated")] = n(l.samples_generated);
    j[QStringLiteral("samples_intact")] = n(l.samples_intact);
    j[QStringLiteral("samples_lost")] = n(l.samples_lost);
    j[QStringLiteral("lost_runs")] = n(l.lost_runs);
    j[QStringLiteral("garbage_insertions")] = n(l.garbage_insertions);
    j[QStringLiteral("garbage_bytes")] = n(l.garbage_bytes);
    j[QStringLiteral("starts")] = n(l.starts);
    j[QStringLiteral("stops")] = n(l.stops);
    j[QStringLiteral("commands")] = n(l.commands);
    j[QStringLiteral("ignored_commands")] = n(l.ignored_commands);
    j[QStringLiteral("stalled")] = l.stalled;
    j[QStringLiteral("disconnected")] = l.disconnected;
    return j;
}

void write_log(const TxbBoardEmulator& board, const Options& o, QTextStream& err) {
    if (o.log_path.isEmpty()) {
        return;
    }
    QSaveFile f(o.log_path);
    const QByteArray bytes = QJsonDocument(log_json(board, o)).toJson(QJsonDocument::Indented);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        err << "triaxcal-txb-emulator: cannot write " << o.log_path << ": " << f.errorString()
            << Qt::endl;
    }
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("triaxcal-txb-emulator"));
    QTextStream out(stdout);
    QTextStream err(stderr);
    QCommandLineParser parser;
    const auto options = parse_options(parser, err);
    if (!options) {
        return 2;
    }
    const Options& o = *options;

    auto signal = emulator::make_stream(o.signal);
    if (!signal) {
        err << "triaxcal-txb-emulator: " << QString::fromStdString(signal.error().message)
            << Qt::endl;
        return 2;
    }
    rig::sim::TxbEmulatorOptions board_options = o.board;
    board_options.set_range = signal->set_range;
    board_options.set_odr = signal->set_odr;
    TxbBoardEmulator board(std::move(signal->stream), board_options);

    QFile sent(o.sent_path);
    if (!o.sent_path.isEmpty()) {
        if (!sent.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Unbuffered)) {
            err << "triaxcal-txb-emulator: cannot write " << o.sent_path << ": "
                << sent.errorString() << Qt::endl;
            return 2;
        }
        board.set_frame_sink([&sent](rig::sim::FrameFate fate, std::uint16_t, std::uint32_t,
                                     std::span<const std::int16_t> xyz) {
            if (fate != rig::sim::FrameFate::intact) {
                return;
            }
            QByteArray bytes;
            bytes.reserve(static_cast<qsizetype>(2 * xyz.size()));
            for (std::int16_t v : xyz) {
                const auto w = static_cast<std::uint16_t>(v);
                bytes.append(static_cast<char>(w & 0xFF));
                bytes.append(static_cast<char>(w >> 8));
            }
            sent.write(bytes); // unbuffered: on disk even if the program is killed next
        });
    }

    const auto transport = rig::make_serial_transport(o.port);
    if (auto opened = transport->open(); !opened) {
        err << "triaxcal-txb-emulator: " << QString::fromStdString(opened.error().message)
            << Qt::endl;
        return 2;
    }
    out << "ready " << QString::fromStdString(o.port.port) << Qt::endl;

    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const auto seconds = [&] {
        return std::chrono::duration<double>(Clock::now() - t0).count();
    };
    bool was_streaming = false;
    bool was_stalled = false;
    double start_s = 0.0;
    long whole_seconds = 0;
    std::vector<std::uint8_t> in;
    while (true) {
        const std::optional<double> next = board.next_event_time();
        long wait_ms = 20;
        if (next) {
            wait_ms =
                std::clamp(static_cast<long>(std::ceil((*next - seconds()) * 1000.0)), 0L, 20L);
        }
        in.clear();
        const rig::IoResult r = transport->read(in, std::chrono::milliseconds(wait_ms));
        const double now = seconds();
        if (!in.empty()) {
            board.receive(in, now);
        } else {
            board.advance(now);
        }
        const std::vector<std::uint8_t> reply = board.take_output();
        if (!reply.empty()) {
            const rig::IoResult w = transport->write(reply, std::chrono::milliseconds(2000));
            if (w.status == rig::IoStatus::gone) {
                write_log(board, o, err);
                err << "triaxcal-txb-emulator: port gone: " << QString::fromStdString(w.message)
                    << Qt::endl;
                return 3;
            }
        }
        if (board.streaming() && !was_streaming) {
            start_s = now;
            whole_seconds = 0;
            out << "start" << Qt::endl;
        }
        if (board.streaming() && !board.stalled()) {
            const auto k = static_cast<long>(std::floor(now - start_s));
            if (k > whole_seconds) {
                whole_seconds = k;
                out << "streaming " << k << " s" << Qt::endl;
            }
        }
        if (!board.streaming() && was_streaming && !board.disconnected()) {
            write_log(board, o, err);
            out << "stop " << board.log().frames_generated << Qt::endl;
        }
        if (board.stalled() && !was_stalled) {
            write_log(board, o, err);
            out << "stall" << Qt::endl;
        }
        was_streaming = board.streaming();
        was_stalled = board.stalled();
        if (board.disconnected()) {
            write_log(board, o, err);
            out << "exit" << Qt::endl;
            return 0;
        }
        if (r.status == rig::IoStatus::gone) {
            write_log(board, o, err);
            err << "triaxcal-txb-emulator: port gone: " << QString::fromStdString(r.message)
                << Qt::endl;
            return 3;
        }
    }
}
