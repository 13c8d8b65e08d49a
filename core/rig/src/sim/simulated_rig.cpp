// The simulated rig: the world and its instrument factories (simulated_rig.hpp).
#include "sim_instruments.hpp"
#include "world.hpp"

#include <triaxcal/rig/sim/physics.hpp>
#include <triaxcal/rig/sim/simulated_rig.hpp>

namespace triaxcal::rig::sim {

Result<SimulatedRig> SimulatedRig::create(SimConfig config) {
    if (auto ok = validate(config); !ok) {
        return ok.error();
    }
    return SimulatedRig(std::make_shared<detail::World>(std::move(config)));
}

SimulatedRig::SimulatedRig(std::shared_ptr<detail::World> world) : world_(std::move(world)) {}
SimulatedRig::SimulatedRig(SimulatedRig&&) noexcept = default;
SimulatedRig& SimulatedRig::operator=(SimulatedRig&&) noexcept = default;
SimulatedRig::~SimulatedRig() = default;

const SimConfig& SimulatedRig::config() const {
    return world_->config();
}

std::unique_ptr<Exciter> SimulatedRig::make_exciter() {
    return detail::make_sim_exciter(world_);
}
std::unique_ptr<Daq> SimulatedRig::make_daq() {
    return detail::make_sim_daq(world_);
}
std::unique_ptr<Vibrometer> SimulatedRig::make_vibrometer() {
    return detail::make_sim_vibrometer(world_);
}
std::unique_ptr<MemsBoard> SimulatedRig::make_mems_board() {
    return detail::make_sim_mems_board(world_);
}
std::unique_ptr<Fixture> SimulatedRig::make_fixture() {
    return detail::make_sim_fixture(world_);
}
std::unique_ptr<MemsSampleStream> SimulatedRig::open_mems_stream() {
    return detail::make_sim_mems_stream(world_);
}

double SimulatedRig::now() const {
    return world_->now();
}

void SimulatedRig::restart(std::uint64_t key) {
    world_->restart(key);
}

void SimulatedRig::wait(double seconds, std::stop_token stop) {
    world_->wait(seconds, stop);
}

SimFaults SimulatedRig::faults() const {
    return world_->state().faults;
}

void SimulatedRig::set_faults(const SimFaults& faults) {
    world_->command([&](detail::WorldState& s) -> Result<bool> {
        s.faults = faults;
        return true;
    });
}

MountingTruth SimulatedRig::mounting_truth() const {
    const detail::WorldState s = world_->state();
    const PlaneModel& plane = world_->config().planes[s.plane];
    return MountingTruth{plane.id, plane.tilt_deg + plane.tilt_error_deg, s.mounting.rotation_deg,
                         s.axes, s.mounting.mems_mounted};
}

double SimulatedRig::mems_odr_true_hz() const {
    return mems_true_odr(world_->config().mems, world_->mems().odr_nominal_hz);
}

Eigen::Matrix3d SimulatedRig::mems_sensitivity() const {
    return sim::mems_sensitivity(world_->config().mems, mems_lsb_per_g(world_->mems().range_g));
}

Eigen::Matrix3d SimulatedRig::mems_sensitivity_at(double frequency_hz) const {
    return sim::mems_sensitivity_at(world_->config().mems, mems_lsb_per_g(world_->mems().range_g),
                                    frequency_hz, mems_odr_true_hz());
}

Complex SimulatedRig::armature_acceleration() const {
    const ExciterState e = world_->state().exciter;
    return e.enabled ? e.drive * exciter_response(world_->config().exciter, e.frequency_hz)
                     : Complex(0.0, 0.0);
}

} // namespace triaxcal::rig::sim
