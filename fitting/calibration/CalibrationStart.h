#pragma once
// Where a calibration starts and how far it looks (issue 12): the measured
// slopes and peaks read through beam and shaft theory as moduli and strengths
//   tension  E = k L / A,          sigma_t = F / A
//   bending  E = k S^3 / (48 I),   MOR = F S c / (4 I)
//   torsion  G = b L / J,          tau = T c / J       (c = outer radius)
// and the packing's effective-property map inverted on them: alpha from G/E,
// S_n from E, the contact modulus kappa E, the strengths from the specimen's
// strength ratios. A modulus or strength no test measures comes from the base
// parameters' Poisson's ratio (G = E / 2(1 + nu)) or a von Mises ratio
// (tau = sigma / sqrt 3), and says so. The ranges are a factor around the
// start on a log scale.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/ParameterSet.h"
#include "core/TestRecord.h"
#include "fitting/calibration/CalibrationTarget.h"
#include "fitting/calibration/EffectivePropertyMap.h"

namespace petiolab::fitting {

// The section and length the lab's formulas see for one test kind.
struct TestGeometry {
    double area_m2 = 0.0;
    double secondMoment_m4 = 0.0;   // about the bending axis
    double polarMoment_m4 = 0.0;    // J of a circle; the torsion constant the formula uses
    double outerDistance_m = 0.0;   // c: centroid to the outermost fibre
    double freeLength_m = 0.0;      // between the clamps, or the bending span
};

struct MeasuredMechanics {
    TestKind kind = TestKind::Tension;
    std::optional<double> slope;   // SI: N/m (tension, bending) or N m/rad (torsion)
    std::optional<double> peak;    // SI: N or N m
    double relativeError = 0.0;    // of the slope, for weighting E from two tests
    TestGeometry geometry;
};

struct CalibrationStartParams {
    BondParameterNames names;
    ParameterSet base;
    double particleDiameter_m = 0.0;
    std::vector<MeasuredMechanics> tests;
    double stiffnessRangeFactor = 1.5;
    double strengthRangeFactor = 1.5;
};

struct CalibrationStart {
    ParameterSet start;
    std::vector<CalibrationFactor> stiffnessFactors;  // S_n, S_t (+ the contact modulus with bending and another slope)
    std::vector<CalibrationFactor> strengthFactors;   // sigma_b, tau_b
    double youngs_Pa = 0.0, shear_Pa = 0.0, tensile_Pa = 0.0, shearStrength_Pa = 0.0;
    // For each of E, G, sigma, tau: which test gave it, or the assumption made.
    std::map<std::string, std::string> sources;
    std::vector<std::string> notes;
    nlohmann::json toJson() const;
};

CalibrationStart startFromData(const EffectivePropertyMap& map, const CalibrationStartParams& params);

}  // namespace petiolab::fitting
