// The plain summary and the calibration.json of a finished calibration: each
// stage's design, responses and decisions, the start and where it came from,
// the identifiability and shape verdicts, and the validation beside the
// study's own errors.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/workflow/calibration/CalibrationWorkflow.h"

#include "core/SignificantDigits.h"
#include "core/TestKindTraits.h"
#include "sim/VirtualTest.h"

namespace petiolab::app {

namespace {

using nlohmann::json;

std::string fmt(double v, int digits = 4) { return significantDigits(v, digits); }

const fitting::ParameterIdentifiability* identOf(const CalibrationWorkflowResult& r, const std::string& name) {
    if (!r.identifiability) return nullptr;
    for (const auto& q : r.identifiability->parameters)
        if (q.name == name) return &q;
    return nullptr;
}

json targetJson(const fitting::CalibrationTarget& t, const std::string& role) {
    json j = {{"id", t.id()},
              {"measured", t.measured},
              {"weight", t.weight},
              {"relative_standard_error", t.relativeStandardError},
              {"replicates", t.replicates},
              {"role", role},
              {"model_radius_mm", t.request.specimen.radius_m * 1e3},
              {"radius_kind", t.request.specimen.radiusKind}};
    const double end = t.request.protocol.endDisplacement;
    if (traitsOf(t.request.protocol.kind).angular) j["extent_deg"] = end * 180.0 / 3.141592653589793;
    else j["extent_mm"] = end * 1e3;
    // The factor a run may go on by while its curve still peaks at its end.
    j["extend_until_peak_factor"] = t.request.protocol.extendUntilPeak;
    return j;
}

json rowJson(const fitting::ValidationRow& v) {
    const std::string id = v.test + "." + v.feature;
    const double se = studyErrorPercent(id);
    json o = {{"test", v.test}, {"feature", v.feature}, {"measured", v.measured}};
    o["simulated"] = std::isfinite(v.simulated) ? json(v.simulated) : json(nullptr);
    o["R_f_percent"] = std::isfinite(v.relativeErrorPercent) ? json(v.relativeErrorPercent) : json(nullptr);
    o["R_k"] = v.rk ? json(*v.rk) : json(nullptr);
    o["study_R_f_percent"] = se >= 0 ? json(se) : json(nullptr);
    o["beats_study"] = se >= 0 && std::isfinite(v.relativeErrorPercent) ? json(v.relativeErrorPercent <= se) : json(nullptr);
    if (!v.note.empty()) o["note"] = v.note;
    return o;
}

}  // namespace

std::string calibrationSummary(const Study& study, const CalibrationWorkflowOptions& o, const CalibrationWorkflowResult& r) {
    const auto& cal = r.main.result;
    std::ostringstream s;
    s << "Calibration of " << (study.title.empty() ? study.folder.string() : study.title) << " (preset " << o.preset
      << ", " << o.replicates << " replicate(s)); spheres of " << fmt(r.particleDiameter_m * 1e3, 3)
      << " mm for every specimen of the study\n";
    s << "Model sections:\n";
    for (const auto& [kind, sec] : r.sections) {
        s << "  " << kind << ": circle of radius " << fmt(sec.radius_m * 1e3, 3) << " mm, " << sec.source;
        // Tension and torsion: what the clamps hold sets the free length.
        for (const auto& t : r.main.targets) {
            if (t.test != kind || !traitsOf(t.request.protocol.kind).gripped) continue;
            const double clamp = sim::VirtualTestOptions::clampLengthFor(t.request.specimen.length_m, t.request.protocol.grip_m);
            s << "; clamped " << fmt(clamp * 1e3, 3) << " mm at each end"
              << (t.request.protocol.grip_m > 0 ? " (the study's grip_mm)" : " (no grip_mm in the study: a seventh of the length, at most 10 mm)");
            break;
        }
        s << "\n";
    }
    const auto& m = r.map;
    s << "The packing as a continuum (effective-property map, " << m.runs << " runs of a unit specimen):\n"
      << "  E = " << fmt(m.e1, 3) << " S_n d, G = " << fmt(m.g1, 3) << " S_n d at S_t/S_n = " << fmt(m.alpha1, 3)
      << "; contact modulus " << fmt(m.kappa, 3) << " x E makes bending agree with tension\n"
      << "  bending-to-tensile strength ratio of the packing " << fmt(m.bendingToTensileStrength(), 3)
      << " (a continuum's is 1)\n";
    for (const auto& n : m.notes) s << "  note: " << n << "\n";
    const auto& st = r.main.start;
    if (st.youngs_Pa > 0) {
        s << "Start from the data: E " << fmt(st.youngs_Pa * 1e-6, 3) << " MPa (" << st.sources.at("E") << "), G "
          << fmt(st.shear_Pa * 1e-6, 3) << " MPa (" << st.sources.at("G") << ")";
        if (st.sources.count("sigma")) s << ", strengths from " << st.sources.at("sigma");
        if (st.sources.count("tau")) s << " / " << st.sources.at("tau");
        s << "; ranges x/÷ " << o.stiffnessRangeFactor << " (stiffness), " << o.strengthRangeFactor << " (strength)\n";
    } else if (st.sources.count("ranges")) {
        s << "Ranges: " << st.sources.at("ranges") << "\n";
    }
    for (const auto& n : st.notes) s << "  note: " << n << "\n";
    for (std::size_t i = 0; i < cal.stages.size(); ++i) {
        const auto& g = cal.stages[i];
        s << "Stage " << cal.stageNames[i] << ": screening " << g.screening.runs.size() << " runs, significant ";
        for (std::size_t k = 0; k < g.significant.size(); ++k) s << (k ? ", " : "") << g.significant[k];
        const int best = g.steepest.analysis.value("best_step", 0);
        s << "; steepest path best at step " << best << " of " << g.steepest.runs.size()
          << (g.steepest.analysis.value("best_step_outside_screening_range", false) ? " (outside the screening range)" : "")
          << "; CCD " << g.ccd.runs.size() << " runs; combined error at its confirmation "
          << fmt(g.confirmedCombinedErrorPercent, 3) << " %\n";
    }
    for (const auto& k : cal.skipped) s << "Stage skipped: " << k << "\n";
    s << "Calibrated parameters:\n";
    for (const auto* group : {&st.stiffnessFactors, &st.strengthFactors})
        for (const auto& f : *group) {
            s << "  " << f.name << " = " << fmt(cal.optimum.get(f.name));
            if (const auto* q = identOf(r, f.name)) {
                s << "  95 % [" << fmt(q->ciLow, 3) << ", " << fmt(q->ciHigh, 3) << "]";
                if (!q->determined) s << "  NOT DETERMINED";
            }
            s << "\n";
        }
    s << "Calibration targets (confirmation run at the optimum):\n";
    for (const auto& t : r.main.targets) {
        const double v = cal.confirmed.count(t.id()) ? cal.confirmed.at(t.id()) : NAN;
        s << "  " << t.id() << ": measured " << fmt(t.measured) << " (±" << fmt(100.0 * t.relativeStandardError, 2)
          << " %, n " << t.replicates << ", weight " << fmt(t.weight, 3) << "), simulated "
          << (std::isfinite(v) ? fmt(v) : std::string("n/a")) << ", R_f "
          << (std::isfinite(v) ? fmt(cal.confirmedErrorPercent.at(t.id()), 3) + " %" : std::string("n/a")) << "\n";
    }
    s << "Curve shape (median over the lab's curves; pass: R_k >= " << o.shapeGate.minCorrelation << ", distance <= "
      << 100.0 * o.shapeGate.maxDistance << " % of the peak):\n";
    for (std::size_t i = 0; i < r.shapes.size(); ++i)
        s << "  " << r.shapeTests[i] << ": R_k " << fmt(r.shapes[i].rk, 3) << ", distance "
          << fmt(100.0 * r.shapes[i].distance, 3) << " %  "
          << (r.shapes[i].pass ? "PASS" : "FAIL: " + r.shapes[i].reason + " (the features may match; the curve does not)")
          << "\n";
    if (r.identifiability) {
        const auto& id = *r.identifiability;
        s << "Identifiability at the optimum: rank " << id.rank << " of " << id.singularValues.size()
          << ", condition number " << fmt(id.conditionNumber, 3) << "\n";
        for (const auto& q : id.parameters)
            if (!q.note.empty()) s << "  " << q.note << "\n";
    }
    s << "Validation, " << r.validationKind << ":\n";
    for (const auto& f : r.folds) {
        for (const auto& v : f.prediction.rows) {
            const std::string id = v.test + "." + v.feature;
            const double se = studyErrorPercent(id);
            s << "  " << id << ": measured " << fmt(v.measured) << ", predicted ";
            if (!std::isfinite(v.simulated)) {
                s << "n/a (" << v.note << ")\n";
                continue;
            }
            s << fmt(v.simulated) << ", R_f " << fmt(v.relativeErrorPercent, 3) << " %";
            if (v.rk) s << ", R_k " << fmt(*v.rk, 3);
            if (se >= 0)
                s << "  | study: R_f " << se << " %"
                  << (v.relativeErrorPercent <= se ? "  -> we beat the study" : "  -> WE DO NOT BEAT THE STUDY");
            s << "\n";
        }
        for (const auto& u : f.undetermined) s << "    without " << f.heldOut << ": " << u << "\n";
    }
    for (const auto& w : r.warnings) s << "Warning: " << w << "\n";
    for (const auto& w : cal.warnings) s << "Warning: " << w << "\n";
    s << "Runs: " << r.runs.requested << " requested, " << r.runs.simulated << " simulated, " << r.runs.cached
      << " from the cache, " << r.runs.identical << " identical to another, " << r.runs.corrupted
      << " corrupted cache entries rerun; " << fmt(r.wall_s, 3) << " s\n";
    return s.str();
}

nlohmann::json CalibrationWorkflowResult::toJson() const {
    json j = main.result.toJson();
    j["particle_diameter_mm"] = particleDiameter_m * 1e3;
    for (const auto& [kind, s] : sections)
        j["sections"][kind] = {{"radius_mm", s.radius_m * 1e3}, {"source", s.source}, {"default", s.isDefault}};
    j["effective_property_map"] = map.toJson();
    j["start"] = main.start.toJson();
    json targetsJ = json::array();
    for (const auto& t : main.targets) targetsJ.push_back(targetJson(t, fitting::isElasticFeature(t.feature) ? "stiffness" : "strength"));
    j["targets"] = targetsJ;
    if (identifiability) j["identifiability"] = identifiability->toJson();
    json shapesJ = json::array();
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        json s = shapes[i].toJson();
        s["test"] = shapeTests[i];
        shapesJ.push_back(s);
    }
    j["curve_shape"] = shapesJ;
    json rows = json::array(), foldsJ = json::array();
    for (const auto& f : folds) {
        json fr = json::array();
        for (const auto& v : f.prediction.rows) {
            rows.push_back(rowJson(v));
            rows.back()["held_out"] = f.heldOut;
            fr.push_back(rowJson(v));
        }
        foldsJ.push_back({{"held_out", f.heldOut},
                          {"calibrated_on", f.calibratedOn},
                          {"optimum", f.optimum.values},
                          {"prediction", fr},
                          {"undetermined", f.undetermined}});
    }
    j["validation"] = rows;
    j["validation_kind"] = validationKind;
    j["folds"] = foldsJ;
    json held = json::array();
    for (const auto& t : heldOut) held.push_back(targetJson(t, "held out"));
    j["held_out_targets"] = held;
    j["workflow_warnings"] = warnings;
    j["runs"] = {{"requested", runs.requested}, {"simulated", runs.simulated}, {"cached", runs.cached},
                 {"identical", runs.identical}, {"corrupted", runs.corrupted}};
    j["wall_time_s"] = wall_s;
    return j;
}

}  // namespace petiolab::app
