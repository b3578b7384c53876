#include "app/workflow/sample/ContinuumTruthEffect.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace petiolab::app {

namespace {

constexpr double kShellFraction = 0.15;  // shell_core: shell thickness / radius
constexpr double kReferenceStrainRate = 1e-3;

// Homogeneous over heterogeneous compliance of three-point bending with the
// modulus (1 + g u) along the specimen, u = spanFraction xi over the span
// xi in [-1, 1], M ~ 1 - |xi| (Simpson's rule, 400 intervals).
double bendingGradientSlopeFactor(double g, double spanFraction) {
    const int n = 400;
    double homogeneous = 0.0, graded = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double xi = -1.0 + 2.0 * i / n;
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        const double m2 = (1.0 - std::abs(xi)) * (1.0 - std::abs(xi));
        homogeneous += w * m2;
        graded += w * m2 / (1.0 + g * spanFraction * xi);
    }
    return homogeneous / graded;
}

// The largest M / sigma over the span, M ~ 1 - |xi|, sigma ~ 1 + g u: where
// a graded beam breaks (1 for a homogeneous one, at midspan).
double bendingGradientPeakFactor(double g, double spanFraction) {
    double worst = 0.0;
    for (int i = 0; i <= 400; ++i) {
        const double xi = -1.0 + 2.0 * i / 400.0;
        worst = std::max(worst, (1.0 - std::abs(xi)) / (1.0 + g * spanFraction * xi));
    }
    return 1.0 / worst;
}

}  // namespace

const std::vector<std::string>& continuumTruthEffectNames() {
    static const std::vector<std::string> names{"section_shape", "shell_core", "axial_gradient",   "moisture",
                                                "rate",          "grip_compliance", "strength_scatter", "helical_fibres"};
    return names;
}

ContinuumTruthEffectRange continuumTruthEffectRange(const std::string& name) {
    if (name == "section_shape") return {1.4, 2.2, "a/b of the elliptical section"};
    if (name == "shell_core") return {2.0, 4.0, "shell/core modulus ratio (shell 15 % of the radius)"};
    if (name == "axial_gradient") return {0.25, 0.5, "modulus and strength (1 +- g) from end to end"};
    if (name == "moisture") return {0.15, 0.35, "loss at the driest and wettest group against the optimum"};
    if (name == "rate") return {0.04, 0.08, "exponent n of (strain rate / 1e-3 s^-1)^n"};
    if (name == "grip_compliance") return {0.15, 0.35, "share of the nominal clamped stiffness the grips take"};
    if (name == "strength_scatter") return {0.15, 0.35, "coefficient of variation of the bond strengths"};
    if (name == "helical_fibres") return {0.15, 0.35, "left torsion x (1 + h), right x (1 - h/3)"};
    std::string known;
    for (const auto& n : continuumTruthEffectNames()) known += (known.empty() ? "" : ", ") + n;
    throw Error("continuum truth: unknown effect '" + name + "' (known: " + known + ")");
}

void ellipseSemiAxes(double radius, double aspect, double& a, double& b) {
    a = radius * std::sqrt(aspect);
    b = radius / std::sqrt(aspect);
}

TruthAdjustment truthAdjustment(const ContinuumTruthEffect& e, const TruthTestConditions& c) {
    TruthAdjustment t;
    const double m = e.magnitude;
    const bool clamped = c.kind != TestKind::Bending;
    if (e.name == "none") return t;
    (void)continuumTruthEffectRange(e.name);  // an unknown name fails
    if (!(m >= 0.0) || !std::isfinite(m)) throw Error("continuum truth: effect magnitude must be finite and >= 0");
    if (e.name == "section_shape") {
        if (m < 1.0) throw Error("continuum truth: section_shape's aspect ratio must be at least 1");
        if (c.kind == TestKind::Bending) {
            t.slopeFactor = 1.0 / m;
            t.peakFactor = 1.0 / std::sqrt(m);
        } else if (c.kind == TestKind::Torsion) {
            t.slopeFactor = 2.0 * m / (1.0 + m * m);
            t.peakFactor = 1.0 / std::sqrt(m);
        }
    } else if (e.name == "shell_core") {
        const double phiA = 1.0 - std::pow(1.0 - kShellFraction, 2), phiI = 1.0 - std::pow(1.0 - kShellFraction, 4);
        if (c.kind != TestKind::Tension)
            t.slopeFactor = t.peakFactor = (1.0 + (m - 1.0) * phiI) / (1.0 + (m - 1.0) * phiA);
    } else if (e.name == "axial_gradient") {
        if (!(m < 1.0)) throw Error("continuum truth: axial_gradient's g must lie below 1");
        if (clamped) {
            const double gu = m * c.freeLengthFraction;
            t.slopeFactor = gu > 0.0 ? 2.0 * gu / std::log((1.0 + gu) / (1.0 - gu)) : 1.0;
            t.peakFactor = 1.0 - gu;
        } else {
            t.slopeFactor = bendingGradientSlopeFactor(m, c.spanFraction);
            t.peakFactor = bendingGradientPeakFactor(m, c.spanFraction);
        }
    } else if (e.name == "moisture") {
        const double d = 2.0 * c.groupPosition - 1.0;
        t.slopeFactor = t.peakFactor = 1.0 - m * d * d;
    } else if (e.name == "rate") {
        t.slopeFactor = t.peakFactor = std::pow(c.strainRate_per_s / kReferenceStrainRate, m);
    } else if (e.name == "grip_compliance") {
        if (clamped) {
            if (!(m < 1.0)) throw Error("continuum truth: grip_compliance's share must lie below 1");
            t.gripShare = m;
            t.toeOfPeakPosition = 0.25 * m;
        }
    } else if (e.name == "strength_scatter") {
        t.peakFactor = 1.0 - 0.6 * m;
        t.linearFractionShift = 1.2 * m;
        t.gradualDrop = true;
    } else if (e.name == "helical_fibres") {
        if (c.kind == TestKind::Torsion)
            t.slopeFactor = t.peakFactor = c.direction == TwistDirection::Left ? 1.0 + m : 1.0 - m / 3.0;
        else if (c.kind == TestKind::Tension)
            t.slopeFactor = 1.0 - m / 4.0;
    }
    return t;
}

}  // namespace petiolab::app
