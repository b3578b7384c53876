#include "app/workflow/calibration/CalibrationWorkflow.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "app/workflow/StudyAnalysis.h"
#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"
#include "fitting/calibration/LabFeatureSimulator.h"

namespace petiolab::app {

namespace {

using nlohmann::json;
using fitting::CalibrationTarget;

// The measured side of a target, under the names the simulated side gets
// (fitting::labFeatureValues for both); G_MPa is the study analysis's, with
// the K it chose for the specimen.
std::optional<double> featureOf(const TestAnalysis& t, const std::string& feature) {
    if (feature == "G_MPa") return t.G_Pa ? std::optional<double>(*t.G_Pa * 1e-6) : std::nullopt;
    const std::map<std::string, double> values = t.force     ? fitting::labFeatureValues(*t.force)
                                                 : t.torsion ? fitting::labFeatureValues(*t.torsion)
                                                             : std::map<std::string, double>{};
    const auto it = values.find(feature);
    return it == values.end() ? std::nullopt : std::optional<double>(it->second);
}

// Abscissa at the peak of a test (m or rad), for the simulated test's extent.
std::optional<double> peakAbscissa(const TestAnalysis& t) {
    if (t.force) return std::abs(t.force->displacementAtPeak_m());
    if (t.torsion) return std::abs(t.torsion->angleAtPeak_rad());
    return std::nullopt;
}

std::string fmt(double v, int digits = 4) {
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}

}  // namespace

std::pair<double, std::string> modelRadius(const Study& study, const CalibrationWorkflowOptions& options) {
    if (options.radius_m > 0) return {options.radius_m, options.radiusKind};
    // Equal-area circle of the study's own section records (U x t of the
    // thin-wall U, DESIGN.md), averaged over the specimens that have one.
    double area = 0.0;
    int n = 0;
    const auto it = study.results.find("sections");
    if (it != study.results.end() && it->is_object())
        for (const auto& [id, rec] : it->items()) {
            const auto U = rec.find("U_mm"), t = rec.find("t_mm");
            if (U != rec.end() && t != rec.end() && U->is_number() && t->is_number() && U->get<double>() > 0 &&
                t->get<double>() > 0) {
                area += U->get<double>() * t->get<double>() * 1e-6;
                ++n;
            }
        }
    if (n == 0) return {3.5e-3, "default 3.5 mm (the study has no section records with U_mm and t_mm)"};
    const double r = std::sqrt(area / n / std::numbers::pi);
    std::ostringstream os;
    // The radius itself is printed beside these words (summary, radius_mm).
    os << "equal-area circle of the mean U x t over " << n << " section records";
    return {r, os.str()};
}

double studyErrorPercent(const std::string& id) {
    // Zhang et al. (2025), validation errors (DESIGN.md section 1).
    if (id == "tension.peak_force_N") return 4.46;
    if (id == "torsion.peak_torque_Nmm") return 8.8;
    if (id == "bending.peak_force_N") return 0.41;
    if (id == "torsion.G_MPa") return 5.97;
    return -1.0;
}

namespace {

StudyAnalysisResult curveAnalysis(const Study& study, Feedback& feedback) {
    StudyAnalysisOptions ao;
    ao.analyseImages = false;  // calibration needs curve features only
    NullFeedback quiet;
    StudyAnalysisResult analysis = analyseStudy(study, ao, quiet);
    feedback.throwIfCancelled();
    return analysis;
}

}  // namespace

std::vector<CalibrationTarget> measuredTargets(const Study& study, const std::vector<std::string>& specs,
                                               const CalibrationWorkflowOptions& options, Feedback& feedback) {
    if (specs.empty()) return {};
    return measuredTargets(study, curveAnalysis(study, feedback), specs, options);
}

std::vector<CalibrationTarget> measuredTargets(const Study& study, const StudyAnalysisResult& analysis,
                                               const std::vector<std::string>& specs,
                                               const CalibrationWorkflowOptions& options) {
    std::vector<CalibrationTarget> out;
    for (const auto& fullSpec : specs) {
        // "<test>.<feature>" or "<test>.<feature>:<weight>" (joint calibration).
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
        if (dot == std::string::npos) throw Error("target '" + spec + "': expected <test>.<feature>, e.g. bending.peak_force_N");
        CalibrationTarget t;
        t.test = spec.substr(0, dot);
        t.feature = spec.substr(dot + 1);
        t.weight = weight;
        const TestKind kind = parseTestKind(t.test);
        double sum = 0.0;
        int n = 0;
        const TestRecord* first = nullptr;
        for (const auto& ta : analysis.tests) {
            if (ta.kind != kind || !ta.error.empty()) continue;
            const auto v = featureOf(ta, t.feature);
            if (!v) throw Error("target '" + spec + "': the curve analysis has no feature '" + t.feature + "'");
            sum += *v;
            ++n;
            if (!first)
                for (const auto& rec : study.tests)
                    if (rec.id == ta.testId) first = &rec;
        }
        if (n == 0) throw Error("target '" + spec + "': the study has no analysed " + t.test + " test");
        t.measured = sum / n;
        SimulationRequest& q = t.request;
        q.protocol.kind = kind;
        // Run the virtual test past the measured peak (mean abscissa at the
        // peak x overrun) so that a simulated peak near the measured one can
        // show; without breakage the "peak" is the end point.
        double xSum = 0.0;
        int xn = 0;
        for (const auto& ta : analysis.tests)
            if (ta.kind == kind && ta.error.empty())
                if (const auto x = peakAbscissa(ta)) {
                    xSum += *x;
                    ++xn;
                }
        if (xn > 0 && options.extentOverrun > 0) q.protocol.endDisplacement = options.extentOverrun * xSum / xn;
        const auto [radius, radiusKind] = modelRadius(study, options);
        q.specimen.radius_m = radius;
        q.specimen.radiusKind = radiusKind;
        if (first) {
            if (first->rateSi) q.protocol.rateSi = *first->rateSi;
            if (first->span_m) q.protocol.span_m = *first->span_m;
            if (const Specimen* s = study.findSpecimen(first->specimenId)) {
                if (s->length_m) q.specimen.length_m = *s->length_m;
                if (kind == TestKind::Torsion) q.protocol.direction = s->direction;
            }
            if (!first->curve.empty()) t.measuredCurve = first->curve;
        }
        out.push_back(std::move(t));
    }
    return out;
}

CalibrationWorkflowResult runCalibration(const Study& study, Simulator& simulator,
                                         const fitting::SimulatorFactory& factory,
                                         const CalibrationWorkflowOptions& options, Feedback& feedback) {
    CalibrationWorkflowResult r;
    const StudyAnalysisResult analysis = curveAnalysis(study, feedback);  // once for all targets
    r.targets = measuredTargets(study, analysis, options.targets, options);
    CalibrationWorkflowOptions heldOptions = options;
    heldOptions.extentOverrun = options.validationOverrun;
    r.heldOut = measuredTargets(study, analysis, options.holdout, heldOptions);
    fitting::RunPoolOptions po;
    po.jobs = options.jobs;
    po.cacheFolder = study.folder / "calibration" / "cache";
    // Simulated curves are read by the same curve analysis as the measured ones.
    fitting::LabFeatureSimulator analysed(simulator);
    fitting::SimulatorFactory analysedFactory;
    if (factory) analysedFactory = [factory] { return std::make_unique<fitting::LabFeatureSimulator>(factory()); };
    fitting::RunPool pool(analysed, po, analysedFactory);

    fitting::CalibrationParams p;
    p.factors = options.factors;
    p.targets = r.targets;
    p.base = options.base;
    p.preset = options.preset;
    p.replicates = options.replicates;
    p.seed = options.seed;
    p.fitStrengths = options.fitStrengths;
    if (options.fitStrengths) {
        // What only breakage sets: where each calibration test peaks.
        std::vector<std::string> specs;
        for (const auto& t : r.targets) {
            const std::string spec = t.test + (t.request.protocol.kind == TestKind::Torsion ? ".angle_at_peak_deg"
                                                                                            : ".displacement_at_peak_mm");
            if (std::find(specs.begin(), specs.end(), spec) == specs.end()) specs.push_back(spec);
        }
        r.strengthTargets = measuredTargets(study, analysis, specs, options);
        p.strengthTargets = r.strengthTargets;
    }
    const double calEnd = options.crossValidate ? 0.6 : 0.9;
    {
        SubFeedback fb(feedback, 0.0, calEnd);
        r.calibration = fitting::calibrate(pool, p, fb);
    }
    {
        SubFeedback fb(feedback, calEnd, options.crossValidate ? 0.7 : 1.0);
        r.validation = fitting::validate(pool, r.calibration.optimum, r.heldOut, options.preset, options.replicates,
                                         options.seed, fb);
    }
    if (options.crossValidate) {
        SubFeedback fb(feedback, 0.7, 1.0);
        p.targets.insert(p.targets.end(), r.heldOut.begin(), r.heldOut.end());
        r.folds = fitting::crossValidate(pool, p, fb);
    }
    r.runs = pool.stats();

    std::ostringstream s;
    s << "Calibration of " << (study.title.empty() ? study.folder.string() : study.title) << " (preset "
      << options.preset << ", " << options.replicates << " replicate(s))\n";
    s << "Significant factors: ";
    for (std::size_t i = 0; i < r.calibration.significant.size(); ++i)
        s << (i ? ", " : "") << r.calibration.significant[i];
    s << "\nCalibrated parameters:\n";
    for (const auto& f : options.factors) s << "  " << f.name << " = " << fmt(r.calibration.optimum.values.at(f.name)) << "\n";
    s << "Model section: circle of radius " << fmt(r.targets.front().request.specimen.radius_m * 1e3, 3) << " mm, "
      << r.targets.front().request.specimen.radiusKind << "\n";
    if (r.calibration.strengthsFitted)
        s << "No bond broke at the stiffness optimum, so a strength stage fitted S_n and both strengths "
             "to the peak(s) and where they occur ("
          << r.calibration.strength.runs.size() << " runs)\n";
    std::vector<fitting::CalibrationTarget> shown = r.targets;
    if (r.calibration.strengthsFitted) shown.insert(shown.end(), r.strengthTargets.begin(), r.strengthTargets.end());
    s << "Calibration targets (confirmation run):\n";
    for (const auto& t : shown)
        s << "  " << t.id() << ": measured " << fmt(t.measured) << ", simulated "
          << fmt(r.calibration.confirmed.at(t.id())) << ", R_f " << fmt(r.calibration.confirmedErrorPercent.at(t.id()), 3)
          << " %\n";
    s << "Validation on held-out tests:\n";
    for (const auto& v : r.validation.rows) {
        const std::string id = v.test + "." + v.feature;
        const double se = studyErrorPercent(id);
        if (!std::isfinite(v.simulated)) {
            s << "  " << id << ": measured " << fmt(v.measured) << ", simulated n/a (" << v.note << ")";
            s << (se >= 0 ? "  -> WE DO NOT BEAT THE STUDY on this held-out test\n" : "\n");
            continue;
        }
        s << "  " << id << ": measured " << fmt(v.measured) << ", simulated " << fmt(v.simulated) << ", R_f "
          << fmt(v.relativeErrorPercent, 3) << " %";
        if (v.rk) s << ", R_k " << fmt(*v.rk, 3);
        if (se >= 0) {
            s << "  | study: R_f " << se << " %" << (id == "tension.peak_force_N" ? ", R_k 0.97" : "");
            s << (v.relativeErrorPercent <= se ? "  -> we beat the study\n"
                                               : "  -> WE DO NOT BEAT THE STUDY on this held-out test\n");
        } else {
            s << "  | study: no published error\n";
        }
    }
    for (const auto& f : r.folds)
        for (const auto& v : f.prediction.rows)
            s << "Cross-validation, calibrated without " << f.heldOutTest << ": " << v.test << "." << v.feature
              << " R_f " << fmt(v.relativeErrorPercent, 3) << " %\n";
    for (const auto& w : r.calibration.warnings) s << "Warning: " << w << "\n";
    s << "Runs: " << r.runs.requested << " requested, " << r.runs.simulated << " simulated, " << r.runs.cached
      << " from the cache, " << r.runs.corrupted << " corrupted cache entries rerun\n";
    r.summary = s.str();
    return r;
}

json CalibrationWorkflowResult::toJson() const {
    json j = calibration.toJson();
    j["validation"] = validation.toJson();
    for (auto& row : j["validation"]) {
        const double se = studyErrorPercent(row["test"].get<std::string>() + "." + row["feature"].get<std::string>());
        row["study_R_f_percent"] = se >= 0 ? json(se) : json(nullptr);
        row["beats_study"] = se >= 0 ? json(row["R_f_percent"].get<double>() <= se) : json(nullptr);
    }
    j["cross_validation"] = fitting::toJson(folds);
    json targetsJ = json::array();
    for (const auto& t : targets)
        targetsJ.push_back({{"id", t.id()}, {"measured", t.measured}, {"weight", t.weight}, {"stage", "calibration"}});
    if (calibration.strengthsFitted)
        for (const auto& t : strengthTargets)
            targetsJ.push_back({{"id", t.id()}, {"measured", t.measured}, {"weight", t.weight}, {"stage", "strength"}});
    j["targets"] = targetsJ;
    j["runs"] = {{"requested", runs.requested}, {"simulated", runs.simulated}, {"cached", runs.cached},
                 {"corrupted", runs.corrupted}};
    return j;
}

void writeCalibration(const CalibrationWorkflowResult& r, const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    writeFileAtomically(folder / "screening.csv", r.calibration.screening.toCsv());
    writeFileAtomically(folder / "steepest.csv", r.calibration.steepest.toCsv());
    writeFileAtomically(folder / "ccd.csv", r.calibration.ccd.toCsv());
    writeFileAtomically(folder / "confirmation.csv", r.calibration.confirmation.toCsv());
    writeFileAtomically(folder / "anova_screening.json", r.calibration.screening.analysis.dump(2));
    writeFileAtomically(folder / "anova_ccd.json", r.calibration.ccd.analysis.dump(2));
    const auto& o = r.calibration.optimum;
    writeFileAtomically(folder / "optimum.json",
                        json({{"name", o.name}, {"values", o.values}, {"options", o.options}}).dump(2));
    std::ostringstream v;
    v << "test,feature,measured,simulated,R_f_percent,R_k,study_R_f_percent\n";
    for (const auto& row : r.validation.rows) {
        const double se = studyErrorPercent(row.test + "." + row.feature);
        // A held-out feature the simulated curve does not give is left empty.
        auto num = [](double x) {
            std::ostringstream o;
            if (std::isfinite(x)) o << x;
            return o.str();
        };
        v << row.test << ',' << row.feature << ',' << row.measured << ',' << num(row.simulated) << ','
          << num(row.relativeErrorPercent) << ',' << (row.rk ? fmt(*row.rk, 6) : "") << ',' << (se >= 0 ? fmt(se) : "")
          << '\n';
    }
    writeFileAtomically(folder / "validation.csv", v.str());
    if (r.calibration.strengthsFitted) {
        writeFileAtomically(folder / "strength.csv", r.calibration.strength.toCsv());
        writeFileAtomically(folder / "strength_confirmation.csv", r.calibration.strengthConfirmation.toCsv());
        writeFileAtomically(folder / "anova_strength.json", r.calibration.strength.analysis.dump(2));
    }
    // Curves for overlays: measured (first test of the kind) and simulated at the optimum.
    const auto curves = folder / "curves";
    std::filesystem::create_directories(curves);
    auto writeMeasured = [&](const std::vector<fitting::CalibrationTarget>& ts) {
        for (const auto& t : ts)
            if (t.measuredCurve && !t.measuredCurve->x.empty())
                writeCurveCsv(curves / (t.test + "_measured.csv"), *t.measuredCurve);
    };
    writeMeasured(r.targets);
    writeMeasured(r.heldOut);
    const auto& cr = r.calibration.confirmationRuns;
    for (std::size_t i = 0; i < cr.size() && i < r.calibration.confirmationTests.size(); ++i)
        if (!cr[i].curve.x.empty())
            writeCurveCsv(curves / (r.calibration.confirmationTests[i] + "_simulated.csv"), cr[i].curve);
    // validation.simulated holds one run per held-out test, in first-seen order.
    std::vector<std::string> heldTests;
    for (const auto& t : r.heldOut)
        if (std::find(heldTests.begin(), heldTests.end(), t.test) == heldTests.end()) heldTests.push_back(t.test);
    for (std::size_t i = 0; i < heldTests.size() && i < r.validation.simulated.size(); ++i)
        if (!r.validation.simulated[i].curve.x.empty())
            writeCurveCsv(curves / (heldTests[i] + "_simulated.csv"), r.validation.simulated[i].curve);
    writeFileAtomically(folder / "calibration.json", r.toJson().dump(2));
    writeFileAtomically(folder / "summary.txt", r.summary);
}

}  // namespace petiolab::app
