// The simulated rig as a bench (simulated_rig.hpp): configuration and its JSON form,
// determinism by seed, concurrent instruments on one time axis, the exciter's limits and
// settling, the MEMS board's frames and ticks, the sample stream, the real-time clock with its
// stop token, and every fault on demand (dropped and corrupted frames, a stall, a disconnect,
// DAQ overload, an amplitude that will not settle).
#include "near.hpp"
#include "sim_bench.hpp"

#include <triaxcal/engine/quality.hpp>
#include <triaxcal/session/acquisition.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <stop_token>
#include <thread>

using namespace triaxcal;
using namespace triaxcal::test;
namespace sim = triaxcal::rig::sim;

namespace {

/// Drives the exciter and records DAQ and MEMS one after the other: a fixed call sequence.
struct Session {
    rig::DaqRecord daq;
    rig::MemsRecord mems;
};

Session run_session(Bench& b) {
    Session s;
    b.fixture->set_mounting({"P35", 35.0, 30.0, "x,y,z", true});
    b.exciter->set_frequency(250.0);
    b.exciter->set_drive(0.5);
    b.exciter->set_enabled(true);
    b.rig.wait(0.2);
    s.daq = *b.daq->acquire(0.5, {});
    s.mems = *b.board->record(0.5, {});
    return s;
}

std::map<std::uint16_t, std::vector<std::int32_t>> frames_by_seq(const rig::MemsRecord& r) {
    std::map<std::uint16_t, std::vector<std::int32_t>> out;
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
        const std::size_t first = r.frames[i].first_sample * 3;
        const std::size_t n = r.frames[i].count * std::size_t{3};
        out[r.frames[i].seq] =
            std::vector<std::int32_t>(r.samples.begin() + static_cast<std::ptrdiff_t>(first),
                                      r.samples.begin() + static_cast<std::ptrdiff_t>(first + n));
    }
    return out;
}

} // namespace

class TestSimulatedRig : public QObject {
    Q_OBJECT

private slots:
    void json_round_trip();
    void json_errors_name_the_field();
    void invalid_configuration_is_refused();
    void same_seed_same_records();
    void restart_forgets_the_history();
    void concurrent_records_share_the_time_axis();
    void exciter_limits();
    void amplitude_settles_after_a_change();
    void board_frames_and_ticks();
    void stream_continues_the_board();
    void dropped_and_corrupted_frames_are_gaps();
    void stall_keeps_the_data();
    void disconnect_keeps_the_data();
    void daq_overload();
    void amplitude_that_will_not_settle();
    void real_time_clock_honours_stop();
};

void TestSimulatedRig::json_round_trip() {
    sim::SimConfig c = sim::default_sim_config(77);
    c.faults.stall_at_s = 12.5;
    c.mounting = {"P55", 55.0, -30.0, "x,-y,-z", false};
    const QJsonObject j = sim::to_json(c);
    const auto back = sim::sim_config_from_json(j);
    QVERIFY2(back, back ? "" : back.error().message.c_str());
    QCOMPARE(sim::to_json(*back), j);
    QCOMPARE(back->mems.gain, c.mems.gain);
    QCOMPARE(*back->faults.stall_at_s, 12.5);
    QCOMPARE(back->reference.certificate.rows.size(), c.reference.certificate.rows.size());
    // Through text, as the database stores it.
    const auto parsed =
        sim::sim_config_from_json(QJsonDocument::fromJson(QJsonDocument(j).toJson()).object());
    QVERIFY(parsed);
    QCOMPARE(sim::to_json(*parsed), j);
    // Left-out fields take the seed's defaults.
    const auto minimal = sim::sim_config_from_json(QJsonObject{{"seed", 77}});
    QVERIFY(minimal);
    QCOMPARE(sim::to_json(*minimal), sim::to_json(sim::default_sim_config(77)));
    // Different seeds draw a different device.
    QVERIFY(sim::default_sim_config(78).mems.gain != c.mems.gain);
    QVERIFY(std::abs(c.mems.odr_error) <= 0.02);
}

