#include "imaging/BundleSegmenter.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <opencv2/imgproc.hpp>

#include "imaging/SecondPhaseTest.h"
#include "imaging/Thresholds.h"

namespace petiolab::imaging {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Fills background regions of `mask` enclosed by it and smaller than maxArea
// pixels (vessels inside a bundle are part of the bundle).
void fillSmallHoles(cv::Mat& mask, double maxArea) {
    cv::Mat bg = mask == 0, labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(bg, labels, stats, centroids, 4, CV_32S);
    std::vector<uchar> fill(static_cast<size_t>(n), 0);
    for (int l = 1; l < n; ++l) {
        const int x = stats.at<int>(l, cv::CC_STAT_LEFT), y = stats.at<int>(l, cv::CC_STAT_TOP);
        const int w = stats.at<int>(l, cv::CC_STAT_WIDTH), h = stats.at<int>(l, cv::CC_STAT_HEIGHT);
        const bool frame = x == 0 || y == 0 || x + w == mask.cols || y + h == mask.rows;
        fill[static_cast<size_t>(l)] = !frame && stats.at<int>(l, cv::CC_STAT_AREA) < maxArea;
    }
    for (int r = 0; r < mask.rows; ++r) {
        const int* lab = labels.ptr<int>(r);
        uchar* m = mask.ptr(r);
        for (int c = 0; c < mask.cols; ++c)
            if (fill[static_cast<size_t>(lab[c])]) m[c] = 255;
    }
}

void removeSmall(cv::Mat& mask, double minArea) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    std::vector<uchar> keep(static_cast<size_t>(n), 0);
    for (int l = 1; l < n; ++l) keep[static_cast<size_t>(l)] = stats.at<int>(l, cv::CC_STAT_AREA) >= minArea;
    for (int r = 0; r < mask.rows; ++r) {
        const int* lab = labels.ptr<int>(r);
        uchar* m = mask.ptr(r);
        for (int c = 0; c < mask.cols; ++c)
            if (!keep[static_cast<size_t>(lab[c])]) m[c] = 0;
    }
}
// Rings by distance from the outline (holes' outlines count too); `small` is
// the bundle mask on the working grid.
std::vector<RadialRing> radialRings(const WorkingGrid& grid, const cv::Mat& small, int rings) {
    cv::Mat fromOutline;
    cv::distanceTransform(grid.mask, fromOutline, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    double dmax = 0;
    cv::minMaxLoc(fromOutline, nullptr, &dmax);
    const int nRings = std::max(1, rings);
    std::vector<RadialRing> out(static_cast<size_t>(nRings));
    const double step = dmax / nRings;
    const double lengthUnit = grid.h;
    const double cellArea = grid.h * grid.h;  // grid.h is in m, or in px without a scale
    for (int i = 0; i < nRings; ++i) {
        out[static_cast<size_t>(i)].inner = i * step * lengthUnit;
        out[static_cast<size_t>(i)].outer = (i + 1) * step * lengthUnit;
    }
    for (int r = 0; r < grid.mask.rows; ++r)
        for (int c = 0; c < grid.mask.cols; ++c) {
            if (!grid.mask.at<uchar>(r, c)) continue;
            const int i = std::min(nRings - 1, static_cast<int>(fromOutline.at<float>(r, c) / std::max(step, 1e-9)));
            out[static_cast<size_t>(i)].sectionArea += cellArea;
            if (small.at<uchar>(r, c)) out[static_cast<size_t>(i)].bundleArea += cellArea;
        }
    for (auto& ring : out) ring.ratio = ring.sectionArea > 0 ? ring.bundleArea / ring.sectionArea : 0.0;
    return out;
}

std::string roundedPx(double v) {
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
}

// The smoothing kernel and the noise limit in pixels, from the µm options
// when the pixel size is known, else from pixel defaults (with a warning).
struct PixelLimits {
    double sigmaPx = 2.0, minAreaPx = 0.0;
};

PixelLimits pixelLimits(double dx, double dy, bool scaleKnown, double sectionPx,
                        const SectionAnalyzerOptions& options, std::vector<std::string>& warnings) {
    PixelLimits px;
    const double pixelUm = scaleKnown ? std::sqrt(dx * dy) * 1e6 : 0.0;
    if (scaleKnown) {
        px.sigmaPx = options.bundleSmoothSigma_um / pixelUm;
        px.minAreaPx = options.minBundleArea_um2 / (dx * dy * 1e12);
    } else {
        px.minAreaPx = 2e-4 * sectionPx;
        warnings.push_back("no pixel size: bundle smoothing and noise limit fall back to 2 px and 0.02 % of the section");
    }
    return px;
}

// Start from the intermeans level, then move to the grey level of the
// bundles' own edges: the gradient-weighted mean intensity in a band
// around the first boundary (Kittler, Illingworth, Föglein & Paler
// 1985). A blurred step edge crosses its half-way level at the true
// edge; a class-statistics level (Otsu, intermeans) is pulled by the
// other tissues (collenchyma, epidermis) and shifts every outline.
double edgeThreshold(const cv::Mat& img, const cv::Mat& inside, BundlePolarity bundles) {
    const double t0 = intermeansThreshold(img, inside, otsuThreshold(img, inside));
    cv::Mat first = bundles == BundlePolarity::Brighter ? (img > t0) : (img <= t0);
    first &= inside;
    const cv::Mat k5 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5));
    cv::Mat grown, shrunk;
    cv::dilate(first, grown, k5);
    cv::erode(first, shrunk, k5);
    const cv::Mat band = grown & ~shrunk & inside;
    cv::Mat gx, gy, g;
    cv::Sobel(img, gx, CV_32F, 1, 0);
    cv::Sobel(img, gy, CV_32F, 0, 1);
    cv::magnitude(gx, gy, g);
    double sw = 0, swi = 0;
    for (int r = 0; r < img.rows; ++r) {
        const uchar* b = band.ptr(r);
        const float* gr = g.ptr<float>(r);
        const float* ir = img.ptr<float>(r);
        for (int c = 0; c < img.cols; ++c)
            if (b[c]) {
                sw += gr[c];
                swi += gr[c] * ir[c];
            }
    }
    return sw > 0 ? swi / sw : t0;
}

