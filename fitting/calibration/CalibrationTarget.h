#pragma once
// What a calibration aims at: one feature of one virtual test, with the value
// the lab measured, and the factors it may move (DESIGN.md section 1,
// "Calibration path"). A target carries the full simulation request of its
// test (specimen, protocol) so that targets of different tests can be
// calibrated jointly.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/Curve.h"
#include "core/Simulator.h"

namespace petiolab::fitting {

struct CalibrationTarget {
    std::string test;      // test label, e.g. "bending" (groups targets of one virtual test)
    std::string feature;   // simulator feature name, e.g. "peak_force_N"
    double measured = 0.0; // the lab's value, in the feature's unit
    double weight = 1.0;   // importance in a joint calibration
    // The lab's uncertainty of `measured` as a fraction of it: the standard
    // error of the group mean from the replicates (0 = not known). Weights and
    // the parameters' confidence intervals come from it.
    double relativeStandardError = 0.0;
    int replicates = 0;    // tests the mean is taken over
    SimulationRequest request;             // specimen + protocol (parameters filled in per run)
    // Where the measured curve stops being linear (m or rad): a run for the
    // slope alone need go no further than about this (0 = unknown).
    double linearEnd = 0.0;
    std::optional<Curve> measuredCurve;    // for R_k in validation
    std::vector<Curve> measuredCurves;     // every curve of the group (the curve-shape gate)
    std::string id() const { return test + "." + feature; }
};

// A model parameter the calibration varies, in SI, with its screening range.
// A log-scale factor is coded on log10 of its value (a stiffness or a strength
// spans factors, not increments): its mid value is the geometric mean, and the
// steepest path can run past the range without reaching zero.
struct CalibrationFactor {
    std::string name;  // ParameterSet key, e.g. "bond_normal_stiffness_N_per_m3"
    double low = 0.0;
    double high = 0.0;
    bool logScale = false;
    double mid() const { return logScale ? std::sqrt(low * high) : 0.5 * (low + high); }
};

// True for the features only the elastic part of a curve sets (slopes,
// stiffness, the torsional modulus): the stiffness stage's targets.
bool isElasticFeature(const std::string& feature);

// The five bond factors of the study with its screening ranges (DESIGN.md
// section 1, the study's Table 3), named as the simulator's parameter specs
// name the roles; throws Error when a role is missing.
std::vector<CalibrationFactor> studyBondFactors(const std::vector<ParameterSpec>& specs);

// Parses "name:low:high,..." into factors; throws Error naming the bad entry.
std::vector<CalibrationFactor> parseFactorList(const std::string& text);

}  // namespace petiolab::fitting
