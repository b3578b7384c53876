#include "imaging/SyntheticSectionGenerator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "imaging/TiffIO.h"
#include "imaging/VendorMetadata.h"

namespace petiolab::imaging {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The U in its own frame (mm, z up): centre-line = left arm going down from
// (−Rc, La) to (−Rc, 0), the lower half circle of radius Rc about the
// origin, right arm up to (Rc, La); wall thickness t, round ends.
struct UShape {
    double Rc = 1.9, La = 1.2, t = 2.2;
    double pathLength() const { return kPi * Rc + 2.0 * La; }

    // Distance from p to the centre-line.
    double distance(cv::Point2d p) const {
        double best;
        // arms
        auto seg = [](cv::Point2d p, cv::Point2d a, cv::Point2d b) {
            const cv::Point2d ab = b - a, ap = p - a;
            const double u = std::clamp(ap.dot(ab) / ab.dot(ab), 0.0, 1.0);
            const cv::Point2d d = ap - ab * u;
            return std::hypot(d.x, d.y);
        };
        best = std::min(seg(p, {-Rc, 0}, {-Rc, La}), seg(p, {Rc, 0}, {Rc, La}));
        // lower half circle
        if (p.y <= 0) best = std::min(best, std::abs(std::hypot(p.x, p.y) - Rc));
        else best = std::min(best, std::min(std::hypot(p.x + Rc, p.y), std::hypot(p.x - Rc, p.y)));
        return best;
    }

