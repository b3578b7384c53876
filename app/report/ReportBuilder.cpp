#include "app/report/ReportBuilder.h"

#include <algorithm>
#include <memory>

#include <qcustomplot.h>

#include "app/report/CalibrationReport.h"
#include "app/report/DiagnosisReport.h"
#include "app/report/CurveFigure.h"
#include "app/report/GroupBoxChart.h"
#include "app/report/GroupChart.h"
#include "app/report/SectionOverlayDrawing.h"
#include "core/Error.h"
#include "core/StudyIO.h"
#include "imaging/ImageLoader.h"
#include "imaging/SectionAnalyzer.h"

namespace petiolab::app {

namespace {

const TestRecord* findTest(const Study& study, const std::string& id) {
    for (const auto& t : study.tests)
        if (t.id == id) return &t;
    return nullptr;
}

// The section numbers a modulus depends on, one row per analysed image.
ReportTable sectionsTable(const nlohmann::json& sections) {
    static const char* keys[] = {"area_mm2", "J_mm4", "r_eq_mm", "bundle_area_ratio", "centreline_mm",
                                 "wall_thickness_mm", "K_thin_mm4", "K_saint_venant_mm4", "pixel_size_source"};
    ReportTable t;
    t.title = "Section results";
    t.headers = {"image"};
    for (const char* k : keys) t.headers.push_back(k);
    for (const auto& [id, s] : sections.items()) {
        std::vector<std::string> row{id};
        for (const char* k : keys) {
            if (!s.is_object() || !s.contains(k)) row.push_back("–");
            else if (s[k].is_number()) row.push_back(formatNumber(s[k].get<double>()));
            else if (s[k].is_string()) row.push_back(s[k].get<std::string>());
            else row.push_back(s[k].dump());
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

// One figure per study image: the SEM image with the section analysis drawn
// over it by the Images page's own overlay code (SectionOverlayDrawing).
// The analysis keeps only numbers, so the image is analysed again here, with
// the scale the study analysis gives it.
void addSectionOverlays(ReportDocument& doc, const Study& study) {
    if (study.images.empty()) return;
    doc.paragraph("Section images as the Images page draws them: green outline (yellow: holes), magenta bundles, "
                  "centroid (yellow dot) and principal axes (dashed red: major, blue: minor), cyan centre-line, wall "
                  "thickness along it (blue thin → red thick).");
    const imaging::SectionAnalyzer analyzer;
    for (const auto& im : study.images) {
        try {
            const auto path = studyFile(study.folder, im.file, im.id);
            std::optional<imaging::PixelScale> userScale;
            if (im.pixelSize_m) userScale = imaging::PixelScale::fromMicrometres(*im.pixelSize_m * 1e6, "study");
            NullFeedback quiet;
            const auto section = std::make_shared<const imaging::SectionResult>(analyzer.analyzeFile(path, userScale, quiet));
            const QImage picture = renderSectionOverlay(imaging::loadImage(path).grey, *section);
            if (picture.isNull()) continue;
            const int w = 640;
            const int h = std::clamp(static_cast<int>(w * picture.height() / std::max(1, picture.width())) + 40, 200, 900);
            doc.figure(im.id + (im.part.empty() ? "" : " (" + im.part + ")"),
                       [section, picture](QCustomPlot& plot) { drawSectionOverlayFigure(plot, picture, *section); }, w, h);
        } catch (const Error& e) {
            doc.paragraph(im.id + ": no overlay (" + e.message() + ")");
        }
    }
}

}  // namespace

ReportDocument buildReport(const Study& study, const StudyAnalysisResult& analysis) {
    ReportDocument doc;
    doc.title = "PetioLab report: " + (study.title.empty() ? study.folder.filename().string() : study.title);
    doc.paragraph("Study folder: " + study.folder.string() + ". " + std::to_string(study.specimens.size()) +
                  " specimens, " + std::to_string(study.tests.size()) + " tests, " +
                  std::to_string(study.images.size()) + " images. Units: torque N·mm, angle °, force N, "
                  "displacement mm, modulus MPa; G = L b / K with the K named per test.");
    for (const auto& w : analysis.warnings) doc.paragraph("Warning: " + w);

    doc.heading("Section geometry");
    addSectionOverlays(doc, study);
    if (analysis.sections.is_object() && !analysis.sections.empty())
        doc.table(sectionsTable(analysis.sections));
    else
        doc.paragraph("No section results: the study has no analysed images, so every modulus used a K from the "
                      "user or the study record (see the K source column).");

    doc.heading("Group statistics");
    {
        // Bars (mean ± SD) beside boxes (quartiles, 1.5 IQR whiskers, every
        // test a point), one pair per quantity and test kind.
        std::vector<std::pair<std::string, std::string>> pairs;
        for (const auto& g : analysis.groups)
            if (std::find(pairs.begin(), pairs.end(), std::make_pair(g.quantity, g.testKind)) == pairs.end())
                pairs.emplace_back(g.quantity, g.testKind);
        const auto shared = std::make_shared<const StudyAnalysisResult>(analysis);
        // Named copies, not a structured binding: Clang 14 (the fuzz and
        // sanitizer builds) cannot capture a binding in a lambda.
        for (const auto& pair : pairs) {
            const std::string q = pair.first, kind = pair.second;
            doc.figure(q + " (" + kind + ") by part, direction and moisture group (mean ± SD)",
                       [shared, q, kind](QCustomPlot& plot) { drawGroupChart(plot, shared->groups, q, kind); });
            doc.figure(q + " (" + kind + ") by part, direction and moisture group (box chart)",
                       [shared, q, kind](QCustomPlot& plot) { drawGroupBoxChart(plot, *shared, q, kind); });
        }
    }
    doc.table(groupsTable(analysis));
    for (const auto& a : analysis.anovas) doc.table(anovaTable(a));

    doc.heading("Moduli and curve features");
    doc.table(testsTable(analysis));

    doc.heading("Curves");
    doc.paragraph("Shaded: the linear window used for the slope (red line: its fit); orange circle: peak; "
                  "dashed line: failure.");
    for (const auto& a : analysis.tests) {
        const TestRecord* t = findTest(study, a.testId);
        if (t == nullptr || t->curve.empty()) continue;
        const Curve curve = t->curve;
        const TestNumbers n = testNumbers(a);
        doc.figure(a.testId, [curve, n](QCustomPlot& plot) { drawCurveFigure(plot, curve, n); }, 640, 420);
    }

    doc.heading("Simulation and calibration");
    const bool hasSim = study.results.is_object() && study.results.contains("simulations");
    const auto calibrationFolder = calibrationFolderOf(study);
    if (!hasSim && !calibrationFolder)
        doc.paragraph("This study holds no simulation or calibration results yet (no calibration/calibration.json: "
                      "run `petiolab calibrate STUDY`), so there are no simulation-vs-test overlays, calibration "
                      "tables or response surfaces to show.");
    if (calibrationFolder) {
        try {
            CalibrationResults cal = loadCalibrationResults(*calibrationFolder);
            attachOverlaysFromCache(cal, study);
            addCalibrationSection(doc, cal);
        } catch (const Error& e) {
            doc.paragraph("The calibration results in " + calibrationFolder->string() +
                          " could not be read: " + e.message());
        }
    }
    try {
        if (const auto diagnosis = loadDiagnosis(study)) addDiagnosisSection(doc, *diagnosis);
    } catch (const Error& e) {
        doc.paragraph("The diagnosis could not be read: " + e.message());
    }
    return doc;
}

}  // namespace petiolab::app
