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
    doc.paragraph("Plackett-Burman screening → steepest path on the relative error → central composite design → "
                  "quadratic response surface and ANOVA → optimum toward the measured target → confirmation and "
                  "validation on held-out tests (DESIGN.md section 1). Results read from " +
                  (r.folder.empty() ? std::string("the run just finished") : r.folder.string()) + ".");
    if (!r.summary.empty()) doc.paragraph(r.summary);
    doc.table(validationTable(r));
    doc.table(confirmationTable(r));
    doc.table(optimumTable(r));
    const auto significant = r.significantFactors();
    for (const auto& id : r.targetIds()) {
        doc.heading("Screening (" + id + ")", 2);
        doc.figure("Pareto chart of the screening effects with Lenth's ME and SME (" + id + ")",
                   [shared, id, significant](QCustomPlot& plot) {
                       drawParetoChart(plot, shared->lenth(id), significant, "Screening effects, " + id);
                   });
        doc.figure("Response surface of " + id + " over the CCD, design points and optimum",
                   [shared, id](QCustomPlot& plot) { drawResponseSurface(plot, *shared, id); }, 640, 480);
        doc.table(lenthTable(r, id));
        doc.table(calibrationAnovaTable(r, "screening", id));
        doc.heading("Central composite design (" + id + ")", 2);
        doc.table(calibrationCoefficientTable(r, "ccd", id));
        doc.table(calibrationAnovaTable(r, "ccd", id));
    }
    doc.table(solutionsTable(r));
    doc.table(steepestPathTable(r));
    if (!r.overlays.empty()) {
        doc.heading("Simulation vs test", 2);
        for (std::size_t i = 0; i < r.overlays.size(); ++i)
            doc.figure(r.overlays[i].test + ": measured and simulated curves",
                       [shared, i](QCustomPlot& plot) { drawOverlayFigure(plot, shared->overlays[i]); });
    } else {
        doc.paragraph("No simulated curves at the optimum were found in the run cache, so no overlays are shown.");
    }
    doc.heading("Designs with their results", 2);
    for (const auto& s : r.stages) doc.table(calibrationStageTable(s, s.name + " runs"));
}

}  // namespace petiolab::app
