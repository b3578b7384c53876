#include "imaging/SectionAnalyzer.h"

#include <cmath>
#include <sstream>

#include "core/Error.h"
#include "imaging/BundleSegmenter.h"
#include "imaging/CentrelineExtractor.h"
#include "imaging/DataBarDetector.h"
#include "imaging/ImageLoader.h"
#include "imaging/MaskGeometry.h"
#include "imaging/SaintVenantTorsion.h"
#include "imaging/SectionSegmenter.h"
#include "imaging/VendorMetadata.h"
#include "imaging/WorkingGrid.h"

namespace petiolab::imaging {

namespace {
// A petiole or stem is between a tenth of a millimetre and some centimetres
// across. A section outside [0.05 mm, 0.5 m] means the pixel size is in the
// wrong unit (a sidecar's nm read as µm, a typo in --pixel-size-um).
constexpr double kMinPlausibleDiameter_m = 5e-5, kMaxPlausibleDiameter_m = 0.5;

void checkPlausibleSize(SectionResult& r) {
    const double d = 2.0 * r.geometry.rEqualArea;
    if (d >= kMinPlausibleDiameter_m && d <= kMaxPlausibleDiameter_m) return;
    std::ostringstream s;
    s.precision(3);
    s << "implausible section size: " << d * 1e3 << " mm across (equal-area diameter) with a pixel size of "
      << r.scale.dx_m * 1e6 << " µm from " << r.scale.source << "; a petiole is 0.05 to 500 mm across: check the "
      << "pixel size and its unit";
    r.warn(s.str());
    r.quality = "poor";
}

// |mean(section) − mean(background)| over the analysed rows, in the image's
// grey levels: the yardstick the bundle step measures its contrast against.
double sectionContrast(const SectionSegmentation& seg) {
    const cv::Mat section = seg.mask.rowRange(0, seg.smoothed.rows);
    const cv::Mat background = section == 0;
    if (cv::countNonZero(section) == 0 || cv::countNonZero(background) == 0) return 0.0;
    return std::abs(cv::mean(seg.smoothed, section)[0] - cv::mean(seg.smoothed, background)[0]);
}
}  // namespace

SectionResult SectionAnalyzer::analyze(const cv::Mat& image, const PixelScale& scaleIn, Feedback& feedback,
                                       const std::string& label) const {
    SectionResult r;
    r.image = label;
    if (image.empty() || image.rows < 1 || image.cols < 1) throw Error("the image has zero size");
    if (image.rows < 8 || image.cols < 8)
        throw Error("the image is too small to hold a section (" + std::to_string(image.cols) + "×" +
                    std::to_string(image.rows) + " px)");
    if (image.depth() != CV_8U && image.depth() != CV_16U) throw Error("8- or 16-bit images only");
    const cv::Mat grey = toGrey(image);
    r.imageSize = grey.size();
    r.scale = scaleIn;
    r.scaleKnown = scaleIn.isKnown();
    if (r.scaleKnown) scaleIn.validate();
    const double dx = r.scaleKnown ? scaleIn.dx_m : 1.0, dy = r.scaleKnown ? scaleIn.dy_m : 1.0;
    const PhysicalFrame frame{dx, dy, grey.rows};
    if (!r.scaleKnown) {
        r.scale.source = "none";
        r.warn("NO PIXEL SIZE: every length below is in pixels, not mm (give --pixel-size-um or a sidecar)");
        r.quality = "poor";
    }
    feedback.setProgress(0.02);

    // 1. Section.
    r.dataBarTop = options_.detectDataBar ? DataBarDetector::detect(grey) : -1;
    const int rows = r.dataBarTop > 0 ? r.dataBarTop : grey.rows;
    SectionSegmentation seg = SectionSegmenter::segment(grey, rows, options_);
    r.threshold = seg.threshold;
    r.sectionBrighter = seg.brighter;
    r.sectionMask = seg.mask;
    for (const auto& w : seg.warnings) r.warn(w);
    if (seg.touchesBorder || seg.objectCount > 1) r.quality = "poor";
    feedback.setProgress(0.15);
    feedback.throwIfCancelled();

    // 2. Geometry (full resolution, exact pixel moments).
    r.geometry = measureMask(r.sectionMask, frame);
    r.contours = maskContours(r.sectionMask, frame);
    if (r.scaleKnown) checkPlausibleSize(r);
    feedback.setProgress(0.25);

    // 3. Working grid: centre-line, wall thickness, bundle labels.
    const WorkingGrid grid = WorkingGrid::fromMask(r.sectionMask, dx, dy, options_.workingMaxSide_px);
    r.workingRoiPx = grid.roiPx;
    r.workingScale = 1.0 / std::sqrt(grid.sx * grid.sy);
    if (options_.analyseCentreline) {
        r.centreline = CentrelineExtractor::extract(grid, frame);
        r.KThin = r.centreline.length * std::pow(r.centreline.thicknessMean, 3) / 3.0;
        if (r.centreline.length <= 0.0) {
            r.warn("no centre-line (the section is compact): the thin-wall formula does not apply");
        } else if (r.centreline.thicknessMean / r.centreline.length > options_.thinWallMaxRatio) {
            std::ostringstream s;
            s.precision(2);
            s << "thin-wall assumption poor: t/U = " << r.centreline.thicknessMean / r.centreline.length
              << "; use K_saint_venant";
            r.warn(s.str());
        }
        if (r.centreline.closed)
            r.warn("the section is closed (hollow): U t³/3 is the open-section formula; use K_saint_venant");
    }
    feedback.setProgress(0.4);
    feedback.throwIfCancelled();

    // 4. Saint-Venant torsion constant.
    if (options_.analyseTorsion) {
        SubFeedback sub(feedback, 0.4, 0.8);
        SaintVenantTorsion::Options to;
        to.maxCells = options_.torsionMaxCells;
        r.torsion = SaintVenantTorsion::solve(r.sectionMask, dx, dy, to, sub);
        if (r.torsion.holes > 0)
            r.warn("the section has " + std::to_string(r.torsion.holes) +
                   " enclosed hole(s); K_saint_venant treats them as multiply connected");
    }
    feedback.setProgress(0.8);
    feedback.throwIfCancelled();

    // 5. Vascular bundles. The geometry above never depends on this step: a
    // failure here is a warning on a result that keeps its area, moments and K.
    r.bundleAreaRatio = std::nan("");
    if (options_.analyseBundles) {
        try {
            const double contrast = sectionContrast(seg);
            BundleSegmentation b =
                BundleSegmenter::segment(grey, r.sectionMask, dx, dy, r.scaleKnown, grid, contrast, options_);
            r.bundleMask = b.mask;
            r.bundleLabels = b.labels;
            r.bundleThreshold = b.threshold;
            r.bundleAreaRatio = b.areaRatio;
            r.bundlePhaseSeparation = b.separation;
            r.bundlePhaseContrast = b.contrast;
            r.bundles = std::move(b.bundles);
            r.radial = std::move(b.rings);
            for (const auto& w : b.warnings) r.warn(w);
        } catch (const CancelledError&) {
            throw;
        } catch (const Error& e) {
            r.warn(std::string("vascular bundles not analysed: ") + e.what());
        } catch (const cv::Exception& e) {
            r.warn(std::string("vascular bundles not analysed: ") + e.err);
        }
    }
    feedback.setProgress(1.0);
    return r;
}

SectionResult SectionAnalyzer::analyzeFile(const std::filesystem::path& path, const std::optional<PixelScale>& userScale,
                                           Feedback& feedback, int page) const {
    LoadedImage img = loadImage(path, page);
    std::vector<std::string> metaWarnings;
    const auto vendor = pixelScaleFromMetadata(path, img.tiffTags, img.grey.size(), metaWarnings);
    PixelScale scale = PixelScale::unknown();
    if (userScale) {
        scale = *userScale;
        if (vendor && std::abs(vendor->dx_m - scale.dx_m) > 0.01 * vendor->dx_m) {
            std::ostringstream s;
            s << "the given pixel size " << scale.dx_m * 1e6 << " µm overrides the " << vendor->source << " value "
              << vendor->dx_m * 1e6 << " µm";
            metaWarnings.push_back(s.str());
        }
    } else if (vendor) {
        scale = *vendor;
    }
    SectionResult r = analyze(img.grey, scale, feedback, path.string());
    for (const auto& w : img.warnings) r.warn(w);
    for (const auto& w : metaWarnings) r.warn(w);
    return r;
}

}  // namespace petiolab::imaging
