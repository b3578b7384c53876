#include "app/workflow/sample/SampleStudyGenerator.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "app/workflow/sample/SampleCsvWriter.h"
#include "app/workflow/sample/SampleRandom.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/StudyIO.h"

namespace petiolab::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kPi = std::numbers::pi;

// The nominal U-section of each part and its modulus factor. K = U t³ / 3 is
// the thin-wall torsion constant of DESIGN.md; U (centre-line length) and t
// (wall thickness) are plausible for radish petioles 4-7 mm across, thicker
// toward the end (base). The factors put the highest modulus at the end, as
// the study states, and average to 1.
struct PartSpec {
    const char* name;
    double U_mm;
    double t_mm;
    double modulusFactor;
    double moistureLowPct;   // measured moisture range of the part (DESIGN.md)
    double moistureHighPct;
};
constexpr std::array<PartSpec, 3> kParts = {{
    {"tip", 10.0, 2.6, 0.93, 55.5, 74.16},
    {"middle", 12.0, 2.8, 0.99, 63.57, 81.83},
    {"end", 15.0, 3.0, 1.08, 71.72, 86.81},
}};

// Moisture groups: the study's non-monotonic pattern (lowest in I, highest in
// II, lower again in III); the factors average to 1.
constexpr std::array<const char*, 3> kGroups = {"I", "II", "III"};
constexpr std::array<double, 3> kGroupModulusFactor = {0.90, 1.09, 1.01};
constexpr std::array<const char*, 2> kDirections = {"left", "right"};

// DESIGN.md section 1, maximum torques in N·mm: [part][direction][group].
constexpr double kPeakTable[3][2][3] = {
    {{7.38, 6.39, 5.65}, {7.21, 6.73, 5.88}},  // tip: left, right
    {{6.42, 5.86, 5.08}, {6.55, 5.43, 4.98}},  // middle
    {{2.59, 2.31, 2.19}, {2.81, 2.20, 2.06}},  // end
};

int indexOf(const std::string& value, const auto& names) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (value == names[i]) return static_cast<int>(i);
    return -1;
}

void checkParameters(const SampleStudyParameters& p) {
    auto positive = [](double v, const char* name) {
        if (!(v > 0.0) || !std::isfinite(v)) throw Error(std::string("sample study: ") + name + " must be positive");
    };
    if (p.torsionReplicates < 1 || p.torsionReplicates > 100)
        throw Error("sample study: torsion replicates must be between 1 and 100");
    if (p.tensionReplicates < 0 || p.tensionReplicates > 100 || p.bendingReplicates < 0 || p.bendingReplicates > 100)
        throw Error("sample study: tension and bending replicates must be between 0 and 100");
    positive(p.length_mm, "length_mm");
    positive(p.G_MPa, "G_MPa");
    positive(p.torsionRate_deg_per_min, "torsion rate");
    positive(p.tensionPeak_N, "tension peak");
    positive(p.tensionStiffness_N_per_mm, "tension stiffness");
    positive(p.tensionRate_mm_per_s, "tension rate");
    positive(p.bendingPeak_N, "bending peak");
    positive(p.bendingStiffness_N_per_mm, "bending stiffness");
    positive(p.bendingRate_mm_per_s, "bending rate");
    positive(p.bendingSpan_mm, "bending span");
    if (p.noiseFraction < 0.0 || p.noiseFraction > 0.05)
        throw Error("sample study: noise fraction must lie in [0, 0.05]");
    if (p.toeProbability < 0.0 || p.toeProbability > 1.0)
        throw Error("sample study: toe probability must lie in [0, 1]");
}

// A toe of 8-18 % of the linear part's extent, with probability p.
double drawToe(SampleRandom& r, double probability, double linearExtent) {
    if (!r.chance(probability)) return 0.0;
    return r.uniform(0.08, 0.18) * linearExtent;
}

// What generate() builds up, test by test: the study, its curves and the
// ground truth of every test, with the progress reported as tests are added.
struct StudyAssembly {
    const SampleStudyParameters& p;
    Feedback& feedback;
    SampleStudy& out;
    int totalTests;
    json truthTests = json::array();

