// TXB/1 as pure code (FORMATS.md §5): the CRC against its check value and a bitwise reference
// written here, a frame laid out byte by byte by hand, decoding split at every byte boundary,
// resynchronisation after garbage, CRC failures, bad headers, the seq wrap, gap estimates from
// ticks and the reply lines.
#include <triaxcal/rig/txb_protocol.hpp>

#include <QTest>

#include <cmath>
#include <random>

using namespace triaxcal::rig;
using txb::Frame;
using txb::FrameDecoder;

namespace {

using Bytes = std::vector<std::uint8_t>;

// CRC-16/CCITT-FALSE bit by bit, straight from its definition (independent of the table code).
std::uint16_t reference_crc(const Bytes& bytes, std::size_t from, std::size_t to) {
    std::uint16_t crc = 0xFFFF;
    for (std::size_t i = from; i < to; ++i) {
        crc ^= static_cast<std::uint16_t>(bytes[i] << 8);
        for (int b = 0; b < 8; ++b) {
            crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                                 : static_cast<std::uint16_t>(crc << 1);
        }
    }
    return crc;
}

Frame make_frame(std::uint16_t seq, std::uint32_t tick, std::size_t n, int base) {
    Frame f;
    f.seq = seq;
    f.tick_us = tick;
    for (std::size_t i = 0; i < 3 * n; ++i) {
        f.xyz.push_back(static_cast<std::int16_t>(base + static_cast<int>(i) * 37 - 500));
    }
    return f;
}

Bytes encode(const std::vector<Frame>& frames) {
    Bytes out;
    for (const Frame& f : frames) {
        txb::append_frame(f.seq, f.tick_us, f.xyz, out);
    }
    return out;
}

std::vector<Frame> some_frames(std::size_t count, std::uint16_t first_seq = 7) {
    std::vector<Frame> frames;
    for (std::size_t k = 0; k < count; ++k) {
        frames.push_back(make_frame(static_cast<std::uint16_t>(first_seq + k),
                                    static_cast<std::uint32_t>(1000 + 4800 * k), 1 + (k * 13) % 64,
                                    static_cast<int>(k) * 101));
    }
    return frames;
}

/// Garbage that holds no 0xA5, so it cannot contain a sync word.
Bytes garbage(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    Bytes g(n);
    for (auto& b : g) {
        b = static_cast<std::uint8_t>(rng() % 256);
        if (b == txb::sync_0) {
            b = 0x11;
        }
    }
    return g;
}

struct Decoded {
    std::vector<Frame> frames;
    txb::DecoderStats stats;
    std::size_t buffered = 0;
};

Decoded decode(const Bytes& bytes, std::size_t chunk, bool finish = true, bool reply = false) {
    FrameDecoder d;
    d.expect_reply(reply);
    Decoded r;
    for (std::size_t i = 0; i < bytes.size(); i += chunk) {
        const std::size_t n = std::min(chunk, bytes.size() - i);
        d.feed(std::span(bytes).subspan(i, n), r.frames);
    }
    if (finish) {
        d.finish(r.frames);
    }
    r.stats = d.stats();
    r.buffered = d.buffered();
    return r;
}

bool same_frames(const std::vector<Frame>& a, const std::vector<Frame>& b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].seq != b[i].seq || a[i].tick_us != b[i].tick_us || a[i].xyz != b[i].xyz) {
            return false;
        }
    }
    return true;
}

std::size_t accounted_bytes(const Decoded& d) {
    return d.stats.frame_bytes + d.stats.rejected_bytes + d.stats.skipped_bytes +
           d.stats.reply_bytes + d.buffered;
}

MemsRecord::Frame rec_frame(std::uint16_t seq, std::uint32_t tick, std::size_t n) {
    return {0, seq, tick, static_cast<std::uint8_t>(n)};
}

} // namespace

class TestTxbProtocol : public QObject {
    Q_OBJECT

private slots:
    void crc_check_value() {
        const std::string s = "123456789";
        const Bytes b(s.begin(), s.end());
        QCOMPARE(txb::crc16_ccitt_false(b), std::uint16_t{0x29B1});
        QCOMPARE(reference_crc(b, 0, b.size()), std::uint16_t{0x29B1});
        std::mt19937 rng(5);
        for (int trial = 0; trial < 200; ++trial) {
            Bytes r(rng() % 500);
            for (auto& x : r) {
                x = static_cast<std::uint8_t>(rng());
            }
            QCOMPARE(txb::crc16_ccitt_false(r), reference_crc(r, 0, r.size()));
        }
    }

