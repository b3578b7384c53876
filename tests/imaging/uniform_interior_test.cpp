// Sections with no second phase inside (issue 16, "phantom bundles"): binary
// masks, a grey disc with mild noise, a ring, two discs, a disc cut by the
// border, a small 288 × 288 mask. Each must keep its geometry (checked against
// the analytic values below) and report 0 bundles, a ratio of 0 and a note.
//  disc/ring: A = π(Ro² − Ri²), Iy = Iz = π(Ro⁴ − Ri⁴)/4, J = Iy + Iz
//  (Gere & Goodno, Mechanics of Materials, Appendix D, cases 9 and 10);
//  a disc of radius R whose centre lies a < R inside the image edge loses the
//  circular segment R² acos(a/R) − a √(R² − a²) (same source, case 24).
// And the converse: a section that does hold bundles still finds them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/Feedback.h"
#include "imaging/SectionAnalyzer.h"
#include "shape_images.h"

using namespace petiolab::imaging;
using namespace petiolab::imaging::test;

namespace {

SectionResult analyse(const cv::Mat& img, std::optional<double> pixelUm, bool torsion = false) {
    petiolab::NullFeedback fb;
    SectionAnalyzerOptions o;
    o.analyseTorsion = torsion;
    return SectionAnalyzer(o).analyze(img, pixelUm ? PixelScale::fromMicrometres(*pixelUm) : PixelScale::unknown(), fb,
                                      "test");
}

bool hasWarning(const SectionResult& r, const std::string& text) {
    for (const auto& w : r.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

void expectNoBundles(const SectionResult& r) {
    EXPECT_EQ(r.bundles.size(), 0u);
    EXPECT_EQ(r.bundleAreaRatio, 0.0);
    EXPECT_TRUE(hasWarning(r, "no vascular bundles")) << ::testing::PrintToString(r.warnings);
    EXPECT_EQ(cv::countNonZero(r.bundleMask), 0);
}

void expectRel(double actual, double expected, double tol, const char* what) {
    EXPECT_NEAR(actual / expected, 1.0, tol) << what << ": " << actual << " vs " << expected;
}

// Disc of radius R px (pixel dx m) off the pixel grid, on a 0/255 mask.
void expectDiscGeometry(const SectionResult& r, double R, double tol) {
    expectRel(r.geometry.area, kPi * R * R, tol, "A");
    expectRel(r.geometry.Iy, kPi * std::pow(R, 4) / 4, tol, "Iy");
    expectRel(r.geometry.Iz, kPi * std::pow(R, 4) / 4, tol, "Iz");
    expectRel(r.geometry.J, kPi * std::pow(R, 4) / 2, tol, "J");
}

TEST(UniformInterior, BinaryMaskDiscKeepsItsGeometryAndHasNoBundles) {
    for (const std::optional<double> px : {std::optional<double>(5.0), std::optional<double>()}) {
        const double dx = px ? *px * 1e-6 : 1.0, R = 300 * dx;
        const cv::Mat img = render({900, 800}, dx, dx, ring(450.3 * dx, 400.7 * dx, R), 0, 255);
        const SectionResult r = analyse(img, px, true);
        expectDiscGeometry(r, R, 0.005);
        expectNoBundles(r);
        // K of a solid circle is its polar moment J (Saint-Venant, Timoshenko & Goodier §104).
        ASSERT_TRUE(r.torsion.solved);
        expectRel(r.torsion.K, kPi * std::pow(R, 4) / 2, 0.03, "K");
    }
}

TEST(UniformInterior, GreyDiscWithMildNoiseHasNoBundles) {
    const double dx = 5e-6, R = 250 * dx;
    cv::Mat img = render({700, 700}, dx, dx, ring(350.2 * dx, 349.6 * dx, R), 40, 170);
    cv::Mat noise(img.size(), CV_32F);
    cv::RNG rng(16);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 6.0);
    cv::Mat f;
    img.convertTo(f, CV_32F);
    f += noise;
    f.convertTo(img, CV_8U);  // saturating
    for (const std::optional<double> px : {std::optional<double>(5.0), std::optional<double>()}) {
        const SectionResult r = analyse(img, px);
        const double len = px ? dx : 1.0, Rl = 250 * len;
        expectDiscGeometry(r, Rl, 0.01);
        expectNoBundles(r);
    }
}

TEST(UniformInterior, RingHasItsLumenAndNoBundles) {
    const double dx = 4e-6, Ro = 320 * dx, Ri = 0.6 * Ro;
    const cv::Mat img = render({800, 800}, dx, dx, ring(400.4 * dx, 399.8 * dx, Ro, Ri), 0, 255);
    const SectionResult r = analyse(img, 4.0);
    expectRel(r.geometry.area, kPi * (Ro * Ro - Ri * Ri), 0.01, "A");
    expectRel(r.geometry.J, kPi * (std::pow(Ro, 4) - std::pow(Ri, 4)) / 2, 0.01, "J");
    expectNoBundles(r);
}

TEST(UniformInterior, TwoDiscsMeasureTheLargestAndHaveNoBundles) {
    const double dx = 5e-6, Ra = 150 * dx, Rb = 120 * dx;
    const auto a = ring(200 * dx, 200 * dx, Ra), b = ring(560 * dx, 200 * dx, Rb);
    const cv::Mat img = render({760, 400}, dx, dx, [&](double y, double z) { return a(y, z) || b(y, z); }, 0, 255);
    const SectionResult r = analyse(img, 5.0);
    expectDiscGeometry(r, Ra, 0.01);
    expectNoBundles(r);
}

TEST(UniformInterior, DiscCutByTheBorderHasTheSegmentsAreaAndNoBundles) {
    const double dx = 5e-6, R = 200 * dx, a = 120 * dx;  // centre 120 px inside the left edge
    const cv::Mat img = render({600, 600}, dx, dx, ring(a, 300 * dx, R), 0, 255);
    const SectionResult r = analyse(img, 5.0);
    const double lost = R * R * std::acos(a / R) - a * std::sqrt(R * R - a * a);
    expectRel(r.geometry.area, kPi * R * R - lost, 0.01, "A");
    EXPECT_TRUE(hasWarning(r, "border"));
    expectNoBundles(r);
}

TEST(UniformInterior, SmallMaskImageIsAnalysed) {
    // 288 × 288 px, the size that used to fail with "the image is uniform".
    for (const std::optional<double> px : {std::optional<double>(10.0), std::optional<double>(2.0),
                                           std::optional<double>()}) {
        const double dx = px ? *px * 1e-6 : 1.0, R = 100 * dx;
        const cv::Mat img = render({288, 288}, dx, dx, ring(144.3 * dx, 143.6 * dx, R), 0, 255);
        const SectionResult r = analyse(img, px, true);
        expectDiscGeometry(r, R, 0.01);
        expectNoBundles(r);
        EXPECT_TRUE(r.torsion.solved);
    }
}

TEST(UniformInterior, ImplausiblePixelSizeKeepsTheGeometryAndSaysSo) {
    // 1e-5 µm per pixel (nm read as µm, twice): the 12 µm bundle blur would be
    // 1.2e6 px; the geometry is still measured, in these units, and flagged.
    const double um = 1e-5, dx = um * 1e-6, R = 100 * dx;
    const cv::Mat img = render({288, 288}, dx, dx, ring(144 * dx, 144 * dx, R), 0, 255);
    const SectionResult r = analyse(img, um);
    expectDiscGeometry(r, R, 0.01);
    EXPECT_EQ(r.bundles.size(), 0u);
    EXPECT_EQ(r.bundleAreaRatio, 0.0);
    EXPECT_TRUE(hasWarning(r, "implausible section size")) << ::testing::PrintToString(r.warnings);
    EXPECT_TRUE(hasWarning(r, "wider than the section")) << ::testing::PrintToString(r.warnings);
    EXPECT_EQ(r.quality, "poor");
}

TEST(UniformInterior, RealSecondPhaseIsStillFound) {
    // A disc of parenchyma (110) with six round bundles (210) of radius rb on a
    // dark background (30), mild noise: six bundles, ratio 6 rb² / R².
    const double dx = 2e-6, R = 400 * dx, rb = 60 * dx, c = 500 * dx;
    cv::Mat img = render({1000, 1000}, dx, dx, ring(c, c, R), 30, 110);
    for (int k = 0; k < 6; ++k) {
        const double a = k * kPi / 3;
        const auto b = ring(c + 0.55 * R * std::cos(a), c + 0.55 * R * std::sin(a), rb);
        const cv::Mat blob = render(img.size(), dx, dx, b, 0, 255);
        img.setTo(210, blob);
    }
    cv::Mat noise(img.size(), CV_32F), f;
    cv::RNG rng(3);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 6.0);
    img.convertTo(f, CV_32F);
    f += noise;
    f.convertTo(img, CV_8U);
    const SectionResult r = analyse(img, 2.0);
    EXPECT_EQ(r.bundles.size(), 6u);
    EXPECT_NEAR(r.bundleAreaRatio, 6 * rb * rb / (R * R), 0.01);
    EXPECT_FALSE(hasWarning(r, "no vascular bundles"));
}

}  // namespace
