// The amplitude loop and synchronous point records on the simulated rig (acquisition.hpp).
#include <triaxcal/engine/sinefit.hpp>
#include <triaxcal/session/acquisition.hpp>

#include <QTest>

#include <cmath>
#include <numbers>

using namespace triaxcal;
using namespace triaxcal::session;

namespace {

std::unique_ptr<rig::Rig> make_rig(const rig::sim::SimFaults& faults = {}) {
    rig::sim::SimConfig config = rig::sim::default_sim_config(3);
    config.faults = faults;
    rig::RigConfig rc;
    rc.simulation = rig::sim::to_json(config);
    auto r = rig::Rig::create(rc);
    if (!r) {
        qFatal("%s", r.error().message.c_str());
    }
    return std::move(r).value();
}

double s_ref(const rig::Rig& rig) { return rig.simulation()->config().reference.sensitivity_v_per_ms2; }

} // namespace

class TestAcquisition : public QObject {
    Q_OBJECT
private slots:
    void reachable_level_respects_the_stroke() {
        const rig::ExciterLimits limits{5.0, 3200.0, 2.5, 50.0, 0.05};
        QCOMPARE(reachable_level(limits, 80.0, 10.0), 10.0);
        // At 1 Hz, 10 m/s² RMS would need 716 mm p-p: the level drops to 90 % of the stroke.
        const double omega = 2.0 * std::numbers::pi;
        const double expected = 0.9 * 0.025 * omega * omega / std::numbers::sqrt2;
        QCOMPARE(reachable_level(limits, 1.0, 10.0), expected);
        // The armature's acceleration limit, with the same margin.
        QCOMPARE(reachable_level(limits, 80.0, 100.0), 45.0);
    }

    void the_loop_brings_a_ref_within_tolerance() {
        auto rig = make_rig();
        MeasurementRules rules;
        for (double f : {8.0, 80.0, 1000.0}) {
            const auto level = settle_level(*rig, f, s_ref(*rig), rules, 0.0, {});
            QVERIFY2(level.ok(), level ? "" : level.error().message.c_str());
            QVERIFY(std::abs(level->a_ref_rms / level->target_rms - 1.0) <= rules.level_tolerance);
            QVERIFY(level->tries >= 1 && level->tries <= rules.max_level_tries);
            // The level really is there: a record taken now agrees.
            const auto rec = record_point(*rig, 0.5, false, {});
            QVERIFY(rec.ok());
            const auto fit = engine::fit_sine3(rec->daq.channels[rec->reference_channel],
                                               rec->daq.sample_rate_hz, f);
            QVERIFY(fit.ok());
            QVERIFY(std::abs(fit->amplitude_rms() / s_ref(*rig) / level->target_rms - 1.0) <= 0.03);
        }
    }

    void an_amplitude_that_will_not_settle_gives_up_with_a_message() {
        rig::sim::SimFaults faults;
        faults.amplitude_modulation = 0.2;
        faults.amplitude_modulation_period_s = 0.7;
        auto rig = make_rig(faults);
        MeasurementRules rules;
        rules.max_level_tries = 5;
        const auto level = settle_level(*rig, 80.0, s_ref(*rig), rules, 0.0, {});
        QVERIFY(!level.ok());
        const QString m = QString::fromStdString(level.error().message);
        QVERIFY2(m.contains(QStringLiteral("did not settle")) && m.contains(QStringLiteral("80 Hz")) &&
                     m.contains(QStringLiteral("5 drive adjustments")),
                 qPrintable(m));
    }

    void a_point_records_daq_and_mems_together() {
        auto rig = make_rig();
        QVERIFY(settle_level(*rig, 160.0, s_ref(*rig), {}, 0.0, {}).ok());
        const auto rec = record_point(*rig, 1.0, true, {});
        QVERIFY2(rec.ok(), rec ? "" : rec.error().message.c_str());
        QVERIFY(rec->mems.has_value());
        QVERIFY(rec->mems->complete());
        const double seconds_daq = static_cast<double>(rec->daq.channels[0].size()) / rec->daq.sample_rate_hz;
        const double seconds_mems = static_cast<double>(rec->mems->sample_count()) / rec->mems->settings.odr_hz;
        QVERIFY(std::abs(seconds_daq - 1.0) < 1e-3);
        QVERIFY(std::abs(seconds_mems - 1.0) < 0.03); // nominal ODR: up to ±2 % off
        QVERIFY(rec->reference_range_v.has_value());
        QVERIFY(rec->reference_channel != rec->vibrometer_channel);
    }
};

QTEST_GUILESS_MAIN(TestAcquisition)
#include "test_acquisition.moc"
