#pragma once
// What an effect of the loading conditions needs to know of the run.
#include "core/TestRecord.h"

namespace petiolab::sim {

// The test a specimen is built for, as the lab ran it (the specimen's own
// record): what an effect of the loading conditions needs.
struct RunConditions {
    TestKind kind = TestKind::Tension;
    // The lab's strain rate (1/s; 0 = unknown): the surface strain rate of the
    // lab's loading, not the sped-up simulation's (labStrainRate).
    double labStrainRate_per_s = 0.0;
    // The specimen's moisture content (%) as the lab recorded it; < 0 = unknown.
    double moisturePct = -1.0;
};

// The lab's strain rate of a test, as its protocol defines it
// (sim/protocols): tension and compression rate / free length; torsion the
// surface shear strain rate, angular rate x r / free length; three-point
// bending the outer fibre's, 12 r x deflection rate / span^2. `radius_m` the
// (equal-area) radius, `length_m` the free length or the span; 0 when any is
// unknown.
double labStrainRate(TestKind kind, double labRate, double radius_m, double length_m);

}  // namespace petiolab::sim
