#include "sim/DemModel.h"

#include <algorithm>

#include "core/Error.h"
#include "sim/LawRegistry.h"
#include "sim/TimeStep.h"

namespace petiolab::sim {

ResolutionPreset resolutionPreset(const std::string& name) {
    // Chosen by measurement (bench/dem_bending_bench, single thread, CPU time on a
    // loaded machine): the 8 mm three-point bending of a 70 mm petiole at the study's
    // 5 mm/s is loaded in 27 ms (speed-up 60, about 2.5 first-mode periods), which the
    // solver's own check finds quasi-static and which gives the peak force of a run at
    // half that speed within 1 %; coarse ~1.3 s CPU, default ~5.2 s CPU on one thread
    // (after the step-loop rework; ~2.5 and ~7.7 s before).
    if (name == "coarse") return {"coarse", 2.0e-3, PackingKind::HexagonalClosePacked, 0.027, 0.7, 1.0, 4.0};
    if (name == "default" || name.empty()) return {"default", 1.5e-3, PackingKind::HexagonalClosePacked, 0.027, 0.7, 1.0, 4.0};
    if (name == "fine") return {"fine", 1.0e-3, PackingKind::HexagonalClosePacked, 0.040, 0.7, 1.0, 4.0};
    throw Error("unknown simulation preset '" + name + "' (known: coarse, default, fine)");
}

std::unique_ptr<SectionShape> sectionFor(const SpecimenGeometry& g) {
    if (!g.sectionPolygon_m.empty()) return std::make_unique<PolygonSection>(g.sectionPolygon_m);
    if (g.radius_m > 0.0) return std::make_unique<CircleSection>(g.radius_m);
    throw Error("the specimen geometry needs a radius or a section polygon");
}

DemModel buildDemModel(const ModelParameters& m, const SpecimenGeometry& g, const PackingOptions& packing,
                       double massScale, int threads, double inertiaScale) {
    if (!(g.length_m > 0.0)) throw Error("the specimen length must be positive");
    if (!(massScale >= 1.0)) throw Error("the mass scaling factor must be at least 1");
    MaterialTable mt;
    const int petiole = mt.add(Material{"petiole", m.youngsModulus_Pa(), m.poisson, m.density_kg_per_m3});
    const int fixture = mt.add(Material{"fixture", m.fixtureYoungs_Pa, m.fixturePoisson, 7800.0});
    mt.setInteraction(petiole, petiole, m.petiolePetiole);
    mt.setInteraction(petiole, fixture, m.petioleFixture);
    mt.setInteraction(fixture, fixture, m.petioleFixture);
    // Linear law: stiffness of a Hertz contact at 1 % overlap of the particle radius.
    {
        const double r = 0.25 * packing.diameter_m;  // effective radius of two equal spheres
        const double kn = 2.0 * mt.pair(petiole, petiole).effectiveYoungs_Pa * std::sqrt(r * 0.01 * r);
        mt.setLinearStiffness(petiole, petiole, kn, 2.0 / 7.0 * kn);
        mt.setLinearStiffness(petiole, fixture, 2 * kn, 4.0 / 7.0 * kn);
    }
    LawOptions lo;
    lo.bondDampingRatio = m.bondDampingRatio;
    WorldSettings ws;
    ws.timeStep_s = 1.0;  // set below
    ws.localDamping = m.localDamping;
    ws.threads = threads;
    DemModel out;
    out.world = std::make_unique<DemWorld>(std::move(mt), makeContactLaw(m.contactLaw), makeRollingLaw(m.rollingLaw, lo),
                                           makeBondLaw(m.bondLaw, lo), ws);
    out.section = sectionFor(g);
    const Packing pk = packExtrudedSection(*out.section, g.length_m, packing);
    out.info = buildSpecimen(*out.world, pk, *out.section, g.length_m, m.density_kg_per_m3,
                             [petiole](const Vec3&) { return petiole; },
                             uniformBonds(m.bondNormalStiffness_N_per_m3, m.bondShearStiffness_N_per_m3,
                                          m.bondNormalStrength_Pa, m.bondShearStrength_Pa, m.bondDiskScale));
    if (massScale != 1.0) out.world->particles().scaleMass(massScale);
    if (!(inertiaScale >= 1.0)) throw Error("the rotational inertia scaling factor must be at least 1");
    if (inertiaScale != 1.0) out.world->particles().scaleInertia(inertiaScale);
    out.massScale = massScale;
    out.rayleighStep_s = rayleighTimeStep(out.world->particles().minRadius(), m.density_kg_per_m3 * massScale,
                                          m.shearModulus_Pa, m.poisson);
    out.bondStep_s = bondCriticalTimeStep(*out.world);
    out.world->setTimeStep(std::min(m.rayleighFraction * out.rayleighStep_s, m.bondStepFraction * out.bondStep_s));
    return out;
}

}  // namespace petiolab::sim
