#pragma once
// A virtual test of the lab run on a bonded specimen in a DemWorld. What
// differs between tests (fixtures, loading, measurement) is its Protocol
// (sim/protocols: tension, torsion, three-point bending, compression); this
// class runs any of them alike: the speed ramp, the curve, the features and
// the quasi-static check.
// Quasi-static control: the loading speed is the lab speed times `speedup`, and
// the masses may be scaled; the run measures whether it stayed quasi-static
// (QuasiStaticCheck.h) and warns when it did not.
#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/Curve.h"
#include "core/Feedback.h"
#include "core/Specimen.h"
#include "core/TestKindTraits.h"
#include "core/TestRecord.h"
#include "sim/DemWorld.h"
#include "sim/QuasiStaticCheck.h"
#include "sim/SpecimenBuilder.h"
#include "sim/protocols/ProtocolRegistry.h"

namespace petiolab::sim {

struct VirtualTestOptions {
    TestKind kind = TestKind::Bending;
    double labRate = 0.0;  // m/s (tension, bending) or rad/s (torsion); 0 = the study's speed
    TwistDirection direction = TwistDirection::Left;
    double span_m = studySpan_m();
    double endDisplacement = 0.0;  // m or rad; 0 = the study's (core/TestKindTraits)
    double speedup = 1000.0;       // simulated speed / lab speed
    double clampLength_m = 0.010;  // gripped length at each end (tension, torsion)
    // True: clampLength_m is the lab's grip, used as given; else at most a
    // seventh of the specimen (the convention when the study records no grip).
    bool clampAsGiven = false;
    double supportRadius_m = 0.005;
    double indenterRadius_m = 0.005;
    // Bending: supports and indenter as triangle meshes (faceted cylinders with a
    // vertex line at the contact) instead of analytic cylinders.
    bool meshFixtures = false;
    int meshSegments = 64;
    int curvePoints = 500;
    // The clamp (or indenter) starts from rest and reaches the loading speed over
    // this fraction of the loading time, along a half cosine (no jump in speed, so
    // no stress wave from an impulsive start); the run is lengthened by half the
    // ramp so it still reaches endDisplacement. 0 = start at full speed.
    double rampFraction = 0.05;
    // The specimen's first natural period in the loaded mode (NaturalPeriod.h),
    // when known: the quasi-static check then covers the whole loading from
    // max(the ramp's end, checkFromPeriods periods) to the end (or the peak),
    // where the features come from; otherwise only its second half.
    double naturalPeriod_s = 0.0;
    double checkFromPeriods = 1.5;
    QuasiStaticLimits quasiStatic;  // warn (and fail the check) above these
    // Tension (m/N) and torsion (rad per N m): the grips as a spring in series
    // behind the crosshead (the grip_compliance effect). The curve's x is then
    // the crosshead's, as the lab measures it: the specimen's own plus load x
    // compliance. 0: rigid grips. Bending has no grips and ignores it.
    double gripCompliance = 0.0;
    // Slip as the grips seat (m or rad; 0: none): the specimen's end slides in
    // the grip by s(F) = d (1 - exp(-c |F| / d)), c the compliance above, so
    // at small loads the grips give twice as much, and the slip levels off at
    // d once they have seated: a toe, then the line shifted by d.
    double gripSlip = 0.0;
    // The crosshead's reading of a specimen displacement x under load y.
    double crossheadReading(double x, double y) const;

    // The gripped length on a specimen of this length: the lab grips 10 mm of a
    // 70 mm petiole, a short model keeps the same proportion.
    // The lab's grip (> 0), used as given; 0 keeps the convention.
    void setLabGrip(double grip_m) {
        if (grip_m > 0.0) clampLength_m = grip_m, clampAsGiven = true;
    }
    double clampLengthFor(double length_m) const {
        return clampAsGiven ? clampLength_m : std::min(clampLength_m, length_m / 7.0);
    }
    // Throws unless the clamps leave a free length on a specimen this long.
    void checkClamps(double length_m) const;
    // What a run clamps at each end of a specimen this long, given the lab's
    // grip (0: none recorded, the convention).
    static double clampLengthFor(double length_m, double grip_m) {
        VirtualTestOptions o;
        o.setLabGrip(grip_m);
        return o.clampLengthFor(length_m);
    }

    // The study's loading speed and extent (core/TestKindTraits) in SI: m/s
    // or rad/s, m or rad.
    static double defaultLabRate(TestKind k);
    static double defaultEndDisplacement(TestKind k);
};

struct VirtualTestResult {
    Curve curve;                   // lab axes, SI
    std::vector<double> time_s;
    std::vector<double> partner;   // the reaction at the other end (same units as curve.y)
    std::vector<double> kineticEnergy_J, externalWork_J;
    std::map<std::string, double> features;
    std::map<std::string, double> diagnostics;
    std::vector<std::string> warnings;
    bool quasiStatic = true;
};

// Called every `every` steps with the world and the frame number (VTK output).
using FrameCallback = std::function<void(const DemWorld& world, int frame)>;
// Called on the running thread after every curve sample with the world and the
// curve so far: live views (the GUI copies what it shows and posts it on).
using SampleCallback = std::function<void(const DemWorld& world, const Curve& curveSoFar)>;

class VirtualTest {
public:
    VirtualTest(DemWorld& world, const SpecimenInfo& info, VirtualTestOptions options);
    VirtualTestResult run(Feedback& feedback, const FrameCallback& frames = {}, long frameEvery = 0,
                          const SampleCallback& onSample = {});
    long plannedSteps() const { return steps_; }

private:
    DemWorld& world_;
    SpecimenInfo info_;
    VirtualTestOptions o_;
    std::unique_ptr<Protocol> protocol_;  // the fixtures, loading and measurement of o_.kind
    double simSpeed_ = 0.0;
    double rampTime_s_ = 0.0;
    long steps_ = 0;
};

}  // namespace petiolab::sim