    // Point and unit normal of the centre-line at arc length s (from the left tip).
    void at(double s, cv::Point2d& c, cv::Point2d& nrm, double& kappa) const {
        if (s < La) {  // left arm, going down; normal points outward (−y)
            c = {-Rc, La - s};
            nrm = {-1, 0};
            kappa = 0;
        } else if (s < La + kPi * Rc) {
            const double a = kPi + (s - La) / Rc;  // from π to 2π: the lower half
            c = {Rc * std::cos(a), Rc * std::sin(a)};
            nrm = {std::cos(a), std::sin(a)};  // outward
            kappa = 1.0 / Rc;                  // the outward side is stretched: Jacobian 1 + n/Rc
        } else {
            c = {Rc, s - La - kPi * Rc};
            nrm = {1, 0};
            kappa = 0;
        }
    }
};

struct Moments {
    double a = 0, y = 0, z = 0, yy = 0, zz = 0, yz = 0;
    void add(double w, double py, double pz) {
        a += w;
        y += w * py;
        z += w * pz;
        yy += w * py * py;
        zz += w * pz * pz;
        yz += w * py * pz;
    }
};

// Area moments of the U by quadrature (midpoint rule, fine enough for 1e-6):
// tube part in (s, n), dA = (1 + κ n) ds dn with n outward; caps as half discs.
Moments shapeMoments(const UShape& u, double rot) {
    Moments m;
    const double cr = std::cos(rot), sr = std::sin(rot);
    auto add = [&](double w, cv::Point2d p) { m.add(w, cr * p.x - sr * p.y, sr * p.x + cr * p.y); };
    const int ns = 6000, nn = 160;
    const double L = u.pathLength(), ds = L / ns, dn = u.t / nn;
    for (int i = 0; i < ns; ++i) {
        const double s = (i + 0.5) * ds;
        cv::Point2d c, nrm;
        double k;
        u.at(s, c, nrm, k);
        for (int j = 0; j < nn; ++j) {
            const double n = -u.t / 2 + (j + 0.5) * dn;
            add((1.0 + k * n) * ds * dn, c + nrm * n);
        }
    }
    // Caps: half discs of radius t/2 above each arm's tip, polar quadrature.
    const int nr = 200, na = 400;
    const double R = u.t / 2;
    for (double cx : {-u.Rc, u.Rc})
        for (int i = 0; i < nr; ++i) {
            const double r = (i + 0.5) * R / nr;
            for (int j = 0; j < na; ++j) {
                const double a = (j + 0.5) * kPi / na;
                add(r * (R / nr) * (kPi / na), {cx + r * std::cos(a), u.La + r * std::sin(a)});
            }
        }
    return m;
}

struct PartGeometry {
    double width_mm, thicknessRatio, armRatio;
};
PartGeometry partGeometry(PetiolePart p) {
    switch (p) {
        case PetiolePart::Tip: return {4.8, 0.36, 0.22};
        case PetiolePart::Middle: return {5.6, 0.37, 0.22};
        case PetiolePart::End: return {6.4, 0.38, 0.20};
    }
    return {5.6, 0.37, 0.22};
}

// Voronoi labels and distance of every pixel to the nearest of `seeds`.
void voronoi(cv::Size size, const std::vector<cv::Point>& seeds, cv::Mat& labels, cv::Mat& dist) {
    cv::Mat src(size, CV_8U, cv::Scalar(255));
    for (const auto& s : seeds)
        if (s.inside(cv::Rect(0, 0, size.width, size.height))) src.at<uchar>(s) = 0;
    cv::distanceTransform(src, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
}

// Pixels whose right or lower neighbour has another label.
cv::Mat voronoiEdges(const cv::Mat& labels) {
    cv::Mat e = cv::Mat::zeros(labels.size(), CV_8U);
    for (int r = 0; r + 1 < labels.rows; ++r)
        for (int c = 0; c + 1 < labels.cols; ++c) {
            const int l = labels.at<int>(r, c);
            if (l != labels.at<int>(r, c + 1) || l != labels.at<int>(r + 1, c)) e.at<uchar>(r, c) = 255;
        }
    return e;
}

double roundScaleBar(double mm) {
    const double candidates[] = {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0};
    double best = candidates[0];
    for (double c : candidates)
        if (c <= mm) best = c;
    return best;
}

// Where the section sits in the image: the pixel size and the maps between
// image pixels and the U's own frame, so every drawing step places the same
// shape the same way.
struct ImageFrame {
    double px_mm = 0;
    cv::Point2d cShape, centrePx;
    double cr = 1, sr = 0;

    // image px -> shape frame (mm), inverse rotation about the centroid
    cv::Point2d toShape(double x, double y) const {
        const double wy = (x - centrePx.x) * px_mm + cShape.x;
        const double wz = (centrePx.y - y) * px_mm + cShape.y;
        return cv::Point2d(cr * wy + sr * wz, -sr * wy + cr * wz);
    }
    cv::Point2d toImage(cv::Point2d p) const {  // shape frame (unrotated) -> image px
        const double wy = cr * p.x - sr * p.y, wz = sr * p.x + cr * p.y;
        return cv::Point2d(centrePx.x + (wy - cShape.x) / px_mm, centrePx.y - (wz - cShape.y) / px_mm);
    }
};

ImageFrame imageFrame(const SyntheticSectionOptions& o, const PartGeometry& pg, const UShape& u, double rot,
                      int usableRows) {
    ImageFrame f;
    const double extentW = pg.width_mm, extentH = u.La + u.Rc + u.t;  // mm, unrotated
    const double diag = std::hypot(extentW, extentH);
    double px_mm = o.pixelSize_um > 0 ? o.pixelSize_um * 1e-3
                                      : std::max(diag / (0.62 * o.size.width), diag / (0.8 * usableRows));
    if (px_mm * 1e3 < 1e-3 || px_mm > 1.0) throw Error("synthetic pixel size out of range");
    f.px_mm = px_mm;
    // The shape's own bounding-box centre goes to the middle of the usable area.
    const Moments mRaw = shapeMoments(u, rot);
    f.cShape = cv::Point2d(mRaw.y / mRaw.a, mRaw.z / mRaw.a);
    f.centrePx = cv::Point2d(o.size.width / 2.0, usableRows / 2.0);
    f.cr = std::cos(rot);
    f.sr = std::sin(rot);
    return f;
}

// What is drawn where, before any grey level: the outline with its depth, the
// tissue bands, the bundles and the parenchyma walls.
struct SectionLayers {
    cv::Mat section;                         // CV_8U, 255 inside the outline
    cv::Mat depth;                           // CV_32F distance inside the outline, mm; -1 outside
    double epidermis = 0, collenchyma = 0;   // depths where the bands end, mm
    cv::Mat bLabels, bDist;                  // bundle Voronoi labels and distance to their seeds, px
    cv::Mat bundles;                         // CV_8U, 255 in a bundle
    cv::Mat walls;                           // CV_8U, 255 on a parenchyma cell wall
};

void drawOutline(const UShape& u, const ImageFrame& f, cv::Size size, int usableRows, SectionLayers& l) {
    l.section = cv::Mat::zeros(size, CV_8U);
    l.depth = cv::Mat(size, CV_32F, cv::Scalar(-1));  // distance inside the outline, mm
    for (int r = 0; r < usableRows; ++r)
        for (int c = 0; c < size.width; ++c) {
            const double d = u.t / 2 - u.distance(f.toShape(c, r));
            if (d >= 0) {
                l.section.at<uchar>(r, c) = 255;
                l.depth.at<float>(r, c) = static_cast<float>(d);
            }
        }
    l.epidermis = std::max(0.012 * u.t, 1.5 * f.px_mm);
    l.collenchyma = l.epidermis + 0.05 * u.t;
}

// Bundle seeds along two helical strands (a spiral seen in section).
std::vector<cv::Point> bundleSeeds(const UShape& u, const ImageFrame& f, std::mt19937_64& rng,
                                   std::normal_distribution<double>& gauss) {
    std::vector<cv::Point> seeds;
    const double L = u.pathLength() + u.t;  // include the ends
    const double spacing = 0.33 * u.t;
    const double amplitude = 0.22 * u.t, wavelength = 1.9 * u.t;
    for (int strand = 0; strand < 2; ++strand)
        for (double s = -u.t / 2 + spacing * (0.5 + 0.5 * strand); s < L - u.t / 2; s += spacing) {
            const double sc = std::clamp(s, 0.0, u.pathLength());
            cv::Point2d c, nrm;
            double k;
            u.at(sc, c, nrm, k);
            const double n = amplitude * std::sin(2 * kPi * s / wavelength + strand * kPi) +
                             0.04 * u.t * gauss(rng);
            const cv::Point2d p = c + nrm * n;
            seeds.push_back(f.toImage(p));
        }
    return seeds;
}

void drawBundles(const std::vector<cv::Point>& seeds, double target, double sectionPx, double px_mm, cv::Size size,
                 int usableRows, SectionLayers& l) {
    voronoi(size, seeds, l.bLabels, l.bDist);
    cv::Mat gaps;
    cv::dilate(voronoiEdges(l.bLabels), gaps, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    // Bundle candidates: in the core, off the gaps; the radius ρ is chosen so
    // that the drawn ratio meets the target (a quantile of seed distances).
    std::vector<float> candidateDist;
    for (int r = 0; r < usableRows; ++r)
        for (int c = 0; c < size.width; ++c)
            if (l.depth.at<float>(r, c) > l.collenchyma + 2 * px_mm && !gaps.at<uchar>(r, c))
                candidateDist.push_back(l.bDist.at<float>(r, c));
    std::sort(candidateDist.begin(), candidateDist.end());
    const size_t want = static_cast<size_t>(std::min<double>(target * sectionPx, static_cast<double>(candidateDist.size())));
    const float rho = want == 0 ? -1.f : candidateDist[want - 1];
    l.bundles = cv::Mat::zeros(size, CV_8U);
    for (int r = 0; r < usableRows; ++r)
        for (int c = 0; c < size.width; ++c)
            if (l.depth.at<float>(r, c) > l.collenchyma + 2 * px_mm && !gaps.at<uchar>(r, c) &&
                l.bDist.at<float>(r, c) <= rho)
                l.bundles.at<uchar>(r, c) = 255;
}

// Parenchyma honeycomb: Voronoi cells on a jittered grid, ~70 µm.
cv::Mat honeycombWalls(cv::Size size, int usableRows, double px_mm, std::mt19937_64& rng,
                       std::uniform_real_distribution<double>& uni) {
    const double cellPx = std::max(5.0, 0.070 / px_mm);
    std::vector<cv::Point> cells;
    for (double y = 0; y < usableRows; y += cellPx)
        for (double x = 0; x < size.width; x += cellPx)
            cells.emplace_back(static_cast<int>(x + (uni(rng) - 0.5) * 0.8 * cellPx),
                               static_cast<int>(y + (uni(rng) - 0.5) * 0.8 * cellPx));
    cv::Mat hLabels, hDist;
    voronoi(size, cells, hLabels, hDist);
    return voronoiEdges(hLabels);
}

// Grey levels (8-bit scale, converted at the end) of each tissue.
cv::Mat tissueGreyLevels(const SectionLayers& l, const UShape& u, double px_mm, cv::Size size, int usableRows) {
    cv::Mat img(size, CV_32F, cv::Scalar(32));
    const double vesselR = 0.05 * u.t / px_mm;
    for (int r = 0; r < usableRows; ++r)
        for (int c = 0; c < size.width; ++c) {
            if (!l.section.at<uchar>(r, c)) continue;
            const float d = l.depth.at<float>(r, c);
            float v;
            if (d < l.epidermis) v = 165;
            else if (d < l.collenchyma) v = 148;
            else if (l.bundles.at<uchar>(r, c)) {
                // vessels: darker dots in a ring around each bundle's seed
                const float sd = l.bDist.at<float>(r, c);
                v = (std::fmod(sd, static_cast<float>(2.5 * vesselR)) < vesselR * 0.6 && sd > vesselR) ? 190 : 214;
            } else v = l.walls.at<uchar>(r, c) ? 172 : 104;
            img.at<float>(r, c) = v;
        }
    return img;
}

// SEM look: slight blur (probe size), shading, streaks, noise.
void addSemLook(cv::Mat& img, double noiseSigma, cv::Size size, int usableRows, std::mt19937_64& rng,
                std::normal_distribution<double>& gauss, std::uniform_real_distribution<double>& uni) {
    cv::GaussianBlur(img, img, cv::Size(0, 0), 0.7);
    std::vector<double> streak(static_cast<size_t>(size.height));
    for (auto& s : streak) s = 1.5 * gauss(rng);
    const double gx = 0.06 * (uni(rng) - 0.5), gy = 0.06 * (uni(rng) - 0.5);
    for (int r = 0; r < usableRows; ++r)
        for (int c = 0; c < size.width; ++c) {
            const double shade = 1.0 + gx * (c - size.width / 2.0) / size.width * 2 + gy * (r - usableRows / 2.0) / usableRows * 2;
            double v = img.at<float>(r, c) * shade + streak[static_cast<size_t>(r)];
            v += noiseSigma * std::sqrt(std::max(v, 1.0) / 128.0) * gauss(rng);
            img.at<float>(r, c) = static_cast<float>(std::clamp(v, 0.0, 255.0));
        }
}

// The data bar below the image: instrument label and scale bar, whose
// position and length go into the ground truth.
void drawDataBar(cv::Mat& img, int barHeight, double px_mm, double maxValue, cv::Size size, SyntheticGroundTruth& t) {
    const int top = size.height - barHeight;
    img.rowRange(top, size.height).setTo(0);
    const double fontScale = barHeight / 60.0;
    const int thick = std::max(1, barHeight / 30);
    std::ostringstream label;
    label << "PetioLab synthetic  15.0kV  x" << static_cast<int>(std::lround(127.0 / (px_mm * 1e3))) << "  SE";
    cv::putText(img, label.str(), cv::Point(barHeight / 3, top + barHeight * 2 / 3), cv::FONT_HERSHEY_SIMPLEX,
                fontScale, cv::Scalar(maxValue), thick, cv::LINE_8);
    t.scaleBar_mm = roundScaleBar(0.2 * size.width * px_mm);
    const double barPx = t.scaleBar_mm / px_mm;
    const int x1 = size.width - barHeight / 3, x0 = static_cast<int>(std::lround(x1 - barPx));
    const int yb = top + barHeight / 2;
    cv::rectangle(img, cv::Point(x0, yb - thick), cv::Point(x1, yb + thick), cv::Scalar(maxValue), cv::FILLED);
    std::ostringstream bl;
    bl << t.scaleBar_mm << "mm";
    cv::putText(img, bl.str(), cv::Point(x0, top + barHeight - thick - 1), cv::FONT_HERSHEY_SIMPLEX,
                fontScale * 0.8, cv::Scalar(maxValue), thick, cv::LINE_8);
    t.dataBarTop = top;
    t.scaleBarStart = {static_cast<double>(x0), static_cast<double>(yb)};
    t.scaleBarEnd = {static_cast<double>(x1), static_cast<double>(yb)};
}

// Ground truth of the analytic shape, in SectionResult's frame.
void setShapeTruth(const UShape& u, double rot, const ImageFrame& f, cv::Size size, SyntheticGroundTruth& t) {
    const double px_mm = f.px_mm;
    const cv::Point2d centrePx = f.centrePx, cShape = f.cShape;
    const Moments m = shapeMoments(u, rot);  // rotated shape frame, mm
    const double cy = m.y / m.a, cz = m.z / m.a;
    t.pixelSize_um = px_mm * 1e3;
    t.area_mm2 = m.a;
    t.Iz_mm4 = m.yy - m.a * cy * cy;
    t.Iy_mm4 = m.zz - m.a * cz * cz;
    t.Iyz_mm4 = m.yz - m.a * cy * cz;
    t.J_mm4 = t.Iy_mm4 + t.Iz_mm4;
    // Centroid: shape frame -> image px -> physical frame (bottom-left origin).
    const cv::Point2d cPx(centrePx.x + (cy - cShape.x) / px_mm, centrePx.y - (cz - cShape.y) / px_mm);
    t.centroidY_mm = (cPx.x + 0.5) * px_mm;
    t.centroidZ_mm = (size.height - cPx.y - 0.5) * px_mm;
    t.wallThickness_mm = u.t;
    t.centreline_mm = u.pathLength() + u.t;
    t.KThin_mm4 = t.centreline_mm * std::pow(u.t, 3) / 3.0;
}

// Distinct bundle seeds that drew at least one pixel.
int drawnBundleCount(const cv::Mat& bLabels, const cv::Mat& bundles) {
    cv::Mat used = bLabels.clone();
    used.setTo(0, bundles == 0);
    std::vector<int> ids(used.begin<int>(), used.end<int>());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return static_cast<int>(std::count_if(ids.begin(), ids.end(), [](int v) { return v > 0; }));
}
}  // namespace

std::string toString(PetiolePart p) {
    switch (p) {
        case PetiolePart::Tip: return "tip";
        case PetiolePart::Middle: return "middle";
        case PetiolePart::End: return "end";
    }
    return "middle";
}

PetiolePart parsePetiolePart(const std::string& text) {
    if (text == "tip") return PetiolePart::Tip;
    if (text == "middle") return PetiolePart::Middle;
    if (text == "end" || text == "base") return PetiolePart::End;
    throw Error("unknown petiole part '" + text + "' (tip, middle or end)");
}

double studyBundleRatio(PetiolePart p) {
    switch (p) {
        case PetiolePart::Tip: return 0.7317;
        case PetiolePart::Middle: return 0.6552;
        case PetiolePart::End: return 0.514;
    }
    return 0.6552;
}

void to_json(nlohmann::json& j, const SyntheticGroundTruth& t) {
    j = {{"pixel_size_um", t.pixelSize_um},
         {"area_mm2", t.area_mm2},
         {"centroid_mm", {t.centroidY_mm, t.centroidZ_mm}},
         {"Iy_mm4", t.Iy_mm4},
         {"Iz_mm4", t.Iz_mm4},
         {"Iyz_mm4", t.Iyz_mm4},
         {"J_mm4", t.J_mm4},
         {"centreline_mm", t.centreline_mm},
         {"wall_thickness_mm", t.wallThickness_mm},
         {"K_thin_mm4", t.KThin_mm4},
         {"bundle_area_ratio", t.bundleAreaRatio},
         {"target_bundle_area_ratio", t.targetBundleRatio},
         {"bundle_count", t.bundleCount},
         {"data_bar_top_row", t.dataBarTop},
         {"scale_bar_mm", t.scaleBar_mm},
         {"scale_bar_px", {t.scaleBarStart.x, t.scaleBarStart.y, t.scaleBarEnd.x, t.scaleBarEnd.y}}};
}

SyntheticSection SyntheticSectionGenerator::generate(const SyntheticSectionOptions& o) {
    if (o.size.width < 64 || o.size.height < 64 || o.size.width > 20000 || o.size.height > 20000)
        throw Error("synthetic image size must be between 64 and 20000 px a side");
    if (o.bitDepth != 8 && o.bitDepth != 16) throw Error("bit depth must be 8 or 16");
    SyntheticSection out;
    out.options = o;
    std::mt19937_64 rng(o.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);

    const PartGeometry pg = partGeometry(o.part);
    UShape u;
    u.t = pg.thicknessRatio * pg.width_mm;
    u.Rc = (pg.width_mm - u.t) / 2.0;
    u.La = pg.armRatio * pg.width_mm;
    const double rot = o.rotation_deg * kPi / 180.0;

    const int barHeight = o.dataBar ? std::max(12, o.size.height * 7 / 100) : 0;
    const int usableRows = o.size.height - barHeight;
    const ImageFrame frame = imageFrame(o, pg, u, rot, usableRows);
    const double px_mm = frame.px_mm;

    // --- masks ---------------------------------------------------------------
    // The random draws come in a fixed order: bundle seeds, honeycomb, SEM look.
    const cv::Size size = o.size;
    SectionLayers layers;
    drawOutline(u, frame, size, usableRows, layers);
    const std::vector<cv::Point> seeds = bundleSeeds(u, frame, rng, gauss);
    const double target = o.bundleRatio >= 0 ? o.bundleRatio : studyBundleRatio(o.part);
    const double sectionPx = cv::countNonZero(layers.section);
    drawBundles(seeds, target, sectionPx, px_mm, size, usableRows, layers);
    layers.walls = honeycombWalls(size, usableRows, px_mm, rng, uni);

    // --- grey levels (8-bit scale, converted at the end) ----------------------
    cv::Mat img = tissueGreyLevels(layers, u, px_mm, size, usableRows);
    addSemLook(img, o.noiseSigma, size, usableRows, rng, gauss, uni);
    const double maxValue = o.bitDepth == 8 ? 255.0 : 65535.0;
    if (o.bitDepth == 16) img *= 65535.0 / 255.0;

    // --- data bar -------------------------------------------------------------
    SyntheticGroundTruth& t = out.truth;
    if (barHeight > 0) drawDataBar(img, barHeight, px_mm, maxValue, size, t);
    img.convertTo(out.image, o.bitDepth == 8 ? CV_8U : CV_16U);
    out.sectionMask = layers.section;
    out.bundleMask = layers.bundles;

    // --- ground truth (analytic shape, SectionResult's frame) ----------------
    setShapeTruth(u, rot, frame, size, t);
    t.bundleAreaRatio = cv::countNonZero(layers.bundles) / sectionPx;
    t.targetBundleRatio = target;
    t.bundleCount = drawnBundleCount(layers.bLabels, layers.bundles);
    out.sidecarText = makeHitachiSidecar("synthetic.tif", size, px_mm * 1e6);
    return out;
}

void SyntheticSectionGenerator::write(SyntheticSection s, const std::filesystem::path& imagePath) {
    namespace fs = std::filesystem;
    const std::string ext = imagePath.extension().string();
    s.sidecarText = makeHitachiSidecar(imagePath.filename().string(), s.image.size(), s.truth.pixelSize_um * 1e3);
    if (ext == ".tif" || ext == ".tiff" || ext == ".TIF" || ext == ".TIFF") {
        writeTiff(imagePath, s.image);
    } else {
        std::vector<uchar> buf;
        if (!cv::imencode(ext.empty() ? ".png" : ext, s.image, buf))
            throw Error("cannot encode the synthetic image as '" + ext + "'", imagePath.string());
        writeFileAtomically(imagePath, std::string(buf.begin(), buf.end()));
    }
    fs::path sidecar = imagePath;
    sidecar.replace_extension(".txt");
    writeFileAtomically(sidecar, s.sidecarText);
    fs::path truth = imagePath;
    truth.replace_extension(".truth.json");
    nlohmann::json j = s.truth;
    j["part"] = toString(s.options.part);
    j["seed"] = s.options.seed;
    j["image"] = imagePath.filename().string();
    writeFileAtomically(truth, j.dump(2) + "\n");
}

}  // namespace petiolab::imaging
