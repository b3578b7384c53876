#include "app/report/CalibrationReport.h"

#include <memory>

#include <qcustomplot.h>

#include "app/report/CalibrationTables.h"
#include "app/report/OverlayFigure.h"
#include "app/report/ParetoChart.h"
#include "app/report/ResponseSurfaceFigure.h"

namespace petiolab::app {

void addCalibrationSection(ReportDocument& doc, const CalibrationResults& r) {
    // Figures draw later (at layout time); they share one copy of the results.
    const auto shared = std::make_shared<const CalibrationResults>(r);
    doc.heading("Calibration", 1);
    doc.paragraph("Start and ranges from the study's own moduli and strengths (the packing's effective-property map "
                  "inverted through beam and shaft theory) → per stage (stiffness on the slopes, then strength on "
                  "every target): two-level screening → steepest path on the relative error, past the range while it "
                  "improves → central composite design → quadratic response surface and ANOVA → optimum → "
                  "confirmation; identifiability of every parameter and the curve-shape gate at the optimum; "
                  "validation on tests held out of a calibration (DESIGN.md sections 1 and 4). Results read from " +
                  (r.folder.empty() ? std::string("the run just finished") : r.folder.string()) + ".");
    if (!r.summary.empty()) doc.paragraph(r.summary);
    doc.table(validationTable(r));
    doc.table(confirmationTable(r));
    doc.table(curveShapeTable(r));
    doc.table(optimumTable(r));
    doc.table(identifiabilityTable(r));
    doc.table(startTable(r));
    for (const auto& stage : r.stageNames()) {
        const auto significant = r.significantFactors(stage);
        doc.heading("Stage " + stage, 2);
        for (const auto& id : r.targetIds(stage)) {
            doc.heading("Screening (" + stage + " stage, " + id + ")", 3);
            doc.figure("Pareto chart of the screening effects with Lenth's ME and SME (" + id + ")",
                       [shared, stage, id, significant](QCustomPlot& plot) {
                           drawParetoChart(plot, shared->lenth(stage, id), significant, "Screening effects, " + id);
                       });
            doc.figure("Response surface of " + id + " over the " + stage + " CCD, design points and optimum",
                       [shared, stage, id](QCustomPlot& plot) { drawResponseSurface(plot, *shared, stage, id); }, 640,
                       480);
            doc.table(lenthTable(r, stage, id));
            doc.table(calibrationAnovaTable(r, stage, "screening", id));
            doc.table(calibrationCoefficientTable(r, stage, "ccd", id));
            doc.table(calibrationAnovaTable(r, stage, "ccd", id));
        }
        doc.table(solutionsTable(r, stage));
        doc.table(steepestPathTable(r, stage));
    }
    if (!r.overlays.empty()) {
        doc.heading("Simulation vs test", 2);
        for (std::size_t i = 0; i < r.overlays.size(); ++i)
            doc.figure(r.overlays[i].test + " (" + r.overlays[i].role + "): measured and simulated curves",
                       [shared, i](QCustomPlot& plot) { drawOverlayFigure(plot, shared->overlays[i]); });
    } else {
        doc.paragraph("No simulated curves at the optimum were found (calibration/curves/ or the run cache), so no "
                      "overlays are shown.");
    }
    doc.heading("Designs with their results", 2);
    for (const auto& s : r.stages) doc.table(calibrationStageTable(s, s.name + " runs"));
}

}  // namespace petiolab::app
