#include "app/workflow/calibration/CalibrationWorkflow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "core/Error.h"
#include "core/TestKindTraits.h"
#include "fitting/calibration/LabFeaturePool.h"
#include "sim/DemModel.h"

namespace petiolab::app {

namespace {

using fitting::CalibrationFactor;
using fitting::CalibrationTarget;

std::vector<std::string> kindsOf(const std::vector<CalibrationTarget>& targets) {
    std::vector<std::string> kinds;
    for (const auto& t : targets)
        if (std::find(kinds.begin(), kinds.end(), t.test) == kinds.end()) kinds.push_back(t.test);
    return kinds;
}

bool isKind(const std::string& s) {
    try {
        parseTestKind(s);
        return true;
    } catch (const Error&) {
        return false;
    }
}

// The default specs of one kind (slope, peak, peak position) among `specs`.
std::vector<std::string> specsOfKind(const std::vector<std::string>& specs, const std::string& kind) {
    std::vector<std::string> out;
    for (const auto& s : specs)
        if (s.rfind(kind + ".", 0) == 0) out.push_back(s);
    return out;
}

// "part=end" -> a test filter (and its negation).
std::function<bool(const TestAnalysis&)> groupFilter(const std::string& spec, bool inGroup) {
    const auto eq = spec.find('=');
    const std::string field = spec.substr(0, eq), value = spec.substr(eq + 1);
    if (field != "part" && field != "moisture_group" && field != "direction")
        throw Error("--holdout '" + spec + "': a group is part=..., moisture_group=... or direction=...");
    return [field, value, inGroup](const TestAnalysis& t) {
        const std::string& v = field == "part" ? t.part : field == "moisture_group" ? t.moistureGroup : t.direction;
        return (v == value) == inGroup;
    };
}

bool isStrengthFactor(const std::string& name, const fitting::BondParameterNames& n) {
    return name == n.normalStrength || name == n.shearStrength;
}

// Everything one calibration needs that does not change between its folds.
struct Context {
    const Study& study;
    const StudyAnalysisResult& analysis;
    const CalibrationWorkflowOptions& options;
    fitting::RunPool& pool;
    fitting::BondParameterNames names;
    ParameterSet base;  // with the study's particle size
    double particleDiameter_m = 0.0;
    const fitting::EffectivePropertyMap* map = nullptr;
    std::vector<ParameterSpec> specs;  // the simulator's parameters
};

fitting::CalibrationParams engineParams(const CalibrationWorkflowOptions& o) {
    fitting::CalibrationParams p;
    p.preset = o.preset;
    p.replicates = o.replicates;
    p.seed = o.seed;
    return p;
}

CalibrationRun calibrateTargets(const Context& c, const std::vector<CalibrationTarget>& targets, Feedback& feedback) {
    CalibrationRun run;
    run.targets = targets;
    fitting::StagedCalibrationParams sp;
    sp.engine = engineParams(c.options);
    sp.targets = targets;
    sp.normalStrength = c.names.normalStrength;
    sp.shearStrength = c.names.shearStrength;
    std::vector<CalibrationFactor> explicitFactors = c.options.factors;
    if (explicitFactors.empty() && c.options.ranges == "study") explicitFactors = fitting::studyBondFactors(c.specs);
    else if (explicitFactors.empty() && c.options.ranges != "data")
        throw Error("--ranges '" + c.options.ranges + "': expected data, study or name:low:high,...");
    if (explicitFactors.empty()) {
        fitting::CalibrationStartParams p;
        p.names = c.names;
        p.base = c.base;
        p.particleDiameter_m = c.particleDiameter_m;
        p.tests = measuredMechanics(targets);
        p.stiffnessRangeFactor = c.options.stiffnessRangeFactor;
        p.strengthRangeFactor = c.options.strengthRangeFactor;
        run.start = fitting::startFromData(*c.map, p);
        sp.stiffnessFactors = run.start.stiffnessFactors;
        sp.strengthFactors = run.start.strengthFactors;
    } else {
        run.start.start = c.base;
        for (const auto& f : explicitFactors) {
            if (!c.base.values.count(f.name))
                throw Error("factor '" + f.name + "' is not a parameter of the base set '" + c.base.name + "'");
            run.start.start.values[f.name] = f.mid();
            (isStrengthFactor(f.name, c.names) ? sp.strengthFactors : sp.stiffnessFactors).push_back(f);
        }
        run.start.stiffnessFactors = sp.stiffnessFactors;
        run.start.strengthFactors = sp.strengthFactors;
        run.start.sources["ranges"] = c.options.ranges == "study" && c.options.factors.empty()
                                          ? "the study's Table 3 (--ranges study)"
                                          : "given (--ranges)";
    }
    sp.start = run.start.start;
    run.result = fitting::calibrateStaged(c.pool, sp, feedback);
    return run;
}

// The rows of `S` (targets then candidates of the main identifiability run)
// whose ids are among `ids`, in that order.
Eigen::MatrixXd rowsFor(const fitting::IdentifiabilityReport& r, const std::vector<std::string>& ids) {
    Eigen::MatrixXd out(static_cast<int>(ids.size()), r.sensitivity.cols());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        int k = -1;
        for (std::size_t j = 0; j < r.rows.size(); ++j)
            if (r.rows[j] == ids[i] || r.rows[j] == ids[i] + " (candidate)") k = static_cast<int>(j);
        out.row(static_cast<int>(i)) = k >= 0 ? Eigen::RowVectorXd(r.sensitivity.row(k))
                                              : Eigen::RowVectorXd::Zero(r.sensitivity.cols());
    }
    return out;
}

// The curves and the section images (the model's geometry comes from them).
StudyAnalysisResult analyseForCalibration(const Study& study, Feedback& feedback, CalibrationWorkflowResult& r) {
    StudyAnalysisOptions ao;
    ao.analyseImages = !study.images.empty();
    NullFeedback quiet;
    const StudyAnalysisResult analysis = analyseStudy(study, ao, quiet);
    feedback.throwIfCancelled();
    for (const auto& w : analysis.warnings)
        if (w.find("section analysis failed") != std::string::npos || w.find("no scale") != std::string::npos)
            r.warnings.push_back(w);
    return analysis;
}

// What is calibrated on and what is held out, as --targets and --holdout say.
struct TargetPlan {
    TargetOptions to;  // the calibrated tests'
    TargetOptions vo;  // the held-out tests'
    std::vector<std::string> specs, heldSpecs;
    std::string group;  // a held-out group "<field>=<value>", or empty
    bool loko = false;  // leave one test kind out
    std::vector<CalibrationTarget> targets;
};

TargetPlan planTargets(const Study& study, const StudyAnalysisResult& analysis,
                       const CalibrationWorkflowOptions& options, CalibrationWorkflowResult& r) {
    // What is calibrated on and what is held out.
    TargetOptions to;
    to.radius_m = options.radius_m;
    to.radiusKind = options.radiusKind;
    to.extentMargin = options.extentMargin;
    TargetOptions vo = to;
    vo.extentMargin = options.validationMargin;
    const std::vector<std::string> allSpecs = options.targets.empty() ? defaultTargetSpecs(analysis, to) : options.targets;
    std::vector<std::string> specs = allSpecs, heldSpecs;
    std::string group;
    bool loko = false;
    for (const auto& h : options.holdout) {
        if (h == "auto") loko = true;
        else if (h == "none") continue;
        else if (h.find('=') != std::string::npos) group = h;
        else if (isKind(h)) {
            auto of = specsOfKind(allSpecs, h);
            if (of.empty()) of = defaultTargetSpecs(analysis, to), of = specsOfKind(of, h);
            if (of.empty()) throw Error("--holdout " + h + ": the study has no analysed " + h + " test");
            heldSpecs.insert(heldSpecs.end(), of.begin(), of.end());
        } else {
            heldSpecs.push_back(h);  // <kind>.<feature>
        }
    }
    for (const auto& h : heldSpecs) {
        const std::string kind = h.substr(0, h.find('.'));
        specs.erase(std::remove_if(specs.begin(), specs.end(), [&](const std::string& s) {
                        return s.rfind(kind + ".", 0) == 0;
                    }), specs.end());
    }
    if (!group.empty()) {
        to.include = groupFilter(group, false);
        vo.include = groupFilter(group, true);
    }
    if (specs.empty()) throw Error("calibration: nothing is left to calibrate on once the held-out tests are removed");
    std::vector<CalibrationTarget> targets = measuredTargets(study, analysis, specs, to);
    if (!group.empty()) r.heldOut = measuredTargets(study, analysis, specs, vo);
    else if (!heldSpecs.empty()) r.heldOut = measuredTargets(study, analysis, heldSpecs, vo);
    for (const auto& t : targets) r.sections.emplace(t.test, ModelSection{t.request.specimen.radius_m, t.request.specimen.radiusKind,
                                                                          t.request.specimen.radiusKind.rfind("DEFAULT", 0) == 0});
    for (const auto& [kind, s] : r.sections)
        if (s.isDefault) r.warnings.push_back(kind + ": model section " + s.source);
    return TargetPlan{std::move(to),    std::move(vo), std::move(specs), std::move(heldSpecs),
                      std::move(group), loko,          std::move(targets)};
}

// The mean model section radius over the calibrated test kinds.
double meanSectionRadius(const CalibrationWorkflowResult& r) {
    double rSum = 0;
    for (const auto& [kind, s] : r.sections) rSum += s.radius_m;
    return rSum / static_cast<double>(r.sections.size());
}

// The given particle size, or the preset's for the mean section `rRef`.
void setParticleDiameter(Context& c, double rRef, const CalibrationWorkflowOptions& options,
                         CalibrationWorkflowResult& r) {
    const double given = c.base.values.count(c.names.particleDiameter) ? c.base.get(c.names.particleDiameter) : 0.0;
    SpecimenGeometry ref;
    ref.radius_m = rRef;
    c.particleDiameter_m = given > 0 ? given : sim::particleDiameter(sim::resolutionPreset(options.preset), ref);
    c.base.values[c.names.particleDiameter] = c.particleDiameter_m;
    r.particleDiameter_m = c.particleDiameter_m;
}

// The effective-property map the data-driven start reads (first 5 % of the progress).
void measurePropertyMap(Context& c, const std::vector<CalibrationTarget>& targets, double rRef,
                        const CalibrationWorkflowOptions& options, Feedback& feedback, CalibrationWorkflowResult& r) {
    SubFeedback fb(feedback, 0.0, 0.05);
    fitting::EffectivePropertyMapParams mp;
    mp.base = c.base;
    mp.preset = options.preset;
    mp.particleDiameter_m = c.particleDiameter_m;
    mp.unitRadius_m = rRef;
    // The surface strain at the end of the lab's linear bending range.
    for (const auto& t : targets)
        if (traitsOf(t.request.protocol.kind).spanned && t.linearEnd > 0 && t.request.protocol.span_m > 0)
            mp.bendingStrain = 12.0 * t.request.specimen.radius_m * t.linearEnd / std::pow(t.request.protocol.span_m, 2);
    r.map = fitting::measureEffectiveProperties(c.pool, c.names, mp, fb);
    c.map = &r.map;
}

// Identifiability at the optimum; candidates: the kinds the targets lack.
// Progress from `at` over 0.1 * `share`.
void assessIdentifiability(const Context& c, const TargetPlan& plan, double at, double share, Feedback& feedback,
                           CalibrationWorkflowResult& r) {
    fitting::IdentifiabilityParams ip;
    for (const auto* group : {&r.main.start.stiffnessFactors, &r.main.start.strengthFactors})
        for (const auto& f : *group) ip.parameters.push_back(f.name);
    if (std::find(ip.parameters.begin(), ip.parameters.end(), c.names.radiusScale) == ip.parameters.end())
        ip.held.push_back(c.names.radiusScale);
    ip.targets = r.main.targets;
    const auto kinds = kindsOf(plan.targets);
    for (TestKind k : calibratedKinds()) {
        if (std::find(kinds.begin(), kinds.end(), toString(k)) != kinds.end()) continue;
        ip.candidates.push_back(candidateTarget(c.study, c.analysis, k, slopeFeature(k), plan.to));
        ip.candidates.push_back(candidateTarget(c.study, c.analysis, k, peakFeature(k), plan.to));
    }
    // Held-out kinds are candidates too, at their own geometry.
    for (const auto& h : r.heldOut) {
        CalibrationTarget cnd = h;
        if (std::find(kinds.begin(), kinds.end(), h.test) == kinds.end()) ip.candidates.push_back(cnd);
    }
    ip.preset = c.options.preset;
    ip.seed = c.options.seed;
    SubFeedback fb(feedback, at, at + 0.1 * share);
    r.identifiability = fitting::identifiability(c.pool, r.main.result.optimum, ip, fb);
}

// The shape of every calibrated test's curve against the lab's.
void checkCurveShapes(const std::vector<CalibrationTarget>& targets, const CalibrationWorkflowOptions& options,
                      CalibrationWorkflowResult& r) {
    for (std::size_t i = 0; i < r.main.result.confirmationTests.size() && i < r.main.result.confirmationRuns.size(); ++i) {
        const std::string& test = r.main.result.confirmationTests[i];
        std::vector<Curve> measured;
        for (const auto& t : targets)
            if (t.test == test && measured.empty()) measured = t.measuredCurves;
        r.shapeTests.push_back(test);
        r.shapes.push_back(fitting::checkCurveShape(measured, r.main.result.confirmationRuns[i].curve, options.shapeGate));
    }
}

// What a leave-one-kind-out fold's targets leave open, from the sensitivities
// at the main optimum.
std::vector<std::string> foldUndetermined(const fitting::IdentifiabilityReport& report,
                                          const std::vector<CalibrationTarget>& rest,
                                          const std::vector<CalibrationTarget>& held,
                                          const ParameterSet& optimum) {
    std::vector<std::string> restIds, heldIds;
    for (const auto& t : rest) restIds.push_back(t.id());
    for (const auto& t : held) heldIds.push_back(t.id());
    fitting::IdentifiabilityParams ip;
    for (const auto& q : report.parameters)
        if (q.calibrated) ip.parameters.push_back(q.name);
    Eigen::MatrixXd S(static_cast<int>(restIds.size() + heldIds.size()),
                      static_cast<int>(ip.parameters.size()));
    const Eigen::MatrixXd all = rowsFor(report, restIds);
    const Eigen::MatrixXd cand = rowsFor(report, heldIds);
    S.topRows(all.rows()) = all.leftCols(S.cols());
    S.bottomRows(cand.rows()) = cand.leftCols(S.cols());
    return fitting::analyseSensitivity(S, rest, held, optimum, ip).undetermined();
}

// Validation by leaving each test kind out in turn: calibrated on the others,
// the left-out kind predicted. Fold f's progress from `at` + f * 0.7 * `share`.
void validateLeavingKindsOut(const Context& c, const TargetPlan& plan, double at, double share, Feedback& feedback,
                             CalibrationWorkflowResult& r) {
    r.validationKind = "leave one test kind out: calibrated on the others, each predicted";
    int f = 0;
    for (const auto& kind : kindsOf(plan.targets)) {
        feedback.throwIfCancelled();
        SubFeedback fb(feedback, at + f * 0.7 * share, at + (f + 1) * 0.7 * share);
        ++f;
        std::vector<CalibrationTarget> rest;
        for (const auto& t : plan.targets)
            if (t.test != kind) rest.push_back(t);
        const auto held = measuredTargets(c.study, c.analysis, specsOfKind(plan.specs, kind), plan.vo);
        feedback.message("validation: calibrate without " + kind);
        ValidationFold fold;
        fold.heldOut = kind;
        for (const auto& t : rest) fold.calibratedOn.push_back(t.id());
        const CalibrationRun run = calibrateTargets(c, rest, fb);
        fold.optimum = run.result.optimum;
        fold.prediction = fitting::validate(c.pool, fold.optimum, held, c.options.preset, c.options.replicates,
                                            c.options.seed, fb);
        if (r.identifiability) {
            // What this fold's targets leave open, from the sensitivities at the main optimum.
            fold.undetermined = foldUndetermined(*r.identifiability, rest, held, fold.optimum);
        }
        r.heldOut.insert(r.heldOut.end(), held.begin(), held.end());
        r.folds.push_back(std::move(fold));
    }
}

// Validation on the held-out tests or group: the main optimum predicts them
// (progress from `at` to the end).
void validateHeldOut(const Context& c, const TargetPlan& plan, double at, Feedback& feedback,
                     CalibrationWorkflowResult& r) {
    const std::string& group = plan.group;
    r.validationKind = group.empty() ? "held-out tests: not calibrated on, predicted"
                                     : "held-out group " + group + ": calibrated on the other tests, predicted";
    ValidationFold fold;
    fold.heldOut = group.empty() ? std::string("held-out tests") : group;
    for (const auto& t : plan.targets) fold.calibratedOn.push_back(t.id());
    fold.optimum = r.main.result.optimum;
    SubFeedback fb(feedback, at, 1.0);
    fold.prediction = fitting::validate(c.pool, fold.optimum, r.heldOut, c.options.preset, c.options.replicates,
                                        c.options.seed, fb);
    r.folds.push_back(std::move(fold));
}

}  // namespace

