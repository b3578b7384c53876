#include "app/workflow/calibration/CalibrationTargets.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "app/workflow/simulation/LabSimulationRequest.h"
#include "core/Error.h"
#include "core/SectionRecord.h"
#include "core/SignificantDigits.h"
#include "core/TestKindTraits.h"
#include "fitting/calibration/LabFeatureSimulator.h"
#include "sim/VirtualTest.h"

namespace petiolab::app {

namespace {

using nlohmann::json;
using fitting::CalibrationTarget;
constexpr double kPi = std::numbers::pi;
constexpr double kDefaultRadius_m = LabSimulationRequest::kDefaultRadius_mm * 1e-3;  // as `petiolab simulate`

bool accepted(const TestAnalysis& t, const TargetOptions& o) { return t.error.empty() && (!o.include || o.include(t)); }

std::vector<const TestAnalysis*> testsOfKind(const StudyAnalysisResult& a, TestKind kind, const TargetOptions& o) {
    std::vector<const TestAnalysis*> out;
    for (const auto& t : a.tests)
        if (t.kind == kind && accepted(t, o)) out.push_back(&t);
    return out;
}

const fitting::CurveFeatures* curveFeatures(const TestAnalysis& t) {
    if (t.force) return &t.force->curve;
    if (t.torsion) return &t.torsion->curve;
    return nullptr;
}

// Area (m^2) of a section result: an analysed image's area_mm2, a record's
// area_mm2, or U x t of the thin-wall U (DESIGN.md).
std::optional<double> areaOf(const json& rec) { return sectionRecordFromJson(rec).area(); }

// Where a specimen's section comes from, most specific first: its own image,
// its own record, an image of its part.
std::optional<std::pair<double, std::string>> sectionArea(const Study& study, const StudyAnalysisResult& a,
                                                          const std::string& specimenId) {
    if (a.sections.contains(specimenId))
        if (auto A = areaOf(a.sections[specimenId])) return std::make_pair(*A, std::string("its section image"));
    if (const auto stored = storedSectionRecord(study, specimenId))
        if (auto A = stored->area()) return std::make_pair(*A, std::string("its section record"));
    const Specimen* sp = study.findSpecimen(specimenId);
    if (sp && !sp->part.empty() && a.sections.contains("part:" + sp->part))
        if (auto A = areaOf(a.sections["part:" + sp->part]))
            return std::make_pair(*A, "the section image of part " + sp->part);
    return std::nullopt;
}

double meanOf(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Mean and relative standard error of the mean, stratified by part x moisture
// x direction: SE^2 = sum (n_g / N)^2 s_g^2 / n_g, with the pooled within-group
// variance for groups of one.
struct MeanAndError {
    double mean = 0.0;
    double relativeError = 0.0;
    int n = 0;
};

MeanAndError stratified(const std::vector<std::pair<std::string, double>>& values) {
    MeanAndError r;
    r.n = static_cast<int>(values.size());
    if (values.empty()) return r;
    std::map<std::string, std::vector<double>> groups;
    for (const auto& [g, v] : values) groups[g].push_back(v);
    double total = 0;
    for (const auto& [g, v] : values) total += v;
    r.mean = total / r.n;
    double within = 0;
    int dof = 0;
    for (const auto& [g, v] : groups) {
        const double m = meanOf(v);
        for (double x : v) within += (x - m) * (x - m);
        dof += static_cast<int>(v.size()) - 1;
    }
    double pooled = dof > 0 ? within / dof : 0.0;
    if (dof == 0 && r.n > 1) {  // every group a single test: the scatter of all of them
        for (const auto& [g, v] : values) pooled += (v - r.mean) * (v - r.mean);
        pooled /= (r.n - 1);
    }
    double se2 = 0;
    for (const auto& [g, v] : groups) {
        const double ng = static_cast<double>(v.size());
        double var = pooled;
        if (v.size() > 1) {
            const double m = meanOf(v);
            var = 0;
            for (double x : v) var += (x - m) * (x - m);
            var /= (ng - 1);
        }
        se2 += (ng / r.n) * (ng / r.n) * var / ng;
    }
    r.relativeError = r.mean != 0 ? std::sqrt(se2) / std::abs(r.mean) : 0.0;
    return r;
}

std::string stratum(const TestAnalysis& t) { return t.part + "|" + t.moistureGroup + "|" + t.direction; }

// The abscissa (m or rad) where a test failed: its sharp drop, else its peak.
double failureAbscissa(const TestAnalysis& t) {
    const fitting::CurveFeatures* c = curveFeatures(t);
    if (!c) return 0.0;
    return c->failure ? std::abs(c->failure->x) : std::abs(c->peakX);
}

// True when the curve peaks before it ends (a peak position is a feature).
bool peaksBeforeItsEnd(const TestAnalysis& t) {
    const fitting::CurveFeatures* c = curveFeatures(t);
    return c && (c->failure || c->peakIndex + 3 < c->points);
}

}  // namespace

const std::vector<TestKind>& calibratedKinds() {
    // Tension, bending, torsion as before compression existed, so the tables
    // of earlier calibrations keep their order; then every other kind.
    static const std::vector<TestKind> kinds = [] {
        std::vector<TestKind> v{TestKind::Tension, TestKind::Bending, TestKind::Torsion};
        for (TestKind k : allTestKinds())
            if (std::find(v.begin(), v.end(), k) == v.end()) v.push_back(k);
        return v;
    }();
    return kinds;
}

// The lab analysis' feature names (fitting::labFeatureValues): torque and
// angle for an angular test, force and displacement for the others.
std::string slopeFeature(TestKind kind) { return traitsOf(kind).angular ? "slope_Nmm_per_rad" : "slope_N_per_mm"; }
std::string peakFeature(TestKind kind) { return traitsOf(kind).angular ? "peak_torque_Nmm" : "peak_force_N"; }
std::string peakPositionFeature(TestKind kind) {
    return traitsOf(kind).angular ? "angle_at_peak_deg" : "displacement_at_peak_mm";
}

std::optional<double> labFeature(const TestAnalysis& t, const std::string& feature) {
    if (feature == "G_MPa") return t.G_Pa ? std::optional<double>(*t.G_Pa * 1e-6) : std::nullopt;
    const std::map<std::string, double> values = t.force     ? fitting::labFeatureValues(*t.force)
                                                 : t.torsion ? fitting::labFeatureValues(*t.torsion)
                                                             : std::map<std::string, double>{};
    const auto it = values.find(feature);
    return it == values.end() ? std::nullopt : std::optional<double>(it->second);
}

ModelSection modelSection(const Study& study, const StudyAnalysisResult& a, TestKind kind, const TargetOptions& o) {
    ModelSection m;
    if (o.radius_m > 0) {
        m.radius_m = o.radius_m;
        m.source = o.radiusKind;
        return m;
    }
    std::vector<double> areas;
    std::map<std::string, int> sources;
    for (const TestAnalysis* t : testsOfKind(a, kind, o))
        if (auto s = sectionArea(study, a, t->specimenId)) {
            areas.push_back(s->first);
            ++sources[s->second];
        }
    std::string from;
    for (const auto& [what, n] : sources) from += (from.empty() ? "" : ", ") + std::to_string(n) + " x " + what;
    if (areas.empty()) {
        // No section of this kind's own specimens: every section the study has.
        for (const auto& [key, rec] : a.sections.items())
            if (auto A = areaOf(rec)) areas.push_back(*A);
        if (!areas.empty()) from = std::to_string(areas.size()) + " section image(s) of other specimens";
        if (areas.empty())
            for (const auto& [key, rec] : storedSectionRecords(study))
                if (auto A = rec.area()) areas.push_back(*A);
        if (!areas.empty() && from.empty()) from = std::to_string(areas.size()) + " section record(s) of other specimens";
    }
    if (areas.empty()) {
        m.radius_m = kDefaultRadius_m;
        m.isDefault = true;
        const std::string fallback = "DEFAULT " + significantDigits(LabSimulationRequest::kDefaultRadius_mm, 3) + " mm: ";
        m.source = fallback + (study.images.empty()
                                   ? "the study has no section image and no section record (give --radius-mm)"
                                   : "no section image of the study could be analysed (see the warnings; give "
                                     "--radius-mm)");
        return m;
    }
    m.radius_m = std::sqrt(meanOf(areas) / kPi);
    m.source = "equal-area circle of the mean section over " + from;
    return m;
}

std::vector<std::string> defaultTargetSpecs(const StudyAnalysisResult& a, const TargetOptions& o) {
    std::vector<std::string> specs;
    for (TestKind kind : calibratedKinds()) {
        const auto tests = testsOfKind(a, kind, o);
        if (tests.empty()) continue;
        const std::string k = toString(kind);
        specs.push_back(k + "." + slopeFeature(kind));
        specs.push_back(k + "." + peakFeature(kind));
        const auto peaked = std::count_if(tests.begin(), tests.end(), [](const TestAnalysis* t) { return peaksBeforeItsEnd(*t); });
        if (2 * peaked > static_cast<long>(tests.size())) specs.push_back(k + "." + peakPositionFeature(kind));
    }
    return specs;
}

std::vector<CalibrationTarget> measuredTargets(const Study& study, const StudyAnalysisResult& analysis,
                                               const std::vector<std::string>& specs, const TargetOptions& options) {
    std::vector<CalibrationTarget> out;
    for (const auto& fullSpec : specs) {
        // "<test>.<feature>" or "<test>.<feature>:<weight>".
        std::string spec = fullSpec;
        double weight = 1.0;
        if (const auto colon = spec.find(':'); colon != std::string::npos) {
            const std::string w = spec.substr(colon + 1);
            try {
                std::size_t used = 0;
                weight = std::stod(w, &used);
                if (used != w.size()) throw std::invalid_argument(w);
            } catch (const std::exception&) {
                throw Error("target '" + fullSpec + "': the weight after ':' must be a number");
            }
            if (!(weight > 0.0) || !std::isfinite(weight))
                throw Error("target '" + fullSpec + "': the weight must be positive");
            spec = spec.substr(0, colon);
        }
        const auto dot = spec.find('.');
        if (dot == std::string::npos)
            throw Error("target '" + spec + "': expected <test>.<feature>, e.g. bending.peak_force_N");
        CalibrationTarget t;
        t.test = spec.substr(0, dot);
        t.feature = spec.substr(dot + 1);
        const TestKind kind = parseTestKind(t.test);
        const auto tests = testsOfKind(analysis, kind, options);
        if (tests.empty()) throw Error("target '" + spec + "': the study has no analysed " + t.test + " test");
        std::vector<std::pair<std::string, double>> values;
        std::vector<double> failures, linearEnds, lengths, spans, grips, rates;
        int left = 0, right = 0;
        for (const TestAnalysis* ta : tests) {
            const auto v = labFeature(*ta, t.feature);
            if (!v) {
                if (t.feature == "G_MPa") continue;  // a specimen without K has no modulus: the others still count
                throw Error("target '" + spec + "': the curve analysis has no feature '" + t.feature + "'");
            }
            values.emplace_back(stratum(*ta), *v);
            failures.push_back(failureAbscissa(*ta));
            if (const auto* c = curveFeatures(*ta)) linearEnds.push_back(std::abs(c->linear.to));
            for (const auto& rec : study.tests)
                if (rec.id == ta->testId) {
                    if (rec.span_m) spans.push_back(*rec.span_m);
                    if (rec.grip_m) grips.push_back(*rec.grip_m);
                    if (rec.rateSi) rates.push_back(*rec.rateSi);
                    if (!t.measuredCurve && !rec.curve.empty()) t.measuredCurve = rec.curve;
                    if (!rec.curve.empty()) t.measuredCurves.push_back(rec.curve);
                    if (const Specimen* s = study.findSpecimen(rec.specimenId)) {
                        if (s->length_m) lengths.push_back(*s->length_m);
                        (s->direction == TwistDirection::Right ? right : left)++;
                    }
                }
        }
        if (values.empty())
            throw Error("target '" + spec + "': no " + t.test + " test has a value of " + t.feature +
                        (t.feature == "G_MPa" ? " (no specimen has a torsion constant K)" : ""));
        const MeanAndError m = stratified(values);
        t.measured = m.mean;
        t.relativeStandardError = m.relativeError;
        t.replicates = m.n;
        // Inverse variance of the group mean, times the user's weight; a mean
        // of one test has no scatter to weigh by (5 % assumed).
        const double rse = m.n > 1 && m.relativeError > 0 ? m.relativeError : 0.05;
        t.weight = weight / (rse * rse);
        t.linearEnd = meanOf(linearEnds);
        SimulationRequest& q = t.request;
        q.protocol.kind = kind;
        // Past the measured failure: the group's mean plus the margin, at least
        // its latest failure.
        const double latest = failures.empty() ? 0.0 : *std::max_element(failures.begin(), failures.end());
        const double extent = std::max((1.0 + options.extentMargin) * meanOf(failures), 1.02 * latest);
        if (extent > 0) q.protocol.endDisplacement = extent;
        q.protocol.extendUntilPeak = options.extendUntilPeak;
        const ModelSection section = modelSection(study, analysis, kind, options);
        q.specimen.radius_m = section.radius_m;
        q.specimen.radiusKind = section.source;
        if (!lengths.empty()) q.specimen.length_m = meanOf(lengths);
        if (!spans.empty()) q.protocol.span_m = meanOf(spans);
        if (!grips.empty() && traitsOf(kind).gripped) q.protocol.grip_m = meanOf(grips);
        if (!rates.empty()) q.protocol.rateSi = meanOf(rates);
        if (traitsOf(kind).angular) q.protocol.direction = right > left ? TwistDirection::Right : TwistDirection::Left;
        out.push_back(std::move(t));
    }
    // Normalised to a mean weight of 1 (only ratios matter; readable in the table).
    double wsum = 0;
    for (const auto& t : out) wsum += t.weight;
    for (auto& t : out) t.weight *= static_cast<double>(out.size()) / wsum;
    // One run per test: its targets share the longest extent.
    for (auto& t : out)
        for (const auto& u : out)
            if (u.test == t.test)
                t.request.protocol.endDisplacement = std::max(t.request.protocol.endDisplacement, u.request.protocol.endDisplacement);
    return out;
}

std::vector<fitting::MeasuredMechanics> measuredMechanics(const std::vector<CalibrationTarget>& targets) {
    std::vector<fitting::MeasuredMechanics> out;
    for (TestKind kind : calibratedKinds()) {
        const TestKindTraits& traits = traitsOf(kind);
        fitting::MeasuredMechanics m;
        m.kind = kind;
        const CalibrationTarget* any = nullptr;
        for (const auto& t : targets) {
            if (t.request.protocol.kind != kind) continue;
            any = &t;
            const double toSi = traits.angular ? 1e-3 : 1e3;  // N mm/rad -> N m/rad; N/mm -> N/m
            if (t.feature == slopeFeature(kind) || t.feature == "stiffness_N_per_mm") {
                m.slope = t.measured * toSi;
                m.relativeError = t.relativeStandardError;
            }
            if (t.feature == peakFeature(kind)) m.peak = t.measured * (traits.angular ? 1e-3 : 1.0);
        }
        if (!any) continue;
        const double r = any->request.specimen.radius_m, L = any->request.specimen.length_m;
        m.geometry.area_m2 = kPi * r * r;
        m.geometry.secondMoment_m4 = kPi * std::pow(r, 4) / 4.0;
        m.geometry.polarMoment_m4 = kPi * std::pow(r, 4) / 2.0;
        m.geometry.outerDistance_m = r;
        // The free length the virtual test will have: the span, between the
        // lab's grips (by sim's clamp rule where the study records none), or
        // the specimen's length between platens.
        m.geometry.freeLength_m =
            traits.spanned   ? any->request.protocol.span_m
            : traits.gripped ? L - 2.0 * sim::VirtualTestOptions::clampLengthFor(L, any->request.protocol.grip_m)
                             : L;
        out.push_back(m);
    }
    return out;
}

CalibrationTarget candidateTarget(const Study& study, const StudyAnalysisResult& analysis, TestKind kind,
                                  const std::string& feature, const TargetOptions& options) {
    CalibrationTarget t;
    t.test = toString(kind);
    t.feature = feature;
    t.measured = 1.0;  // no measurement: only its sensitivities are used
    SimulationRequest& q = t.request;
    q.protocol.kind = kind;
    q.protocol.rateSi = sim::VirtualTestOptions::defaultLabRate(kind);
    // The section of every specimen the study has; lengths as its specimens'.
    std::vector<double> radii;
    for (TestKind k : calibratedKinds())
        if (!testsOfKind(analysis, k, options).empty()) radii.push_back(modelSection(study, analysis, k, options).radius_m);
    q.specimen.radius_m = radii.empty() ? kDefaultRadius_m : meanOf(radii);
    q.specimen.radiusKind = "the study's sections (a test the study does not have)";
    std::vector<double> lengths;
    for (const auto& sp : study.specimens)
        if (sp.length_m) lengths.push_back(*sp.length_m);
    if (!lengths.empty()) q.specimen.length_m = meanOf(lengths);
    q.protocol.span_m = std::min(q.protocol.span_m, 5.0 / 7.0 * q.specimen.length_m);
    return t;
}

}  // namespace petiolab::app
