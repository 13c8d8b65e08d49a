// The TXB/1 board driver against the board emulator in virtual time (EmulatedTransport): exact
// samples, exact fault counts, the 1 s silence watchdog, a port that disappears, reconnecting,
// the stop token and a board left streaming. The expected counts come from the fault lists each
// test gives the emulator, worked out by hand, and are cross-checked with the emulator's log.
#include <triaxcal/rig/serial_mems_board.hpp>
#include <triaxcal/rig/sim/txb_board_emulator.hpp>

#include <QTest>

#include <cmath>

using namespace triaxcal::rig;
using sim::EmulatedTransport;
using sim::FrameFate;
using sim::TxbBoardEmulator;

namespace {

constexpr double odr_nominal = 6660.0;
constexpr double odr_true = 6660.0 * 1.0087;

sim::SineStreamOptions sine_options() {
    sim::SineStreamOptions o;
    o.odr_true_hz = odr_true;
    o.first_tick_us = 4294967296ULL - 3'000'000; // the 32-bit tick wraps 3 s into the record
    return o;
}

/// The emulator, what it sent intact, and a board talking to it.
struct Bench {
    std::shared_ptr<TxbBoardEmulator> emulator;
    EmulatedTransport* transport = nullptr; // owned by board
    std::unique_ptr<SerialMemsBoard> board;
    std::vector<std::int32_t> intact; // samples of the frames written intact
    std::vector<FrameFate> fates;
    std::function<void()> on_frame;

    explicit Bench(sim::TxbEmulatorOptions options = {}, std::size_t max_read = 4096,
                   bool replug = true) {
        emulator = std::make_shared<TxbBoardEmulator>(
            std::make_unique<sim::SineMemsStream>(sine_options()), options);
        emulator->set_frame_sink([this](FrameFate fate, std::uint16_t, std::uint32_t,
                                        std::span<const std::int16_t> xyz) {
            fates.push_back(fate);
            if (fate == FrameFate::intact) {
                intact.insert(intact.end(), xyz.begin(), xyz.end());
            }
            if (on_frame) {
                on_frame();
            }
        });
        sim::EmulatedTransportOptions t;
        t.max_read = max_read;
        t.replug_on_open = replug;
        auto owned = std::make_unique<EmulatedTransport>(emulator, t);
        transport = owned.get();
        board = std::make_unique<SerialMemsBoard>(std::move(owned));
    }
};

std::vector<std::uint64_t> range(std::uint64_t from, std::uint64_t to) {
    std::vector<std::uint64_t> v;
    for (auto i = from; i < to; ++i) {
        v.push_back(i);
    }
    return v;
}

QString text(const std::optional<triaxcal::Error>& e) {
    return e ? QString::fromStdString(e->message) : QString();
}

} // namespace

class TestSerialMemsBoard : public QObject {
    Q_OBJECT

private slots:
    void identity_and_settings() {
        Bench b;
        const auto id = b.board->identity();
        QVERIFY2(id.ok(), id.ok() ? "" : id.error().message.c_str());
        QCOMPARE(QString::fromStdString(id->vendor), QStringLiteral("TriaxCal"));
        QCOMPARE(QString::fromStdString(id->part), QStringLiteral("SINE-EMU"));
        QCOMPARE(QString::fromStdString(id->serial), QStringLiteral("000001"));
        const auto s = b.board->settings();
        QVERIFY(s.ok());
        QCOMPARE(s->range_g, 2.0);
        QCOMPARE(s->odr_hz, odr_nominal);
        QCOMPARE(s->lsb_per_g, 16384.0);
        QCOMPARE(b.board->capabilities().odrs_hz, std::vector<double>{odr_nominal});
        QCOMPARE(*b.board->set_range(4.0), 2.0); // the one range this board has
        QVERIFY(!b.board->set_odr(-1.0).ok());
    }

    void settings_go_to_the_sensor_hooks() {
        sim::TxbEmulatorOptions o;
        std::vector<double> asked;
        o.set_range = [&](double g) -> triaxcal::Result<double> {
            asked.push_back(g);
            if (g > 16.0) {
                return triaxcal::make_error("no range above 16 g");
            }
            return g <= 4.0 ? 4.0 : 16.0;
        };
        Bench b(o);
        QCOMPARE(*b.board->set_range(3.0), 4.0);
        QCOMPARE(*b.board->set_range(5.0), 16.0);
        const auto refused = b.board->set_range(20.0);
        QVERIFY(!refused.ok());
        QVERIFY2(QString::fromStdString(refused.error().message)
                     .contains(QStringLiteral("refused RANGE 20: ERR 2 no range above 16 g")),
                 refused.error().message.c_str());
        QCOMPARE(asked, (std::vector<double>{3.0, 5.0, 20.0}));
    }

