#pragma once
// One virtual test as a lab user asks for it: the test, the specimen, the
// loading in the lab's units, the parameters and the solver settings. The CLI
// (`petiolab simulate`) and the Simulation page both fill one and run it with
// runLabSimulation, so they assemble the same run and report the same numbers
// (issue 15). Every default is written once: the study's speeds, extents and
// specimen lengths in core/TestKindTraits, the rest below.
//
// Named Lab... because core's SimulationRequest is the SI request that
// fitting/ hands a Simulator; assembleRun turns this one into that one's parts.
#include <string>
#include <utility>
#include <vector>

#include "app/workflow/simulation/SimulatedRunAnalysis.h"
#include "core/Feedback.h"
#include "core/ParameterSet.h"
#include "core/Simulator.h"
#include "sim/DemRun.h"

namespace petiolab::app {

struct LabSimulationRequest {
    // A petiole-sized circle where no section is given (the sample study's
    // equivalent radius is about 3.4 mm); calibration uses it too when a study
    // has no section record.
    static constexpr double kDefaultRadius_mm = 3.5;

    TestKind test = TestKind::Bending;
    ParameterSet parameters;
    // The specimen: a polygon section when given, else a circle.
    double radius_mm = 0.0;  // 0: kDefaultRadius_mm, said so in the results
    std::vector<std::pair<double, double>> sectionPolygon_m;  // (y, z) around the centroid
    std::string sectionLabel;  // where the polygon came from, said in the results
    double length_mm = 0.0;  // 0: the test's own (core/TestKindTraits: 70 mm, compression L/D = 2)
    double span_mm = studySpan_m() * 1e3;  // bending: the study's (core/TestKindTraits)
    double grip_mm = 0.0;  // gripped tests: held in each grip; 0: a seventh of the length, at most 10 mm
    // The loading, in the lab's units: any core/Units spelling of a speed
    // (mm/s, mm/min) or, for torsion, of an angular speed (°/min, rpm).
    double speed = 0.0;      // 0: the study's (TestKindTraits::studySpeed)
    std::string speedUnit;   // empty: the study's unit for the test
    double end = 0.0;        // 0: the study's extent (TestKindTraits::studyEnd)
    std::string endUnit;     // empty: mm, or ° for torsion
    TwistDirection direction = TwistDirection::Left;  // torsion only
    sim::DemRunSettings settings;
};

// The run a request stands for, in SI: what sim::runDemTest takes.
struct AssembledRun {
    ParameterSet parameters;
    SpecimenGeometry geometry;
    SimulationProtocol protocol;
    sim::DemRunSettings settings;
};

// Checks the request and converts it; throws petiolab::Error naming what is
// wrong (a unit of the wrong kind, a span not shorter than the specimen, grips
// that leave no free length), before any solver work.
AssembledRun assembleRun(const LabSimulationRequest& request);

// The same run as core's SI request, what calibration and diagnosis hand a
// Simulator (fitting's RunPool): sim::DemSimulator runs it with the solver
// settings' defaults, so the settings other than preset, seed and threads
// must be the defaults (throws Error naming one that is not).
SimulationRequest simulationRequestOf(const AssembledRun& run);

struct LabSimulationOutcome {
    AssembledRun run;
    sim::DemRunReport report;
    SimulatedRunAnalysis lab;  // the lab's curve analysis, what calibration compares
};

// Assembles and runs the request. With settings.outDir, the summary JSON
// written there carries the lab analysis too (simulatedRunSummaryJson).
LabSimulationOutcome runLabSimulation(const LabSimulationRequest& request, Feedback& feedback);

}  // namespace petiolab::app