// The bundles in the box `wide`: the thresholded candidates, opened, their
// small holes filled, clipped to the section and cleared of noise.
cv::Mat bundleMask(const cv::Mat& img, const cv::Mat& inside, const cv::Mat& sectionWide, double threshold,
                   BundlePolarity bundles, double minAreaPx) {
    cv::Mat mask = bundles == BundlePolarity::Brighter ? (img > threshold) : (img <= threshold);
    mask &= inside;
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));
    fillSmallHoles(mask, std::max(4.0, minAreaPx));
    mask &= sectionWide;
    removeSmall(mask, std::max(1.0, minAreaPx));
    return mask;
}

// Markers: the cores of each blob, where the distance to its edge
// exceeds 60 % of the blob's largest; two round bundles joined by
// a neck give two cores, one irregular bundle gives one. Returns the
// number of markers.
int bundleMarkers(const cv::Mat& small, const cv::Mat& dist, const cv::Mat& compLabels, int nComp,
                  cv::Mat& markers) {
    std::vector<float> compMax(static_cast<size_t>(nComp + 1), 0.f);
    for (int r = 0; r < small.rows; ++r)
        for (int c = 0; c < small.cols; ++c) {
            float& m = compMax[static_cast<size_t>(compLabels.at<int>(r, c))];
            m = std::max(m, dist.at<float>(r, c));
        }
    cv::Mat peaks = cv::Mat::zeros(small.size(), CV_8U);
    for (int r = 0; r < small.rows; ++r)
        for (int c = 0; c < small.cols; ++c) {
            const int l = compLabels.at<int>(r, c);
            if (l > 0 && dist.at<float>(r, c) >= 0.6f * compMax[static_cast<size_t>(l)]) peaks.at<uchar>(r, c) = 255;
        }
    int nPeaks = cv::connectedComponents(peaks, markers, 8, CV_32S) - 1;
    // A blob without a marker would be lost: give it its own.
    std::vector<char> hasMarker(static_cast<size_t>(nComp + 1), 0);
    for (int r = 0; r < small.rows; ++r)
        for (int c = 0; c < small.cols; ++c)
            if (markers.at<int>(r, c) > 0) hasMarker[static_cast<size_t>(compLabels.at<int>(r, c))] = 1;
    for (int r = 0; r < small.rows; ++r)
        for (int c = 0; c < small.cols; ++c) {
            const int l = compLabels.at<int>(r, c);
            if (l > 0 && !hasMarker[static_cast<size_t>(l)]) {
                hasMarker[static_cast<size_t>(l)] = 1;
                markers.at<int>(r, c) = ++nPeaks;
            }
        }
    return nPeaks;
}