    void addTest(const Specimen& s, TestKind kind, const SampledCurve& curve, double rateSi, double sampleRateHz,
                 json truth) {
        Study& study = out.study;
        TestRecord t;
        t.id = s.id + "-" + toString(kind);
        t.specimenId = s.id;
        t.kind = kind;
        t.curveFile = "curves/" + t.id + ".csv";
        t.rateSi = rateSi;
        if (kind == TestKind::Bending) t.span_m = p.bendingSpan_mm * 1e-3;
        char rate[32];
        std::snprintf(rate, sizeof rate, "%g", sampleRateHz);
        t.fixture["sample_rate_Hz"] = rate;
        t.fixture["clamps"] = kind == TestKind::Bending ? "two rollers, central indenter" : "rubber-lined jaws";
        const int style = static_cast<int>(study.tests.size()) % SampleCsvStyle::count();
        truth["test_id"] = t.id;
        truth["specimen_id"] = s.id;
        truth["kind"] = toString(kind);
        truth["part"] = s.part;
        truth["moisture_group"] = s.moistureGroup;
        truth["direction"] = toString(s.direction);
        truth["curve_file"] = t.curveFile;
        truth["csv_style"] = sampleCsvStyle(style).description;
        truth["sample_rate_Hz"] = sampleRateHz;
        truth["points"] = curve.x.size();
        truthTests.push_back(std::move(truth));
        study.tests.push_back(std::move(t));
        out.curves.push_back(curve);
        out.csvStyles.push_back(style);
        feedback.setProgress(static_cast<double>(study.tests.size()) / totalTests);
        feedback.throwIfCancelled();
    }
};

// One torsion specimen of part pi, moisture group gi, direction di, drawn
// from its own stream r, and its test.
void addTorsionTest(StudyAssembly& a, std::size_t pi, std::size_t gi, std::size_t di, int rep, double degPerSecond,
                    SampleRandom& r) {
    const SampleStudyParameters& p = a.p;
    Study& study = a.out.study;
    const double L = p.length_mm;
    const PartSpec& part = kParts[pi];
    Specimen s;
    s.id = std::string(part.name) + "-" + kGroups[gi] + "-" + (di == 0 ? "L" : "R") + "-" + std::to_string(rep);
    s.part = part.name;
    s.moistureGroup = kGroups[gi];
    s.direction = di == 0 ? TwistDirection::Left : TwistDirection::Right;
    s.length_m = L * 1e-3;
    // Moisture: the group's third of the part's measured range.
    const double span = (part.moistureHighPct - part.moistureLowPct) / 3.0;
    s.moisturePct = std::round(100.0 * (part.moistureLowPct + span * (gi + r.uniform(0.1, 0.9)))) / 100.0;

    const double U = part.U_mm * r.lognormalFactor(p.sectionScatterCv);
    const double t = part.t_mm * r.lognormalFactor(p.sectionScatterCv);
    const double K = U * t * t * t / 3.0;                 // mm⁴
    const double G = p.G_MPa * part.modulusFactor * kGroupModulusFactor[gi] *
                     r.lognormalFactor(p.modulusScatterCv);  // MPa
    const double b = G * K / L;                           // N·mm/rad, from G = L b / K
    const double peak = kPeakTable[pi][di][gi] * r.lognormalFactor(p.peakScatterCv);

    SampleCurveShape shape;
    shape.slope = b * kPi / 180.0;                        // N·mm per degree
    shape.peak = peak;
    shape.linearFraction = r.uniform(0.75, 0.85);
    shape.saturationUnits = r.uniform(2.5, 4.0);
    shape.toe = drawToe(r, p.toeProbability, shape.linearFraction * peak / shape.slope);
    shape.sharpDrop = true;
    const double rateHz = pickSampleRate(shape.peakPosition(), degPerSecond, {10, 20, 25, 50}, 400);
    const double noise = p.noiseFraction * peak;
    SampledCurve curve = sampleCurve(shape, degPerSecond, rateHz, noise, 3, 4, r);
    // Left-handed tests run to negative angles and torques, as
    // testers record them; the analysis works on magnitudes.
    const double sign = di == 0 ? -1.0 : 1.0;
    if (sign < 0)
        for (std::size_t i = 0; i < curve.x.size(); ++i) {
            curve.x[i] = 0.0 - curve.x[i];  // 0.0 - 0.0 is +0, not -0
            curve.y[i] = 0.0 - curve.y[i];
        }
    study.results["sections"][s.id] = {{"K_mm4", K},
                                       {"U_mm", U},
                                       {"t_mm", t},
                                       {"formula", "thin-wall U t^3 / 3"},
                                       {"source", "sample-generator"}};
    json truth = {
        {"length_mm", L},
        {"U_mm", U},
        {"t_mm", t},
        {"K_mm4", K},
        {"G_MPa", G},
        {"slope_Nmm_per_rad", b},
        {"peak_torque_Nmm", peak},
        {"peak_torque_measured_Nmm", curve.measuredPeak},
        {"table_peak_torque_Nmm", kPeakTable[pi][di][gi]},
        {"angle_at_peak_deg", shape.peakPosition()},
        {"failure_angle_deg", curve.failureX},
        {"linear_from_deg", shape.linearStart()},
        {"linear_to_deg", shape.linearEnd()},
        {"toe_deg", shape.toe},
        {"noise_sd_Nmm", noise},
        {"sign", sign},
        {"rate_deg_per_min", p.torsionRate_deg_per_min},
    };
    // measuredPeak was taken before the sign flip: a magnitude.
    study.specimens.push_back(s);
    a.addTest(study.specimens.back(), TestKind::Torsion, curve, p.torsionRate_deg_per_min * kPi / 180.0 / 60.0,
              rateHz, std::move(truth));
}