void TestSimulatedRig::json_errors_name_the_field() {
    QJsonObject j = sim::to_json(sim::default_sim_config(1));
    QJsonObject mems = j["mems"].toObject();
    mems["gain"] = QJsonArray{QJsonArray{1, 0, 0}, QJsonArray{0, 1}, QJsonArray{0, 0, 1}};
    j["mems"] = mems;
    const auto r = sim::sim_config_from_json(j);
    QVERIFY(!r);
    QVERIFY2(r.error().message.find("mems.gain[1]") != std::string::npos,
             r.error().message.c_str());

    QJsonObject k = sim::to_json(sim::default_sim_config(1));
    QJsonObject daq = k["daq"].toObject();
    daq["resolution_bits"] = "twenty-four";
    k["daq"] = daq;
    const auto r2 = sim::sim_config_from_json(k);
    QVERIFY(!r2);
    QVERIFY2(r2.error().message.find("daq.resolution_bits") != std::string::npos,
             r2.error().message.c_str());
}

void TestSimulatedRig::invalid_configuration_is_refused() {
    sim::SimConfig c = sim::default_sim_config(1);
    c.mounting.plane_id = "P42";
    const auto r = sim::SimulatedRig::create(c);
    QVERIFY(!r);
    QVERIFY(r.error().message.find("P42") != std::string::npos);
    c = sim::default_sim_config(1);
    c.mems.odr_hz = 1000.0;
    QVERIFY(!sim::SimulatedRig::create(c));
}

// The same configuration and the same calls give bit-identical records; another seed does not.
void TestSimulatedRig::same_seed_same_records() {
    Bench a = Bench::make(sim::default_sim_config(4));
    Bench b = Bench::make(sim::default_sim_config(4));
    Bench c = Bench::make(sim::default_sim_config(5));
    const Session sa = run_session(a);
    const Session sb = run_session(b);
    const Session sc = run_session(c);
    QCOMPARE(sa.daq.channels, sb.daq.channels);
    QCOMPARE(sa.mems.samples, sb.mems.samples);
    QVERIFY(sa.daq.channels != sc.daq.channels);
    QVERIFY(sa.mems.samples != sc.mems.samples);
    QCOMPARE(a.rig.now(), b.rig.now());
}

// After restart(key) the records depend on the key and the commands that follow only: a bench
// with a history and a fresh one record the same bytes; another key gives other noise.
void TestSimulatedRig::restart_forgets_the_history() {
    Bench a = Bench::make(sim::default_sim_config(4));
    Bench b = Bench::make(sim::default_sim_config(4));
    Bench c = Bench::make(sim::default_sim_config(4));
    run_session(a);
    a.exciter->set_frequency(80.0);
    a.rig.wait(3.0);
    a.rig.restart(5);
    b.rig.restart(5);
    c.rig.restart(6);
    const Session sa = run_session(a);
    const Session sb = run_session(b);
    const Session sc = run_session(c);
    QCOMPARE(sa.daq.channels, sb.daq.channels);
    QCOMPARE(sa.mems.samples, sb.mems.samples);
    QVERIFY(sa.daq.channels != sc.daq.channels);
    QVERIFY(sa.mems.samples != sc.mems.samples);
    QCOMPARE(a.rig.now(), b.rig.now());
    QVERIFY(a.rig.now() >= 6 * 120.0); // the clock moved on to the key's time
}

// A DAQ record and a MEMS record started on two threads after the same command cover the same
// world time, whatever the threads' timing: the result equals the sequential one, and both
// records start at the command's time.
void TestSimulatedRig::concurrent_records_share_the_time_axis() {
    for (int repeat = 0; repeat < 3; ++repeat) {
        Bench seq = Bench::make(sim::default_sim_config(21));
        Bench par = Bench::make(sim::default_sim_config(21));
        for (Bench* b : {&seq, &par}) {
            QVERIFY(b->fixture->set_mounting({"P15", 15.0, 45.0, "x,y,z", true}));
            QVERIFY(b->exciter->set_frequency(500.0));
            QVERIFY(b->exciter->set_drive(0.4));
            QVERIFY(b->exciter->set_enabled(true));
            b->rig.wait(0.25);
        }
        const double t0 = par.rig.now();
        const auto d = seq.daq->acquire(1.0, {});
        const auto m = seq.board->record(1.0, {});
        // DAQ and MEMS on their own instrument threads at once, as the sequencer records.
        const auto both = session::record_point(*par.hosts, 1.0, true, {});
        QVERIFY2(both, both ? "" : both.error().message.c_str());
        QVERIFY(d && m && both->mems);
        QCOMPARE(both->daq.channels, d->channels);
        QCOMPARE(both->mems->samples, m->samples);
        QCOMPARE(both->mems->frames.front().tick_us, m->frames.front().tick_us);
        // The board's first sample is the sensor's first at or after the command's time t0:
        // its tick is t0 in board microseconds plus less than one sample period.
        const double odr = par.rig.mems_odr_true_hz();
        const sim::MemsModel& mm = par.rig.config().mems;
        const double t0_ticks = t0 * 1e6 * (1.0 + mm.mcu_clock_ppm * 1e-6);
        const std::uint32_t t0_tick = static_cast<std::uint32_t>(
            static_cast<std::uint64_t>(std::floor(t0_ticks)) + mm.tick_offset_us);
        const std::uint32_t after = both->mems->frames.front().tick_us - t0_tick;
        QVERIFY2(after <= static_cast<std::uint32_t>(1e6 / odr + 1.0),
                 qPrintable(QString("first sample %1 µs after the command").arg(after)));
        QVERIFY(par.rig.now() >= t0 + 1.0 - 32.0 / odr);
    }
}

