// The gap benchmark (GapBenchmarkWorkflow.h) end to end, reduced: four
// cases from the continuum truth (beam and shaft theory with one effect or
// none, ContinuumTruthEffect.h), each calibrated and diagnosed with the
// stand-in model of DiagnosisStandIn.h, which declares grip_compliance,
// helical_fibres (left torsion gain) and uniform_softening; its grips here
// hold the torsion specimens too (BeamAndShaftModelWithClampedGrips), as the
// truth's do. The truths: grip_compliance (the grips of tension and
// torsion), helical_fibres (left 1 + h, right 1 - h/3, tension 1 - h/4), none
// twice. Chance among the three answers is 1/3; the benchmark must name both
// effects and no effect in the effect-free cases, resume without a run, and
// keep the truths out of the studies.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "app/workflow/StudyAnalysis.h"
#include "app/workflow/calibration/CalibrationTargets.h"
#include "fitting/calibration/LabFeaturePool.h"
#include "fitting/calibration/StagedCalibration.h"
#include "app/workflow/diagnosis/GapBenchmarkWorkflow.h"
#include "core/Error.h"
#include "tests/app/DiagnosisStandIn.h"

using namespace petiolab;
using namespace petiolab::app;
namespace fs = std::filesystem;

namespace {

using namespace diagnosistest;

// The stand-in whose grip_compliance is also a rotational spring behind the
// torsion head: theta' = theta + c_r T up to the peak, the grips' twist held
// after it. Its typical c_r, 56 rad/(N m), softens the nominal torsion
// specimen (G J / L_g = 3.41e-3 N m/rad) by the share the typical tension
// grip takes of the nominal tension one (1e-4 m/N x 1922 N/m = 0.19).
class BeamAndShaftModelWithClampedGrips : public BeamAndShaftModelWithEffects {
public:
    SimulationResult run(const SimulationRequest& q, Feedback& fb) override {
        SimulationResult out = BeamAndShaftModelWithEffects::run(q, fb);
        const auto it = q.parameters.values.find("grip_torsion_compliance_rad_per_Nm");
        if (q.protocol.kind != TestKind::Torsion || it == q.parameters.values.end()) return out;
        double held = 0.0;
        for (std::size_t i = 0; i < out.curve.x.size(); ++i) {
            held = std::max(held, out.curve.y[i]);
            out.curve.x[i] += it->second * held;  // SI: rad += rad/(N m) x N m
        }
        return out;
    }
    std::string version() const override { return BeamAndShaftModelWithEffects::version() + " + torsion grips"; }
    std::vector<ParameterSpec> parameterSpecs() const override {
        auto specs = BeamAndShaftModelWithEffects::parameterSpecs();
        specs.push_back({"grip_torsion_compliance_rad_per_Nm", "", "rad/(N m)", 0.0, 1e3, 0.0, "torsion grips",
                         "grip_compliance", 56.0});
        return specs;
    }
};

GapBenchmarkOptions benchmarkOptions(const fs::path& folder) {
    GapBenchmarkOptions o;
    o.folder = folder;
    o.cases = 4;
    o.seed = 11;
    o.effects = {"grip_compliance", "helical_fibres"};
    o.design.tensionPerGroup = o.design.bendingPerGroup = 4;
    o.design.torsionPerGroupAndDirection = 6;
    o.design.tensionSpeedFactors = {1.0};
    o.diagnosis.gapMap.phases = {"slope", "peak"};
    o.diagnosis.gapMap.replicates = 1;
    o.diagnosis.gapMap.jobs = 2;
    o.diagnosis.bootstrapReplicates = 200;
    return o;
}

// The calibration engine of `petiolab calibrate` (the study's joint targets,
// the staged DOE path) on the stand-in's own parameters, in ranges a factor
// of about 2 around the truth's: the workflow's start from the packing's
// effective-property map needs a bonded-particle model.
CaseCalibration calibrateWithStandIn(const Study& study, Feedback& feedback) {
    StudyAnalysisOptions ao;
    NullFeedback quiet;
    const StudyAnalysisResult analysis = analyseStudy(study, ao, quiet);
    TargetOptions to;
    const auto targets = measuredTargets(study, analysis, defaultTargetSpecs(analysis, to), to);
    BeamAndShaftModelWithClampedGrips model;
    fitting::RunPoolOptions po;
    po.jobs = 2;
    po.cacheFolder = study.folder / "calibration" / "cache";
    fitting::LabFeaturePool analysed(model, {}, po);
    fitting::StagedCalibrationParams sp;
    sp.targets = targets;
    sp.stiffnessFactors = {{"E_Pa", 1.7e6, 6.8e6, true}};
    sp.strengthFactors = {{"tensile_Pa", 0.11e6, 0.44e6, true}, {"shear_Pa", 0.08e6, 0.32e6, true}};
    sp.start = nominal();
    for (const auto* f : {&sp.stiffnessFactors[0], &sp.strengthFactors[0], &sp.strengthFactors[1]})
        sp.start.values[f->name] = f->mid();
    const fitting::StagedCalibrationResult r = fitting::calibrateStaged(analysed.pool(), sp, feedback);
    return {r.optimum, analysed.pool().stats()};
}

}  // namespace

