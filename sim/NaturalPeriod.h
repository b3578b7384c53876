#pragma once
// The first natural period of a bonded specimen in the mode a virtual test
// loads, estimated before the run from the specimen's own stiffness and mass,
// so the loading can last a chosen number of periods (issue 12: a fixed
// loading time is shorter than one period of a soft specimen, and its "peak"
// is then an inertial spike).
//
// Stiffness: the affine (Voigt) moduli of the bond network, i.e. every bond
// stretched as a uniform strain would stretch it,
//   E = (1/V) sum_b [k_n lx^4 + k_t lx^2 (ly^2 + lz^2)] / l^2,
//   G = (1/V) sum_b [k_n lx^2 lq^2 / l^2 + k_t ((lx^2 + lq^2) / 4 - lx^2 lq^2 / l^2)],
//       pure shear in the xq plane, q = y, z averaged,
// an upper bound of the relaxed moduli, so the period comes out short and the
// loading errs on the slow side. Mass: the spheres' (mass scaling included);
// the section's second moment from the spheres' positions.
// The mode is the protocol's (sim/protocols), L the free length, S the span:
//   tension, compression  fixed-fixed bar,   T = 2 L sqrt(mu / (E A))
//   torsion  fixed-fixed shaft,       T = 2 L sqrt(mu / (G A))   (shear wave speed sqrt(G / rho))
//   bending  simply supported beam,   T = (2 / pi) S^2 sqrt(mu / (E I))
#include <string>

#include "core/TestRecord.h"
#include "sim/DemWorld.h"
#include "sim/SpecimenBuilder.h"
#include "sim/protocols/Protocol.h"

namespace petiolab::sim {

struct NaturalPeriodEstimate {
    double period_s = 0.0;
    double youngs_Pa = 0.0;      // affine estimate of the bond network's E
    double shear_Pa = 0.0;       // affine estimate of its G
    double massPerLength_kg_per_m = 0.0;
    std::string mode;            // which mode the period is of, in words
};

// `freeLength_m`: the protocol's (Protocol::freeLength).
NaturalPeriodEstimate firstNaturalPeriod(const DemWorld& world, const SpecimenInfo& info, const Protocol& protocol,
                                         double freeLength_m);
NaturalPeriodEstimate firstNaturalPeriod(const DemWorld& world, const SpecimenInfo& info, TestKind kind,
                                         double freeLength_m);

}  // namespace petiolab::sim
