#pragma once
// Turns model parameters, a specimen geometry and a resolution into a ready
// DemWorld: materials (petiole, fixture), laws from the registry, the bonded
// specimen, mass scaling and the time step (the smaller of the Rayleigh step
// fraction and the bond-stability fraction), all reported.
#include <memory>
#include <string>

#include "core/Simulator.h"
#include "core/TestKindTraits.h"
#include "sim/DemWorld.h"
#include "sim/ModelParameters.h"
#include "sim/Packing.h"
#include "sim/SectionShape.h"
#include "sim/SpecimenBuilder.h"
#include "sim/effects/RunConditions.h"

namespace petiolab::sim {

// Resolution / speed presets of DemSimulator (SimulationRequest::preset).
// Resolution is a number of particles across the section (its equal-area
// diameter), so a 2 mm and a 6 mm petiole are modelled alike: a fixed sphere
// size would make a thin specimen a chain of single spheres (issue 12). The
// counts give the earlier fixed sizes on the study's 7 mm section (2, 1.5 and
// 1 mm). The loading lasts `loadingPeriods` first natural periods of the
// specimen in the tested mode (NaturalPeriod.h), so a soft or slender specimen
// is loaded as slowly as a stiff one needs; `localDamping` is Cundall's alpha
// used when the parameter set does not name one (it vanishes at equilibrium,
// so it does not change a quasi-static answer, only how fast the run gets
// there).
struct ResolutionPreset {
    std::string name;
    double particlesAcross = 3.5;
    PackingKind packing = PackingKind::HexagonalClosePacked;
    // Bending's first mode is damped by the spheres' local damping; the axial
    // and torsional modes of the clamped tests are elastic waves that it barely
    // touches, and each round trip adds a step of rho c v A to the force (a
    // staircase curve), 1 / (2 N) of the force after N round trips: those tests
    // get more periods.
    double loadingPeriods = 8.0;       // bending
    double wavePeriods = 24.0;         // the clamped tests: tension, torsion, compression
    double loadingPeriodsFor(TestKind kind) const { return traitsOf(kind).spanned ? loadingPeriods : wavePeriods; }
    double localDamping = 0.7;
    double massScale = 1.0;
    // Rotational inertia scaling: the bonds' rotational (twist/bend) stiffness sets
    // the stability limit about 2x below the translational one for the study's bonds;
    // scaling the spheres' rotational inertia lifts it. Static equilibrium does not
    // depend on inertia, so a quasi-static answer is unchanged (checked by the
    // speed-up test); only the spin of single spheres is slowed.
    double inertiaScale = 1.0;
    // How often a run that fails the quasi-static check is rerun at half the
    // speed-up before its features are withheld.
    int quasiStaticReruns = 3;
    // The particle diameter; 0 until resolved for a geometry (particleDiameter).
    double diameter_m = 0.0;
};
ResolutionPreset resolutionPreset(const std::string& name);  // coarse, default, fine; throws Error

// The diameter `preset` gives a specimen of this section: its equal-area
// diameter over particlesAcross.
double particleDiameter(const ResolutionPreset& preset, const SpecimenGeometry& geometry);

struct DemModel {
    std::unique_ptr<DemWorld> world;
    std::unique_ptr<SectionShape> section;
    SpecimenInfo info;
    double rayleighStep_s = 0.0;
    double bondStep_s = 0.0;
    double massScale = 1.0;
};

std::unique_ptr<SectionShape> sectionFor(const SpecimenGeometry& geometry);

// `conditions`: the lab test the specimen is built for (effects of the loading
// conditions read it; the baseline does not).
DemModel buildDemModel(const ModelParameters& parameters, const SpecimenGeometry& geometry,
                       const PackingOptions& packing, double massScale, int threads, double inertiaScale = 1.0,
                       const RunConditions& conditions = {});

}  // namespace petiolab::sim
