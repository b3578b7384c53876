#include "fitting/calibration/CalibrationStart.h"

#include <cmath>

#include "core/Error.h"
#include "core/SignificantDigits.h"

namespace petiolab::fitting {

namespace {

const MeasuredMechanics* find(const std::vector<MeasuredMechanics>& tests, TestKind kind) {
    for (const auto& t : tests)
        if (t.kind == kind) return &t;
    return nullptr;
}

// Inverse-variance mean of two estimates (equal weights when unknown).
double combine(double a, double ra, double b, double rb) {
    const double wa = ra > 0 ? 1.0 / (ra * ra) : 1.0, wb = rb > 0 ? 1.0 / (rb * rb) : 1.0;
    return std::exp((wa * std::log(a) + wb * std::log(b)) / (wa + wb));
}

CalibrationFactor around(const std::string& name, double value, double factor) {
    return {name, value / factor, value * factor, true};
}

// The tests of each kind among the measured ones.
struct MeasuredKinds {
    const MeasuredMechanics* tension;
    const MeasuredMechanics* bending;
    const MeasuredMechanics* torsion;
    const MeasuredMechanics* compression;
};

MeasuredKinds kindsOf(const CalibrationStartParams& p) {
    return {find(p.tests, TestKind::Tension), find(p.tests, TestKind::Bending), find(p.tests, TestKind::Torsion),
            find(p.tests, TestKind::Compression)};
}

// E and G of the measured slopes, and the bond stiffnesses and the contact
// modulus that give them in this packing.
void startStiffnesses(const EffectivePropertyMap& map, const CalibrationStartParams& p, const MeasuredKinds& kinds,
                      CalibrationStart& s) {
    const BondParameterNames& n = p.names;
    const double nu = map.poisson;
    const MeasuredMechanics* tension = kinds.tension;
    const MeasuredMechanics* bending = kinds.bending;
    const MeasuredMechanics* torsion = kinds.torsion;
    const MeasuredMechanics* compression = kinds.compression;

    // Moduli through beam and shaft theory.
    std::optional<double> Et, Eb, G;
    double rt = 0, rb = 0;
    // Compression measures the same E as tension (F = E A delta / L): used when
    // the study has no tension slope.
    const MeasuredMechanics* axial = tension && tension->slope ? tension : compression;
    const char* axialName = axial == tension ? "tension" : "compression";
    if (axial && axial->slope) {
        const auto& g = axial->geometry;
        Et = *axial->slope * g.freeLength_m / g.area_m2;
        rt = axial->relativeError;
    }
    if (bending && bending->slope) {
        const auto& g = bending->geometry;
        Eb = *bending->slope * std::pow(g.freeLength_m, 3) / (48.0 * g.secondMoment_m4);
        rb = bending->relativeError;
    }
    if (torsion && torsion->slope) {
        const auto& g = torsion->geometry;
        G = *torsion->slope * g.freeLength_m / g.polarMoment_m4;
    }
    if (Et && Eb) {
        s.youngs_Pa = combine(*Et, rt, *Eb, rb);
        s.sources["E"] = std::string(axialName) + " (" + significantDigits(*Et * 1e-6) + " MPa) and bending (" + significantDigits(*Eb * 1e-6) + " MPa)";
    } else if (Et || Eb) {
        s.youngs_Pa = Et ? *Et : *Eb;
        s.sources["E"] = Et ? axialName : "bending";
    }
    if (G) {
        s.shear_Pa = *G;
        s.sources["G"] = "torsion";
    }
    if (s.youngs_Pa > 0 && !G) {
        s.shear_Pa = s.youngs_Pa / (2.0 * (1.0 + nu));
        s.sources["G"] = "assumed E / 2(1 + nu), nu = " + significantDigits(nu) + " (no torsion slope)";
    } else if (!(s.youngs_Pa > 0) && G) {
        s.youngs_Pa = 2.0 * (1.0 + nu) * *G;
        s.sources["E"] = "assumed 2(1 + nu) G, nu = " + significantDigits(nu) + " (no tension or bending slope)";
    }
    const double d = p.particleDiameter_m;
    if (s.youngs_Pa > 0) {
        const double alpha = map.alphaForShearRatio(s.shear_Pa / s.youngs_Pa);
        const double sn = s.youngs_Pa / (map.e(alpha) * d);
        s.start.values[n.normalStiffness] = sn;
        s.start.values[n.shearStiffness] = alpha * sn;
        if (map.g(alpha) / map.e(alpha) < 0.98 * s.shear_Pa / s.youngs_Pa ||
            map.g(alpha) / map.e(alpha) > 1.02 * s.shear_Pa / s.youngs_Pa)
            s.notes.push_back("the packing's G/E reaches only " + significantDigits(map.g(alpha) / map.e(alpha)) + " (measured " +
                              significantDigits(s.shear_Pa / s.youngs_Pa) + "): torsion and the axial tests cannot both be matched");
    } else {
        s.notes.push_back("no slope among the tests: the stiffnesses start at the base values");
    }
    const double E = s.youngs_Pa > 0 ? s.youngs_Pa : map.e(map.alpha1) * p.base.get(n.normalStiffness) * d;
    s.start.values[n.contactShearModulus] = map.kappa * E / (2.0 * (1.0 + nu));

}

// The tensile and shear strengths of the measured peaks, and the bond
// strengths that give them in this packing.
void startStrengths(const EffectivePropertyMap& map, const CalibrationStartParams& p, const MeasuredKinds& kinds,
                    CalibrationStart& s) {
    const BondParameterNames& n = p.names;
    const MeasuredMechanics* tension = kinds.tension;
    const MeasuredMechanics* bending = kinds.bending;
    const MeasuredMechanics* torsion = kinds.torsion;
    // Strengths.
    std::optional<double> sigT, mor, tau;
    if (tension && tension->peak) sigT = *tension->peak / tension->geometry.area_m2;
    if (bending && bending->peak) {
        const auto& g = bending->geometry;
        mor = *bending->peak * g.freeLength_m * g.outerDistance_m / (4.0 * g.secondMoment_m4);
    }
    if (torsion && torsion->peak) {
        const auto& g = torsion->geometry;
        tau = *torsion->peak * g.outerDistance_m / g.polarMoment_m4;
    }
    std::optional<double> sigmaB, tauB;
    if (map.st > 0 && map.sb > 0) {
        if (sigT && mor) {
            sigmaB = std::sqrt(*sigT / map.st * (*mor / map.sb));
            s.sources["sigma"] = "tension and bending peaks";
            const double lab = *mor / *sigT, model = map.bendingToTensileStrength();
            if (std::abs(std::log(lab / model)) > std::log(1.15))
                s.notes.push_back("this packing's bending-to-tensile strength ratio is " + significantDigits(model) + ", the lab's " +
                                  significantDigits(lab) + ": one normal strength cannot match both the tension and the bending peak");
        } else if (sigT) {
            sigmaB = *sigT / map.st;
            s.sources["sigma"] = "tension peak";
        } else if (mor) {
            sigmaB = *mor / map.sb;
            s.sources["sigma"] = "bending peak";
        }
    }
    if (tau && map.sq > 0) {
        tauB = *tau / map.sq;
        s.sources["tau"] = "torsion peak";
    }
    if (sigmaB && !tauB && map.sq > 0) {
        tauB = map.st * *sigmaB / std::sqrt(3.0) / map.sq;
        s.sources["tau"] = "assumed tau = sigma / sqrt 3 (von Mises; no torsion peak)";
    } else if (!sigmaB && tauB && map.st > 0) {
        sigmaB = std::sqrt(3.0) * map.sq * *tauB / map.st;
        s.sources["sigma"] = "assumed sigma = sqrt 3 tau (von Mises; no tension or bending peak)";
    }
    if (sigmaB) {
        s.start.values[n.normalStrength] = *sigmaB;
        s.start.values[n.shearStrength] = *tauB;
        s.tensile_Pa = sigT ? *sigT : mor ? *mor : map.st * *sigmaB;
        s.shearStrength_Pa = tau ? *tau : map.sq * *tauB;
    } else {
        s.notes.push_back("no peak among the tests: the strengths start at the base values");
    }
}

// The ranges: a factor around the start.
void startRanges(const EffectivePropertyMap& map, const CalibrationStartParams& p, const MeasuredKinds& kinds,
                 CalibrationStart& s) {
    const BondParameterNames& n = p.names;
    const MeasuredMechanics* tension = kinds.tension;
    const MeasuredMechanics* bending = kinds.bending;
    const MeasuredMechanics* torsion = kinds.torsion;
    const MeasuredMechanics* compression = kinds.compression;
    for (const char* name : {n.normalStiffness.c_str(), n.shearStiffness.c_str()})
        s.stiffnessFactors.push_back(around(name, s.start.get(name), p.stiffnessRangeFactor));
    // The contact modulus moves only bending (the indentation at its supports
    // and indenter): a factor only when a bending slope must agree with
    // another test's; otherwise it stays at kappa E, and says so.
    const bool bendingSlope = bending && bending->slope;
    if (bendingSlope && ((tension && tension->slope) || (compression && compression->slope) || (torsion && torsion->slope)))
        // Twice as wide (on the log scale): its effect on bending is weaker and
        // changes sign (dented supports against a stiffened compressed side).
        s.stiffnessFactors.push_back(around(n.contactShearModulus, s.start.get(n.contactShearModulus),
                                            p.stiffnessRangeFactor * p.stiffnessRangeFactor));
    else
        s.notes.push_back("the contact modulus is held at " + significantDigits(map.kappa) +
                          " x E: no bending slope to weigh against another test's");
    for (const char* name : {n.normalStrength.c_str(), n.shearStrength.c_str()})
        s.strengthFactors.push_back(around(name, s.start.get(name), p.strengthRangeFactor));
}

}  // namespace

CalibrationStart startFromData(const EffectivePropertyMap& map, const CalibrationStartParams& p) {
    const BondParameterNames& n = p.names;
    if (!(p.particleDiameter_m > 0.0)) throw Error("calibration start: no particle size");
    CalibrationStart s;
    s.start = p.base;
    s.start.values[n.particleDiameter] = p.particleDiameter_m;
    const MeasuredKinds kinds = kindsOf(p);
    startStiffnesses(map, p, kinds, s);
    startStrengths(map, p, kinds, s);
    startRanges(map, p, kinds, s);
    return s;
}

nlohmann::json CalibrationStart::toJson() const {
    nlohmann::json f = nlohmann::json::array();
    for (const auto* group : {&stiffnessFactors, &strengthFactors})
        for (const auto& x : *group)
            f.push_back({{"name", x.name}, {"low", x.low}, {"high", x.high}, {"log_scale", x.logScale}});
    return {{"start", start.values},
            {"youngs_modulus_MPa", youngs_Pa * 1e-6},
            {"shear_modulus_MPa", shear_Pa * 1e-6},
            {"tensile_strength_MPa", tensile_Pa * 1e-6},
            {"shear_strength_MPa", shearStrength_Pa * 1e-6},
            {"sources", sources},
            {"ranges", f},
            {"notes", notes}};
}

}  // namespace petiolab::fitting
