#pragma once
// One virtual test from start to finish: parameters + geometry + protocol in,
// the curve, features, diagnostics and (optionally) the output files out.
// Shared by DemSimulator (calibration) and `petiolab simulate` (CLI).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/Feedback.h"
#include "core/Simulator.h"
#include "sim/DemModel.h"
#include "sim/VirtualTest.h"

namespace petiolab::sim {

struct DemRunSettings {
    std::string preset = "default";  // resolution / speed preset (coarse, default, fine)
    double diameter_m = 0.0;         // 0 = the preset's
    double speedup = 0.0;            // 0 = the preset's number of natural periods
    double loadingPeriods = 0.0;     // > 0: the loading lasts this many natural periods (instead of the preset's)
    double massScale = 0.0;          // 0 = the preset's
    std::string packing;             // empty = the preset's
    std::string fixtures = "analytic";  // bending supports and indenter: "analytic" cylinders or "mesh"
    std::uint64_t seed = 1;
    int threads = 1;
    std::filesystem::path outDir;    // empty = write nothing
    long vtkEvery = 0;               // steps between VTK frames; 0 = no VTK
    int curvePoints = 500;
    // The loading speed's start-up ramp (VirtualTestOptions::rampFraction);
    // negative = one natural period of the loading (1 / the preset's periods).
    double rampFraction = -1.0;
    // Reruns at half the speed-up of a run that is not quasi-static; negative =
    // the preset's. None when `speedup` is given (the user fixed it).
    int quasiStaticReruns = -1;
    // Live view: called after every curve sample, on the running thread. Not part
    // of a run's identity (the calibration cache ignores it).
    SampleCallback onSample;
};

struct DemRunReport {
    VirtualTestResult test;
    SpecimenInfo info;
    ResolutionPreset preset;  // as used (after overrides)
    double speedup = 0.0;
    bool meshFixtures = false;  // bending: triangle-mesh supports and indenter
    double wall_s = 0.0;
    std::vector<BondBreakEvent> events;
    std::vector<std::string> files;
    std::map<std::string, double> diagnostics;  // everything of the summary JSON that is a number
};

DemRunReport runDemTest(const ParameterSet& parameters, const SpecimenGeometry& geometry,
                        const SimulationProtocol& protocol, const DemRunSettings& settings, Feedback& feedback);

// The summary JSON of a run (features, diagnostics, warnings, broken bonds by mode).
std::string summaryJson(const DemRunReport& report, const SimulationProtocol& protocol,
                        const SpecimenGeometry& geometry, const std::string& parameterSetName);

}  // namespace petiolab::sim
