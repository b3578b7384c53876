#pragma once
// The embedded DEM solver behind core's Simulator interface: the calibration in
// fitting/ calls run() dozens of times with the "coarse" preset, from the worker
// threads of its pool, and the GUI from its job thread.
//
// One instance may be shared between threads: run() builds everything it uses
// locally (the world, the test, the report) and reads only the defaults given at
// construction; the last report is kept behind a mutex and handed out as a copy.
// The defaults' onSample hook, if set, is called on each running thread, so a
// hook shared by concurrent runs must itself be thread-safe.
#include <mutex>

#include "core/Simulator.h"
#include "sim/DemRun.h"

namespace petiolab::sim {

class DemSimulator : public Simulator {
public:
    DemSimulator() = default;
    // Defaults for what SimulationRequest does not carry (output folder, VTK, overrides).
    explicit DemSimulator(DemRunSettings defaults) : defaults_(std::move(defaults)) {}
    SimulationResult run(const SimulationRequest& request, Feedback& feedback) override;
    // Part of every cached run's key: bump it whenever a change alters the numbers
    // of a run, even in the last bits (1.2: bonds after each slab's contacts, in lanes;
    // the loading speed ramps up over the first 5 % of the loading).
    // 1.3: particles sized by the section, loading by natural periods, reruns of
    // runs that are not quasi-static. 1.4: a brittle run whose imbalance after
    // the first break does not fall with the loading rate, and whose peak does
    // not move, is accepted at its first rerun (QuasiStaticLimits). 1.5: the
    // bending rollers start touching the specimen where they stand (no gap, no
    // toe from the packing's rough surface).
    std::string version() const override { return "petiolab-dem 1.5 (hertz-mindlin + bonding-v2)"; }
    // Only a random packing draws from the seed; a lattice is the same for every seed.
    bool dependsOnSeed(const SimulationRequest& request) const override;
    // The bonded-particle model's parameters by role (core/Simulator.h), ranges
    // wide enough for any petiole-like tissue.
    std::vector<ParameterSpec> parameterSpecs() const override;
    // The report of the run that finished last (on any thread); a copy.
    DemRunReport lastReport() const;

private:
    const DemRunSettings defaults_{};  // value-initialised: clang deletes a defaulted constructor otherwise
    mutable std::mutex lastMutex_;
    DemRunReport last_;
};

}  // namespace petiolab::sim
