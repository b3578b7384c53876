#include "app/workflow/sample/ContinuumTruthStudy.h"

#include <cmath>
#include <numbers>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/workflow/sample/SampleCsvWriter.h"
#include "app/workflow/sample/SampleRandom.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/StudyIO.h"
#include "imaging/VendorMetadata.h"

namespace petiolab::app {

namespace {

using nlohmann::json;
constexpr double kPi = std::numbers::pi;

// One specimen's mechanics (mm, N, MPa; torsion in N mm and rad).
struct Mechanics {
    double slope = 0.0;   // N/mm or N mm/rad
    double peak = 0.0;    // N or N mm
};

Mechanics mechanicsOf(const ContinuumTruthParameters& p, TestKind kind, double r, double E, double sigma, double tau) {
    const double A = kPi * r * r, I = kPi * std::pow(r, 4) / 4.0, J = 2.0 * I;
    const double G = E / (2.0 * (1.0 + p.poisson));
    const double Lg = p.length_mm - 2.0 * p.grip_mm, S = p.span_mm;
    Mechanics m;
    switch (kind) {
        case TestKind::Tension:
            m.slope = E * A / Lg;
            m.peak = sigma * A;
            break;
        case TestKind::Bending: {
            const double kappa = 6.0 * (1.0 + p.poisson) / (7.0 + 6.0 * p.poisson);  // circle (Cowper)
            const double compliance = std::pow(S, 3) / (48.0 * E * I) + S / (4.0 * kappa * G * A);
            m.slope = 1.0 / compliance;
            m.peak = 4.0 * sigma * I / (r * S);
            break;
        }
        case TestKind::Torsion:
            m.slope = G * J / Lg;
            m.peak = tau * J / r;
            break;
        case TestKind::Compression:
            throw Error("continuum truth: no compression tests (its specimens are petioles of " +
                        std::to_string(p.length_mm) + " mm, not short cylinders)");
    }
    return m;
}

void check(const ContinuumTruthParameters& p) {
    auto positive = [](double v, const char* what) {
        if (!(v > 0.0) || !std::isfinite(v)) throw Error(std::string("continuum truth: ") + what + " must be positive");
    };
    positive(p.radius_mm, "radius_mm");
    positive(p.youngs_MPa, "youngs_MPa");
    positive(p.tensileStrength_MPa, "tensile strength");
    positive(p.shearStrength_MPa, "shear strength");
    positive(p.span_mm, "span");
    if (!(p.length_mm > 2.0 * p.grip_mm + 4.0 * p.radius_mm) || !(p.span_mm < p.length_mm))
        throw Error("continuum truth: the specimen must be longer than its grips and its span");
    if (!(p.poisson >= 0.0 && p.poisson < 0.5)) throw Error("continuum truth: Poisson's ratio must lie in [0, 0.5)");
    if (p.moistureGroups.empty()) throw Error("continuum truth: at least one moisture group");
    if (p.tensionSpeedFactors.empty()) throw Error("continuum truth: at least one tension speed");
    for (double f : p.tensionSpeedFactors) positive(f, "a tension speed factor");
    if (p.effect.name != "none") (void)continuumTruthEffectRange(p.effect.name);
}

// The strain rate a test imposes on the lab's specimen (1/s), the rate
// effect's argument: v / L_g, 6 r v / S^2 (outer fibre, three-point bending),
// omega r / L_g.
double strainRateOf(const ContinuumTruthParameters& p, TestKind kind, double xRate) {
    const double Lg = p.length_mm - 2.0 * p.grip_mm;
    if (kind == TestKind::Tension) return xRate / Lg;
    if (kind == TestKind::Bending) return 6.0 * p.radius_mm * xRate / (p.span_mm * p.span_mm);
    return xRate * kPi / 180.0 * p.radius_mm / Lg;
}

}  // namespace

std::map<std::string, double> continuumTruthFeatures(const ContinuumTruthParameters& p, TestKind kind) {
    const Mechanics m =
        mechanicsOf(p, kind, p.radius_mm, p.youngs_MPa, p.tensileStrength_MPa, p.shearStrength_MPa);
    if (kind == TestKind::Torsion)
        return {{"slope_Nmm_per_rad", m.slope}, {"peak_torque_Nmm", m.peak},
                {"angle_at_peak_deg", m.peak / m.slope * 180.0 / kPi}};
    return {{"slope_N_per_mm", m.slope}, {"peak_force_N", m.peak}, {"displacement_at_peak_mm", m.peak / m.slope}};
}

namespace {

// One test of the truth study: its specimen drawn from the scatter, its
// mechanics (with the effect, if any), its sampled curve and its record.
void addTruthTest(const ContinuumTruthParameters& p, TestKind kind, const std::string& group, double groupPosition,
                  TwistDirection dir, int rep, std::uint64_t index, ContinuumTruthStudy& out, json& tests) {
    Study& study = out.study;
    SampleRandom rnd = SampleRandom::stream(p.seed, index);
    const double r = p.radius_mm * rnd.lognormalFactor(p.radiusScatterCv);
    const double E = p.youngs_MPa * rnd.lognormalFactor(p.modulusScatterCv);
    const double sigma = p.tensileStrength_MPa * rnd.lognormalFactor(p.strengthScatterCv);
    const double tau = p.shearStrength_MPa * rnd.lognormalFactor(p.strengthScatterCv);
    Mechanics m = mechanicsOf(p, kind, r, E, sigma, tau);
    const bool torsion = kind == TestKind::Torsion;
    const double speedFactor =
        kind == TestKind::Tension ? p.tensionSpeedFactors[static_cast<std::size_t>(rep - 1) % p.tensionSpeedFactors.size()] : 1.0;
    const double xRate = kind == TestKind::Tension   ? p.tensionRate_mm_per_s * speedFactor
                         : kind == TestKind::Bending ? p.bendingRate_mm_per_s
                                                     : p.torsionRate_deg_per_min / 60.0;
    TruthTestConditions conditions;
    conditions.kind = kind;
    conditions.direction = dir;
    conditions.groupPosition = groupPosition;
    conditions.strainRate_per_s = strainRateOf(p, kind, xRate);
    conditions.freeLengthFraction = (p.length_mm - 2.0 * p.grip_mm) / p.length_mm;
    conditions.spanFraction = p.span_mm / p.length_mm;
    const TruthAdjustment adjust = truthAdjustment(p.effect, conditions);
    m.slope *= adjust.slopeFactor;
    m.peak *= adjust.peakFactor;
    if (adjust.gripShare > 0.0) {
        // The grips are the lab's, not the specimen's: one compliance per
        // kind, the share m of the nominal specimen's stiffness.
        const double nominal = mechanicsOf(p, kind, p.radius_mm, p.youngs_MPa, p.tensileStrength_MPa,
                                           p.shearStrength_MPa).slope * adjust.slopeFactor;
        const double compliance = adjust.gripShare / ((1.0 - adjust.gripShare) * nominal);
        m.slope = 1.0 / (1.0 / m.slope + compliance);
    }
    Specimen s;
    const char* tag = kind == TestKind::Tension ? "T" : kind == TestKind::Bending ? "B" : dir == TwistDirection::Left ? "L" : "R";
    s.id = "spec-" + group + "-" + tag + "-" + std::to_string(rep);
    s.part = "whole";
    s.moistureGroup = group;
    s.moisturePct = 60.0 + 20.0 * groupPosition;
    s.direction = dir;
    s.length_m = p.length_mm * 1e-3;
    SampleCurveShape shape;
    shape.slope = torsion ? m.slope * kPi / 180.0 : m.slope;  // per degree for torsion
    shape.peak = m.peak;
    shape.linearFraction = std::max(0.3, rnd.uniform(0.9, 0.95) - adjust.linearFractionShift);  // brittle: linear nearly to the peak
    shape.saturationUnits = rnd.uniform(1.0, 1.5);
    shape.sharpDrop = !adjust.gradualDrop;
    shape.toe = adjust.toeOfPeakPosition * m.peak / shape.slope;
    const double rateHz = kind == TestKind::Bending ? pickSampleRate(shape.peakPosition(), xRate, {100, 200, 250, 500}, 300)
                                                    : pickSampleRate(shape.peakPosition(), xRate, {10, 20, 25, 50}, 300);
    SampledCurve curve = sampleCurve(shape, xRate, rateHz, p.noiseFraction * m.peak, torsion ? 3 : 4, 4, rnd);
    if (torsion && dir == TwistDirection::Left)
        for (std::size_t i = 0; i < curve.x.size(); ++i) {
            curve.x[i] = 0.0 - curve.x[i];
            curve.y[i] = 0.0 - curve.y[i];
        }
    TestRecord t;
    t.id = s.id + "-" + toString(kind);
    t.specimenId = s.id;
    t.kind = kind;
    t.curveFile = "curves/" + t.id + ".csv";
    t.rateSi = torsion ? p.torsionRate_deg_per_min / 60.0 * kPi / 180.0 : xRate * 1e-3;
    if (kind == TestKind::Bending) t.span_m = p.span_mm * 1e-3;
    else t.grip_m = p.grip_mm * 1e-3;
    tests.push_back({{"test_id", t.id},
                     {"speed_factor", speedFactor},
                     {"effect_slope_factor", adjust.slopeFactor},
                     {"effect_peak_factor", adjust.peakFactor},
                     {"kind", toString(kind)},
                     {"moisture_group", group},
                     {"direction", toString(dir)},
                     {"radius_mm", r},
                     {"E_MPa", E},
                     {"tensile_strength_MPa", sigma},
                     {"shear_strength_MPa", tau},
                     {torsion ? "slope_Nmm_per_rad" : "slope_N_per_mm", m.slope},
                     {torsion ? "peak_torque_Nmm" : "peak_force_N", m.peak},
                     {torsion ? "angle_at_peak_deg" : "displacement_at_peak_mm", shape.peakPosition()}});
    study.specimens.push_back(s);
    study.tests.push_back(t);
    out.curves.push_back(std::move(curve));
}

// What the study was made from, for the checks that read it.
json groundTruthJson(const ContinuumTruthParameters& p, const json& tests) {
    return {
        {"generator", "continuum truth (app/workflow/sample/ContinuumTruthStudy.h)"},
        {"seed", p.seed},
        {"formulas",
         {{"tension", "k = E A / L_g, F_max = sigma_t A"},
          {"bending", "1/k = S^3/(48 E I) + S/(4 kappa G A), kappa = 6(1+nu)/(7+6nu); F_max = 4 sigma_t I/(r S)"},
          {"torsion", "b = G J / L_g, T_max = tau_s J / r, G = E/2(1+nu)"},
          {"L_g", "length - 2 grip"}}},
        {"parameters",
         {{"radius_mm", p.radius_mm}, {"length_mm", p.length_mm}, {"E_MPa", p.youngs_MPa}, {"poisson", p.poisson},
          {"tensile_strength_MPa", p.tensileStrength_MPa}, {"shear_strength_MPa", p.shearStrength_MPa},
          {"span_mm", p.span_mm}, {"grip_mm", p.grip_mm}, {"modulus_scatter_cv", p.modulusScatterCv},
          {"strength_scatter_cv", p.strengthScatterCv}, {"radius_scatter_cv", p.radiusScatterCv},
          {"noise_fraction", p.noiseFraction}, {"tension_speed_factors", p.tensionSpeedFactors}}},
        {"effect", {{"name", p.effect.name}, {"magnitude", p.effect.magnitude},
                    {"meaning", p.effect.name == "none" ? "" : continuumTruthEffectRange(p.effect.name).meaning},
                    {"model", "app/workflow/sample/ContinuumTruthEffect.h"}}},
        {"tests", tests}};
}

}  // namespace

ContinuumTruthStudy generateContinuumTruthStudy(const ContinuumTruthParameters& p, Feedback& feedback) {
    check(p);
    ContinuumTruthStudy out;
    Study& study = out.study;
    study.title = "Continuum-truth study (homogeneous, brittle; E " + std::to_string(p.youngs_MPa) + " MPa, r " +
                  std::to_string(p.radius_mm) + " mm; seed " + std::to_string(p.seed) + ")";
    json tests = json::array();
    std::uint64_t index = 0;
    const int perGroup = p.tensionPerGroup + p.bendingPerGroup + 2 * p.torsionPerGroupAndDirection;
    const int total = perGroup * static_cast<int>(p.moistureGroups.size());
    const double groupCount = static_cast<double>(p.moistureGroups.size());
    auto add = [&](TestKind kind, const std::string& group, double groupPosition, TwistDirection dir, int rep) {
        addTruthTest(p, kind, group, groupPosition, dir, rep, index++, out, tests);
        feedback.setProgress(static_cast<double>(study.tests.size()) / total);
    };
    for (std::size_t gi = 0; gi < p.moistureGroups.size(); ++gi) {
        const std::string& g = p.moistureGroups[gi];
        const double pos = groupCount > 1 ? static_cast<double>(gi) / (groupCount - 1.0) : 0.5;
        for (int i = 1; i <= p.tensionPerGroup; ++i) add(TestKind::Tension, g, pos, TwistDirection::None, i);
        for (int i = 1; i <= p.bendingPerGroup; ++i) add(TestKind::Bending, g, pos, TwistDirection::None, i);
        for (int i = 1; i <= p.torsionPerGroupAndDirection; ++i) add(TestKind::Torsion, g, pos, TwistDirection::Left, i);
        for (int i = 1; i <= p.torsionPerGroupAndDirection; ++i) add(TestKind::Torsion, g, pos, TwistDirection::Right, i);
        feedback.throwIfCancelled();
    }
    if (p.sectionImage) {
        ImageRecord im;
        im.id = "section";
        im.part = "whole";
        im.file = "images/section.png";
        study.images.push_back(im);
    }
    out.groundTruth = groundTruthJson(p, tests);
    for (TestKind k : {TestKind::Tension, TestKind::Bending, TestKind::Torsion})
        out.groundTruth["nominal"][toString(k)] = continuumTruthFeatures(p, k);
    return out;
}

void writeContinuumTruthStudy(ContinuumTruthStudy& s, const ContinuumTruthParameters& p,
                              const std::filesystem::path& folder) {
    std::error_code ec;
    std::filesystem::create_directories(folder / "curves", ec);
    if (ec) throw Error("cannot create folder: " + ec.message(), (folder / "curves").string());
    for (std::size_t i = 0; i < s.curves.size(); ++i) {
        const TestRecord& t = s.study.tests[i];
        writeSampleCsv(folder / t.curveFile, t.kind, s.curves[i], static_cast<int>(i) % SampleCsvStyle::count(),
                       t.kind == TestKind::Torsion ? 3 : 4, 4);
    }
    if (p.sectionImage) {
        // A binary mask of the nominal disc, its radius 300 px, with the
        // scale in a Hitachi sidecar (PixelSize in nm); with section_shape
        // the ellipse of the same area, its major axis horizontal.
        const double pixel_mm = p.radius_mm / 300.0;
        double a_px = 300.0, b_px = 300.0;
        if (p.effect.name == "section_shape") ellipseSemiAxes(300.0, p.effect.magnitude, a_px, b_px);
        const int size = static_cast<int>(2.0 * a_px + 200.0);
        cv::Mat img(size, size, CV_8U, cv::Scalar(0));
        if (a_px == b_px) cv::circle(img, {size / 2, size / 2}, 300, cv::Scalar(255), cv::FILLED, cv::LINE_8);
        else
            cv::ellipse(img, {size / 2, size / 2}, cv::Size(static_cast<int>(std::lround(a_px)), static_cast<int>(std::lround(b_px))),
                        0.0, 0.0, 360.0, cv::Scalar(255), cv::FILLED, cv::LINE_8);
        std::filesystem::create_directories(folder / "images", ec);
        std::vector<unsigned char> png;
        if (!cv::imencode(".png", img, png)) throw Error("could not encode the section image");
        writeFileAtomically(folder / "images" / "section.png", std::string(png.begin(), png.end()));
        writeFileAtomically(folder / "images" / "section.txt",
                            imaging::makeHitachiSidecar("section.png", img.size(), pixel_mm * 1e6, "continuum truth"));
        s.groundTruth["image"] = {{"file", "images/section.png"}, {"radius_px", 300}, {"semi_axes_px", {a_px, b_px}}, {"pixel_size_mm", pixel_mm},
                                  {"area_mm2", kPi * p.radius_mm * p.radius_mm}};
    }
    writeFileAtomically(folder / "ground_truth.json", s.groundTruth.dump(1) + "\n");
    s.study.folder = folder;
    saveStudy(s.study);
}

}  // namespace petiolab::app