    void frame_layout_by_hand() {
        const std::vector<std::int16_t> xyz{1, -2, 32767};
        Bytes out;
        txb::append_frame(0x1234, 0x89ABCDEF, xyz, out);
        Bytes expected{0xA5, 0x5A, 0x01, 0x34, 0x12, 0xEF, 0xCD, 0xAB,
                       0x89, 0x01, 0x01, 0x00, 0xFE, 0xFF, 0xFF, 0x7F};
        const std::uint16_t crc = reference_crc(expected, 2, expected.size());
        expected.push_back(static_cast<std::uint8_t>(crc & 0xFF));
        expected.push_back(static_cast<std::uint8_t>(crc >> 8));
        QCOMPARE(out, expected);
        QCOMPARE(out.size(), txb::frame_size(1));
    }

    void frames_outside_the_contract_are_not_encoded() {
        Bytes out;
        txb::append_frame(1, 2, std::vector<std::int16_t>{}, out);
        txb::append_frame(1, 2, std::vector<std::int16_t>(3 * 65, 0), out);
        txb::append_frame(1, 2, std::vector<std::int16_t>(4, 0), out);
        QVERIFY(out.empty());
    }

    void round_trip_every_size() {
        std::vector<Frame> frames;
        for (std::size_t n = 1; n <= 64; ++n) {
            frames.push_back(make_frame(static_cast<std::uint16_t>(n * 1000),
                                        static_cast<std::uint32_t>(n * 77777), n,
                                        static_cast<int>(n) * -311));
        }
        const Decoded d = decode(encode(frames), 1 << 20);
        QVERIFY(same_frames(d.frames, frames));
        QCOMPARE(d.stats.frames, frames.size());
        QCOMPARE(d.stats.resyncs, std::size_t{0});
        QCOMPARE(d.stats.crc_errors, std::size_t{0});
        QCOMPARE(d.buffered, std::size_t{0});
    }

    void split_at_every_byte_boundary() {
        const std::vector<Frame> frames = some_frames(4);
        Bytes bytes = garbage(5, 1);
        const Bytes enc = encode(frames);
        bytes.insert(bytes.end(), enc.begin(), enc.end());
        const Decoded whole = decode(bytes, bytes.size());
        QVERIFY(same_frames(whole.frames, frames));
        for (std::size_t cut = 0; cut <= bytes.size(); ++cut) {
            FrameDecoder d;
            std::vector<Frame> got;
            d.feed(std::span(bytes).first(cut), got);
            d.feed(std::span(bytes).subspan(cut), got);
            QVERIFY2(same_frames(got, frames), qPrintable(QString("cut at %1").arg(cut)));
            QCOMPARE(d.stats().resyncs, std::size_t{1});
            QCOMPARE(d.stats().skipped_bytes, std::size_t{5});
        }
        const Decoded bytewise = decode(bytes, 1);
        QVERIFY(same_frames(bytewise.frames, frames));
        QCOMPARE(bytewise.stats.resyncs, std::size_t{1});
    }

