#pragma once
// The effects of the diagnosis catalogue (issue 13) as beam and shaft theory
// sees them, for the continuum truth (ContinuumTruthStudy.h): a truth of
// another construction than the DEM the diagnosis runs, so that `petiolab
// gap-benchmark` checks the diagnosis blind. One effect per study, at one
// magnitude; each changes a test's slope and peak (and where the mechanics
// says so, the curve's shape) by closed-form mechanics:
//  - section_shape, m = a/b of an elliptical section of the same area (the
//    image shows the ellipse; the model's equal-area circle has r^2 = a b).
//    Bending across the minor axis: I = pi a b^3/4, slope x 1/m, peak
//    (sigma I / b) x m^-1/2; torsion (Saint-Venant, ellipse) J = pi a^3 b^3 /
//    (a^2 + b^2): slope x 2m/(1 + m^2), peak (tau_max at the minor axis) x
//    m^-1/2; tension unchanged.
//  - shell_core, m = shell/core modulus ratio s, the shell 15 % of the radius
//    and the area-weighted modulus the homogeneous one (tension unchanged):
//    bending and torsion weigh the shell by r^4, slope and (strain-limited)
//    peak x (1 + (s-1) phi_I)/(1 + (s-1) phi_A), phi_A = 1-(1-t)^2,
//    phi_I = 1-(1-t)^4.
//  - axial_gradient, m = g: modulus and strength (1 + g u) along the
//    specimen, u from -1 at one end to +1 at the other. Clamped tests: the
//    harmonic mean over the free length, the peak at the weakest section;
//    bending: the compliance integral of M(z)^2 / E(z) over the span, the
//    peak where M/sigma is largest.
//  - moisture, m = a: modulus and strength x (1 - a (2p - 1)^2), p from 0 to
//    1 over the moisture groups in order (60 % to 80 % moisture): an optimum
//    in the middle group.
//  - rate, m = n: slope and peak x (strain rate / 1e-3 s^-1)^n, the strain
//    rate the lab's: v/L_g (tension), 6 r v / S^2 (bending), omega r / L_g
//    (torsion).
//  - grip_compliance, m = the share of the nominal clamped specimen's
//    stiffness the grips take: a spring in series, 1/k' = 1/k + c with c =
//    m/((1-m) k_nominal), fixed per kind (tension, torsion), and a seating
//    toe a quarter of m of the way to the peak; bending has no grips.
//  - strength_scatter, m = the bond strengths' coefficient of variation:
//    weakest-link failure earlier and more gradual: peak x (1 - 0.6 m), the
//    line ends 1.2 m earlier (of the peak), a gradual drop.
//  - helical_fibres, m = h: left torsion x (1 + h), right x (1 - h/3), and the
//    inclined fibres lower the axial stiffness: tension slope x (1 - h/4).
// Magnitudes are drawn in ranges where the effect moves a feature by several
// times the replicate scatter (6 %), and is no larger than the lab's own.
#include <string>
#include <vector>

#include "core/Specimen.h"
#include "core/TestRecord.h"

namespace petiolab::app {

struct ContinuumTruthEffect {
    std::string name = "none";  // a catalogue name, or "none"
    double magnitude = 0.0;     // its meaning per name (see above)
};

struct ContinuumTruthEffectRange {
    double low = 0.0;
    double high = 0.0;
    const char* meaning = "";
};

// The catalogue, in DESIGN.md's order.
const std::vector<std::string>& continuumTruthEffectNames();

// Where the benchmark draws an effect's magnitude; throws for an unknown name.
ContinuumTruthEffectRange continuumTruthEffectRange(const std::string& name);

// What one test sees of the specimen and the lab.
struct TruthTestConditions {
    TestKind kind = TestKind::Tension;
    TwistDirection direction = TwistDirection::None;
    double groupPosition = 0.5;    // 0 .. 1 over the moisture groups in order
    double strainRate_per_s = 1e-3;
    double freeLengthFraction = 0.7;  // free length / specimen length (clamped tests)
    double spanFraction = 0.7;        // span / specimen length (bending)
};

// How the effect changes one test of the homogeneous circular specimen.
struct TruthAdjustment {
    double slopeFactor = 1.0;
    double peakFactor = 1.0;
    double gripShare = 0.0;           // grip_compliance: m (the generator makes c from the nominal slope)
    double toeOfPeakPosition = 0.0;   // seating toe, as a fraction of the peak's position
    double linearFractionShift = 0.0; // subtracted from the shape's linear fraction
    bool gradualDrop = false;
};

TruthAdjustment truthAdjustment(const ContinuumTruthEffect& effect, const TruthTestConditions& conditions);

// The elliptical section's semi-axes for section_shape at aspect m, the same
// area as the circle of radius r: a = r sqrt(m), b = r / sqrt(m).
void ellipseSemiAxes(double radius, double aspect, double& a, double& b);

}  // namespace petiolab::app
