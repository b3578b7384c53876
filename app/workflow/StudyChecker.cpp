#include "app/workflow/StudyChecker.h"

#include <set>

#include "core/CurveCsv.h"
#include "core/Error.h"
#include "core/Excerpt.h"
#include "core/SignificantDigits.h"
#include "core/StudyIO.h"
#include "core/TestKindTraits.h"

namespace petiolab::app {

namespace fs = std::filesystem;

int StudyCheckReport::errorCount() const {
    int n = 0;
    for (const auto& p : problems) n += p.severity == StudyProblem::Severity::Error;
    return n;
}

int StudyCheckReport::warningCount() const { return static_cast<int>(problems.size()) - errorCount(); }

StudyCheckReport checkStudy(const fs::path& folder) {
    StudyCheckReport report;
    auto error = [&](std::string where, std::string what) {
        report.problems.push_back({StudyProblem::Severity::Error, std::move(where), std::move(what)});
    };
    auto warn = [&](std::string where, std::string what) {
        report.problems.push_back({StudyProblem::Severity::Warning, std::move(where), std::move(what)});
    };

    Study study;
    try {
        study = loadStudy(folder, /*loadCurves=*/false);
    } catch (const Error& e) {
        error("", e.what());
        return report;
    }
    if (study.specimens.empty()) warn((folder / "study.json").string(), "the study has no specimens");

    std::set<std::string> testedSpecimens;
    int clampedWithoutGrip = 0;
    for (const auto& t : study.tests) {
        if (traitsOf(t.kind).gripped && !t.grip_m) ++clampedWithoutGrip;
        testedSpecimens.insert(t.specimenId);
        const Specimen* sp = study.findSpecimen(t.specimenId);
        if (t.curveFile.empty()) {
            warn(t.id, "no curve file");
        } else {
            try {
                const Curve c = readCurveCsv(studyFile(folder, t.curveFile, t.id + ": curve_file"), t.kind);
                (void)c;
            } catch (const Error& e) {
                error(t.id, e.what());
            }
        }
        if (traitsOf(t.kind).angular && sp != nullptr) {
            if (!sp->length_m) error(t.id, "torsion test of specimen '" + excerpt(sp->id) + "' without length_mm: no modulus can be computed");
            if (sp->direction == TwistDirection::None) warn(t.id, "torsion test without direction (left/right)");
        }
        if (traitsOf(t.kind).spanned && !t.span_m) warn(t.id, "bending test without span_mm");
        if (t.grip_m && sp != nullptr && sp->length_m && 2.0 * *t.grip_m >= *sp->length_m)
            error(t.id, "grip_mm " + significantDigits(*t.grip_m * 1e3) + " at each end leaves no free length on the " +
                            significantDigits(*sp->length_m * 1e3) + " mm specimen '" + excerpt(sp->id) + "'");
        if (!t.rateSi) warn(t.id, "no test speed recorded");
    }
    // One line, not one per test: the convention is a fair default, but the
    // free length sets every simulated slope of a clamped test.
    if (clampedWithoutGrip > 0)
        warn((folder / "study.json").string(),
             std::to_string(clampedWithoutGrip) + " tension/torsion test(s) without grip_mm: the model clamps a seventh of "
             "the length (at most 10 mm) at each end; give the lab's grip length for the free length the lab tested");
    for (const auto& s : study.specimens) {
        if (!testedSpecimens.count(s.id)) warn(s.id, "specimen has no tests");
        if (s.part.empty()) warn(s.id, "specimen has no part (tip/middle/end)");
        if (s.moistureGroup.empty()) warn(s.id, "specimen has no moisture group");
    }
    for (const auto& im : study.images) {
        try {
            const fs::path image = studyFile(folder, im.file, im.id + ": file");
            std::error_code ec;
            if (!fs::exists(image, ec)) error(im.id, "image file not found: " + image.string());
            else if (!fs::is_regular_file(image, ec)) error(im.id, "image is not a regular file: " + image.string());
        } catch (const Error& e) {
            error(im.id, e.what());
        }
        if (!im.specimenId.empty() && !study.findSpecimen(im.specimenId))
            error(im.id, "image refers to unknown specimen '" + excerpt(im.specimenId) + "'");
    }
    return report;
}

}  // namespace petiolab::app
