// `triaxcal-cli mems record --port DEV --seconds S --out FILE [--format int16le|int32le]
// [--baud N]` (FORMATS.md §1): records a MEMS board over TXB/1 (§5) into a raw file (§4). The
// file is written with whatever was received even when the record is not whole; the exit
// status is then 1 and the message says what is missing. Ctrl-C (SIGINT) or SIGTERM during the
// record stops it through its stop token (the board gets its STOP), the samples received so
// far are written, the JSON says "interrupted": true, and the exit status is 1.
#include "cli.hpp"

#include <triaxcal/rig/mems_raw.hpp>
#include <triaxcal/rig/serial_mems_board.hpp>
#include <triaxcal/rig/txb_protocol.hpp>

#include <QJsonArray>
#include <QJsonObject>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <fcntl.h>
#include <poll.h>
#include <stop_token>
#include <thread>
#include <unistd.h>

namespace triaxcal::cli {

namespace {

// The write end of the self-pipe of the active InterruptWatch, or -1. A signal handler gets no
// context argument, so this one process-wide value is unavoidable; it is lock-free, written
// only by InterruptWatch and read by the handler, which does nothing but write() one byte.
std::atomic<int> interrupt_pipe{-1};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_interrupt_signal(int signal_number) {
    const int saved_errno = errno;
    const int fd = interrupt_pipe.load(std::memory_order_relaxed);
    if (fd >= 0) {
        const auto byte = static_cast<unsigned char>(signal_number);
        [[maybe_unused]] const ssize_t written = ::write(fd, &byte, 1);
    }
    errno = saved_errno;
}

/// While it lives, SIGINT and SIGTERM request a stop of `stop` instead of killing the process
/// (self-pipe: the handler writes the signal number into a pipe; a watcher thread reads it and
/// requests the stop). The previous handlers come back when it goes.
class InterruptWatch {
public:
    explicit InterruptWatch(std::stop_source stop) : stop_(std::move(stop)) {
        if (::pipe2(fds_, O_CLOEXEC | O_NONBLOCK) != 0) {
            fds_[0] = fds_[1] = -1;
            return; // no watch: the signals keep their default action
        }
        interrupt_pipe.store(fds_[1]);
        struct sigaction action {};
        action.sa_handler = on_interrupt_signal;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;
        installed_ = ::sigaction(SIGINT, &action, &old_int_) == 0 &&
                     ::sigaction(SIGTERM, &action, &old_term_) == 0;
        watcher_ = std::thread([this] { watch(); });
    }
    ~InterruptWatch() {
        if (fds_[0] < 0) {
            return;
        }
        if (installed_) {
            ::sigaction(SIGINT, &old_int_, nullptr);
            ::sigaction(SIGTERM, &old_term_, nullptr);
        }
        interrupt_pipe.store(-1);
        const unsigned char quit = 0;
        [[maybe_unused]] const ssize_t written = ::write(fds_[1], &quit, 1);
        watcher_.join();
        ::close(fds_[0]);
        ::close(fds_[1]);
    }
    InterruptWatch(const InterruptWatch&) = delete;
    InterruptWatch& operator=(const InterruptWatch&) = delete;

    /// The signal that stopped the record (SIGINT or SIGTERM), or 0.
    int signal() const { return signal_.load(); }

private:
    void watch() {
        for (;;) {
            pollfd p{fds_[0], POLLIN, 0};
            if (::poll(&p, 1, -1) < 0) {
                if (errno == EINTR) {
                    continue;
                }
                return;
            }
            unsigned char byte = 0;
            while (::read(fds_[0], &byte, 1) == 1) {
                if (byte == 0) {
                    return;
                }
                int expected = 0;
                signal_.compare_exchange_strong(expected, static_cast<int>(byte));
                stop_.request_stop();
            }
        }
    }

