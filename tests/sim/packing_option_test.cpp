// The packing as an option of the parameter set ("packing": "random"), so that
// it is part of a run's identity: a lattice ignores the seed, a random dense
// packing does not (replicates need the latter). Checked against the packing
// itself: the sphere count of a random packing changes with the seed, the
// lattice's does not; an unknown packing name is refused with the known ones.
#include <gtest/gtest.h>

#include "core/Error.h"
#include "sim/DemRun.h"
#include "sim/ModelParameters.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {

DemRunReport shortTension(const std::string& packing, std::uint64_t seed) {
    ModelParameters m;
    m.packing = packing;
    SpecimenGeometry g;
    g.length_m = 0.012;
    g.radius_m = 2e-3;
    SimulationProtocol p;
    p.kind = TestKind::Tension;
    p.endDisplacement = 1e-4;
    DemRunSettings s;
    s.diameter_m = 1e-3;
    s.seed = seed;
    s.speedup = 20000;
    s.curvePoints = 10;
    NullFeedback fb;
    return runDemTest(m.toParameterSet("packing-option"), g, p, s, fb);
}

}  // namespace

TEST(PackingOption, RandomPackingFollowsTheSeedALatticeDoesNot) {
    EXPECT_EQ(shortTension("hcp", 1).info.particles, shortTension("hcp", 2).info.particles);
    const auto a = shortTension("random", 1), b = shortTension("random", 2);
    EXPECT_NE(a.test.curve.y, b.test.curve.y);
    EXPECT_EQ(a.test.curve.y, shortTension("random", 1).test.curve.y);  // same seed, same run
}

TEST(PackingOption, RoundTripsAndRejectsUnknownNames) {
    ModelParameters m;
    m.packing = "sc";
    EXPECT_EQ(ModelParameters::fromParameterSet(m.toParameterSet("x")).packing, "sc");
    ParameterSet bad = ModelParameters{}.toParameterSet("bad");
    bad.options["packing"] = "fcc";
    try {
        ModelParameters::fromParameterSet(bad);
        FAIL() << "an unknown packing was accepted";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("fcc"), std::string::npos);
        EXPECT_NE(e.message().find("random"), std::string::npos) << e.message();
    }
}
