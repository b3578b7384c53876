// The calibration/ folder of a study: per stage its designs (CSV) and ANOVAs
// (JSON), the final confirmation, optimum.json (usable by `petiolab simulate
// --params`), validation.csv beside the study's own errors, the measured and
// simulated curves, calibration.json and summary.txt. Each file atomically;
// calibration.json last, so a reader that finds it finds the rest.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "core/AtomicFile.h"
#include "core/CurveCsv.h"

namespace petiolab::app {

namespace {

std::string num(double x) {
    std::ostringstream o;
    if (std::isfinite(x)) o << std::setprecision(10) << x;
    return o.str();
}

}  // namespace

void writeCalibration(const CalibrationWorkflowResult& r, const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    const auto& cal = r.main.result;
    for (std::size_t i = 0; i < cal.stages.size(); ++i) {
        const auto& g = cal.stages[i];
        const std::string n = cal.stageNames[i];
        writeFileAtomically(folder / (n + "_screening.csv"), g.screening.toCsv());
        writeFileAtomically(folder / (n + "_steepest.csv"), g.steepest.toCsv());
        writeFileAtomically(folder / (n + "_ccd.csv"), g.ccd.toCsv());
        writeFileAtomically(folder / (n + "_confirmation.csv"), g.confirmation.toCsv());
        writeFileAtomically(folder / ("anova_" + n + "_screening.json"), g.screening.analysis.dump(2));
        writeFileAtomically(folder / ("anova_" + n + "_ccd.json"), g.ccd.analysis.dump(2));
    }
    writeFileAtomically(folder / "confirmation.csv", cal.confirmation.toCsv());
    const auto& o = cal.optimum;
    writeFileAtomically(folder / "optimum.json",
                        nlohmann::json({{"name", o.name}, {"values", o.values}, {"options", o.options}}).dump(2));
    std::ostringstream v;
    v << "held_out,test,feature,measured,simulated,R_f_percent,R_k,study_R_f_percent\n";
    for (const auto& f : r.folds)
        for (const auto& row : f.prediction.rows) {
            const double se = studyErrorPercent(row.test + "." + row.feature);
            // A held-out feature the simulated curve does not give is left empty.
            v << f.heldOut << ',' << row.test << ',' << row.feature << ',' << num(row.measured) << ','
              << num(row.simulated) << ',' << num(row.relativeErrorPercent) << ',' << (row.rk ? num(*row.rk) : "")
              << ',' << (se >= 0 ? num(se) : "") << '\n';
        }
    writeFileAtomically(folder / "validation.csv", v.str());
    // Curves for overlays: measured (first test of the kind) and simulated at the optimum.
    const auto curves = folder / "curves";
    std::filesystem::create_directories(curves);
    auto writeMeasured = [&](const std::vector<fitting::CalibrationTarget>& ts) {
        for (const auto& t : ts)
            if (t.measuredCurve && !t.measuredCurve->x.empty())
                writeCurveCsv(curves / (t.test + "_measured.csv"), *t.measuredCurve);
    };
    writeMeasured(r.main.targets);
    writeMeasured(r.heldOut);
    for (std::size_t i = 0; i < cal.confirmationRuns.size() && i < cal.confirmationTests.size(); ++i)
        if (!cal.confirmationRuns[i].curve.x.empty())
            writeCurveCsv(curves / (cal.confirmationTests[i] + "_simulated.csv"), cal.confirmationRuns[i].curve);
    // Held-out predictions: the fold's run of each held-out test.
    for (const auto& f : r.folds) {
        std::vector<std::string> tests;
        for (const auto& row : f.prediction.rows)
            if (std::find(tests.begin(), tests.end(), row.test) == tests.end()) tests.push_back(row.test);
        for (std::size_t i = 0; i < tests.size() && i < f.prediction.simulated.size(); ++i)
            if (!f.prediction.simulated[i].curve.x.empty())
                writeCurveCsv(curves / (tests[i] + "_predicted.csv"), f.prediction.simulated[i].curve);
    }
    writeFileAtomically(folder / "summary.txt", r.summary);
    writeFileAtomically(folder / "calibration.json", r.toJson().dump(2));
}

}  // namespace petiolab::app
