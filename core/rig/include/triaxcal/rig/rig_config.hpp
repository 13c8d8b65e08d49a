// Which instrument backends make up the bench, as stored in the database and in Settings.
//
// A rig configuration names one driver per instrument kind, with the driver's options; the
// drivers are an explicit registration list (registered_drivers()), like libsigrok's driver
// table: no static self-registration, so what exists is readable in one place. With no
// configuration every kind is "simulated" and they share one simulated world.
#pragma once

#include <triaxcal/engine/result.hpp>

#include <QJsonObject>
#include <QString>

#include <span>
#include <string>
#include <string_view>

namespace triaxcal::rig {

enum class InstrumentKind { exciter, daq, vibrometer, mems_board, fixture };

std::string_view to_string(InstrumentKind kind); ///< "exciter", "daq", ...

struct BackendConfig {
    std::string driver = "simulated";
    QJsonObject options;
};

struct RigConfig {
    BackendConfig exciter;
    BackendConfig daq;
    BackendConfig vibrometer;
    BackendConfig mems_board;
    BackendConfig fixture;
    /// The simulated world shared by every "simulated" backend (sim::SimConfig as JSON); empty
    /// means the default simulation.
    QJsonObject simulation;

    const BackendConfig& backend(InstrumentKind kind) const;
    BackendConfig& backend(InstrumentKind kind);
    /// Whether any instrument is simulated (a simulated world must then be built).
    bool uses_simulation() const;
    /// Whether every instrument is simulated: the demonstration bench, on which the desktop
    /// application also enters the simulated laboratory's records itself.
    bool fully_simulated() const;
};

struct DriverInfo {
    InstrumentKind kind;
    std::string_view name;
    std::string_view description;
    bool needs_hardware;
};

/// Every driver the program knows, by kind.
std::span<const DriverInfo> registered_drivers();

/// Reads {"exciter": {"driver": "simulated", "options": {...}}, ..., "simulation": {...}};
/// missing kinds are simulated. Unknown drivers and kinds are errors naming the field and the
/// drivers that exist. `source` names the configuration in messages.
Result<RigConfig> rig_config_from_json(const QJsonObject& json, const QString& source);
QJsonObject to_json(const RigConfig& config);

} // namespace triaxcal::rig
