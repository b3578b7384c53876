#pragma once
// A physical effect the baseline model leaves out (issue 13, DESIGN.md section
// 4), added to a run through hooks, one file per effect, registered by name in
// EffectRegistry. Each has one or two parameters with a plausible range and a
// null value; at its null value an effect is not built at all, so the run is
// the baseline's bit for bit.
//
// Hooks so far: the properties of each bond at build time, from where the bond
// sits in the specimen and which way it points; the virtual test's grips before
// the run. (The specimen's own record comes with the effects that need it.)
#include "sim/effects/RunConditions.h"
#include "sim/Bond.h"
#include "sim/Vec3.h"
#include "sim/VirtualTest.h"

namespace petiolab::sim {

// Where a bond sits: what a build-time effect may grade its properties by.
struct BondSite {
    Vec3 position{0, 0, 0};  // the contact point (m), x along the specimen
    double along = 0.0;      // x / length, 0 at one end, 1 at the other
    double depth_m = 0.0;    // below the section's surface (SectionShape::distanceToBoundary)
    // A uniform draw in (0, 1) of this bond's own, from the run's seed and the
    // bond's place in the build order (serial), so the same seed gives the same
    // specimen on any thread count.
    double uniform = 0.5;
    Vec3 axis{1, 0, 0};      // unit, from the bond's first sphere to its second
};

// Every stiffness and strength of a bond times `factor`: the effects that
// scale the tissue as a whole (rate, moisture).
inline void scaleBond(BondProperties& p, double factor) {
    p.normalStiffness_N_per_m3 *= factor;
    p.shearStiffness_N_per_m3 *= factor;
    p.normalStrength_Pa *= factor;
    p.shearStrength_Pa *= factor;
}

class Effect {
public:
    virtual ~Effect() = default;
    virtual const char* name() const = 0;
    // Build time: change the properties of the bond at `site`.
    virtual void adjustBond(const BondSite& site, BondProperties& properties) const { (void)site, (void)properties; }
    // Before the run: change how the virtual test loads and measures (grips).
    virtual void adjustTest(VirtualTestOptions& options) const { (void)options; }
    // True when it uses BondSite::uniform: the run then depends on its seed
    // even on a lattice packing (so replicates are real replicates).
    virtual bool drawsFromSeed() const { return false; }
};

}  // namespace petiolab::sim
