// The rig configuration, the driver registration list and the operator-set instruments.
#include <triaxcal/rig/manual_instruments.hpp>
#include <triaxcal/rig/rig.hpp>
#include <triaxcal/rig/rig_config.hpp>

#include <QJsonDocument>
#include <QTest>

using namespace triaxcal;
using namespace triaxcal::rig;

namespace {

QJsonObject parse(const char* text) {
    QJsonParseError e{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray(text), &e);
    return doc.object();
}

} // namespace

class TestRigConfig : public QObject {
    Q_OBJECT
private slots:
    void empty_configuration_is_all_simulated() {
        const auto config = rig_config_from_json(QJsonObject(), QStringLiteral("rig"));
        QVERIFY(config.ok());
        for (InstrumentKind k : {InstrumentKind::exciter, InstrumentKind::daq,
                                 InstrumentKind::vibrometer, InstrumentKind::mems_board,
                                 InstrumentKind::fixture}) {
            QCOMPARE(QString::fromStdString(config->backend(k).driver), QStringLiteral("simulated"));
        }
        QVERIFY(config->uses_simulation());
    }

    void fully_simulated_only_when_every_instrument_is() {
        RigConfig c;
        QVERIFY(c.fully_simulated() && c.uses_simulation());
        c.vibrometer.driver = "manual";
        QVERIFY(!c.fully_simulated());
        QVERIFY(c.uses_simulation());
    }

    void every_kind_has_a_simulated_driver() {
        for (InstrumentKind k : {InstrumentKind::exciter, InstrumentKind::daq,
                                 InstrumentKind::vibrometer, InstrumentKind::mems_board,
                                 InstrumentKind::fixture}) {
            bool found = false;
            for (const DriverInfo& d : registered_drivers()) {
                found = found || (d.kind == k && d.name == "simulated" && !d.needs_hardware);
            }
            QVERIFY2(found, std::string(to_string(k)).c_str());
        }
    }