    void garbage_runs_are_resyncs_data() {
        QTest::addColumn<QList<int>>("garbage_before"); // garbage length before frame k (0: none)
        QTest::addColumn<int>("trailing");
        QTest::newRow("none") << QList<int>{0, 0, 0, 0, 0} << 0;
        QTest::newRow("leading") << QList<int>{9, 0, 0, 0, 0} << 0;
        QTest::newRow("between") << QList<int>{0, 3, 0, 200, 0} << 0;
        QTest::newRow("one byte") << QList<int>{0, 1, 1, 1, 1} << 0;
        QTest::newRow("trailing") << QList<int>{0, 0, 0, 0, 0} << 17;
        QTest::newRow("everywhere") << QList<int>{4, 5, 6, 7, 8} << 9;
    }
    void garbage_runs_are_resyncs() {
        QFETCH(QList<int>, garbage_before);
        QFETCH(int, trailing);
        const std::vector<Frame> frames = some_frames(5);
        Bytes bytes;
        std::size_t runs = 0;
        std::size_t garbage_total = 0;
        for (std::size_t k = 0; k < frames.size(); ++k) {
            const auto g = static_cast<std::size_t>(garbage_before[static_cast<int>(k)]);
            const Bytes gb = garbage(g, static_cast<unsigned>(k));
            bytes.insert(bytes.end(), gb.begin(), gb.end());
            runs += g > 0 ? 1 : 0;
            garbage_total += g;
            const Bytes enc = encode({frames[k]});
            bytes.insert(bytes.end(), enc.begin(), enc.end());
        }
        const Bytes tail = garbage(static_cast<std::size_t>(trailing), 99);
        bytes.insert(bytes.end(), tail.begin(), tail.end());
        runs += trailing > 0 ? 1 : 0;
        garbage_total += static_cast<std::size_t>(trailing);
        for (std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{64}, bytes.size()}) {
            const Decoded d = decode(bytes, chunk);
            QVERIFY(same_frames(d.frames, frames));
            QCOMPARE(d.stats.resyncs, runs);
            QCOMPARE(d.stats.skipped_bytes, garbage_total);
            QCOMPARE(d.stats.crc_errors, std::size_t{0});
            QCOMPARE(accounted_bytes(d), bytes.size());
        }
    }

    void false_sync_in_garbage_does_not_hide_the_next_frame() {
        // A plausible header (n = 40) whose claimed span covers the real frame after it.
        const std::vector<Frame> frames = some_frames(3);
        Bytes bytes = encode({frames[0]});
        const Bytes fake{0xA5, 0x5A, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 40, 0x10, 0x20};
        bytes.insert(bytes.end(), fake.begin(), fake.end());
        const Bytes rest = encode({frames[1], frames[2]});
        bytes.insert(bytes.end(), rest.begin(), rest.end());
        for (std::size_t chunk : {std::size_t{1}, std::size_t{5}, bytes.size()}) {
            const Decoded d = decode(bytes, chunk);
            QVERIFY(same_frames(d.frames, frames));
            QCOMPARE(d.stats.crc_errors, std::size_t{1}); // the fake frame's CRC
            QCOMPARE(d.stats.resyncs, std::size_t{1});
        }
    }

    void crc_failure_loses_one_frame_data() {
        QTest::addColumn<int>("bad");    // index of the corrupted frame
        QTest::addColumn<int>("offset"); // byte of it that is flipped
        QTest::newRow("payload of the first") << 0 << 12;
        QTest::newRow("seq of a middle one") << 2 << 3;
        QTest::newRow("tick") << 3 << 6;
        QTest::newRow("the CRC itself") << 1 << -1;
        QTest::newRow("the last frame") << 5 << 11;
    }
    void crc_failure_loses_one_frame() {
        QFETCH(int, bad);
        QFETCH(int, offset);
        const std::vector<Frame> frames = some_frames(6);
        Bytes bytes;
        std::vector<Frame> expected;
        for (std::size_t k = 0; k < frames.size(); ++k) {
            Bytes enc = encode({frames[k]});
            if (static_cast<int>(k) == bad) {
                const std::size_t at =
                    offset < 0 ? enc.size() - 1 : static_cast<std::size_t>(offset);
                enc[at] ^= 0x40;
            } else {
                expected.push_back(frames[k]);
            }
            bytes.insert(bytes.end(), enc.begin(), enc.end());
        }
        for (std::size_t chunk : {std::size_t{1}, std::size_t{7}, bytes.size()}) {
            const Decoded d = decode(bytes, chunk);
            QVERIFY(same_frames(d.frames, expected));
            QCOMPARE(d.stats.crc_errors, std::size_t{1});
            QCOMPARE(d.stats.resyncs, std::size_t{0});
            QCOMPARE(d.stats.rejected_bytes,
                     txb::frame_size(frames[static_cast<std::size_t>(bad)].count()));
            QCOMPARE(accounted_bytes(d), bytes.size());
        }
        if (bad == 5) { // the last frame's fate is open until the stream ends
            const Decoded open = decode(bytes, bytes.size(), false);
            QCOMPARE(open.stats.crc_errors, std::size_t{0});
            QCOMPARE(open.buffered, txb::frame_size(frames[5].count()));
        }
    }

    void sync_pattern_inside_a_broken_payload_starts_no_frame() {
        // Samples whose bytes spell a valid header: A5 5A 01 .. with n = 2.
        Frame tricky = make_frame(50, 5000, 8, 0);
        tricky.xyz[0] = static_cast<std::int16_t>(0x5AA5); // bytes A5 5A
        tricky.xyz[1] = 0x0001;                            // 01 00
        tricky.xyz[2] = 0x0000;
        tricky.xyz[3] = 0x0000;
        tricky.xyz[4] = 0x0200; // 00 02: n = 2 at offset 9 of the fake header
        const Frame next = make_frame(51, 6000, 3, 9);
        Bytes bytes = encode({tricky});
        bytes.back() ^= 0x01; // break its CRC
        const Bytes enc = encode({next});
        bytes.insert(bytes.end(), enc.begin(), enc.end());
        const Decoded d = decode(bytes, 1);
        QCOMPARE(d.frames.size(), std::size_t{1});
        QCOMPARE(d.frames[0].seq, std::uint16_t{51});
        QCOMPARE(d.stats.crc_errors, std::size_t{1});
        QCOMPARE(d.stats.bad_headers, std::size_t{0});
        QCOMPARE(d.stats.resyncs, std::size_t{0});
    }

    void bad_headers_data() {
        QTest::addColumn<int>("offset");
        QTest::addColumn<int>("value");
        QTest::newRow("n = 0") << 9 << 0;
        QTest::newRow("n = 65") << 9 << 65;
        QTest::newRow("n = 255") << 9 << 255;
        QTest::newRow("type 2") << 2 << 2;
        QTest::newRow("type 0") << 2 << 0;
    }
    void bad_headers() {
        QFETCH(int, offset);
        QFETCH(int, value);
        const std::vector<Frame> frames = some_frames(3);
        Bytes first = encode({frames[0]});
        first[static_cast<std::size_t>(offset)] = static_cast<std::uint8_t>(value);
        Bytes bytes = first;
        const Bytes rest = encode({frames[1], frames[2]});
        bytes.insert(bytes.end(), rest.begin(), rest.end());
        const Decoded d = decode(bytes, 1);
        QVERIFY(same_frames(d.frames, {frames[1], frames[2]}));
        QCOMPARE(d.stats.bad_headers, std::size_t{1});
        QCOMPARE(d.stats.resyncs, std::size_t{1});
        QCOMPARE(d.stats.crc_errors, std::size_t{0});
        QCOMPARE(accounted_bytes(d), bytes.size());
    }

    void reply_after_the_frames() {
        const std::vector<Frame> frames = some_frames(3);
        Bytes bytes = encode(frames);
        const std::string stop = "OK 1234\r\n";
        bytes.insert(bytes.end(), stop.begin(), stop.end());
        for (std::size_t chunk : {std::size_t{1}, bytes.size()}) {
            FrameDecoder d;
            d.expect_reply(true);
            std::vector<Frame> got;
            for (std::size_t i = 0; i < bytes.size(); i += chunk) {
                d.feed(std::span(bytes).subspan(i, std::min(chunk, bytes.size() - i)), got);
            }
            QVERIFY(same_frames(got, frames));
            const auto reply = d.take_reply();
            QVERIFY(reply.has_value());
            QCOMPARE(QString::fromStdString(*reply), QStringLiteral("OK 1234"));
            QVERIFY(!d.take_reply().has_value());
            QCOMPARE(d.stats().resyncs, std::size_t{0});
            QCOMPARE(d.stats().reply_bytes, stop.size());
        }
        // Not expecting a reply, the same text is garbage.
        const Decoded plain = decode(bytes, bytes.size());
        QCOMPARE(plain.stats.resyncs, std::size_t{1});
        QCOMPARE(plain.stats.skipped_bytes, stop.size());
        // A broken last frame followed by the reply: its length is trusted.
        Bytes broken = encode(frames);
        broken[broken.size() - 5] ^= 0x08;
        broken.insert(broken.end(), stop.begin(), stop.end());
        const Decoded b = decode(broken, 1, true, true);
        QCOMPARE(b.frames.size(), std::size_t{2});
        QCOMPARE(b.stats.crc_errors, std::size_t{1});
        QCOMPARE(b.stats.resyncs, std::size_t{0});
        QCOMPARE(b.stats.reply_bytes, stop.size());
    }

    void chunking_never_changes_the_result() {
        std::mt19937 rng(11);
        for (int trial = 0; trial < 50; ++trial) {
            Bytes bytes;
            for (int k = 0; k < 8; ++k) {
                Bytes enc = encode({make_frame(static_cast<std::uint16_t>(k), 0, 1 + rng() % 64,
                                               static_cast<int>(rng() % 1000))});
                if (rng() % 4 == 0) {
                    enc[rng() % enc.size()] ^= static_cast<std::uint8_t>(1 + rng() % 255);
                }
                bytes.insert(bytes.end(), enc.begin(), enc.end());
                if (rng() % 3 == 0) {
                    for (unsigned g = rng() % 30; g > 0; --g) {
                        bytes.push_back(static_cast<std::uint8_t>(rng())); // may hold 0xA5
                    }
                }
            }
            const Decoded whole = decode(bytes, bytes.size());
            const Decoded bytewise = decode(bytes, 1);
            QVERIFY(same_frames(whole.frames, bytewise.frames));
            QCOMPARE(whole.stats.resyncs, bytewise.stats.resyncs);
            QCOMPARE(whole.stats.crc_errors, bytewise.stats.crc_errors);
            QCOMPARE(accounted_bytes(whole), bytes.size());
            QCOMPARE(accounted_bytes(bytewise), bytes.size());
        }
    }

    // ---------------------------------------------------------------------------- gaps

    void gaps_from_ticks_data() {
        QTest::addColumn<QList<int>>("sizes"); // n of each frame the board made
        QTest::addColumn<QList<int>>("lost");  // indices of the frames that never arrived
        QTest::addColumn<int>("first_seq");
        QTest::addColumn<qint64>("first_tick");
        const QList<int> uniform(40, 32);
        QTest::newRow("no gap") << uniform << QList<int>{} << 3 << qint64{1000};
        QTest::newRow("one frame") << uniform << QList<int>{10} << 3 << qint64{1000};
        QTest::newRow("runs") << uniform << QList<int>{5, 6, 7, 20, 30} << 3 << qint64{1000};
        QTest::newRow("across the seq wrap")
            << uniform << QList<int>{9, 10, 11} << 65530 << qint64{1000};
        QTest::newRow("across the tick wrap")
            << uniform << QList<int>{15, 16} << 0 << qint64{4294967296LL - 60000};
        QList<int> varied;
        for (int k = 0; k < 40; ++k) {
            varied << 1 + (k * 29) % 64;
        }
        QTest::newRow("frames of varying size")
            << varied << QList<int>{4, 12, 13, 14, 27} << 100 << qint64{777};
    }
    void gaps_from_ticks() {
        QFETCH(QList<int>, sizes);
        QFETCH(QList<int>, lost);
        QFETCH(int, first_seq);
        QFETCH(qint64, first_tick);
        const double rate = 6660.0 * 1.0173; // the true rate, 1.7 % off the nominal 6660 Hz
        std::vector<MemsRecord::Frame> frames;
        std::size_t sample = 0;
        std::size_t expected_missing = 0;
        std::size_t expected_gaps = 0;
        bool prev_lost = false;
        for (int k = 0; k < sizes.size(); ++k) {
            const auto tick = static_cast<std::uint32_t>(
                (first_tick + std::llround(static_cast<double>(sample) * 1e6 / rate)) &
                0xFFFFFFFFLL);
            const bool is_lost = lost.contains(k);
            if (is_lost) {
                expected_missing += static_cast<std::size_t>(sizes[k]);
                expected_gaps += prev_lost ? 0 : 1;
            } else {
                frames.push_back(rec_frame(static_cast<std::uint16_t>(first_seq + k), tick,
                                           static_cast<std::size_t>(sizes[k])));
            }
            prev_lost = is_lost;
            sample += static_cast<std::size_t>(sizes[k]);
        }
        const auto gaps = txb::estimate_gaps(frames, 6660.0);
        QCOMPARE(gaps.size(), expected_gaps);
        std::size_t missing = 0;
        for (const auto& g : gaps) {
            QVERIFY(g.from_ticks);
            missing += g.missing_samples;
        }
        QCOMPARE(missing, expected_missing);
        const double measured = txb::measured_rate_hz(frames, 6660.0);
        QVERIFY2(std::abs(measured / rate - 1.0) < 1e-4, qPrintable(QString::number(measured)));
    }

    void gaps_without_usable_ticks_use_the_neighbours() {
        std::vector<MemsRecord::Frame> frames{rec_frame(10, 0, 20), rec_frame(11, 0, 20),
                                              rec_frame(14, 0, 20), rec_frame(15, 0, 20)};
        const auto gaps = txb::estimate_gaps(frames, 1000.0);
        QCOMPARE(gaps.size(), std::size_t{1});
        QCOMPARE(gaps[0].before_frame, std::size_t{2});
        QCOMPARE(gaps[0].lost_frames, std::size_t{2});
        QCOMPARE(gaps[0].missing_samples, std::size_t{40});
        QVERIFY(!gaps[0].from_ticks);
        // With the nominal rate when no pair of consecutive frames measures it.
        std::vector<MemsRecord::Frame> two{rec_frame(1, 0, 10), rec_frame(3, 20000, 10)};
        const auto g2 = txb::estimate_gaps(two, 1000.0);
        QCOMPARE(g2.size(), std::size_t{1});
        QCOMPARE(g2[0].missing_samples, std::size_t{10});
        QVERIFY(g2[0].from_ticks);
    }

    // ---------------------------------------------------------------------------- lines

    void replies_data() {
        QTest::addColumn<QString>("line");
        QTest::addColumn<bool>("valid");
        QTest::addColumn<bool>("ok");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("text");
        QTest::newRow("OK") << "OK" << true << true << 0 << "";
        QTest::newRow("OK value") << "OK 6660" << true << true << 0 << "6660";
        QTest::newRow("OK cr") << "OK 2\r" << true << true << 0 << "2";
        QTest::newRow("ERR") << "ERR 3 sensor not ready" << true << false << 3
                             << "sensor not ready";
        QTest::newRow("ERR code only") << "ERR 12" << true << false << 12 << "";
        QTest::newRow("ERR no code") << "ERR sensor" << false << false << 0 << "";
        QTest::newRow("OKAY") << "OKAY" << false << false << 0 << "";
        QTest::newRow("empty") << "" << false << false << 0 << "";
        QTest::newRow("binary") << "\xA5Z\x01" << false << false << 0 << "";
    }
    void replies() {
        QFETCH(QString, line);
        QFETCH(bool, valid);
        QFETCH(bool, ok);
        QFETCH(int, code);
        QFETCH(QString, text);
        const auto r = txb::parse_reply(line.toStdString());
        QCOMPARE(r.ok(), valid);
        if (valid) {
            QCOMPARE(r->ok, ok);
            QCOMPARE(r->code, code);
            QCOMPARE(QString::fromStdString(r->text), text);
        } else {
            QVERIFY(r.error().message.find("neither") != std::string::npos);
        }
    }

    void identity_fields() {
        const auto id = txb::parse_identity("TXB/1,Acme,LSM6DSO,SN-42,fw 1.2");
        QVERIFY(id.ok());
        QCOMPARE(QString::fromStdString(id->vendor), QStringLiteral("Acme"));
        QCOMPARE(QString::fromStdString(id->part), QStringLiteral("LSM6DSO"));
        QCOMPARE(QString::fromStdString(id->serial), QStringLiteral("SN-42"));
        QCOMPARE(QString::fromStdString(id->firmware), QStringLiteral("fw 1.2"));
        QVERIFY(!txb::parse_identity("TXB/1,Acme,LSM6DSO,SN-42").ok());
        QVERIFY(!txb::parse_identity("TXB/2,Acme,LSM6DSO,SN-42,1").ok());
        QVERIFY(txb::parse_identity("SCPI,a,b,c,d").error().message.find("TXB/1") !=
                std::string::npos);
    }

    void numbers_and_lines() {
        QCOMPARE(*txb::parse_number("6660", "ODR?"), 6660.0);
        QCOMPARE(*txb::parse_number(" 0.5 ", "RANGE?"), 0.5);
        QVERIFY(!txb::parse_number("abc", "ODR?").ok());
        QVERIFY(!txb::parse_number("12 Hz", "ODR?").ok());
        QVERIFY(!txb::parse_number("inf", "ODR?").ok());
        QVERIFY(!txb::parse_number("", "ODR?").ok());
        QCOMPARE(QString::fromStdString(txb::format_number(6660.0)), QStringLiteral("6660"));
        QCOMPARE(QString::fromStdString(txb::format_number(208.125)), QStringLiteral("208.125"));

        const std::string s = "OK 1\r\nERR 2 x\nOK";
        Bytes buf(s.begin(), s.end());
        QCOMPARE(QString::fromStdString(*txb::take_line(buf)), QStringLiteral("OK 1"));
        QCOMPARE(QString::fromStdString(*txb::take_line(buf)), QStringLiteral("ERR 2 x"));
        QVERIFY(!txb::take_line(buf).has_value());
        QCOMPARE(buf.size(), std::size_t{2});

        const txb::Command c = txb::parse_command("  range 4\r");
        QCOMPARE(QString::fromStdString(c.name), QStringLiteral("RANGE"));
        QCOMPARE(QString::fromStdString(c.argument), QStringLiteral("4"));
        QCOMPARE(QString::fromStdString(txb::parse_command("*idn?").name), QStringLiteral("*IDN?"));
    }
};

QTEST_GUILESS_MAIN(TestTxbProtocol)
#include "test_txb_protocol.moc"
