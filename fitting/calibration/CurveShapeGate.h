#pragma once
// Does the simulated curve look like the lab's? (issue 12: features alone let
// a staircase pass as a torsion curve.) Against each measured curve of the
// group, in magnitudes: the study's R_k over the points before the peaks
// (CurveSimilarity.h), and a curve distance, the RMS difference of the two
// curves over the measured curve up to its peak, relative to that peak. The
// verdict takes the median over the group's curves (a simulated curve should
// be as close as a typical replicate), and fails when either falls short.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/Curve.h"

namespace petiolab::fitting {

struct CurveShapeGateParams {
    double minCorrelation = 0.95;  // R_k
    double maxDistance = 0.10;     // RMS difference / measured peak
    int points = 200;              // resampling of the distance
    int maxCurves = 12;            // measured curves compared (the first ones)
};

struct CurveShapeVerdict {
    double rk = 0.0;               // median over the measured curves
    double distance = 0.0;         // median
    int curves = 0;
    bool pass = false;
    std::string reason;            // why it failed (empty when it passed)
    nlohmann::json toJson() const;
};

// RMS of (simulated - measured) over the measured curve from its start to its
// peak, relative to the peak (magnitudes); the simulated curve must reach that
// far (else the distance runs to where it ends, and the verdict says so).
double curveDistance(const Curve& measured, const Curve& simulated, int points = 200, double* coveredFraction = nullptr);

CurveShapeVerdict checkCurveShape(const std::vector<Curve>& measured, const Curve& simulated,
                                  const CurveShapeGateParams& params = {});

}  // namespace petiolab::fitting
