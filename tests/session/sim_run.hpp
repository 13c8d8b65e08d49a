// A recorded run directory (FORMATS.md §2) made in the test from the simulated rig: the planes
// characterised with the simulated vibrometer along x', y', z' (tests/rig/sim_bench.hpp, the
// bench test_sim_calibration uses), then each position swept with the DAQ and the MEMS board
// recording together after the amplitude loop (session::record_point). Only instrument records go
// into the directory, as a lab's acquisition program would write them; the simulator's ground
// truth (mems_sensitivity_at) is returned beside it for the tests to compare with.
#pragma once

#include "../rig/sim_bench.hpp"

#include <triaxcal/rig/reference_table.hpp>
#include <triaxcal/rig/run_directory.hpp>
#include <triaxcal/rig/sim/sim_config.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::test {

struct SimPosition {
    std::string plane;
    double rotation_deg = 0.0;
};

struct SimRunPlan {
    std::uint64_t seed = 7;
    std::vector<double> frequencies_hz{80.0, 160.0, 1250.0};
    /// The six planes, with rotations that excite every axis (8 positions).
    std::vector<SimPosition> positions{{"P00", 0.0},  {"P15", 0.0},  {"P35", 0.0}, {"P35", 90.0},
                                       {"P55", 45.0}, {"P75", -45.0}, {"P90", 0.0}, {"P90", 90.0}};
    double record_seconds = 1.0;
};

struct SimRun {
    rig::RunDirectoryContents contents;           ///< what was written (to derive variants)
    std::map<double, Eigen::Matrix3d> truth;     ///< the simulator's S(f), LSB/(m/s²)
};

inline std::string sim_file_name(const SimPosition& p, double f, const char* ext) {
    return "data/" + p.plane + "_r" + std::to_string(static_cast<int>(p.rotation_deg)) + "_" +
           std::to_string(static_cast<int>(f)) + ext;
}

/// Records the plan on a fresh simulated bench; nothing when an instrument step failed (the
/// message says which).
inline std::optional<SimRun> record_sim_run(const SimRunPlan& plan, std::string& failure) {
    const rig::sim::SimConfig config = rig::sim::default_sim_config(plan.seed);
    Bench b = Bench::make(config);
    SimRun run;
    rig::RunManifest& m = run.contents.manifest;

    auto reference = rig::parse_reference_table(b.certificate().to_csv(), QStringLiteral("sim certificate"));
    if (!reference) {
        failure = reference.error().message;
        return std::nullopt;
    }
    run.contents.reference = *reference;
    m.reference = {reference->model, reference->serial, "reference.csv"};

    std::vector<std::string> planes;
    for (const SimPosition& p : plan.positions) {
        if (std::find(planes.begin(), planes.end(), p.plane) == planes.end()) {
            planes.push_back(p.plane);
        }
    }
    for (const std::string& id : planes) {
        const rig::sim::PlaneModel* model = rig::sim::find_plane(config, id);
        rig::PlaneTable table;
        table.plane.id = id;
        table.plane.tilt_deg = model->tilt_deg; // the nominal tilt the operator declares
        table.plane.a_ref_rms = 10.0;
        for (double f : plan.frequencies_hz) {
            const auto r = characterise_plane(b, id, model->tilt_deg, f);
            if (!r || r->overload || r->rejection) {
                failure = "characterising " + id + " at " + std::to_string(f) + " Hz failed";
                return std::nullopt;
            }
            engine::PlanePoint point; // the paper's u (the budget's defaults)
            point.frequency_hz = f;
            point.phasors = {r->relative(0), r->relative(1), r->relative(2)};
            table.plane.points.push_back(point);
        }
        run.contents.planes.push_back(table);
        m.planes.push_back({id, model->tilt_deg, "planes/" + id + ".csv"});
    }

    for (const SimPosition& p : plan.positions) {
        const double tilt = rig::sim::find_plane(config, p.plane)->tilt_deg;
        if (!b.fixture->set_mounting({p.plane, tilt, p.rotation_deg, "x,y,z", true})) {
            failure = "mounting " + p.plane;
            return std::nullopt;
        }
        for (double f : plan.frequencies_hz) {
            if (!set_level(b, f, 10.0)) {
                failure = "the level at " + std::to_string(f) + " Hz did not settle";
                return std::nullopt;
            }
            b.rig.wait(0.2);
            const auto rec = session::record_point(*b.hosts, plan.record_seconds, true, {});
            if (!rec || !rec->mems || !rec->mems->complete()) {
                failure = "recording " + p.plane + " at " + std::to_string(f) + " Hz failed";
                return std::nullopt;
            }
            const rig::MemsSettings& ms = rec->mems->settings;
            m.daq.sample_rate_hz = rec->daq.sample_rate_hz;
            m.dut = {"TriaxCal", "SIM-MEMS6", "SIM-0001", ms.lsb_per_g, ms.range_g, ms.odr_hz};
            rig::RunPoint point;
            point.plane = p.plane;
            point.rotation_deg = p.rotation_deg;
            point.frequency_hz = f;
            point.reference = {sim_file_name(p, f, ".wav"), 0, std::nullopt};
            point.mems = {sim_file_name(p, f, ".bin"), rig::MemsSampleFormat::int16le};
            m.points.push_back(point);
            rig::RunPointContents data;
            data.reference_channels = {rec->daq.channels[rec->reference_channel]};
            data.mems_samples = rec->mems->samples;
            run.contents.points.push_back(std::move(data));
        }
    }
    for (double f : plan.frequencies_hz) {
        run.truth[f] = b.rig.mems_sensitivity_at(f);
    }
    return run;
}

} // namespace triaxcal::test