    void clean_record_is_exact_data() {
        QTest::addColumn<int>("max_read");
        QTest::newRow("whole reads") << 4096;
        QTest::newRow("7-byte reads") << 7;
        QTest::newRow("byte by byte") << 1;
    }
    void clean_record_is_exact() {
        QFETCH(int, max_read);
        Bench b({}, static_cast<std::size_t>(max_read));
        const auto rec = b.board->record(4.0, {});
        QVERIFY2(rec.ok(), rec.ok() ? "" : rec.error().message.c_str());
        QVERIFY2(rec->complete(), qPrintable(text(rec->fault)));
        QCOMPARE(rec->samples, b.intact);
        QVERIFY(rec->sample_count() >= static_cast<std::size_t>(std::ceil(4.0 * odr_nominal)));
        QCOMPARE(rec->frames.size(), static_cast<std::size_t>(b.emulator->log().frames_intact));
        QCOMPARE(rec->crc_errors, std::size_t{0});
        QCOMPARE(rec->resyncs, std::size_t{0});
        QCOMPARE(rec->settings.odr_hz, odr_nominal);
        QCOMPARE(QString::fromStdString(rec->identity.part), QStringLiteral("SINE-EMU"));
        for (std::size_t i = 0; i < rec->frames.size(); ++i) {
            QCOMPARE(rec->frames[i].first_sample, i * 32);
        }
        QCOMPARE(b.emulator->log().starts, std::uint64_t{1});
        QCOMPARE(b.emulator->log().stops, std::uint64_t{1});
    }

    void fault_counts_are_exact_data() {
        QTest::addColumn<QList<int>>("drop");
        QTest::addColumn<QList<int>>("corrupt");
        QTest::addColumn<QList<int>>("garbage");
        QTest::addColumn<int>("first_seq");
        QTest::addColumn<int>("max_read");
        QTest::addColumn<int>("gaps"); // by hand from the lists
        QTest::addColumn<int>("lost"); // frames lost (each 32 samples)
        QTest::addColumn<int>("crc");
        QTest::addColumn<int>("resyncs");
        QTest::newRow("drops") << QList<int>{10, 11, 12, 200} << QList<int>{} << QList<int>{} << 0
                               << 4096 << 2 << 4 << 0 << 0;
        QTest::newRow("corrupted")
            << QList<int>{} << QList<int>{3, 90, 91} << QList<int>{} << 0 << 64 << 2 << 3 << 3 << 0;
        QTest::newRow("garbage") << QList<int>{} << QList<int>{} << QList<int>{1, 50, 300} << 0
                                 << 4096 << 0 << 0 << 0 << 3;
        QTest::newRow("all, across the seq wrap")
            << QList<int>{35, 36, 150} << QList<int>{37, 100} << QList<int>{60, 250} << 65500 << 13
            << 3 << 5 << 2 << 2; // seq 65535 is frame 35: the first gap spans the wrap
        QTest::newRow("garbage before a dropped frame")
            << QList<int>{70} << QList<int>{} << QList<int>{70} << 0 << 1 << 1 << 1 << 0 << 1;
    }
    void fault_counts_are_exact() {
        QFETCH(QList<int>, drop);
        QFETCH(QList<int>, corrupt);
        QFETCH(QList<int>, garbage);
        QFETCH(int, first_seq);
        QFETCH(int, max_read);
        QFETCH(int, gaps);
        QFETCH(int, lost);
        QFETCH(int, crc);
        QFETCH(int, resyncs);
        sim::TxbEmulatorOptions o;
        o.first_seq = static_cast<std::uint16_t>(first_seq);
        o.faults.drop.assign(drop.begin(), drop.end());
        o.faults.corrupt.assign(corrupt.begin(), corrupt.end());
        o.faults.garbage_before.assign(garbage.begin(), garbage.end());
        o.faults.garbage_bytes = 23;
        Bench b(o, static_cast<std::size_t>(max_read));
        const auto rec = b.board->record(3.0, {});
        QVERIFY(rec.ok());
        QVERIFY2(!rec->fault, qPrintable(text(rec->fault)));
        QCOMPARE(rec->samples, b.intact);
        QCOMPARE(rec->gaps.size(), static_cast<std::size_t>(gaps));
        QCOMPARE(rec->missing_samples(), static_cast<std::size_t>(lost) * 32);
        QCOMPARE(rec->crc_errors, static_cast<std::size_t>(crc));
        QCOMPARE(rec->resyncs, static_cast<std::size_t>(resyncs));
        QCOMPARE(rec->complete(), gaps == 0);
        // The emulator's own account agrees.
        const sim::TxbEmulatorLog& log = b.emulator->log();
        QCOMPARE(log.lost_runs, static_cast<std::uint64_t>(gaps));
        QCOMPARE(log.samples_lost, static_cast<std::uint64_t>(rec->missing_samples()));
        QCOMPARE(log.frames_corrupted, static_cast<std::uint64_t>(crc));
        QCOMPARE(log.garbage_insertions, static_cast<std::uint64_t>(resyncs));
        // Each gap sits where its samples are missing: before the first frame after it.
        for (const MemsRecord::Gap& g : rec->gaps) {
            QVERIFY(g.at_sample % 32 == 0 && g.at_sample > 0);
        }
    }

