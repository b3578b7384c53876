#pragma once
// One virtual test of the lab, as the solver runs it: its fixtures, how it
// loads the specimen, what it measures, its first natural mode and its lab
// strain rate. VirtualTest runs any protocol the same way (the speed ramp,
// the curve samples, the features and the quasi-static check); a protocol
// says only what differs between tests. Registered by name in
// ProtocolRegistry: a new test is one file and one registry line.
//
// A protocol holds the indices of the fixtures it added, so each run makes
// its own (makeProtocol).
#include <map>
#include <string>
#include <vector>

#include "core/TestKindTraits.h"
#include "sim/DemWorld.h"
#include "sim/SpecimenBuilder.h"

namespace petiolab::sim {

struct VirtualTestOptions;

// The specimen's affine moduli, mass and section (NaturalPeriod.h), from
// which a protocol estimates the period of the mode it loads.
struct SpecimenModuli {
    double youngs_Pa = 0.0;
    double shear_Pa = 0.0;
    double massPerLength_kg_per_m = 0.0;
    double area_m2 = 0.0;
    double secondMoment_m4 = 0.0;  // about the bending axis (y), from the spheres
};

struct NaturalMode {
    double period_s = 0.0;
    std::string mode;  // in words
};

class Protocol {
public:
    virtual ~Protocol() = default;
    virtual TestKind kind() const = 0;
    const TestKindTraits& traits() const { return traitsOf(kind()); }

    // The length the lab's formulas see on a specimen this long: between the
    // grips, the span, or between the platens. Throws Error when the
    // fixtures leave none. `diameter_m` is the spheres' size.
    virtual double freeLength(double length_m, const VirtualTestOptions& o, double diameter_m) const = 0;
    // The lab's strain rate (1/s) of the specimen's surface (RunConditions.h).
    virtual double strainRate(double labRate, double radius_m, double freeLength_m) const = 0;
    // The period of the first mode this test excites.
    virtual NaturalMode firstMode(const SpecimenModuli& m, double freeLength_m) const = 0;

    // Adds the fixtures to the world; `simSpeed` is the loading speed (m/s or
    // rad/s) they start at. May adjust `o` (the clamp length it used).
    virtual void setUp(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions& o, double simSpeed) = 0;
    virtual void setLoadingSpeed(DemWorld& world, double speed) const = 0;
    // The curve's abscissa (the specimen's own displacement or angle, SI) and
    // ordinate (force or torque on the moving fixture, positive as the lab's
    // machine reads it); `partner` the same reaction at the other end.
    virtual double position(const DemWorld& world) const = 0;
    virtual double load(const DemWorld& world, double& partner) const = 0;

    // Quantities besides the curve, sampled with it (one call per curve
    // point) and reduced to features over the samples whose abscissa lies in
    // the curve's linear window [from, to] (SI).
    virtual void recordSample(const DemWorld&) {}
    virtual void addFeatures(const std::vector<double>& /*curveX*/, double /*from*/, double /*to*/,
                             std::map<std::string, double>& /*features*/) const {}
    // Diagnostics of the fixtures for the run's summary (SI keys with units).
    virtual void addDiagnostics(std::map<std::string, double>&) const {}
};

}  // namespace petiolab::sim
