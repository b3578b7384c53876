#pragma once
// A study made from a continuum-mechanics truth, not by the DEM solver it is
// used to check (issue 12): homogeneous, linear elastic and brittle, solid
// circular section; every curve from beam and shaft theory with the lab's
// specimen scatter and sensor noise:
//   tension  k = E A / L_g,                        F_max = sigma_t A
//   bending  d = F S^3 / (48 E I) + F S / (4 kappa G A)   (Timoshenko, kappa = 6(1+nu)/(7+6nu))
//            F_max = 4 sigma_t I / (r S)           (modulus of rupture = sigma_t)
//   torsion  b = G J / L_g,                        T_max = tau_s J / r,  G = E / 2(1 + nu)
// with L_g the free length between the lab's grips and S the span. Curves are
// linear up to near the peak (a short rounding), then drop sharply. Each
// specimen draws its own E, strengths and radius (lognormal scatter); the
// section image is a binary disc mask (a uniform interior: no bundles to see)
// with a Hitachi sidecar giving its scale, so the model's geometry must come
// from the image. What every curve was built from goes to ground_truth.json.
// Optionally one effect of the diagnosis catalogue is added, in closed form
// (ContinuumTruthEffect.h), for `petiolab gap-benchmark`. The moisture groups
// carry a moisture content, 60 % to 80 % in their order; tension tests can
// alternate between speeds (tensionSpeedFactors, on tensionRate_mm_per_s).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/workflow/sample/ContinuumTruthEffect.h"
#include "app/workflow/sample/SampleCurveShape.h"
#include "core/Feedback.h"
#include "core/Study.h"

namespace petiolab::app {

struct ContinuumTruthParameters {
    std::uint64_t seed = 1;
    double radius_mm = 3.0;
    double length_mm = 70.0;
    double youngs_MPa = 3.4;
    double poisson = 0.27;
    double tensileStrength_MPa = 0.22;
    double shearStrength_MPa = 0.16;
    double span_mm = 50.0;
    double grip_mm = 10.0;              // gripped at each end (tension, torsion)
    std::vector<std::string> moistureGroups{"I", "II", "III"};
    int tensionPerGroup = 6;            // 3 groups x (6 + 6 + 6 left + 6 right) = 72 tests
    int bendingPerGroup = 6;
    int torsionPerGroupAndDirection = 6;
    double modulusScatterCv = 0.06;
    double strengthScatterCv = 0.06;
    double radiusScatterCv = 0.02;
    double noiseFraction = 0.0015;      // of the peak
    double tensionRate_mm_per_s = 0.05;
    double bendingRate_mm_per_s = 5.0;
    double torsionRate_deg_per_min = 360.0;
    std::vector<double> tensionSpeedFactors{1.0};  // test i of a group at factor [i mod size]
    bool sectionImage = true;
    ContinuumTruthEffect effect;                    // none by default
};

struct ContinuumTruthStudy {
    Study study;
    std::vector<SampledCurve> curves;   // one per test, lab units
    nlohmann::json groundTruth;
};

ContinuumTruthStudy generateContinuumTruthStudy(const ContinuumTruthParameters& parameters, Feedback& feedback);

// Writes curves/*.csv, images/section.png and its sidecar, ground_truth.json,
// then study.json (atomically, last).
void writeContinuumTruthStudy(ContinuumTruthStudy& study, const ContinuumTruthParameters& parameters,
                              const std::filesystem::path& folder);

// The truth's noiseless features of a test kind at the nominal specimen
// (mean E, strengths, radius), in the calibration's feature names and lab
// units: slope_N_per_mm / slope_Nmm_per_rad, peak_force_N / peak_torque_Nmm,
// displacement_at_peak_mm / angle_at_peak_deg.
std::map<std::string, double> continuumTruthFeatures(const ContinuumTruthParameters& parameters, TestKind kind);

}  // namespace petiolab::app
