// Factories of the simulated instruments over the shared world (internal; SimulatedRig's
// make_*() methods return these behind the interfaces of instruments.hpp).
#pragma once

#include "world.hpp"

#include <triaxcal/rig/instruments.hpp>
#include <triaxcal/rig/sim/mems_stream.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace triaxcal::rig::sim::detail {

std::unique_ptr<Exciter> make_sim_exciter(std::shared_ptr<World> world);
std::unique_ptr<Daq> make_sim_daq(std::shared_ptr<World> world);
std::unique_ptr<Vibrometer> make_sim_vibrometer(std::shared_ptr<World> world);
std::unique_ptr<Fixture> make_sim_fixture(std::shared_ptr<World> world);
std::unique_ptr<MemsBoard> make_sim_mems_board(std::shared_ptr<World> world);
std::unique_ptr<MemsSampleStream> make_sim_mems_stream(std::shared_ptr<World> world);

/// The board's microsecond counter at world time t (its own crystal, an arbitrary start).
std::uint32_t board_tick_us(const MemsModel& mems, double t);

/// printf-style number for error messages.
std::string number(double value);

} // namespace triaxcal::rig::sim::detail
