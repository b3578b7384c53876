// The curve-shape gate (CurveShapeGate.h): a simulated curve must look like
// the lab's, not only share its features.
//  - the measured curve against itself: R_k 1, distance 0, pass;
//  - the staircase the issue saw at a torsion optimum (a 1.6 N mm plateau from
//    10 to 40 deg, a jump to 3.8 N mm at 52 deg, a spike to 4.7 N mm at 88 deg,
//    then down to zero) against a smooth torsion curve rising to 4.5 N mm at
//    90 deg: fails, though its peak is within 5 % of the measured one;
//  - a simulated curve that stops halfway to the measured peak: fails, saying so.
// The distance is checked by hand on two lines: y = x and y = 1.1 x up to the
// peak at x = 1 differ by 0.1 x; RMS of 0.1 x over [0, 1] = 0.1 / sqrt 3.
#include <gtest/gtest.h>

#include <cmath>

#include "fitting/calibration/CurveShapeGate.h"

using namespace petiolab;
using namespace petiolab::fitting;

namespace {

constexpr double kDeg = 3.141592653589793 / 180.0;

Curve curve(const std::vector<std::pair<double, double>>& points) {
    Curve c;
    c.xAxis = {"angle", Dimension::Angle, "°"};
    c.yAxis = {"torque", Dimension::Torque, "N·mm"};
    for (const auto& [x, y] : points) {
        c.x.push_back(x);
        c.y.push_back(y);
    }
    return c;
}

// A smooth torsion curve: linear to 70 % of the peak, rounding to the peak at
// 90 deg, then a drop (N m, rad).
Curve smooth() {
    std::vector<std::pair<double, double>> p;
    for (int i = 0; i <= 400; ++i) {
        const double deg = 100.0 * i / 400.0;
        double y = deg <= 63 ? 4.5 * 0.7 * deg / 63.0 : 4.5 * (0.7 + 0.3 * std::sin((deg - 63) / 27.0 * 1.5707963));
        if (deg > 90) y = 0.5;
        p.emplace_back(deg * kDeg, y * 1e-3);
    }
    return curve(p);
}

Curve staircase() {
    std::vector<std::pair<double, double>> p;
    for (int i = 0; i <= 500; ++i) {
        const double deg = 120.0 * i / 500.0;
        double y;
        if (deg < 10) y = 0.16 * deg;
        else if (deg < 40) y = 1.6;
        else if (deg < 52) y = 1.6 + (3.8 - 1.6) * (deg - 40) / 12.0;
        else if (deg < 85) y = 3.8;
        else if (deg < 88) y = 3.8 + (4.7 - 3.8) * (deg - 85) / 3.0;
        else y = std::max(0.0, 4.7 * (1.0 - (deg - 88) / 30.0));
        p.emplace_back(deg * kDeg, y * 1e-3);
    }
    return curve(p);
}

}  // namespace

TEST(CalibShapeGate, IdenticalCurvesPass) {
    const CurveShapeVerdict v = checkCurveShape({smooth()}, smooth());
    EXPECT_TRUE(v.pass) << v.reason;
    EXPECT_NEAR(v.rk, 1.0, 1e-9);
    EXPECT_NEAR(v.distance, 0.0, 1e-9);
}

TEST(CalibShapeGate, DistanceOfTwoLinesIsTheHandWorkedRms) {
    std::vector<std::pair<double, double>> a, b;
    for (int i = 0; i <= 1000; ++i) {
        const double x = 1.2 * i / 1000.0;
        a.emplace_back(x, x <= 1.0 ? x : 0.1);
        b.emplace_back(x, 1.1 * std::min(x, 1.0));
    }
    EXPECT_NEAR(curveDistance(curve(a), curve(b), 2001), 0.1 / std::sqrt(3.0), 1e-3);
}

TEST(CalibShapeGate, TheStaircaseFailsThoughItsPeakMatches) {
    const Curve s = staircase();
    double peak = 0;
    for (double y : s.y) peak = std::max(peak, y);
    ASSERT_NEAR(peak / 4.5e-3, 1.0, 0.05);  // the features would pass
    const CurveShapeVerdict v = checkCurveShape({smooth()}, s);
    EXPECT_FALSE(v.pass);
    EXPECT_LT(v.rk, 0.95);
    EXPECT_GT(v.distance, 0.10);
    EXPECT_NE(v.reason.find("R_k"), std::string::npos) << v.reason;
    EXPECT_NE(v.reason.find("curve distance"), std::string::npos) << v.reason;
}

TEST(CalibShapeGate, ACurveThatStopsShortFails) {
    Curve half = smooth();
    half.x.resize(150);
    half.y.resize(150);
    const CurveShapeVerdict v = checkCurveShape({smooth()}, half);
    EXPECT_FALSE(v.pass);
    EXPECT_NE(v.reason.find("stops at"), std::string::npos) << v.reason;
}