// Torsion: every specimen its own stream, in a fixed order.
void addTorsionTests(StudyAssembly& a, std::uint64_t& specimenIndex) {
    const SampleStudyParameters& p = a.p;
    const double degPerSecond = p.torsionRate_deg_per_min / 60.0;
    for (std::size_t pi = 0; pi < kParts.size(); ++pi)
        for (std::size_t gi = 0; gi < kGroups.size(); ++gi)
            for (std::size_t di = 0; di < kDirections.size(); ++di)
                for (int rep = 1; rep <= p.torsionReplicates; ++rep) {
                    SampleRandom r = SampleRandom::stream(p.seed, specimenIndex++);
                    addTorsionTest(a, pi, gi, di, rep, degPerSecond, r);
                }
}

// One tension (or bending) specimen of the middle part, group II, drawn from
// its own stream r, and its test.
void addTensionOrBendingTest(StudyAssembly& a, bool tension, int rep, SampleRandom& r) {
    const SampleStudyParameters& p = a.p;
    Study& study = a.out.study;
    const double L = p.length_mm;
    Specimen s;
    s.id = std::string("middle-II-") + (tension ? "T" : "B") + "-" + std::to_string(rep);
    s.part = "middle";
    s.moistureGroup = "II";
    s.length_m = L * 1e-3;
    const PartSpec& part = kParts[1];
    const double span = (part.moistureHighPct - part.moistureLowPct) / 3.0;
    s.moisturePct = std::round(100.0 * (part.moistureLowPct + span * (1 + r.uniform(0.1, 0.9)))) / 100.0;

    SampleCurveShape shape;
    const double k = (tension ? p.tensionStiffness_N_per_mm : p.bendingStiffness_N_per_mm) *
                     r.lognormalFactor(p.stiffnessScatterCv);
    const double peak = (tension ? p.tensionPeak_N : p.bendingPeak_N) * r.lognormalFactor(p.forceScatterCv);
    shape.slope = k;
    shape.peak = peak;
    if (tension) {
        // Elastic, then tensile failure (rounding), then fracture.
        shape.linearFraction = r.uniform(0.60, 0.75);
        shape.saturationUnits = r.uniform(2.0, 3.5);
        shape.sharpDrop = true;
    } else {
        // Elastic, then plastic: a rounded peak and a slow decline.
        shape.linearFraction = r.uniform(0.55, 0.70);
        shape.saturationUnits = r.uniform(2.5, 4.0);
        shape.sharpDrop = false;
        shape.softenTo = r.uniform(0.80, 0.90);
        shape.softenLength = r.uniform(0.25, 0.40);
    }
    shape.toe = drawToe(r, p.toeProbability, shape.linearFraction * peak / k);
    const double xRate = tension ? p.tensionRate_mm_per_s : p.bendingRate_mm_per_s;
    const double rateHz = tension ? pickSampleRate(shape.peakPosition(), xRate, {10, 20, 50}, 300)
                                  : pickSampleRate(shape.peakPosition(), xRate, {100, 200, 250, 500}, 300);
    const double noise = p.noiseFraction * peak;
    SampledCurve curve = sampleCurve(shape, xRate, rateHz, noise, 4, 4, r);
    json truth = {
        {"length_mm", L},
        {"stiffness_N_per_mm", k},
        {"peak_force_N", peak},
        {"peak_force_measured_N", curve.measuredPeak},
        {"displacement_at_peak_mm", shape.peakPosition()},
        {"failure_displacement_mm", curve.failureX},
        {"linear_from_mm", shape.linearStart()},
        {"linear_to_mm", shape.linearEnd()},
        {"toe_mm", shape.toe},
        {"noise_sd_N", noise},
        {"rate_mm_per_s", xRate},
    };
    if (!tension) truth["span_mm"] = p.bendingSpan_mm;
    study.specimens.push_back(s);
    a.addTest(study.specimens.back(), tension ? TestKind::Tension : TestKind::Bending, curve, xRate * 1e-3, rateHz,
              std::move(truth));
}

