#pragma once
// What a section analysis produces: the numbers of issue 3 and everything a
// viewer needs to draw them (masks, contours in px and mm, centroid, principal
// axes, centre-line, wall-thickness samples, bundle labels, stress function).
//
// Frames: pixel coordinates are OpenCV's (x right, y down, pixel centres at
// integers). The physical frame has its origin at the bottom-left corner of
// the image, y to the right and z up (so the section is seen as on screen);
// principal angles are counter-clockwise from +y. Internally everything is SI;
// to_json writes mm. Without a pixel size, one pixel counts as one unit and
// every "_mm" value is in pixels (the result says so in `units` and warnings).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "imaging/PixelScale.h"

namespace petiolab::imaging {

struct Polyline {
    std::vector<cv::Point2d> px;  // pixel coordinates
    std::vector<cv::Point2d> m;   // physical (y, z) in metres (or px units without scale)
    bool closed = false;
    bool isHole = false;          // contour of a hole kept open in the section
};

struct SectionGeometry {
    double area = 0.0;              // m²
    cv::Point2d centroid;           // (y, z), m
    cv::Point2d centroidPx;         // pixel coordinates
    double Iy = 0.0, Iz = 0.0, Iyz = 0.0;  // about centroidal axes, m⁴ (Iy = ∫z² dA)
    double I1 = 0.0, I2 = 0.0;      // principal, I1 >= I2
    double principalAngle = 0.0;    // rad, axis of I1, counter-clockwise from +y, in (-π/2, π/2]
    double J = 0.0;                 // Iy + Iz
    double rEq = 0.0;               // sqrt(J/A), the study's equivalent radius
    double rEqualArea = 0.0;        // sqrt(A/π)
    double rEqualJ = 0.0;           // (2J/π)^(1/4)
    double perimeter = 0.0;         // m, outline plus hole outlines
    double feretMax = 0.0, feretMin = 0.0;  // m, calipers of the pixel union
    double feretMaxAngle = 0.0;     // rad, direction of the longest caliper
};

struct WallSample {
    cv::Point2d px;       // on the centre-line
    double s = 0.0;       // arc length from the start of the centre-line, m
    double thickness = 0.0;  // 2 × distance to the outline, m
};

struct Centreline {
    Polyline path;                 // pruned medial axis, ends extended to the outline
    double length = 0.0;           // U, m
    std::vector<WallSample> samples;
    double thicknessMean = 0.0;    // t, m
    double thicknessSd = 0.0;      // m
    int endpoints = 0;             // skeleton ends left after pruning (2 for a U, 0 for a ring)
    bool closed = false;           // the centre-line is a loop (hollow section)
};

struct Bundle {
    int label = 0;                 // in bundleLabels
    double area = 0.0;             // m²
    cv::Point2d centroidPx;
    double equivalentDiameter = 0.0;  // m, sqrt(4A/π)
};

struct RadialRing {
    double inner = 0.0, outer = 0.0;  // distance from the outline, m
    double sectionArea = 0.0, bundleArea = 0.0;  // m²
    double ratio = 0.0;
};

struct TorsionSolution {
    double K = 0.0;           // Saint-Venant torsion constant, m⁴
    int cells = 0;            // unknowns of the Poisson problem (material cells + one per hole)
    int holes = 0;            // holes treated as multiply-connected (φ constant on each)
    double cellDx = 0.0, cellDy = 0.0;  // m
    cv::Rect roiPx;           // where the grid lies in the image (pixels)
    cv::Mat phi;              // CV_32F Prandtl stress function on the grid (m²), 0 outside
    bool solved = false;
};

struct SectionResult {
    std::string image;             // file name or label
    cv::Size imageSize;
    PixelScale scale;              // source "none" = no scale
    bool scaleKnown = false;
    int dataBarTop = -1;           // first excluded row of the SEM data bar, -1 = none found
    double threshold = 0.0;        // grey level used for the section
    bool sectionBrighter = true;
    double bundleThreshold = 0.0;
    // The second-phase test of the bundle step (SecondPhaseTest.h): class
    // separation in pooled sd and contrast as a fraction of the section's;
    // 0 when the test did not run (explicit threshold, no bundle step).
    double bundlePhaseSeparation = 0.0, bundlePhaseContrast = 0.0;

    cv::Mat sectionMask;           // CV_8U 0/255, image size
    cv::Mat bundleMask;            // CV_8U 0/255, image size
    cv::Mat bundleLabels;          // CV_32S on the working grid (see workingRoiPx/workingScale)
    cv::Rect workingRoiPx;         // image region of the working grid
    double workingScale = 1.0;     // working-grid pixels per image pixel
    std::vector<Polyline> contours;  // outline first, then kept holes

    SectionGeometry geometry;
    Centreline centreline;
    double KThin = 0.0;            // U t³ / 3, m⁴
    TorsionSolution torsion;

    double bundleAreaRatio = 0.0;
    std::vector<Bundle> bundles;
    std::vector<RadialRing> radial;

    std::string quality = "ok";    // "ok", "warning" or "poor"
    std::vector<std::string> warnings;

    void warn(const std::string& text);
};

// The keys (area_mm2, centroid_mm, ..., warnings) plus the equivalent
// radii, Feret diameters, quality and unit; overlay data is left to the API.
void to_json(nlohmann::json& j, const SectionResult& r);
// Per-bundle and radial details, for the GUI and --json consumers that want them.
nlohmann::json detailsToJson(const SectionResult& r);
// CSV header and one row of the same scalar keys.
std::string csvHeader();
std::string csvRow(const SectionResult& r);

}  // namespace petiolab::imaging