void TestSimulatedRig::exciter_limits() {
    Bench b = Bench::make(sim::default_sim_config(1));
    const rig::ExciterLimits lim = b.exciter->limits();
    QCOMPARE(lim.min_frequency_hz, 5.0);
    // Above the default plan's last frequency, 3150 Hz (session::default_calibration_plan).
    QCOMPARE(lim.max_frequency_hz, 3200.0);
    auto r = b.exciter->set_frequency(4.0);
    QVERIFY(!r);
    QVERIFY(r.error().message.find("5-3200 Hz") != std::string::npos);
    QVERIFY(b.exciter->set_frequency(3150.0));
    QVERIFY(!b.exciter->set_frequency(3300.0));
    QCOMPARE(b.exciter->state().frequency_hz, 3150.0);
    QVERIFY(!b.exciter->set_drive(lim.max_drive * 1.1));
    QVERIFY(b.exciter->set_frequency(5.0));
    // 1.5 V at 5 Hz: about 30 m/s², 86 mm of stroke: refused, naming the stroke.
    r = b.exciter->set_drive(1.5);
    QVERIFY(!r);
    QVERIFY2(r.error().message.find("stroke") != std::string::npos, r.error().message.c_str());
    QVERIFY(b.exciter->set_drive(0.5));
    // Raising the frequency keeps the stroke; back to 5 Hz with that drive is refused again.
    QVERIFY(b.exciter->set_frequency(100.0));
    QVERIFY(b.exciter->set_drive(1.5));
    QVERIFY(!b.exciter->set_frequency(5.0));
    QCOMPARE(b.exciter->state().frequency_hz, 100.0);
    QCOMPARE(b.exciter->state().drive, 1.5);
}

// After a change the armature amplitude moves with the exciter's time constant: a record taken
// at once sees the transient (the engine's stability figure shows it), one after a wait does not.
void TestSimulatedRig::amplitude_settles_after_a_change() {
    Bench b = Bench::make(sim::default_sim_config(6));
    const double f = 200.0;
    QVERIFY(set_level(b, f, 5.0));
    QVERIFY(b.exciter->set_drive(b.exciter->state().drive * 2.0));
    const auto at_once = b.daq->acquire(0.2, {});
    b.rig.wait(0.5);
    const auto later = b.daq->acquire(0.2, {});
    QVERIFY(at_once && later);
    const auto v1 = engine::amplitude_variation_percent(at_once->channels[0], 50000.0, f, 8);
    const auto v2 = engine::amplitude_variation_percent(later->channels[0], 50000.0, f, 8);
    QVERIFY(v1 && v2);
    QVERIFY2(*v1 > 10.0, qPrintable(QString("at once: %1 %").arg(*v1)));
    QVERIFY2(*v2 < 0.05, qPrintable(QString("later: %1 %").arg(*v2)));
    // The first 5 ms (one period) follow 1 − 0.5·e^{−t/τ} of the new amplitude, on average.
    const double tau = b.rig.config().exciter.settle_time_constant_s;
    const auto head =
        engine::fit_sine3(std::span(at_once->channels[0]).subspan(0, 250), 50000.0, f);
    const auto tail = engine::fit_sine3(later->channels[0], 50000.0, f);
    QVERIFY(head && tail);
    const double mean_factor = 1.0 - 0.5 * tau / 0.005 * (1.0 - std::exp(-0.005 / tau));
    TC_COMPARE_REL(head->amplitude_peak / tail->amplitude_peak, mean_factor, 0.02);
}