double studyErrorPercent(const std::string& id) {
    // Zhang et al. (2025), validation errors (DESIGN.md section 1).
    if (id == "tension.peak_force_N") return 4.46;
    if (id == "torsion.peak_torque_Nmm") return 8.8;
    if (id == "bending.peak_force_N") return 0.41;
    if (id == "torsion.G_MPa") return 5.97;
    return -1.0;
}

CalibrationWorkflowResult runCalibration(const Study& study, Simulator& simulator,
                                         const fitting::SimulatorFactory& factory,
                                         const CalibrationWorkflowOptions& options, Feedback& feedback) {
    const auto t0 = std::chrono::steady_clock::now();
    CalibrationWorkflowResult r;
    const StudyAnalysisResult analysis = analyseForCalibration(study, feedback, r);
    const TargetPlan plan = planTargets(study, analysis, options, r);
    const std::vector<CalibrationTarget>& targets = plan.targets;

    // One sphere size for the whole study, from its mean section.
    const double rRef = meanSectionRadius(r);
    fitting::RunPoolOptions po;
    po.jobs = options.jobs;
    po.cacheFolder = study.folder / "calibration" / "cache";
    fitting::LabFeaturePool analysed(simulator, factory, po);
    fitting::RunPool& pool = analysed.pool();
    Context c{study,   analysis, options, pool, fitting::BondParameterNames::of(analysed.simulator()), options.base, 0.0,
              nullptr, analysed.simulator().parameterSpecs()};
    setParticleDiameter(c, rRef, options, r);

    const int folds = plan.loko ? static_cast<int>(kindsOf(targets).size()) : 0;
    const double share = 1.0 / (1.0 + 0.7 * (plan.loko && folds >= 2 ? folds : 0) + 0.1);
    measurePropertyMap(c, targets, rRef, options, feedback, r);
    double at = 0.05;
    {
        SubFeedback fb(feedback, at, at + share * 0.95);
        feedback.message("calibration on " + std::to_string(targets.size()) + " targets");
        r.main = calibrateTargets(c, targets, fb);
        at += share * 0.95;
    }
    feedback.throwIfCancelled();

    if (options.identifiability) {
        assessIdentifiability(c, plan, at, share, feedback, r);
        at += 0.1 * share;
    }
    checkCurveShapes(targets, options, r);

    // Validation.
    if (plan.loko && folds >= 2) {
        validateLeavingKindsOut(c, plan, at, share, feedback, r);
    } else if (!r.heldOut.empty()) {
        validateHeldOut(c, plan, at, feedback, r);
    } else {
        r.validationKind = plan.loko ? "none: the study has one test kind, so no kind can be left out"
                                     : "none (--holdout none)";
    }
    r.runs = pool.stats();
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.summary = calibrationSummary(study, options, r);
    feedback.setProgress(1.0);
    return r;
}

std::vector<fitting::ValidationRow> CalibrationWorkflowResult::validationRows() const {
    std::vector<fitting::ValidationRow> rows;
    for (const auto& f : folds) rows.insert(rows.end(), f.prediction.rows.begin(), f.prediction.rows.end());
    return rows;
}

}  // namespace petiolab::app