// Tension and bending: middle part, group II.
void addTensionAndBendingTests(StudyAssembly& a, std::uint64_t& specimenIndex) {
    const SampleStudyParameters& p = a.p;
    for (int kindIndex = 0; kindIndex < 2; ++kindIndex) {
        const bool tension = kindIndex == 0;
        const int n = tension ? p.tensionReplicates : p.bendingReplicates;
        for (int rep = 1; rep <= n; ++rep) {
            SampleRandom r = SampleRandom::stream(p.seed, specimenIndex++);
            addTensionOrBendingTest(a, tension, rep, r);
        }
    }
}

// ground_truth.json without its images: the formulas, the parameters and the
// truth of every test.
json groundTruthDocument(const SampleStudyParameters& p, json truthTests) {
    return {
        {"generator", "petiolab sample-study"},
        {"seed", p.seed},
        {"reference", "Zhang et al. (2025), Front. Plant Sci. 16:1634962; DESIGN.md section 1"},
        {"formulas",
         {{"K", "K_mm4 = U_mm * t_mm^3 / 3 (thin-wall open section)"},
          {"G", "G_MPa = length_mm * slope_Nmm_per_rad / K_mm4"},
          {"peaks", "peak_* is the noiseless maximum; peak_*_measured the largest written sample"},
          {"linear", "linear_from/to: where the curve is exactly linear with the given slope (after the toe)"},
          {"sign", "left-handed torsion curves are written with negative angle and torque; values here are "
                   "magnitudes"}}},
        {"parameters",
         {{"torsion_replicates", p.torsionReplicates},
          {"tension_replicates", p.tensionReplicates},
          {"bending_replicates", p.bendingReplicates},
          {"length_mm", p.length_mm},
          {"G_MPa", p.G_MPa},
          {"modulus_scatter_cv", p.modulusScatterCv},
          {"peak_scatter_cv", p.peakScatterCv},
          {"section_scatter_cv", p.sectionScatterCv},
          {"torsion_rate_deg_per_min", p.torsionRate_deg_per_min},
          {"tension_peak_N", p.tensionPeak_N},
          {"tension_stiffness_N_per_mm", p.tensionStiffness_N_per_mm},
          {"tension_rate_mm_per_s", p.tensionRate_mm_per_s},
          {"bending_peak_N", p.bendingPeak_N},
          {"bending_stiffness_N_per_mm", p.bendingStiffness_N_per_mm},
          {"bending_rate_mm_per_s", p.bendingRate_mm_per_s},
          {"bending_span_mm", p.bendingSpan_mm},
          {"force_scatter_cv", p.forceScatterCv},
          {"stiffness_scatter_cv", p.stiffnessScatterCv},
          {"noise_fraction_of_peak", p.noiseFraction},
          {"toe_probability", p.toeProbability}}},
        {"tests", std::move(truthTests)},
    };
}

