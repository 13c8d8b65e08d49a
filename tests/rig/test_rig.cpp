// A bench built from a configuration: the default is the simulated rig, every instrument on
// its own thread, records taken concurrently see the same world; configuration errors name the
// instrument and the setting to fix.
#include <triaxcal/engine/sinefit.hpp>
#include <triaxcal/rig/rig.hpp>

#include <QJsonDocument>
#include <QTest>

#include <cmath>

using namespace triaxcal;
using namespace triaxcal::rig;

class TestRig : public QObject {
    Q_OBJECT
private slots:
    void default_rig_is_simulated_and_threaded() {
        auto rig = Rig::create(RigConfig{});
        QVERIFY2(rig.ok(), rig ? "" : rig.error().message.c_str());
        QVERIFY((*rig)->simulation() != nullptr);

        // Each instrument on its own thread, none on ours.
        std::vector<QThread*> threads = {
            (*rig)->exciter().call([](Exciter&, std::stop_token) { return QThread::currentThread(); }),
            (*rig)->daq().call([](Daq&, std::stop_token) { return QThread::currentThread(); }),
            (*rig)->vibrometer().call([](Vibrometer&, std::stop_token) { return QThread::currentThread(); }),
            (*rig)->mems_board().call([](MemsBoard&, std::stop_token) { return QThread::currentThread(); }),
            (*rig)->fixture().call([](Fixture&, std::stop_token) { return QThread::currentThread(); }),
        };
        for (std::size_t i = 0; i < threads.size(); ++i) {
            QVERIFY(threads[i] != QThread::currentThread());
            for (std::size_t j = i + 1; j < threads.size(); ++j) {
                QVERIFY(threads[i] != threads[j]);
            }
        }
    }

    void concurrent_records_see_the_same_excitation() {
        auto made = Rig::create(RigConfig{});
        QVERIFY(made.ok());
        Rig& rig = **made;
        QVERIFY(rig.fixture().call([](Fixture& f, std::stop_token) {
            return f.set_mounting({"P00", 0.0, 0.0, "x,y,z", true});
        }).ok());
        const double f_hz = 80.0;
        QVERIFY(rig.exciter().call([f_hz](Exciter& e, std::stop_token) {
            auto a = e.set_frequency(f_hz);
            auto b = e.set_drive(0.5);
            auto c = e.set_enabled(true);
            return a.ok() && b.ok() && c.ok();
        }));
        rig.simulation()->wait(2.0);

        // Both records run at the same time on their own threads.
        auto daq_job = rig.daq().submit([](Daq& d, std::stop_token stop) { return d.acquire(1.0, stop); });
        auto mems_job = rig.mems_board().submit(
            [](MemsBoard& m, std::stop_token stop) { return m.record(1.0, stop); });
        daq_job.future.waitForFinished();
        mems_job.future.waitForFinished();
        const Result<DaqRecord> daq = daq_job.future.result();
        const Result<MemsRecord> mems = mems_job.future.result();
        QVERIFY2(daq.ok(), daq ? "" : daq.error().message.c_str());
        QVERIFY2(mems.ok(), mems ? "" : mems.error().message.c_str());
        QVERIFY(mems->complete());

        // The reference channel's acceleration (through the configured sensitivity) and the
        // level MEMS's z axis (through its true S_zz) measure the same vertical amplitude.
        const auto ref = daq->channel_index(DaqChannelRole::reference_accelerometer);
        QVERIFY2(ref, "the simulated DAQ has no reference channel");
        const auto fit_ref = engine::fit_sine3(daq->channels[*ref], daq->sample_rate_hz, f_hz);
        QVERIFY(fit_ref.ok());
        const double s_ref = rig.simulation()->config().reference.sensitivity_v_per_ms2;
        const double a_ref = fit_ref->amplitude_rms() / s_ref;

        std::vector<double> z(mems->sample_count());
        for (std::size_t n = 0; n < z.size(); ++n) {
            z[n] = mems->samples[3 * n + 2];
        }
        const double odr = rig.simulation()->mems_odr_true_hz();
        const auto fit_z = engine::fit_sine3(z, odr, f_hz);
        QVERIFY(fit_z.ok());
        const double s_zz = rig.simulation()->mems_sensitivity_at(f_hz)(2, 2);
        const double a_mems = fit_z->amplitude_rms() / s_zz;
        QVERIFY2(std::abs(a_mems / a_ref - 1.0) < 0.02,
                 qPrintable(QStringLiteral("a_ref %1, MEMS %2").arg(a_ref).arg(a_mems)));
        QVERIFY(a_ref > 0.1);
    }

    void missing_serial_port_names_the_instrument() {
        RigConfig config;
        config.mems_board.driver = "txb-serial";
        config.mems_board.options.insert(QStringLiteral("port"), QStringLiteral("/dev/does-not-exist"));
        auto rig = Rig::create(config, QStringLiteral("rig.json"));
        QVERIFY(!rig.ok());
        const QString message = QString::fromStdString(rig.error().message);
        QVERIFY2(message.startsWith(QStringLiteral("rig.json: mems_board (driver \"txb-serial\"): ")),
                 qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("/dev/does-not-exist")), qPrintable(message));

        config.mems_board.options = QJsonObject();
        rig = Rig::create(config, QStringLiteral("rig.json"));
        QVERIFY(!rig.ok());
        QVERIFY(QString::fromStdString(rig.error().message).contains(QStringLiteral("mems_board.options.port")));
    }

    void simulated_instruments_need_the_simulated_fixture() {
        RigConfig config;
        config.fixture.driver = "manual";
        auto rig = Rig::create(config, QStringLiteral("rig.json"));
        QVERIFY(!rig.ok());
        QVERIFY(QString::fromStdString(rig.error().message).contains(QStringLiteral("fixture")));
    }

    void bad_simulation_names_the_field() {
        RigConfig config;
        config.simulation = QJsonDocument::fromJson(R"({"seed": "seven"})").object();
        auto rig = Rig::create(config, QStringLiteral("rig.json"));
        QVERIFY(!rig.ok());
        QVERIFY2(QString::fromStdString(rig.error().message).startsWith(QStringLiteral("rig.json: simulation: ")),
                 rig.error().message.c_str());
    }
};

QTEST_GUILESS_MAIN(TestRig)
#include "test_rig.moc"
