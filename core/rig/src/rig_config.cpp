// The rig configuration and the registration list of drivers.
#include <triaxcal/rig/rig_config.hpp>

#include <QJsonValue>

#include <array>

namespace triaxcal::rig {

namespace {

constexpr std::array<InstrumentKind, 5> all_kinds = {
    InstrumentKind::exciter, InstrumentKind::daq, InstrumentKind::vibrometer,
    InstrumentKind::mems_board, InstrumentKind::fixture};

// THE list of drivers. Adding a backend means adding a line here and its case in rig.cpp.
constexpr std::array<DriverInfo, 8> drivers = {{
    {InstrumentKind::exciter, "simulated", "simulated exciter and amplifier (METHOD.md §1)", false},
    {InstrumentKind::daq, "simulated", "simulated 24-bit 50 kHz DAQ: reference and vibrometer", false},
    {InstrumentKind::vibrometer, "simulated", "simulated laser-Doppler vibrometer", false},
    {InstrumentKind::vibrometer, "manual",
     "a vibrometer set by hand: scale and decoder delay from the options, aimed by the operator",
     true},
    {InstrumentKind::mems_board, "simulated", "simulated MEMS board with a known sensitivity matrix",
     false},
    {InstrumentKind::mems_board, "txb-serial", "a MEMS board speaking TXB/1 on a serial port", true},
    {InstrumentKind::fixture, "simulated", "the simulated rig's planes and mounting", false},
    {InstrumentKind::fixture, "manual", "planes mounted by the operator, confirmed step by step",
     true},
}};

bool driver_exists(InstrumentKind kind, std::string_view name) {
    for (const DriverInfo& d : drivers) {
        if (d.kind == kind && d.name == name) {
            return true;
        }
    }
    return false;
}

std::string driver_names(InstrumentKind kind) {
    std::string names;
    for (const DriverInfo& d : drivers) {
        if (d.kind == kind) {
            names += (names.empty() ? "\"" : ", \"") + std::string(d.name) + "\"";
        }
    }
    return names;
}

} // namespace

std::string_view to_string(InstrumentKind kind) {
    switch (kind) {
    case InstrumentKind::exciter:
        return "exciter";
    case InstrumentKind::daq:
        return "daq";
    case InstrumentKind::vibrometer:
        return "vibrometer";
    case InstrumentKind::mems_board:
        return "mems_board";
    case InstrumentKind::fixture:
        return "fixture";
    }
    return "?";
}

const BackendConfig& RigConfig::backend(InstrumentKind kind) const {
    switch (kind) {
    case InstrumentKind::exciter:
        return exciter;
    case InstrumentKind::daq:
        return daq;
    case InstrumentKind::vibrometer:
        return vibrometer;
    case InstrumentKind::mems_board:
        return mems_board;
    case InstrumentKind::fixture:
        break;
    }
    return fixture;
}

BackendConfig& RigConfig::backend(InstrumentKind kind) {
    return const_cast<BackendConfig&>(std::as_const(*this).backend(kind));
}

bool RigConfig::uses_simulation() const {
    for (InstrumentKind k : all_kinds) {
        if (backend(k).driver == "simulated") {
            return true;
        }
    }
    return false;
}

bool RigConfig::fully_simulated() const {
    for (InstrumentKind k : all_kinds) {
        if (backend(k).driver != "simulated") {
            return false;
        }
    }
    return true;
}

std::span<const DriverInfo> registered_drivers() { return drivers; }

Result<RigConfig> rig_config_from_json(const QJsonObject& json, const QString& source) {
    const std::string where = source.toStdString() + ": ";
    RigConfig config;
    for (auto it = json.begin(); it != json.end(); ++it) {
        const std::string key = it.key().toStdString();
        bool known = key == "simulation";
        for (InstrumentKind k : all_kinds) {
            known = known || key == to_string(k);
        }
        if (!known) {
            return make_error(where + "unknown field \"" + key +
                              "\"; expected exciter, daq, vibrometer, mems_board, fixture or "
                              "simulation");
        }
    }
    for (InstrumentKind k : all_kinds) {
        const std::string name(to_string(k));
        const QJsonValue v = json.value(QString::fromStdString(name));
        if (v.isUndefined()) {
            continue;
        }
        if (!v.isObject()) {
            return make_error(where + name + ": expected an object {\"driver\": …, \"options\": {…}}");
        }
        const QJsonObject o = v.toObject();
        const QJsonValue driver = o.value(QStringLiteral("driver"));
        if (!driver.isString()) {
            return make_error(where + name + ".driver: expected one of " + driver_names(k));
        }
        BackendConfig& b = config.backend(k);
        b.driver = driver.toString().toStdString();
        if (!driver_exists(k, b.driver)) {
            return make_error(where + name + ".driver: unknown driver \"" + b.driver +
                              "\"; this program has " + driver_names(k));
        }
        const QJsonValue options = o.value(QStringLiteral("options"));
        if (!options.isUndefined() && !options.isObject()) {
            return make_error(where + name + ".options: expected an object");
        }
        b.options = options.toObject();
    }
    const QJsonValue sim = json.value(QStringLiteral("simulation"));
    if (!sim.isUndefined() && !sim.isObject()) {
        return make_error(where + "simulation: expected an object");
    }
    config.simulation = sim.toObject();
    return config;
}

QJsonObject to_json(const RigConfig& config) {
    QJsonObject json;
    for (InstrumentKind k : all_kinds) {
        const BackendConfig& b = config.backend(k);
        QJsonObject o;
        o.insert(QStringLiteral("driver"), QString::fromStdString(b.driver));
        if (!b.options.isEmpty()) {
            o.insert(QStringLiteral("options"), b.options);
        }
        json.insert(QString::fromStdString(std::string(to_string(k))), o);
    }
    if (!config.simulation.isEmpty()) {
        json.insert(QStringLiteral("simulation"), config.simulation);
    }
    return json;
}

} // namespace triaxcal::rig