    void every_kth_frame() {
        sim::TxbEmulatorOptions o;
        o.faults.drop_every = 50;    // frames 49, 99, …, 599
        o.faults.corrupt_every = 75; // frames 74, 224, 374, 524 (149, 299, 449, 599 are dropped)
        Bench b(o, 100);
        // 3 s at 6660 Hz is 19980 samples: 625 frames of 32 (indices 0 … 624).
        const auto rec = b.board->record(3.0, {});
        QVERIFY(rec.ok());
        const sim::TxbEmulatorLog& log = b.emulator->log();
        QCOMPARE(log.frames_generated, std::uint64_t{625});
        QCOMPARE(rec->samples, b.intact);
        QCOMPARE(rec->crc_errors, std::size_t{4});
        QCOMPARE(rec->gaps.size(), std::size_t{16});
        QCOMPARE(rec->missing_samples(), std::size_t{16 * 32});
        QCOMPARE(rec->resyncs, std::size_t{0});
        QCOMPARE(log.frames_dropped, std::uint64_t{12});
        QCOMPARE(log.frames_corrupted, std::uint64_t{4});
    }

    void frames_lost_after_the_last_arrival_are_a_final_gap() {
        sim::TxbEmulatorOptions o;
        o.faults.drop = range(100, 100000); // the link dies for good after frame 99
        Bench b(o);
        const auto rec = b.board->record(5.0, {});
        QVERIFY(rec.ok());
        QVERIFY(rec->fault.has_value()); // silent for 1 s: the watchdog
        QCOMPARE(rec->sample_count(), std::size_t{100 * 32});
        QCOMPARE(rec->samples, b.intact);
        const std::uint64_t made = b.emulator->log().frames_generated;
        QVERIFY(made > 100);
        QCOMPARE(rec->gaps.size(), std::size_t{1});
        QCOMPARE(rec->gaps[0].at_sample, rec->sample_count());
        QCOMPARE(rec->missing_samples(), static_cast<std::size_t>((made - 100) * 32));
    }

    void silent_board_trips_the_watchdog() {
        sim::TxbEmulatorOptions o;
        o.faults.stall_at_s = 1.5;
        Bench b(o);
        const auto rec = b.board->record(10.0, {});
        QVERIFY(rec.ok());
        QVERIFY(rec->fault.has_value());
        QVERIFY2(text(rec->fault).contains(QStringLiteral("no frame for 1.00 s")),
                 qPrintable(text(rec->fault)));
        QVERIFY(text(rec->fault).contains(QStringLiteral("samples received before are kept")));
        QVERIFY(b.emulator->stalled());
        QCOMPARE(rec->samples, b.intact); // everything sent before the stall
        const auto made = static_cast<std::size_t>(std::floor(1.5 * odr_true / 32));
        QCOMPARE(rec->frames.size(), made);
        QVERIFY(!rec->complete());
        // The watchdog fired 1 s (virtual) after the last frame, within one poll.
        const double last_frame_s = static_cast<double>(made * 32) / odr_true;
        const double t = b.transport->now_s();
        QVERIFY2(t >= last_frame_s + 1.0 && t <= last_frame_s + 1.0 + 0.02 + 0.03 + 1e-6,
                 qPrintable(QString::number(t - last_frame_s)));
    }

    void board_silent_from_the_start() {
        sim::TxbEmulatorOptions o;
        o.faults.stall_at_s = 0.0;
        Bench b(o);
        const auto rec = b.board->record(2.0, {});
        QVERIFY(rec.ok());
        QVERIFY2(text(rec->fault).contains(QStringLiteral("no frame at all")),
                 qPrintable(text(rec->fault)));
        QCOMPARE(rec->sample_count(), std::size_t{0});
    }

