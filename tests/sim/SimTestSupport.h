#pragma once
// Small builders shared by the sim/ tests: one material, one world.
#include <memory>
#include <string>

#include "sim/DemRun.h"
#include "sim/DemWorld.h"
#include "sim/LawRegistry.h"

namespace petiolab::sim::test {

inline MaterialTable singleMaterial(double E, double nu, double rho, double e, double mu, double muRoll) {
    MaterialTable t;
    const int id = t.add(Material{"m", E, nu, rho});
    t.setInteraction(id, id, InteractionCoefficients{e, mu, muRoll});
    return t;
}

inline std::unique_ptr<DemWorld> makeWorld(MaterialTable materials, double dt, const std::string& contact = "hertz-mindlin",
                                           const std::string& rolling = "none", int threads = 1) {
    WorldSettings s;
    s.timeStep_s = dt;
    s.threads = threads;
    return std::make_unique<DemWorld>(std::move(materials), makeContactLaw(contact), makeRollingLaw(rolling),
                                      makeBondLaw("bonding-v2"), s);
}

// The coarse preset's three-point bending of a 70 mm, 3.5 mm petiole over a 50 mm
// span with the study's parameters (the run the calibration repeats). The
// parameter set leaves local damping to the resolution preset, as the shipped
// preset does.
struct StudyBendingRun {
    ParameterSet params;
    SpecimenGeometry geometry;
    SimulationProtocol protocol;
    DemRunSettings settings;
};

inline StudyBendingRun coarseStudyBending() {
    StudyBendingRun r;
    r.params = ModelParameters{}.toParameterSet("study");
    r.params.values.erase("local_damping");
    r.geometry.length_m = 0.070;
    r.geometry.radius_m = 3.5e-3;
    r.protocol.kind = TestKind::Bending;
    r.protocol.span_m = 0.050;
    r.settings.preset = "coarse";
    r.settings.curvePoints = 200;
    return r;
}

}  // namespace petiolab::sim::test