// Frames of 32 samples, seq +1 per frame, ticks in the board's microseconds at the true ODR.
void TestSimulatedRig::board_frames_and_ticks() {
    Bench b = Bench::make(sim::default_sim_config(9));
    const auto id = b.board->identity();
    QVERIFY(id);
    QCOMPARE(id->serial, b.rig.config().mems.identity.serial);
    QCOMPARE(*b.board->set_odr(3000.0), 3330.0); // the next rate up
    QCOMPARE(*b.board->set_range(3.0), 4.0);
    QVERIFY(!b.board->set_range(20.0));
    const auto rec = b.board->record(1.0, {});
    QVERIFY(rec && rec->complete());
    const double odr = b.rig.mems_odr_true_hz();
    QCOMPARE(rec->settings.odr_hz, 3330.0);
    QCOMPARE(rec->settings.lsb_per_g, 8192.0);
    QCOMPARE(rec->sample_count(), rec->frames.size() * 32);
    QCOMPARE(rec->frames.size(), static_cast<std::size_t>(std::floor(odr) / 32));
    const double ppm = b.rig.config().mems.mcu_clock_ppm;
    for (std::size_t i = 1; i < rec->frames.size(); ++i) {
        QCOMPARE(rec->frames[i].seq, static_cast<std::uint16_t>(rec->frames[i - 1].seq + 1));
        const std::uint32_t dt = rec->frames[i].tick_us - rec->frames[i - 1].tick_us;
        TC_COMPARE_ABS(static_cast<double>(dt), 32e6 / odr * (1.0 + ppm * 1e-6), 1.0);
    }
}

// The stream for the TXB/1 emulator: the sensor's samples from now on, the board's ODR and
// range followed; without noise it continues exactly what the board records.
void TestSimulatedRig::stream_continues_the_board() {
    sim::SimConfig c = sim::default_sim_config(10);
    c.mems.noise_ug_per_rthz = 0.0;
    Bench b = Bench::make(c);
    QVERIFY(b.fixture->set_mounting({"P35", 35.0, 15.0, "x,y,z", true}));
    QVERIFY(set_level(b, 120.0, 10.0));
    b.rig.wait(0.1);
    const auto stream = b.rig.open_mems_stream();
    const sim::MemsStreamInfo info = stream->info();
    QCOMPARE(info.odr_true_hz, b.rig.mems_odr_true_hz());
    QCOMPARE(info.settings.lsb_per_g, 8192.0);
    const std::uint64_t tick = stream->next_tick_us();
    std::vector<std::int16_t> xyz;
    stream->next(700, xyz);
    stream->next(900, xyz);
    QCOMPARE(xyz.size(), std::size_t{4800});
    const auto rec = b.board->record(0.5, {});
    QVERIFY(rec);
    QCOMPARE(rec->frames.front().tick_us, static_cast<std::uint32_t>(tick));
    int max_diff = 0;
    for (std::size_t i = 0; i < xyz.size(); ++i) {
        max_diff = std::max(max_diff, std::abs(xyz[i] - rec->samples[i]));
    }
    QVERIFY2(max_diff <= 1, qPrintable(QString("largest difference %1 LSB").arg(max_diff)));
    // A range change reaches the stream.
    QCOMPARE(*b.board->set_range(16.0), 16.0);
    QCOMPARE(stream->info().settings.lsb_per_g, 2048.0);
}

