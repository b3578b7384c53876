#include "app/workflow/simulation/LabSimulationRequest.h"

#include <cmath>
#include <numbers>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "core/TestKindTraits.h"
#include "core/Units.h"
#include "sim/DemModel.h"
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

// The radius of the circle of the section's area, as the solver measures it.
double equalAreaRadius(const SpecimenGeometry& g) {
    if (g.sectionPolygon_m.empty()) return g.radius_m;
    return std::sqrt(sim::sectionFor(g)->area() / std::numbers::pi);
}

}  // namespace

AssembledRun assembleRun(const LabSimulationRequest& q) {
    AssembledRun a;
    a.parameters = q.parameters;
    a.settings = q.settings;

    const TestKindTraits& kind = traitsOf(q.test);
    if (q.length_mm < 0 || std::isnan(q.length_mm)) throw Error("the specimen length must be positive (mm)");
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
    // No length given: the test's own specimen (core/TestKindTraits), the
    // lab's petiole or, for compression, a cylinder of so many diameters of
    // the section's equal-area circle.
    if (q.length_mm > 0) a.geometry.length_m = q.length_mm * 1e-3;
    else if (kind.defaultLengthInDiameters > 0)
        a.geometry.length_m = kind.defaultLengthInDiameters * 2.0 * equalAreaRadius(a.geometry);
    else a.geometry.length_m = kind.defaultLength_mm * 1e-3;

    SimulationProtocol& p = a.protocol;
    p.kind = q.test;
    p.direction = kind.angular ? (q.direction == TwistDirection::None ? TwistDirection::Left : q.direction)
                               : TwistDirection::None;
    p.span_m = q.span_mm * 1e-3;
    p.grip_m = q.grip_mm * 1e-3;
    // 0 keeps the solver's default (the same study value, in SI), so a request
    // that names the study's speed and one that leaves it out run alike.
    if (q.speed < 0) throw Error("the loading speed must be positive");
    if (q.speed > 0)
        p.rateSi = toSi(q.speed, q.speedUnit, kind.studySpeed.unit,
                        kind.angular ? Dimension::AngularVelocity : Dimension::Velocity, "loading speed");
    if (q.end < 0) throw Error("the end displacement or angle must be positive");
    if (q.end > 0) p.endDisplacement = toSi(q.end, q.endUnit, kind.studyEnd.unit, kind.x.dimension, "end of the loading");

    if (kind.spanned) {
        if (!(q.span_mm > 0)) throw Error("the bending span must be positive (mm)");
        if (p.span_m >= a.geometry.length_m)
            throw Error("the bending span (" + significantDigits(q.span_mm, 4) + " mm) must be shorter than the " +
                        "specimen (" + significantDigits(a.geometry.length_m * 1e3, 4) + " mm)");
    }
    if (kind.gripped) {
        if (q.grip_mm < 0) throw Error("the grip length must not be negative (mm)");
        sim::VirtualTestOptions clamps;
        clamps.setLabGrip(p.grip_m);
        clamps.checkClamps(a.geometry.length_m);  // the run's own message, before the run
    }
    return a;
}

SimulationRequest simulationRequestOf(const AssembledRun& a) {
    const sim::DemRunSettings defaults;
    const sim::DemRunSettings& s = a.settings;
    auto same = [](double x, double y) { return x == y; };
    if (!same(s.diameter_m, defaults.diameter_m) || !same(s.speedup, defaults.speedup) ||
        !same(s.loadingPeriods, defaults.loadingPeriods) || !same(s.massScale, defaults.massScale) ||
        !same(s.rampFraction, defaults.rampFraction) || s.packing != defaults.packing ||
        s.fixtures != defaults.fixtures || s.curvePoints != defaults.curvePoints ||
        s.quasiStaticReruns != defaults.quasiStaticReruns)
        throw Error("this run sets solver options (resolution, speed-up, mass scale, ramp, packing, fixtures or curve "
                    "points) that a calibration's runs do not carry; give them through the parameter set instead");
    SimulationRequest q;
    q.parameters = a.parameters;
    q.specimen = a.geometry;
    q.protocol = a.protocol;
    q.seed = s.seed;
    q.threads = s.threads;
    q.preset = s.preset;
    return q;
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