    std::stop_source stop_;
    int fds_[2] = {-1, -1};
    bool installed_ = false;
    struct sigaction old_int_ {};
    struct sigaction old_term_ {};
    std::atomic<int> signal_{0};
    std::thread watcher_;
};

const char* signal_name(int signal_number) {
    return signal_number == SIGINT ? "SIGINT" : signal_number == SIGTERM ? "SIGTERM" : "a signal";
}

QJsonObject record_json(const rig::MemsRecord& rec, const QString& port, const QString& out,
                        rig::MemsSampleFormat format, double seconds, int interrupted_by) {
    const auto n = [](std::size_t v) {
        return static_cast<double>(v);
    };
    QJsonObject o;
    o[QStringLiteral("samples")] = n(rec.sample_count());
    o[QStringLiteral("frames")] = n(rec.frames.size());
    o[QStringLiteral("crc_errors")] = n(rec.crc_errors);
    o[QStringLiteral("gaps")] = n(rec.gaps.size());
    o[QStringLiteral("missing_samples")] = n(rec.missing_samples());
    o[QStringLiteral("resyncs")] = n(rec.resyncs);
    o[QStringLiteral("odr_hz")] = rec.settings.odr_hz;
    o[QStringLiteral("lsb_per_g")] = rec.settings.lsb_per_g;
    // Extensions (FORMATS.md allows new optional fields).
    o[QStringLiteral("range_g")] = rec.settings.range_g;
    o[QStringLiteral("odr_measured_hz")] = rig::txb::measured_rate_hz(rec.frames, 0.0);
    o[QStringLiteral("complete")] = rec.complete();
    o[QStringLiteral("cancelled")] = rec.cancelled;
    o[QStringLiteral("interrupted")] = interrupted_by != 0;
    o[QStringLiteral("signal")] = interrupted_by != 0
                                      ? QJsonValue(QString::fromLatin1(signal_name(interrupted_by)))
                                      : QJsonValue();
    o[QStringLiteral("fault")] =
        rec.fault ? QJsonValue(QString::fromStdString(rec.fault->message)) : QJsonValue();
    QJsonArray gaps;
    for (const rig::MemsRecord::Gap& g : rec.gaps) {
        gaps.append(QJsonObject{{QStringLiteral("at_sample"), n(g.at_sample)},
                                {QStringLiteral("missing_samples"), n(g.missing_samples)}});
    }
    o[QStringLiteral("gap_list")] = gaps;
    o[QStringLiteral("identity")] =
        QJsonObject{{QStringLiteral("vendor"), QString::fromStdString(rec.identity.vendor)},
                    {QStringLiteral("part"), QString::fromStdString(rec.identity.part)},
                    {QStringLiteral("serial"), QString::fromStdString(rec.identity.serial)},
                    {QStringLiteral("firmware"), QString::fromStdString(rec.identity.firmware)}};
    o[QStringLiteral("port")] = port;
    o[QStringLiteral("file")] = out;
    o[QStringLiteral("format")] = QString::fromLatin1(rig::to_string(format));
    o[QStringLiteral("seconds_requested")] = seconds;
    return o;
}

void print_text(Context& context, const rig::MemsRecord& rec, const QString& port,
                const QString& out, rig::MemsSampleFormat format) {
    QTextStream& s = context.out;
    s.setRealNumberPrecision(7);
    const rig::MemsIdentity& id = rec.identity;
    s << "MEMS record from " << port << " (" << QString::fromStdString(id.vendor) << ' '
      << QString::fromStdString(id.part) << ", serial " << QString::fromStdString(id.serial)
      << ", firmware " << QString::fromStdString(id.firmware) << "): " << rec.sample_count()
      << " samples in " << rec.frames.size() << " frames written to " << out << " ("
      << rig::to_string(format) << ")\n";
    s << "  ODR " << rec.settings.odr_hz << " Hz nominal ("
      << rig::txb::measured_rate_hz(rec.frames, 0.0) << " Hz by the board ticks), range ±"
      << rec.settings.range_g << " g, " << rec.settings.lsb_per_g << " LSB/g\n";
    s << "  CRC errors " << rec.crc_errors << ", gaps " << rec.gaps.size() << " ("
      << rec.missing_samples() << " missing samples), resyncs " << rec.resyncs << '\n';
    s.flush();
}

int run_record(Context& context, const QStringList& args) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Records a MEMS board over its serial protocol TXB/1 (FORMATS.md §5) into a raw file "
        "(FORMATS.md §4). A record with gaps or one that ended early (silent board, port gone) "
        "is still written, and the exit status is 1."));
    parser.addPositionalArgument(QStringLiteral("record"), QStringLiteral("The subcommand."));
    parser.addOption({QStringLiteral("port"),
                      QStringLiteral("The board's serial port, e.g. /dev/ttyACM0."),
                      QStringLiteral("DEV")});
    parser.addOption(
        {QStringLiteral("seconds"), QStringLiteral("Length of the record."), QStringLiteral("S")});
    parser.addOption(
        {QStringLiteral("out"), QStringLiteral("The raw file to write."), QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("format"), QStringLiteral("int16le or int32le."),
                      QStringLiteral("FORMAT"), QStringLiteral("int16le")});
    parser.addOption({QStringLiteral("baud"), QStringLiteral("Baud rate."), QStringLiteral("N"),
                      QString::number(rig::txb::default_baud)});
    Context sub{context.command, args, context.json, context.db_path, context.out, context.err};
    if (auto code = parse_command_line(sub, parser)) {
        return *code;
    }
    if (parser.positionalArguments().size() != 1) {
        return fail(context, exit_bad_input,
                    QStringLiteral("mems record takes no arguments besides its options, got '%1'")
                        .arg(parser.positionalArguments().mid(1).join(QLatin1Char(' '))));
    }
    for (const char* required : {"port", "seconds", "out"}) {
        if (!parser.isSet(QString::fromLatin1(required))) {
            return fail(context, exit_bad_input,
                        QStringLiteral("mems record needs --%1 (see --help)").arg(required));
        }
    }
    QString error;
    const auto seconds = number_option(parser, QStringLiteral("seconds"), error);
    if (!error.isEmpty()) {
        return fail(context, exit_bad_input, error);
    }
    if (!seconds || *seconds <= 0.0) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--seconds: give a positive duration, got '%1'")
                        .arg(parser.value(QStringLiteral("seconds"))));
    }
    const QString format_name = parser.value(QStringLiteral("format"));
    const auto format = rig::parse_mems_sample_format(format_name.toStdString());
    if (!format) {
        return fail(
            context, exit_bad_input,
            QStringLiteral("--format: expected int16le or int32le, got '%1'").arg(format_name));
    }
    bool baud_ok = false;
    const int baud = parser.value(QStringLiteral("baud")).toInt(&baud_ok);
    if (!baud_ok || baud <= 0) {
        return fail(context, exit_bad_input,
                    QStringLiteral("--baud: expected a baud rate, got '%1'")
                        .arg(parser.value(QStringLiteral("baud"))));
    }
    const QString port = parser.value(QStringLiteral("port"));
    const QString out = parser.value(QStringLiteral("out"));

    rig::SerialBoardSettings settings;
    settings.port = port.toStdString();
    settings.baud = baud;
    const auto board = rig::make_serial_mems_board(settings);
    std::stop_source stop;
    int interrupted_by = 0;
    Result<rig::MemsRecord> rec = make_error("not recorded");
    {
        // Until the file is written, SIGINT/SIGTERM stop the record instead of losing it.
        InterruptWatch watch(stop);
        rec = board->record(*seconds, stop.get_token());
        interrupted_by = watch.signal();
        if (rec) {
            if (auto written = rig::write_mems_raw(out, rec->samples, *format); !written) {
                return fail(context, exit_work_failed,
                            QString::fromStdString(written.error().message));
            }
        }
    }
    if (!rec) {
        return fail(context, exit_work_failed,
                    interrupted_by != 0
                        ? QStringLiteral("interrupted by %1 before the record started: %2")
                              .arg(QString::fromLatin1(signal_name(interrupted_by)),
                                   QString::fromStdString(rec.error().message))
                        : QString::fromStdString(rec.error().message));
    }
    if (context.json) {
        print_json(context, record_json(*rec, port, out, *format, *seconds, interrupted_by));
    } else {
        print_text(context, *rec, port, out, *format);
    }
    const QString kept =
        QStringLiteral("%1 holds the %2 samples received").arg(out).arg(rec->sample_count());
    if (interrupted_by != 0) {
        return fail(
            context, exit_work_failed,
            QStringLiteral("interrupted by %1 after %2 of the %3 s requested; %4")
                .arg(QString::fromLatin1(signal_name(interrupted_by)))
                .arg(rec->settings.odr_hz > 0.0
                         ? QStringLiteral("%1 s").arg(static_cast<double>(rec->sample_count()) /
                                                          rec->settings.odr_hz,
                                                      0, 'f', 2)
                         : QStringLiteral("the samples received"))
                .arg(*seconds)
                .arg(kept));
    }
    if (rec->fault) {
        return fail(
            context, exit_work_failed,
            QStringLiteral("%1; %2").arg(QString::fromStdString(rec->fault->message), kept));
    }
    if (!rec->gaps.empty()) {
        return fail(context, exit_work_failed,
                    QStringLiteral("the record has %1 gap(s), %2 missing samples, so it is not "
                                   "whole: do not analyse it as if it were; %3")
                        .arg(rec->gaps.size())
                        .arg(rec->missing_samples())
                        .arg(kept));
    }
    return exit_success;
}

} // namespace

int run_mems(Context& context) {
    const QString sub = context.args.isEmpty() ? QString() : context.args.front();
    if (sub == QLatin1String("record")) {
        return run_record(context, context.args);
    }
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        context.out << "Usage: triaxcal-cli mems record --port DEV --seconds S --out FILE "
                       "[--format int16le|int32le] [--baud N]\n";
        context.out.flush();
        return exit_success;
    }
    return fail(context, exit_bad_input,
                sub.isEmpty()
                    ? QStringLiteral("expected a subcommand: mems record (see mems --help)")
                    : QStringLiteral("unknown subcommand '%1'; expected: record").arg(sub));
}

} // namespace triaxcal::cli
