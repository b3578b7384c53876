#include "app/workflow/simulation/LabSimulationRequest.h"

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "core/Units.h"
#include "sim/VirtualTest.h"

namespace petiolab::app {

namespace {

// A lab value in SI; its unit must be of the test's kind of quantity.
double toSi(double value, const std::string& unit, const char* fallbackUnit, Dimension expected, const char* what) {
    const Unit u = parseUnit(unit.empty() ? fallbackUnit : unit);
    if (u.dimension != expected)
        throw Error(std::string(what) + ": '" + u.symbol + "' is a " + dimensionName(u.dimension) + ", expected a " +
                    dimensionName(expected));
    return u.toSi(value);
}

}  // namespace

AssembledRun assembleRun(const LabSimulationRequest& q) {
    AssembledRun a;
    a.parameters = q.parameters;
    a.settings = q.settings;

    if (!(q.length_mm > 0)) throw Error("the specimen length must be positive (mm)");
    a.geometry.length_m = q.length_mm * 1e-3;
    if (!q.sectionPolygon_m.empty()) {
        if (q.radius_mm > 0) throw Error("give either a radius or a section outline, not both");
        a.geometry.sectionPolygon_m = q.sectionPolygon_m;
        a.geometry.radiusKind = q.sectionLabel.empty() ? "polygon section" : "polygon section of " + q.sectionLabel;
    } else if (q.radius_mm > 0) {
        a.geometry.radius_m = q.radius_mm * 1e-3;
        a.geometry.radiusKind = "as given";
    } else {
        a.geometry.radius_m = LabSimulationRequest::kDefaultRadius_mm * 1e-3;
        a.geometry.radiusKind = "default " + significantDigits(LabSimulationRequest::kDefaultRadius_mm, 3) + " mm";
    }

    SimulationProtocol& p = a.protocol;
    p.kind = q.test;
    const bool torsion = q.test == TestKind::Torsion;
    p.direction = torsion ? (q.direction == TwistDirection::None ? TwistDirection::Left : q.direction)
                          : TwistDirection::None;
    p.span_m = q.span_mm * 1e-3;
    p.grip_m = q.grip_mm * 1e-3;
    const auto study = sim::VirtualTestOptions::studyLabSpeed(q.test);
    const auto studyEnd = sim::VirtualTestOptions::studyLabEnd(q.test);
    // 0 keeps the solver's default (the same study value, in SI), so a request
    // that names the study's speed and one that leaves it out run alike.
    if (q.speed < 0) throw Error("the loading speed must be positive");
    if (q.speed > 0)
        p.rateSi = toSi(q.speed, q.speedUnit, study.unit,
                        torsion ? Dimension::AngularVelocity : Dimension::Velocity, "loading speed");
    if (q.end < 0) throw Error("the end displacement or angle must be positive");
    if (q.end > 0)
        p.endDisplacement = toSi(q.end, q.endUnit, studyEnd.unit, torsion ? Dimension::Angle : Dimension::Length,
                                 "end of the loading");

    if (q.test == TestKind::Bending) {
        if (!(q.span_mm > 0)) throw Error("the bending span must be positive (mm)");
        if (p.span_m >= a.geometry.length_m)
            throw Error("the bending span (" + significantDigits(q.span_mm, 4) + " mm) must be shorter than the " +
                        "specimen (" + significantDigits(q.length_mm, 4) + " mm)");
    } else {
        if (q.grip_mm < 0) throw Error("the grip length must not be negative (mm)");
        sim::VirtualTestOptions clamps;
        clamps.setLabGrip(p.grip_m);
        clamps.checkClamps(a.geometry.length_m);  // the run's own message, before the run
    }
    return a;
}

LabSimulationOutcome runLabSimulation(const LabSimulationRequest& request, Feedback& feedback) {
    LabSimulationOutcome out;
    out.run = assembleRun(request);
    const AssembledRun& a = out.run;
    out.report = sim::runDemTest(a.parameters, a.geometry, a.protocol, a.settings, feedback);
    out.lab = analyseSimulatedRun(out.report, a.geometry, a.protocol);
    if (!a.settings.outDir.empty()) {
        // The solver wrote its summary; the one left in the folder also says
        // what the lab's analysis reads from the curve, as --json prints it.
        const auto file = a.settings.outDir / (toString(a.protocol.kind) + "_summary.json");
        writeFileAtomically(file, simulatedRunSummaryJson(out.report, a.geometry, a.protocol, a.parameters.name, out.lab) +
                                      "\n");
    }
    return out;
}

}  // namespace petiolab::app
