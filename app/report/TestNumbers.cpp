#include "app/report/TestNumbers.h"

#include <cmath>

#include "core/TestKindTraits.h"
#include "core/Units.h"

namespace petiolab::app {

DisplayUnits displayUnits(TestKind kind) {
    // The axes of core/TestKindTraits: "deflection (mm)", "|force| (N)"; an
    // angular test's slope per rad, a force test's per mm.
    const TestKindTraits& t = traitsOf(kind);
    DisplayUnits u;
    u.xLabel = t.x.quantity + " (" + t.x.labUnit + ")";
    u.yLabel = "|" + t.y.quantity + "| (" + t.y.labUnit + ")";
    u.peakUnit = t.y.labUnit;
    u.xUnit = t.x.labUnit;
    u.slopeUnit = t.angular ? t.y.labUnit + "/rad" : t.y.labUnit + "/" + t.x.labUnit;
    u.xFactor = 1.0 / parseUnit(t.x.labUnit).toSi(1.0);
    u.yFactor = 1.0 / parseUnit(t.y.labUnit).toSi(1.0);
    return u;
}

TestNumbers testNumbers(const TestAnalysis& t) {
    TestNumbers n;
    n.testId = t.testId;
    n.specimenId = t.specimenId;
    n.part = t.part;
    n.moistureGroup = t.moistureGroup;
    n.direction = t.direction;
    n.kind = t.kind;
    n.error = t.error;
    const DisplayUnits u = displayUnits(t.kind);
    const fitting::CurveFeatures* c = t.torsion ? &t.torsion->curve : t.force ? &t.force->curve : nullptr;
    if (c != nullptr) {
        // Slope per rad (torsion) or per mm (force): y factor over the x factor
        // of the slope's own unit (rad stays rad, m becomes mm).
        const double slopeFactor = traitsOf(t.kind).angular ? 1e3 : 1e-3;
        n.slope = c->linear.fit.slope * slopeFactor;
        n.slopeSe = c->linear.fit.slopeSe * slopeFactor;
        n.r2 = c->linear.fit.r2;
        n.intercept = c->linear.fit.intercept * u.yFactor;
        n.windowFrom = c->linear.from * u.xFactor;
        n.windowTo = c->linear.to * u.xFactor;
        n.windowAutomatic = c->linear.automatic;
        n.peak = c->peakY * u.yFactor;
        n.xAtPeak = c->peakX * u.xFactor;
        if (c->failure) n.failureX = c->failure->x * u.xFactor;
    }
    if (t.G_Pa) n.G_MPa = *t.G_Pa * 1e-6;
    if (t.K_m4) n.K_mm4 = *t.K_m4 * 1e12;
    n.kSource = toString(t.kSource);
    return n;
}

}  // namespace petiolab::app
