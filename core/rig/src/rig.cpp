// Building a bench from its configuration: the driver of each kind, on its own thread.
#include <triaxcal/rig/manual_instruments.hpp>
#include <triaxcal/rig/rig.hpp>
#include <triaxcal/rig/serial_mems_board.hpp>

namespace triaxcal::rig {

namespace {

template <class T> using Made = Result<std::unique_ptr<T>>;

std::string prefix(InstrumentKind kind, const BackendConfig& b) {
    return std::string(to_string(kind)) + " (driver \"" + b.driver + "\"): ";
}

template <class T> Made<T> from(std::unique_ptr<T> p) {
    return Made<T>(std::move(p));
}

template <class T>
Result<std::unique_ptr<InstrumentHost<T>>> host(InstrumentKind kind, const BackendConfig& b,
                                                const QString& source,
                                                std::function<Made<T>()> make) {
    auto h = std::make_unique<InstrumentHost<T>>(
        QString::fromStdString(std::string(to_string(kind))), std::move(make));
    if (!h->ok()) {
        return make_error(source.toStdString() + ": " + prefix(kind, b) + h->error().message);
    }
    return h;
}

Result<SerialBoardSettings> serial_settings(const QJsonObject& options, const QString& source) {
    SerialBoardSettings s;
    const QJsonValue port = options.value(QStringLiteral("port"));
    if (!port.isString() || port.toString().isEmpty()) {
        return make_error(source.toStdString() +
                          ": mems_board.options.port: expected the serial port of the board, "
                          "e.g. \"/dev/ttyACM0\"");
    }
    s.port = port.toString().toStdString();
    const QJsonValue baud = options.value(QStringLiteral("baud"));
    if (!baud.isUndefined()) {
        if (!baud.isDouble() || baud.toInt() <= 0) {
            return make_error(source.toStdString() +
                              ": mems_board.options.baud: expected a positive baud rate");
        }
        s.baud = baud.toInt();
    }
    return s;
}

} // namespace

Result<bool> check_rig_config(const RigConfig& config, const QString& source) {
    if (config.fixture.driver != "simulated" &&
        (config.daq.driver == "simulated" || config.mems_board.driver == "simulated")) {
        return make_error(source.toStdString() +
                          ": fixture: a simulated DAQ or MEMS board needs the simulated fixture, "
                          "since the simulated world must know what is mounted; set fixture to "
                          "\"simulated\" or use real instruments");
    }
    if (config.uses_simulation()) {
        if (auto sim_config = sim::sim_config_from_json(config.simulation); !sim_config) {
            return make_error(source.toStdString() + ": simulation: " + sim_config.error().message);
        }
    }
    if (config.mems_board.driver == "txb-serial") {
        if (auto settings = serial_settings(config.mems_board.options, source); !settings) {
            return settings.error();
        }
    }
    return true;
}

Result<std::unique_ptr<Rig>> Rig::create(const RigConfig& config, const QString& source,
                                         RigFactories factories) {
    if (auto ok = check_rig_config(config, source); !ok) {
        return ok.error();
    }
    std::unique_ptr<Rig> rig(new Rig());
    rig->config_ = config;
    if (config.uses_simulation()) {
        auto sim_config = sim::sim_config_from_json(config.simulation);
        if (!sim_config) {
            return make_error(source.toStdString() + ": simulation: " + sim_config.error().message);
        }
        auto world = sim::SimulatedRig::create(std::move(sim_config).value());
        if (!world) {
            return make_error(source.toStdString() + ": simulation: " + world.error().message);
        }
        rig->simulation_ = std::make_shared<sim::SimulatedRig>(std::move(world).value());
    }
    const auto sim = rig->simulation_;

    // The fixed order keeps the simulation's per-instrument noise streams reproducible.
    {
        const BackendConfig& b = config.exciter;
        auto h = host<Exciter>(InstrumentKind::exciter, b, source,
                               [sim] { return from(sim->make_exciter()); });
        if (!h) {
            return h.error();
        }
        rig->exciter_ = std::move(h).value();
    }
    {
        const BackendConfig& b = config.daq;
        auto h = host<Daq>(InstrumentKind::daq, b, source, [sim] { return from(sim->make_daq()); });
        if (!h) {
            return h.error();
        }
        rig->daq_ = std::move(h).value();
    }
    {
        const BackendConfig& b = config.vibrometer;
        std::function<Made<Vibrometer>()> make;
        if (b.driver == "manual") {
            make = [options = b.options, source]() -> Made<Vibrometer> {
                auto v = ManualVibrometer::create(options, source);
                if (!v) {
                    return v.error();
                }
                return Made<Vibrometer>(std::move(v).value());
            };
        } else {
            make = [sim] {
                return from(sim->make_vibrometer());
            };
        }
        auto h = host<Vibrometer>(InstrumentKind::vibrometer, b, source, std::move(make));
        if (!h) {
            return h.error();
        }
        rig->vibrometer_ = std::move(h).value();
    }
    {
        const BackendConfig& b = config.mems_board;
        std::function<Made<MemsBoard>()> make;
        if (factories.mems_board) {
            make = [sim, f = std::move(factories.mems_board)] {
                return f(sim);
            };
        } else if (b.driver == "txb-serial") {
            auto settings = serial_settings(b.options, source);
            if (!settings) {
                return settings.error();
            }
            make = [s = *settings]() -> Made<MemsBoard> {
                auto board = make_serial_mems_board(s);
                // Opening the port proves the board is there; the error says which port.
                if (auto id = board->identity(); !id) {
                    return id.error();
                }
                return Made<MemsBoard>(std::move(board));
            };
        } else {
            make = [sim] {
                return from(sim->make_mems_board());
            };
        }
        auto h = host<MemsBoard>(InstrumentKind::mems_board, b, source, std::move(make));
        if (!h) {
            return h.error();
        }
        rig->mems_board_ = std::move(h).value();
    }
    {
        const BackendConfig& b = config.fixture;
        std::function<Made<Fixture>()> make;
        if (b.driver == "manual") {
            make = [] {
                return Made<Fixture>(std::make_unique<ManualFixture>());
            };
        } else {
            make = [sim] {
                return from(sim->make_fixture());
            };
        }
        auto h = host<Fixture>(InstrumentKind::fixture, b, source, std::move(make));
        if (!h) {
            return h.error();
        }
        rig->fixture_ = std::move(h).value();
    }
    return rig;
}

void Rig::begin_point(std::uint64_t ordinal) {
    if (simulation_) {
        simulation_->restart(ordinal);
    }
}

void Rig::request_stop_all() {
    exciter_->request_stop_all();
    daq_->request_stop_all();
    vibrometer_->request_stop_all();
    mems_board_->request_stop_all();
    fixture_->request_stop_all();
}

} // namespace triaxcal::rig