// Watershed on the inverted distance map, confined to the bundles; writes
// labels 1..nPeaks into `labels` (0 outside the bundles).
void watershedBundles(const cv::Mat& small, const cv::Mat& dist, cv::Mat& markers, int nPeaks, cv::Mat& labels) {
    double dmax = 0;
    cv::minMaxLoc(dist, nullptr, &dmax);
    cv::Mat relief, relief3;
    dist.convertTo(relief, CV_8U, dmax > 0 ? -250.0 / dmax : 0.0, 250.0);
    cv::cvtColor(relief, relief3, cv::COLOR_GRAY2BGR);
    const int outsideLabel = nPeaks + 1;
    markers.setTo(outsideLabel, small == 0);
    cv::watershed(relief3, markers);
    for (int r = 0; r < small.rows; ++r)
        for (int c = 0; c < small.cols; ++c) {
            const int l = markers.at<int>(r, c);
            labels.at<int>(r, c) = (small.at<uchar>(r, c) && l > 0 && l < outsideLabel) ? l : 0;
        }
}

// Area, centroid and equivalent diameter of each labelled bundle 1..nMarkers.
void measureBundles(const cv::Mat& labels, int nMarkers, const WorkingGrid& grid, double cellAreaPhys,
                    std::vector<Bundle>& bundles) {
    std::vector<double> area(static_cast<size_t>(nMarkers + 1), 0.0), sx(area), sy(area);
    for (int r = 0; r < labels.rows; ++r)
        for (int c = 0; c < labels.cols; ++c) {
            const int l = labels.at<int>(r, c);
            if (l <= 0) continue;
            area[static_cast<size_t>(l)] += 1;
            sx[static_cast<size_t>(l)] += c;
            sy[static_cast<size_t>(l)] += r;
        }
    for (int l = 1; l <= nMarkers; ++l) {
        const double a = area[static_cast<size_t>(l)];
        if (a <= 0) continue;
        Bundle b;
        b.label = l;
        b.area = a * cellAreaPhys;
        b.centroidPx = grid.toImagePx({sx[static_cast<size_t>(l)] / a, sy[static_cast<size_t>(l)] / a});
        b.equivalentDiameter = std::sqrt(4.0 * b.area / kPi);
        bundles.push_back(b);
    }
}

// Labels the bundles of `small` (non-empty) on the working grid, touching
// ones split by the watershed when asked, and measures them.
void labelBundles(const cv::Mat& small, const WorkingGrid& grid, bool separateTouching, double cellAreaPhys,
                  BundleSegmentation& out) {
    cv::Mat dist;
    cv::distanceTransform(small, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    cv::Mat compLabels;
    const int nComp = cv::connectedComponents(small, compLabels, 8, CV_32S) - 1;
    int nMarkers = nComp;
    out.labels = compLabels;
    if (separateTouching) {
        cv::Mat markers;
        const int nPeaks = bundleMarkers(small, dist, compLabels, nComp, markers);
        if (nPeaks > nComp) {
            watershedBundles(small, dist, markers, nPeaks, out.labels);
            nMarkers = nPeaks;
        }
    }
    measureBundles(out.labels, nMarkers, grid, cellAreaPhys, out.bundles);
}
}  // namespace

