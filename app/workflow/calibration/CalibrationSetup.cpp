#include "app/workflow/calibration/CalibrationSetup.h"

#include <cmath>

#include "core/CommaList.h"
#include "core/Error.h"
#include "sim/ModelParameters.h"
#include "sim/Packing.h"

namespace petiolab::app {

CalibrationWorkflowOptions calibrationOptions(const CalibrationSetup& s) {
    return calibrationOptions(s, sim::loadPreset(s.base));
}

CalibrationWorkflowOptions calibrationOptions(const CalibrationSetup& s, ParameterSet base) {
    CalibrationWorkflowOptions w;
    w.targets = splitList(s.targets);
    w.holdout = splitList(s.holdout);
    if (w.holdout.empty()) w.holdout = {"auto"};
    if (s.ranges == "data" || s.ranges == "study") {
        w.ranges = s.ranges;
        if (!s.factors.empty()) throw Error("--factors picks among the factors of an explicit --ranges name:low:high,...");
    } else {
        w.factors = fitting::parseFactorList(s.ranges);
        if (!s.factors.empty()) {
            std::vector<fitting::CalibrationFactor> chosen;
            for (const auto& name : splitList(s.factors)) {
                bool found = false;
                for (const auto& f : w.factors)
                    if (f.name == name) {
                        chosen.push_back(f);
                        found = true;
                    }
                if (!found) throw Error("--factors: '" + name + "' has no range; give it in --ranges name:low:high");
            }
            w.factors = chosen;
        }
    }
    if (s.replicates < 1) throw Error("--replicates must be at least 1");
    if (s.jobs < 0) throw Error("--jobs must not be negative (0: the machine's cores)");
    w.base = std::move(base);
    for (const auto& f : w.factors)
        if (!w.base.values.count(f.name))
            throw Error("factor '" + f.name + "' is not a parameter of the base set '" + w.base.name + "'");
    if (!s.packing.empty()) {
        sim::parsePackingKind(s.packing);  // a bad name fails here, not in the first run
        w.base.options["packing"] = s.packing;  // part of every run's cache key
    }
    w.preset = s.preset;
    w.replicates = s.replicates;
    w.jobs = s.jobs;
    w.seed = s.seed;
    if (s.radius_mm < 0 || !std::isfinite(s.radius_mm))
        throw Error("--radius-mm must be positive (or 0 for the study's sections)");
    w.radius_m = s.radius_mm * 1e-3;
    w.radiusKind = "as given (--radius-mm)";
    w.identifiability = s.identifiability;
    return w;
}

}  // namespace petiolab::app