    void port_gone_keeps_the_data_and_reconnects() {
        sim::TxbEmulatorOptions o;
        o.faults.disconnect_at_s = 1.2;
        Bench b(o, 333);
        const auto rec = b.board->record(5.0, {});
        QVERIFY(rec.ok());
        QVERIFY2(text(rec->fault).contains(QStringLiteral("the port disappeared after 1.")),
                 qPrintable(text(rec->fault)));
        QCOMPARE(rec->samples, b.intact);
        QCOMPARE(rec->frames.size(), static_cast<std::size_t>(std::floor(1.2 * odr_true / 32)));
        QVERIFY(!b.board->is_open());

        // Replugged: reconnect, and the next record is whole again.
        const auto id = b.board->reconnect();
        QVERIFY2(id.ok(), id.ok() ? "" : id.error().message.c_str());
        b.intact.clear();
        const auto again = b.board->record(1.0, {});
        QVERIFY(again.ok());
        // The disconnect is set for 1.2 s after every START: a 1 s record finishes first.
        QVERIFY2(again->complete(), qPrintable(text(again->fault)));
        QCOMPARE(again->samples, b.intact);
    }

    void unplugged_board_cannot_reconnect() {
        sim::TxbEmulatorOptions o;
        o.faults.disconnect_at_s = 0.5;
        Bench b(o, 4096, false);
        const auto rec = b.board->record(2.0, {});
        QVERIFY(rec.ok() && rec->fault);
        const auto id = b.board->reconnect();
        QVERIFY(!id.ok());
        QVERIFY2(QString::fromStdString(id.error().message).contains(QStringLiteral("unplugged")),
                 id.error().message.c_str());
    }

    void stop_token_ends_the_record_soon() {
        Bench b;
        std::stop_source stop;
        double stop_at = -1.0;
        b.on_frame = [&] {
            if (stop_at < 0 && b.intact.size() >= 3 * 3000) {
                stop.request_stop();
                stop_at = b.transport->now_s();
            }
        };
        const auto rec = b.board->record(10.0, stop.get_token());
        QVERIFY(rec.ok());
        QVERIFY(rec->cancelled);
        QVERIFY(!rec->fault);
        QVERIFY(!rec->complete());
        QCOMPARE(rec->samples, b.intact);
        QVERIFY(rec->sample_count() >= 3000 && rec->sample_count() < 3000 + 2 * 32);
        QVERIFY2(b.transport->now_s() - stop_at <= 0.05,
                 qPrintable(QString::number(b.transport->now_s() - stop_at)));
        // The board is back in command mode: the next command works at once.
        QVERIFY(b.board->identity().ok());
    }

    void stop_requested_before_the_record() {
        Bench b;
        std::stop_source stop;
        stop.request_stop();
        const auto rec = b.board->record(1.0, stop.get_token());
        QVERIFY(rec.ok());
        QVERIFY(rec->cancelled);
        QCOMPARE(rec->sample_count(), std::size_t{0});
        QCOMPARE(b.emulator->log().starts, std::uint64_t{0});
    }

    void board_left_streaming_is_stopped_first() {
        Bench b;
        const std::string start = "START\n";
        b.emulator->receive(
            std::span(reinterpret_cast<const std::uint8_t*>(start.data()), start.size()), 0.0);
        b.emulator->advance(0.3); // frames are waiting when the host connects
        QVERIFY(b.emulator->streaming());
        const auto id = b.board->identity();
        QVERIFY2(id.ok(), id.ok() ? "" : id.error().message.c_str());
        QVERIFY(!b.emulator->streaming());
        b.intact.clear();
        const auto rec = b.board->record(1.0, {});
        QVERIFY(rec.ok() && rec->complete());
        QCOMPARE(rec->samples, b.intact);
    }

    void refused_start_is_an_error() {
        sim::TxbEmulatorOptions o;
        o.faults.refuse_start = true;
        Bench b(o);
        const auto rec = b.board->record(1.0, {});
        QVERIFY(!rec.ok());
        QVERIFY2(QString::fromStdString(rec.error().message)
                     .contains(QStringLiteral("refused START: ERR 3 sensor not ready")),
                 rec.error().message.c_str());
    }

    void mute_board_is_an_error_within_the_reply_timeout() {
        sim::TxbEmulatorOptions o;
        o.faults.mute = true;
        Bench b(o);
        const auto id = b.board->identity();
        QVERIFY(!id.ok());
        QVERIFY2(QString::fromStdString(id.error().message).contains(QStringLiteral("no reply")),
                 id.error().message.c_str());
        QVERIFY(b.transport->now_s() <= 1.0 + 1e-6);
    }

    void bad_duration_is_refused() {
        Bench b;
        QVERIFY(!b.board->record(0.0, {}).ok());
        QVERIFY(!b.board->record(std::nan(""), {}).ok());
        QCOMPARE(b.emulator->log().starts, std::uint64_t{0});
    }
};

QTEST_GUILESS_MAIN(TestSerialMemsBoard)
#include "test_serial_mems_board.moc"