    void round_trip() {
        const QJsonObject json = parse(R"({
            "mems_board": {"driver": "txb-serial", "options": {"port": "/dev/ttyACM0", "baud": 921600}},
            "fixture": {"driver": "manual"},
            "simulation": {"seed": 7}})");
        const auto config = rig_config_from_json(json, QStringLiteral("rig"));
        QVERIFY2(config.ok(), config ? "" : config.error().message.c_str());
        QCOMPARE(QString::fromStdString(config->mems_board.driver), QStringLiteral("txb-serial"));
        QCOMPARE(config->mems_board.options.value(QStringLiteral("port")).toString(),
                 QStringLiteral("/dev/ttyACM0"));
        QCOMPARE(QString::fromStdString(config->fixture.driver), QStringLiteral("manual"));
        QCOMPARE(config->simulation.value(QStringLiteral("seed")).toInt(), 7);
        const auto again = rig_config_from_json(to_json(*config), QStringLiteral("rig"));
        QVERIFY(again.ok());
        QCOMPARE(to_json(*again), to_json(*config));
    }

    void bad_configurations_data() {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("unknown kind") << R"({"oscilloscope": {"driver": "simulated"}})"
                                      << "rig.json: unknown field \"oscilloscope\"";
        QTest::newRow("unknown driver") << R"({"daq": {"driver": "ni-4431"}})"
                                        << "rig.json: daq.driver: unknown driver \"ni-4431\"; "
                                           "this program has \"simulated\"";
        QTest::newRow("driver not a string") << R"({"exciter": {"driver": 3}})"
                                             << "rig.json: exciter.driver: expected one of";
        QTest::newRow("options not an object")
            << R"({"mems_board": {"driver": "txb-serial", "options": []}})"
            << "rig.json: mems_board.options: expected an object";
        QTest::newRow("kind not an object") << R"({"fixture": "manual"})"
                                            << "rig.json: fixture: expected an object";
    }

    void bad_configurations() {
        QFETCH(QString, json);
        QFETCH(QString, expected);
        const auto config = rig_config_from_json(parse(json.toUtf8().constData()),
                                                 QStringLiteral("rig.json"));
        QVERIFY(!config.ok());
        const QString message = QString::fromStdString(config.error().message);
        QVERIFY2(message.startsWith(expected), qPrintable(message));
    }

    void manual_fixture_checks_the_declaration() {
        ManualFixture fixture;
        QVERIFY(fixture.set_mounting({"P35", 35.0, 45.0, "x,-y,-z", true}).ok());
        QCOMPARE(fixture.mounting().rotation_deg, 45.0);
        const auto steep = fixture.set_mounting({"P99", 99.0, 0.0, "x,y,z", true});
        QVERIFY(!steep.ok());
        QVERIFY(QString::fromStdString(steep.error().message).contains(QStringLiteral("P99")));
        QVERIFY(!fixture.set_mounting({"P35", 35.0, 0.0, "x,x,z", true}).ok());
        // A refused declaration leaves the previous one in place.
        QCOMPARE(QString::fromStdString(fixture.mounting().plane_id), QStringLiteral("P35"));
    }

    void manual_vibrometer_from_options() {
        const auto v = ManualVibrometer::create(
            parse(R"({"decoder_delay_s": 7.1e-6, "ranges": [{"scale_mps_per_v": 0.005,
                      "max_velocity_mps": 0.05}, {"scale_mps_per_v": 0.025, "max_velocity_mps": 0.25}],
                      "range_index": 1})"),
            QStringLiteral("rig.json"));
        QVERIFY2(v.ok(), v ? "" : v.error().message.c_str());
        QCOMPARE((*v)->settings().scale_mps_per_v, 0.025);
        QCOMPARE((*v)->settings().decoder_delay_s, 7.1e-6);
        QVERIFY((*v)->set_aim(TableAxis::y).ok());
        QCOMPARE((*v)->settings().aim, TableAxis::y);
        QVERIFY(!(*v)->set_range(2).ok());

        const auto no_delay = ManualVibrometer::create(
            parse(R"({"ranges": [{"scale_mps_per_v": 0.005, "max_velocity_mps": 0.05}]})"),
            QStringLiteral("rig.json"));
        QVERIFY(!no_delay.ok());
        QVERIFY(QString::fromStdString(no_delay.error().message)
                    .contains(QStringLiteral("vibrometer.options.decoder_delay_s")));
    }

    // What the Settings screen checks before it saves a configuration: the same refusals as
    // Rig::create, without opening anything.
    void check_without_opening() {
        RigConfig all_simulated;
        QVERIFY(check_rig_config(all_simulated).ok());

        RigConfig serial;
        serial.mems_board.driver = "txb-serial";
        auto no_port = check_rig_config(serial, QStringLiteral("settings"));
        QVERIFY(!no_port.ok());
        QVERIFY2(QString::fromStdString(no_port.error().message)
                     .contains(QStringLiteral("mems_board.options.port")),
                 no_port.error().message.c_str());
        // A port that does not exist is only found when the rig is built.
        serial.mems_board.options = parse(R"({"port": "/dev/ttyTRIAXCAL-none", "baud": 921600})");
        QVERIFY(check_rig_config(serial).ok());
        QVERIFY(!Rig::create(serial).ok());
        serial.mems_board.options = parse(R"({"port": "/dev/ttyACM0", "baud": -3})");
        QVERIFY(!check_rig_config(serial).ok());

        RigConfig manual_fixture;
        manual_fixture.fixture.driver = "manual";
        auto mixed = check_rig_config(manual_fixture);
        QVERIFY(!mixed.ok());
        QVERIFY(QString::fromStdString(mixed.error().message).contains(QStringLiteral("fixture")));

        RigConfig bad_world;
        bad_world.simulation = parse(R"({"seed": "one"})");
        QVERIFY(!check_rig_config(bad_world).ok());
    }
};

QTEST_GUILESS_MAIN(TestRigConfig)
#include "test_rig_config.moc"