// One representative SEM section per part.
void addSectionImages(SampleStudy& out, std::uint64_t seed) {
    Study& study = out.study;
    out.images = makeSampleSectionImages(seed);
    out.groundTruth["images"] = json::array();
    for (const auto& im : out.images) {
        ImageRecord rec;
        rec.id = im.part + "-section";
        rec.part = im.part;
        rec.file = im.file;
        study.images.push_back(rec);
        json t = im.section.truth;
        t["image"] = im.file;
        t["part"] = im.part;
        out.groundTruth["images"].push_back(t);
    }
}

}  // namespace

SampleStudyGenerator::SampleStudyGenerator(SampleStudyParameters parameters) : parameters_(parameters) {}

double SampleStudyGenerator::tablePeakTorque_Nmm(const std::string& part, const std::string& group,
                                                 const std::string& direction) {
    const int p = indexOf(part, std::array<const char*, 3>{"tip", "middle", "end"});
    const int g = indexOf(group, kGroups);
    const int d = indexOf(direction, kDirections);
    if (p < 0 || g < 0 || d < 0)
        throw Error("the study's torque table has no entry for part '" + part + "', group '" + group +
                    "', direction '" + direction + "'");
    return kPeakTable[p][d][g];
}

SampleStudy SampleStudyGenerator::generate(Feedback& feedback) const {
    const SampleStudyParameters& p = parameters_;
    checkParameters(p);
    SampleStudy out;
    Study& study = out.study;
    study.title = "Sample study: radish petioles (synthetic, after Zhang et al. 2025, Front. Plant Sci. 16:1634962)";
    study.results["sections"] = json::object();
    study.results["sample_study"] = {{"seed", p.seed}, {"ground_truth_file", "ground_truth.json"},
                                     {"generator", "petiolab sample-study"}};
    // Specimens are numbered across torsion, then tension and bending; the
    // number picks each one's random stream, so this order fixes the study.
    std::uint64_t specimenIndex = 0;
    const int totalTests = 18 * p.torsionReplicates + p.tensionReplicates + p.bendingReplicates;
    StudyAssembly assembly{p, feedback, out, totalTests};

    addTorsionTests(assembly, specimenIndex);
    addTensionAndBendingTests(assembly, specimenIndex);
    out.groundTruth = groundTruthDocument(p, std::move(assembly.truthTests));
    addSectionImages(out, p.seed);
    return out;
}

void SampleStudyGenerator::write(SampleStudy& sample, const fs::path& folder, Feedback& feedback) {
    if (sample.curves.size() != sample.study.tests.size() || sample.csvStyles.size() != sample.curves.size())
        throw Error("sample study: curves and tests do not match");
    std::error_code ec;
    fs::create_directories(folder / "curves", ec);
    if (ec) throw Error("cannot create folder: " + ec.message(), (folder / "curves").string());
    for (std::size_t i = 0; i < sample.curves.size(); ++i) {
        const TestRecord& t = sample.study.tests[i];
        const bool torsion = t.kind == TestKind::Torsion;
        writeSampleCsv(folder / t.curveFile, t.kind, sample.curves[i], sample.csvStyles[i], torsion ? 3 : 4, 4);
        feedback.setProgress(static_cast<double>(i + 1) / static_cast<double>(sample.curves.size() + 1));
        feedback.throwIfCancelled();
    }
    for (const auto& im : sample.images) imaging::SyntheticSectionGenerator::write(im.section, folder / im.file);
    writeFileAtomically(folder / "ground_truth.json", sample.groundTruth.dump(1) + "\n");
    sample.study.folder = folder;
    saveStudy(sample.study);  // last: a folder with study.json is a complete study
    feedback.setProgress(1.0);
}

}  // namespace petiolab::app