BundleSegmentation BundleSegmenter::segment(const cv::Mat& grey, const cv::Mat& section, double dx, double dy,
                                            bool scaleKnown, const WorkingGrid& grid, double sectionContrast,
                                            const SectionAnalyzerOptions& options) {
    BundleSegmentation out;
    out.mask = cv::Mat::zeros(section.size(), CV_8U);
    const double sectionPx = cv::countNonZero(section(grid.roiPx));  // the whole section lies in the box
    const PixelLimits px = pixelLimits(dx, dy, scaleKnown, sectionPx, options, out.warnings);
    const double sigmaPx = px.sigmaPx, minAreaPx = px.minAreaPx;

    // No bundles at all (a uniform interior, a section too thin): zero
    // bundles and zero ratio, with the rings still describing the section.
    const auto none = [&](const std::string& why) {
        out.warnings.push_back(why);
        out.areaRatio = 0.0;
        out.labels = cv::Mat::zeros(grid.mask.size(), CV_32S);
        out.rings = radialRings(grid, cv::Mat::zeros(grid.mask.size(), CV_8U), options.radialRings);
        return out;
    };

    // Work in the section's box (plus a margin for the blur). The kernel is
    // checked before anything is allocated: a pixel size given in the wrong
    // unit (µm for nm) made it 10^6 px wide and ended in bad_alloc.
    const cv::Rect box = grid.roiPx;
    const double boxSide = std::max(box.width, box.height);
    if (!std::isfinite(sigmaPx) || sigmaPx > boxSide)
        return none("the bundle smoothing (" + roundedPx(options.bundleSmoothSigma_um) + " µm) is " +
                    roundedPx(sigmaPx) + " px, wider than the section (" + roundedPx(boxSide) +
                    " px across): implausible pixel size; no vascular bundles analysed");
    const int margin = static_cast<int>(std::ceil(3.0 * sigmaPx)) + 2;
    const cv::Rect wide = cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
                          cv::Rect(0, 0, grey.cols, grey.rows);
    cv::Mat img;
    grey(wide).convertTo(img, CV_32F);
    if (sigmaPx > 0.3) cv::GaussianBlur(img, img, cv::Size(0, 0), sigmaPx, sigmaPx, cv::BORDER_REPLICATE);
    // Candidates stay clear of the outline, where the blur mixes in the background.
    cv::Mat inside = section(wide).clone();
    const int erode = static_cast<int>(std::ceil(2.0 * sigmaPx)) + 1;
    cv::erode(inside, inside, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * erode + 1, 2 * erode + 1)));
    if (cv::countNonZero(inside) < 16) return none("section too thin to look for vascular bundles");
    if (options.bundleThreshold) {
        out.threshold = *options.bundleThreshold;
    } else {
        const SecondPhase phase = SecondPhaseTest::evaluate(img, inside, sectionContrast, options.minBundleSeparation,
                                                            options.minBundleContrast);
        out.separation = phase.separation;
        out.contrast = phase.contrast;
        if (!phase.present) return none(phase.note);
        out.threshold = edgeThreshold(img, inside, options.bundles);
    }
    const cv::Mat mask = bundleMask(img, inside, section(wide), out.threshold, options.bundles, minAreaPx);
    mask.copyTo(out.mask(wide));
    out.areaRatio = sectionPx > 0 ? cv::countNonZero(mask) / sectionPx : 0.0;  // nothing outside `wide` is set

    // Labels, sizes and radial distribution on the working grid.
    const cv::Mat small = grid.resample(out.mask) & grid.mask;
    out.labels = cv::Mat::zeros(small.size(), CV_32S);
    const double cellArea = grid.h * grid.h;
    const double cellAreaPhys = cellArea;  // grid.h is in m, or in px without a scale
    if (cv::countNonZero(small) > 0) labelBundles(small, grid, options.separateTouchingBundles, cellAreaPhys, out);

    out.rings = radialRings(grid, small, options.radialRings);
    return out;
}

}  // namespace petiolab::imaging