// Lost frames show as gaps at the right places, corrupted ones also as CRC errors; the frames
// that arrive hold exactly the samples of a fault-free board (faults draw from their own
// generator).
void TestSimulatedRig::dropped_and_corrupted_frames_are_gaps() {
    Bench clean = Bench::make(sim::default_sim_config(12));
    Bench faulty = Bench::make(sim::default_sim_config(12));
    sim::SimFaults f;
    f.frame_drop_probability = 0.04;
    f.frame_corrupt_probability = 0.03;
    faulty.rig.set_faults(f);
    clean.rig.set_faults({});
    const auto a = clean.board->record(3.0, {});
    const auto b = faulty.board->record(3.0, {});
    QVERIFY(a && b);
    QVERIFY(a->complete());
    QVERIFY(!b->complete());
    QVERIFY(b->crc_errors > 0);
    QVERIFY(!b->gaps.empty());
    // Every seq jump is a gap of 32 samples per missing frame, where the samples are missing
    // (the board's seq starts at 0, so frames lost before the first one are a gap too).
    std::size_t g = 0;
    const std::size_t leading = b->frames.front().seq;
    if (leading > 0) {
        QCOMPARE(b->gaps[0].at_sample, std::size_t{0});
        QCOMPARE(b->gaps[0].missing_samples, leading * 32);
        ++g;
    }
    std::size_t seq_missing = leading;
    for (std::size_t i = 1; i < b->frames.size(); ++i) {
        const std::size_t jump =
            static_cast<std::uint16_t>(b->frames[i].seq - b->frames[i - 1].seq) - 1u;
        if (jump > 0) {
            QVERIFY(g < b->gaps.size());
            QCOMPARE(b->gaps[g].at_sample, b->frames[i].first_sample);
            QCOMPARE(b->gaps[g].missing_samples, jump * 32);
            ++g;
            seq_missing += jump;
        }
    }
    QCOMPARE(g, b->gaps.size());
    QCOMPARE(b->missing_samples(), seq_missing * 32);
    const std::size_t trailing = a->frames.size() - 1 - b->frames.back().seq;
    QCOMPARE(b->sample_count() + b->missing_samples() + trailing * 32, a->sample_count());
    const auto clean_frames = frames_by_seq(*a);
    for (const auto& [seq, samples] : frames_by_seq(*b)) {
        QCOMPARE(samples, clean_frames.at(seq));
    }
}

// A stall: the data before it is kept, the fault says the board stopped sending for 1 s, the
// clock has moved on by the reader's timeout; after the stall the board records again.
void TestSimulatedRig::stall_keeps_the_data() {
    Bench b = Bench::make(sim::default_sim_config(14));
    Bench clean = Bench::make(sim::default_sim_config(14));
    QVERIFY(set_level(b, 80.0, 10.0));
    QVERIFY(set_level(clean, 80.0, 10.0));
    sim::SimFaults f;
    f.stall_at_s = b.rig.now() + 0.5;
    f.stall_duration_s = 2.0;
    b.rig.set_faults(f);
    clean.rig.set_faults({});
    const double t0 = b.rig.now();
    const auto rec = b.board->record(2.0, {});
    const auto ref = clean.board->record(2.0, {});
    QVERIFY(rec && ref);
    QVERIFY(rec->fault);
    QVERIFY2(rec->fault->message.find("stopped sending for 1 s") != std::string::npos,
             rec->fault->message.c_str());
    const double odr = b.rig.mems_odr_true_hz();
    TC_COMPARE_ABS(static_cast<double>(rec->sample_count()), 0.5 * odr, 33.0);
    QCOMPARE(std::vector<std::int32_t>(ref->samples.begin(),
                                       ref->samples.begin() +
                                           static_cast<std::ptrdiff_t>(rec->samples.size())),
             rec->samples);
    TC_COMPARE_ABS(b.rig.now(), t0 + 1.5, 0.01);
    // Still inside the stall: nothing at all, with the fault.
    const auto silent = b.board->record(0.2, {});
    QVERIFY(silent && silent->fault && silent->sample_count() == 0);
    b.rig.wait(1.0);
    const auto again = b.board->record(0.5, {});
    QVERIFY(again && again->complete());
}

void TestSimulatedRig::disconnect_keeps_the_data() {
    Bench b = Bench::make(sim::default_sim_config(15));
    sim::SimFaults f;
    f.disconnect_at_s = b.rig.now() + 0.3;
    b.rig.set_faults(f);
    const auto rec = b.board->record(1.0, {});
    QVERIFY(rec && rec->fault);
    QVERIFY(rec->fault->message.find("disappeared") != std::string::npos);
    TC_COMPARE_ABS(static_cast<double>(rec->sample_count()), 0.3 * b.rig.mems_odr_true_hz(), 33.0);
    const auto after = b.board->record(1.0, {});
    QVERIFY(!after);
    QVERIFY(after.error().message.find("reconnect") != std::string::npos);
    QVERIFY(!b.board->identity());
    b.rig.set_faults({}); // plugged in again
    QVERIFY(b.board->identity());
    QVERIFY(b.board->record(0.2, {}));
}