TEST(GapBenchmark, NamesTheEffectsOfABlindReducedBenchmarkAndResumes) {
    const fs::path folder = fs::temp_directory_path() / "petiolab_gap_benchmark_test";
    fs::remove_all(folder);
    const GapBenchmarkOptions o = benchmarkOptions(folder);
    BeamAndShaftModelWithClampedGrips model;
    NullFeedback fb;
    const GapBenchmarkResult r = runGapBenchmark(o, model, {}, calibrateWithStandIn, fb);
    std::cout << r.summary;
    ASSERT_EQ(r.cases.size(), 4u);
    EXPECT_EQ(r.cases[0].plan.truth.name, "grip_compliance");
    EXPECT_EQ(r.cases[1].plan.truth.name, "helical_fibres");
    EXPECT_EQ(r.cases[2].plan.truth.name, "none");
    EXPECT_EQ(r.cases[3].plan.truth.name, "none");
    EXPECT_GT(r.score.overallAccuracy, 1.0 / 3.0);  // above chance
    EXPECT_EQ(r.cases[0].outcome.verdict, "grip_compliance");
    EXPECT_EQ(r.cases[1].outcome.verdict, "helical_fibres");
    EXPECT_DOUBLE_EQ(r.score.falseAlarmRate, 0.0);
    EXPECT_GT(r.score.meanHeldOutShrink, 0.5);  // the held-out gap at least halved
    EXPECT_GT(r.runsSimulated, 0);
    // The truths are kept outside the studies the diagnosis reads.
    for (int i = 0; i < 4; ++i) {
        const std::string name = "case-00" + std::to_string(i);
        EXPECT_FALSE(fs::exists(folder / name / "study" / "ground_truth.json"));
        EXPECT_TRUE(fs::is_regular_file(folder / "answers" / (name + ".json")));
        EXPECT_TRUE(fs::is_regular_file(folder / name / "study" / "diagnosis" / "diagnosis.json"));
    }

    // Run again: every case is read back from its result, nothing is simulated.
    const GapBenchmarkResult again = runGapBenchmark(o, model, {}, calibrateWithStandIn, fb);
    EXPECT_EQ(again.runsSimulated, 0);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_TRUE(again.cases[i].resumed);
        EXPECT_EQ(again.cases[i].outcome.verdict, r.cases[i].outcome.verdict);
    }
    EXPECT_DOUBLE_EQ(again.score.top1, r.score.top1);

    // Another seed in the same folder is refused, naming the manifest.
    GapBenchmarkOptions other = o;
    other.seed = 12;
    try {
        (void)runGapBenchmark(other, model, {}, calibrateWithStandIn, fb);
        FAIL() << "another benchmark's folder was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("gap_benchmark.json"), std::string::npos) << e.what();
    }
    // So is the same benchmark diagnosed another way (its cases would mix).
    GapBenchmarkOptions finer = o;
    finer.diagnosis.gapMap.preset = "default";
    EXPECT_THROW((void)runGapBenchmark(finer, model, {}, calibrateWithStandIn, fb), Error);
    if (!HasFailure()) fs::remove_all(folder);  // else kept: every case's diagnosis.txt says why
}

TEST(GapBenchmark, ThePlanCyclesThroughTheTruthsAndKeepsItsFirstCases) {
    GapBenchmarkOptions o;
    o.seed = 5;
    const auto& names = continuumTruthEffectNames();
    ASSERT_EQ(names.size(), 8u);
    int none = 0;
    for (int i = 0; i < 30; ++i) {
        const GapBenchmarkCasePlan p = planGapBenchmarkCase(o, i);
        if (p.truth.name == "none") {
            ++none;
            continue;
        }
        const ContinuumTruthEffectRange range = continuumTruthEffectRange(p.truth.name);
        EXPECT_GE(p.truth.magnitude, range.low);
        EXPECT_LE(p.truth.magnitude, range.high);
    }
    EXPECT_EQ(none, 6);  // 30 cases: 3 per effect, 6 effect-free
    EXPECT_EQ(planGapBenchmarkCase(o, 7).toJson(), planGapBenchmarkCase(o, 7).toJson());
    GapBenchmarkOptions otherSeed = o;
    otherSeed.seed = 6;
    EXPECT_NE(planGapBenchmarkCase(o, 0).studySeed, planGapBenchmarkCase(otherSeed, 0).studySeed);
    o.effects = {"no_such_effect"};
    EXPECT_THROW(planGapBenchmarkCase(o, 0), Error);
}
