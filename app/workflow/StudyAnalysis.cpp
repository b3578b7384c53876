#include "app/workflow/StudyAnalysis.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <set>

#include "app/workflow/AnalysisTables.h"
#include "core/Error.h"
#include "core/SectionRecord.h"
#include "core/StudyIO.h"
#include "core/TestKindTraits.h"
#include "imaging/SectionAnalyzer.h"
#include "fitting/curves/TorsionalModulus.h"
#include "fitting/stats/GroupStatistics.h"
#include "fitting/stats/TwoWayAnova.h"

namespace petiolab::app {

using nlohmann::json;

std::string toString(KSource s) {
    switch (s) {
        case KSource::User: return "user";
        case KSource::SaintVenant: return "K_saint_venant";
        case KSource::ThinWall: return "K_thin";
        case KSource::StudyRecord: return "study_record";
        case KSource::None: return "none";
    }
    return "none";
}

namespace {

constexpr double kMm4 = 1e-12;

// The K of one specimen and where it came from. Section results of the
// study's images (written by the section analysis under results.sections)
// carry K_saint_venant_mm4 and K_thin_mm4; a plain record carries K_mm4.
std::pair<std::optional<double>, KSource> torsionConstantFor(const Study& study, const std::string& specimenId,
                                                             const StudyAnalysisOptions& options,
                                                             const json& sections) {
    if (options.userK_mm4) return {*options.userK_mm4 * kMm4, KSource::User};
    // Only positive, finite constants count (loadStudy has refused mistyped
    // ones; a K_thin of 0 is a compact section's "no thin-wall K"): the typed
    // record holds no others.
    auto fromRecord = [&](const SectionRecord& rec) -> std::pair<std::optional<double>, KSource> {
        if (rec.K_saintVenant_m4 && !(options.preferThinWall && rec.K_thinWall_m4))
            return {rec.K_saintVenant_m4, KSource::SaintVenant};
        if (rec.K_thinWall_m4) return {rec.K_thinWall_m4, KSource::ThinWall};
        if (rec.K_m4) return {rec.K_m4, KSource::StudyRecord};
        return {std::nullopt, KSource::None};
    };
    // Trust order: the specimen's own section image, its own record, then a
    // representative section image of its part.
    if (sections.contains(specimenId)) {
        auto r = fromRecord(sectionRecordFromJson(sections[specimenId]));
        if (r.first) return r;
    }
    if (const auto stored = storedSectionRecord(study, specimenId)) {
        auto r = fromRecord(*stored);
        if (r.first) return r;
    }
    const Specimen* sp = study.findSpecimen(specimenId);
    if (sp && !sp->part.empty() && sections.contains("part:" + sp->part))
        return fromRecord(sectionRecordFromJson(sections["part:" + sp->part]));
    return {std::nullopt, KSource::None};
}

TestAnalysis analyseOne(const Study& study, const TestRecord& test, const StudyAnalysisOptions& options,
                        const json& sections, Feedback& feedback) {
    TestAnalysis a;
    a.testId = test.id;
    a.specimenId = test.specimenId;
    a.kind = test.kind;
    const Specimen* sp = study.findSpecimen(test.specimenId);
    if (sp) {
        a.part = sp->part;
        a.moistureGroup = sp->moistureGroup;
        a.direction = toString(sp->direction);
    }
    if (test.curve.empty()) {
        a.error = "no curve loaded (" + (test.curveFile.empty() ? std::string("no curve file") : test.curveFile) + ")";
        return a;
    }
    fitting::CurveAnalysisOptions curveOptions = options.curve;
    if (auto it = options.windowOverrides.find(test.id); it != options.windowOverrides.end()) {
        if (traitsOf(test.kind).angular) {
            curveOptions.angleWindowFrom_rad = it->second.first;
            curveOptions.angleWindowTo_rad = it->second.second;
        } else {
            curveOptions.displacementWindowFrom_m = it->second.first;
            curveOptions.displacementWindowTo_m = it->second.second;
        }
    }
    try {
        if (traitsOf(test.kind).angular) {
            auto [K, source] = torsionConstantFor(study, test.specimenId, options, sections);
            a.K_m4 = K;
            a.kSource = source;
            if (sp && sp->length_m && K) {
                curveOptions.length_m = *sp->length_m;
                curveOptions.K_m4 = *K;
                curveOptions.kLabel = toString(source);
            }
            a.torsion = fitting::analyseTorsion(test.curve, curveOptions, feedback);
            a.warnings = a.torsion->curve.warnings;
            if (a.torsion->modulus) a.G_Pa = a.torsion->modulus->G_Pa;
            if (!sp || !sp->length_m) a.warnings.push_back("no specimen length: no modulus");
            else if (!K) a.warnings.push_back("no torsion constant K for this specimen (no section result, no --K-mm4): no modulus");
        } else {
            a.force = fitting::analyseForce(test.curve, test.kind, curveOptions, feedback);
            a.warnings = a.force->curve.warnings;
        }
    } catch (const CancelledError&) {
        throw;
    } catch (const Error& e) {
        a.error = e.what();
    }
    return a;
}

void addGroups(StudyAnalysisResult& r, const std::string& quantity, TestKind kind, bool byDirection,
               const std::function<std::optional<double>(const TestAnalysis&)>& value) {
    std::vector<fitting::GroupedValue> records;
    for (const auto& t : r.tests) {
        if (t.kind != kind) continue;
        if (auto v = value(t)) records.push_back({t.part, t.moistureGroup, byDirection ? t.direction : "", *v});
    }
    if (records.empty()) return;
    fitting::GroupStatisticsOptions o;
    o.byDirection = byDirection;
    for (const auto& g : fitting::groupStatistics(records, o)) {
        GroupRow row;
        row.quantity = quantity;
        row.testKind = toString(kind);
        row.part = g.part;
        row.moistureGroup = g.moistureGroup;
        row.direction = g.direction;
        row.n = static_cast<int>(g.stats.n);
        row.mean = g.stats.mean;
        row.sd = g.stats.sd;
        row.ciLow = g.stats.ciLow;
        row.ciHigh = g.stats.ciHigh;
        r.groups.push_back(row);
    }
}

void addAnova(StudyAnalysisResult& r, const std::string& quantity, TestKind kind,
              const std::function<std::optional<double>(const TestAnalysis&)>& value) {
    std::vector<fitting::TwoWayObservation> data;
    for (const auto& t : r.tests)
        if (t.kind == kind)
            if (auto v = value(t)) data.push_back({t.part, t.moistureGroup, *v});
    if (data.empty()) return;
    AnovaReport report;
    report.quantity = quantity;
    report.design = "part × moisture_group (" + toString(kind) + ")";
    try {
        fitting::TwoWayAnovaOptions o;
        o.factorA = "part";
        o.factorB = "moisture_group";
        report.table = fitting::toJson(fitting::twoWayAnova(data, o));
    } catch (const Error& e) {
        report.error = e.message();
    }
    r.anovas.push_back(report);
}

// Runs the section analysis on every image of the study; returns the results
// by specimen id, in mm keys (K_saint_venant_mm4, K_thin_mm4, ...). An image
// without a physical scale is reported but never supplies a K: in pixels it
// would be a number of the wrong unit.
nlohmann::json analyseSections(const Study& study, StudyAnalysisResult& r, Feedback& feedback) {
    json sections = json::object();
    const imaging::SectionAnalyzer analyzer;
    for (std::size_t i = 0; i < study.images.size(); ++i) {
        feedback.throwIfCancelled();
        const ImageRecord& im = study.images[i];
        try {
            std::optional<imaging::PixelScale> userScale;
            if (im.pixelSize_m) userScale = imaging::PixelScale::fromMicrometres(*im.pixelSize_m * 1e6, "study");
            NullFeedback quiet;
            const imaging::SectionResult section = analyzer.analyzeFile(studyFile(study.folder, im.file, im.id), userScale, quiet);
            json j = section;
            j["image_id"] = im.id;
            if (!section.scaleKnown) {
                r.warnings.push_back(im.id + ": image has no scale (no vendor metadata, no pixel_size_um): its K is not used");
                continue;
            }
            const std::string key = !im.specimenId.empty() ? im.specimenId : !im.part.empty() ? "part:" + im.part : "";
            if (key.empty()) continue;
            if (sections.contains(key)) {
                r.warnings.push_back(key + ": several images; the first (" +
                                     sections[key]["image_id"].get<std::string>() + ") is used for K");
                continue;
            }
            sections[key] = j;
        } catch (const CancelledError&) {
            throw;
        } catch (const Error& e) {
            r.warnings.push_back(im.id + ": section analysis failed: " + e.what());
        }
        feedback.setProgress(0.5 * static_cast<double>(i + 1) / static_cast<double>(study.images.size()));
    }
    return sections;
}

}  // namespace

StudyAnalysisResult analyseStudy(const Study& study, const StudyAnalysisOptions& options, Feedback& feedback) {
    StudyAnalysisResult r;
    const json sections = options.analyseImages && !study.images.empty() ? analyseSections(study, r, feedback)
                                                                          : json::object();
    const double start = study.images.empty() || !options.analyseImages ? 0.0 : 0.5;
    const std::size_t n = study.tests.size();
    for (std::size_t i = 0; i < n; ++i) {
        feedback.throwIfCancelled();
        NullFeedback quiet;  // per-curve fits are short; the study reports per test
        r.tests.push_back(analyseOne(study, study.tests[i], options, sections, quiet));
        feedback.setProgress(start + (1.0 - start) * static_cast<double>(i + 1) / static_cast<double>(std::max<std::size_t>(n, 1)));
    }
    for (const auto& t : r.tests)
        if (!t.error.empty()) r.warnings.push_back(t.testId + ": " + t.error);

    auto G = [](const TestAnalysis& t) -> std::optional<double> {
        return t.G_Pa ? std::optional<double>(*t.G_Pa * 1e-6) : std::nullopt;
    };
    auto peakTorque = [](const TestAnalysis& t) -> std::optional<double> {
        return t.torsion ? std::optional<double>(t.torsion->peakTorque_Nm() * 1e3) : std::nullopt;
    };
    auto slope = [](const TestAnalysis& t) -> std::optional<double> {
        return t.torsion ? std::optional<double>(t.torsion->slope_Nm_per_rad() * 1e3) : std::nullopt;
    };
    auto peakForce = [](const TestAnalysis& t) -> std::optional<double> {
        return t.force ? std::optional<double>(t.force->peakForce_N()) : std::nullopt;
    };
    auto stiffness = [](const TestAnalysis& t) -> std::optional<double> {
        return t.force ? std::optional<double>(t.force->stiffness_N_per_m() * 1e-3) : std::nullopt;
    };
    addGroups(r, "G_MPa", TestKind::Torsion, true, G);
    addGroups(r, "peak_torque_Nmm", TestKind::Torsion, true, peakTorque);
    addGroups(r, "slope_Nmm_per_rad", TestKind::Torsion, true, slope);
    for (TestKind k : allTestKinds()) {
        if (traitsOf(k).angular) continue;
        addGroups(r, "peak_force_N", k, false, peakForce);
        addGroups(r, "stiffness_N_per_mm", k, false, stiffness);
    }
    addAnova(r, "G_MPa", TestKind::Torsion, G);
    addAnova(r, "peak_torque_Nmm", TestKind::Torsion, peakTorque);
    r.sections = sections;
    return r;
}

json StudyAnalysisResult::toJson() const { return analysisToJson(*this); }
std::string StudyAnalysisResult::summaryText() const { return analysisSummaryText(*this); }

}  // namespace petiolab::app