// A conditioner gain error of ×100 drives the reference channel over its range.
void TestSimulatedRig::daq_overload() {
    Bench b = Bench::make(sim::default_sim_config(16));
    QVERIFY(set_level(b, 160.0, 10.0));
    auto rec = b.daq->acquire(0.5, {});
    QVERIFY(rec);
    QCOMPARE(rec->overload, (std::vector<bool>{false, false}));
    sim::SimFaults f;
    f.reference_gain = 100.0;
    b.rig.set_faults(f);
    rec = b.daq->acquire(0.5, {});
    QVERIFY(rec);
    QCOMPARE(rec->overload, (std::vector<bool>{true, false}));
    const double top = *std::max_element(rec->channels[0].begin(), rec->channels[0].end());
    QVERIFY(top < 10.0 && top > 9.99);
    // A smaller range overloads on its own.
    QVERIFY(b.daq->configure({50000.0, {0.316, 10.0}}));
    b.rig.set_faults({});
    b.exciter->set_drive(b.exciter->state().drive * 3.0);
    rec = b.daq->acquire(0.5, {});
    QVERIFY(rec && rec->overload[0]);
    QVERIFY(!b.daq->configure({44100.0, {}}));
}

// With the modulation fault the amplitude loop cannot hold a_ref within ±2 %, and the engine's
// stability figure rejects every record; without it the same loop holds 0.2 %.
void TestSimulatedRig::amplitude_that_will_not_settle() {
    Bench b = Bench::make(sim::default_sim_config(17));
    const double f = 160.0;
    QVERIFY(set_level(b, f, 10.0));
    sim::SimFaults faults;
    faults.amplitude_modulation = 0.1;
    faults.amplitude_modulation_period_s = 3.0;
    b.rig.set_faults(faults);
    int within = 0;
    double drive = b.exciter->state().drive;
    for (int i = 0; i < 8; ++i) {
        QVERIFY(b.exciter->set_drive(drive));
        const auto rec = b.daq->acquire(1.0, {});
        QVERIFY(rec);
        const auto r = read_reference(b, *rec, f);
        QVERIFY2(r, r ? "" : r.error().message.c_str());
        const double a = r->a_ref_rms;
        within += std::abs(a / 10.0 - 1.0) <= 0.02 ? 1 : 0;
        const auto v = engine::amplitude_variation_percent(rec->channels[0], 50000.0, f, 8);
        QVERIFY(v);
        QVERIFY2(*v > 2.0, qPrintable(QString("variation %1 %").arg(*v)));
        drive *= 10.0 / a;
    }
    QVERIFY2(within < 6, qPrintable(QString("%1 of 8 records within ±2 %").arg(within)));
}

// Real time: a record takes its duration of world (wall) time; a stop ends it early with what
// was recorded, marked cancelled.
void TestSimulatedRig::real_time_clock_honours_stop() {
    sim::SimConfig c = sim::default_sim_config(18);
    c.realtime = true;
    Bench b = Bench::make(c);
    QVERIFY(b.exciter->set_enabled(true));
    QVERIFY(b.exciter->set_drive(0.5));
    const double t0 = b.rig.now();
    const auto short_rec = b.daq->acquire(0.05, {});
    QVERIFY(short_rec && !short_rec->cancelled);
    QCOMPARE(short_rec->channels[0].size(), std::size_t{2500});
    QVERIFY(b.rig.now() >= t0 + 0.05);

    std::stop_source daq_stop;
    std::stop_source mems_stop;
    Result<rig::DaqRecord> d = make_error("not run");
    Result<rig::MemsRecord> m = make_error("not run");
    {
        std::jthread td([&] { d = b.daq->acquire(30.0, daq_stop.get_token()); });
        std::jthread tm([&] { m = b.board->record(30.0, mems_stop.get_token()); });
        daq_stop.request_stop();
        mems_stop.request_stop();
    }
    QVERIFY(d && m);
    QVERIFY(d->cancelled && m->cancelled);
    QVERIFY(d->channels[0].size() < 30 * 50000);
    QCOMPARE(d->channels[0].size(), d->channels[1].size());
    QVERIFY(m->sample_count() < 30 * 6000);
}

QTEST_GUILESS_MAIN(TestSimulatedRig)
#include "test_simulated_rig.moc"
