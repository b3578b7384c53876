#pragma once
// A held-out test group's curves (issue 13 section 6): the lab's (the group's
// first test), the calibrated model's and the model refitted with the effect
// without that group's tests, in lab units, from one entry of
// diagnosis.json's "held_out_curves". Drawn by the Diagnosis page and the
// report.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

class QCustomPlot;
class QCPGraph;

namespace petiolab::app {

struct HeldOutCurveItems {
    QCPGraph* measured = nullptr;
    QCPGraph* baseline = nullptr;
    QCPGraph* withEffect = nullptr;
};

// "tension whole II 3 mm/min (held out: moisture group II)".
std::string heldOutCurveLabel(const nlohmann::json& entry);

// An entry without curves (or not an object) draws an empty, titled plot.
HeldOutCurveItems drawHeldOutCurves(QCustomPlot& plot, const nlohmann::json& entry);

}  // namespace petiolab::app
