// The diagnosis end to end without the DEM (app/workflow/diagnosis): studies
// from the continuum truth (beam and shaft theory, ContinuumTruthStudy.h),
// some with an effect the truth adds after the fact, against a stand-in model
// of the same theory that declares three effects of its own:
//  - grip_compliance: a spring in series behind the tension crosshead,
//    x' = x + c F (1/k' = 1/k + c), typical c = 1e-4 m/N;
//  - helical_fibres: left-handed torsion carries (1 + h) times the torque, typical h = 0.2;
//  - uniform_softening: every stiffness times (1 - f), typical f = 0.2, which
//    the base parameters absorb exactly (E scales every slope alike), so no
//    test can see it.
// The truths: none; tension grips with c = 1.5e-4 m/N (the tension slope 22 %
// low at k = 1.9 N/mm); left torsion 30 % stiffer and stronger. The diagnosis
// must answer none, grip_compliance (at about 1.5 typicals: ln(1 + 1.5e-4 k) /
// ln(1 + 1e-4 k)) and helical_fibres, and call uniform_softening not testable.
// Where it names an effect, the gap on the tests held out of the refit (each
// moisture group in turn) must at least halve once the effect is added
// (issue 13 section 5's target), with a bootstrap interval above 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "app/workflow/diagnosis/DiagnosisWorkflow.h"
#include "core/Error.h"
#include "core/StudyIO.h"
#include "tests/app/DiagnosisStandIn.h"

using namespace petiolab;
using namespace petiolab::app;
namespace fs = std::filesystem;

namespace {

using namespace diagnosistest;

Study truthStudy(Truth truth, std::uint64_t seed) {
    return diagnosistest::truthStudy(truth, seed,
                                     fs::temp_directory_path() / ("petiolab_diagnosis_" + std::to_string(static_cast<int>(truth))));
}

// Diagnosed with `model` (the stand-in when none is given).
DiagnosisResult diagnose(const Study& study, Simulator* model = nullptr, double modelFormLimit = 100.0) {
    DiagnosisOptions o;
    o.modelFormLimit = modelFormLimit;
    o.gapMap.parameters = nominal();
    o.gapMap.phases = {"slope", "peak"};
    o.gapMap.replicates = 1;
    o.gapMap.jobs = 2;
    BeamAndShaftModelWithEffects standIn;
    NullFeedback fb;
    DiagnosisResult r = runDiagnosis(study, model ? *model : standIn, {}, o, fb);
    std::cout << r.summary;
    return r;
}

const fitting::EffectScore& scoreOf(const DiagnosisResult& r, const std::string& effect) {
    for (const auto& s : r.screening.ranking)
        if (s.effect == effect) return s;
    throw Error("no score for " + effect);
}

}  // namespace

TEST(DiagnosisWorkflow, NoEffectInTheTruthGivesNone) {
    const Study study = truthStudy(Truth::None, 2);
    const DiagnosisResult r = diagnose(study);
    EXPECT_EQ(r.screening.verdict, "none");
    EXPECT_EQ(r.verdict, "none");
    EXPECT_EQ(r.baseParameters.size(), 4u);
    EXPECT_FALSE(scoreOf(r, "uniform_softening").testable);
    const auto j = r.toJson();
    for (const char* key : {"verdict", "ranking", "gap_map", "not_separable", "not_testable", "shrink", "shrink_summary"})
        EXPECT_TRUE(j.contains(key)) << key;
    // No effect is the verdict, so no shrink is claimed for one.
    EXPECT_FALSE(j.at("shrink_summary").at("is_verdict").get<bool>());
    fs::remove_all(study.folder);
}

namespace {

// The held-out shrink of a verdict: measured on every fold of tests held out
// in turn (the moisture groups by default), at least halved, its interval
// above 0, and the JSON's rows held out.
void expectAHeldOutShrink(const DiagnosisResult& r, std::size_t folds = 3, const std::string& firstFold = "moisture group I") {
    ASSERT_TRUE(r.shrink.measured()) << r.shrink.note;
    EXPECT_TRUE(r.shrink.isVerdict);
    EXPECT_EQ(r.shrink.effect, r.verdict);
    EXPECT_EQ(r.verdict, r.screening.verdict);  // the refit confirms the screening
    ASSERT_EQ(r.shrink.folds.size(), folds);
    EXPECT_EQ(r.shrink.folds.front().heldOut, firstFold);
    for (const auto& f : r.shrink.folds) EXPECT_GT(f.step.magnitude, 0.0) << f.heldOut;
    EXPECT_GE(r.shrink.measure.shrink, 0.5);
    EXPECT_GT(r.shrink.measure.low, 0.0);
    EXPECT_LE(r.shrink.measure.low, r.shrink.measure.high);
    EXPECT_EQ(r.shrink.measure.replicates, 400);
    // At most two candidates refitted (here the other effects would have to be
    // reversed, or are not testable, so only the verdict's), the verdict's the
    // larger held-out shrink, and first in the JSON's ranking.
    ASSERT_GE(r.refits.size(), 1u);
    EXPECT_LE(r.refits.size(), 2u);
    EXPECT_EQ(r.refits.front().effect, r.verdict);
    EXPECT_GE(r.refits.front().measure.shrink, r.refits.back().measure.shrink);
    const auto j = r.toJson();
    EXPECT_EQ(j.at("verdict"), r.verdict);
    EXPECT_EQ(j.at("ranking").front().at("effect"), r.verdict);
    EXPECT_TRUE(j.at("ranking").front().at("refitted").get<bool>());
    ASSERT_EQ(j.at("shrink").size(), r.shrink.cells.size());
    for (const auto& row : j.at("shrink")) {
        EXPECT_TRUE(row.at("held_out").get<bool>());
        for (const char* key : {"test", "feature", "gap_before", "gap_after"}) EXPECT_TRUE(row.contains(key)) << key;
    }
}

}  // namespace

TEST(DiagnosisWorkflow, TensionGripsAreFoundAtTheirMagnitude) {
    const Study study = truthStudy(Truth::Grips, 2);
    const DiagnosisResult r = diagnose(study);
    EXPECT_EQ(r.screening.verdict, "grip_compliance");
    const auto& g = scoreOf(r, "grip_compliance");
    const double k = 1922.0;  // N/m, the truth's nominal tension stiffness (ground_truth.json)
    EXPECT_NEAR(g.magnitude, std::log(1 + 1.5e-4 * k) / std::log(1 + 1e-4 * k), 0.35);
    // Its parameter at that magnitude, in the ranking's JSON: about the truth's 1.5e-4 m/N.
    const auto j = r.toJson();
    for (const auto& e : j.at("ranking")) {
        if (e.at("effect") != "grip_compliance") continue;
        EXPECT_NEAR(e.at("params").at("grip_compliance_m_per_N").get<double>(), 1.5e-4, 0.35e-4);
    }
    EXPECT_FALSE(scoreOf(r, "helical_fibres").beatsScatter);
    expectAHeldOutShrink(r);
    // The model refitted with the grips has about the truth's compliance, and
    // the held-out tension slopes come within scatter of the lab's.
    EXPECT_NEAR(r.shrink.refittedModel.parameters.at("grip_compliance_m_per_N"), 1.5e-4, 0.35e-4);
    for (const auto& c : r.shrink.cells)
        if (c.test.rfind("tension", 0) == 0 && c.feature == "slope_N_per_mm" && c.contrast.empty()) {
            EXPECT_LT(std::abs(c.zAfter), std::abs(c.zBefore)) << c.test;
            EXPECT_LT(std::abs(c.zAfter), 3.0) << c.test;
        }
    // The curves of the held-out groups, one per kind, direction and fold (3
    // moisture groups x tension, bending, left and right torsion): the tension curve with the grips is as soft as the
    // lab's, the calibrated model's stiffer (secants at a third of the peak;
    // the lab's curve is one specimen's, with its own scatter of about 8 %).
    ASSERT_EQ(r.shrink.curves.size(), 12u);
    const auto secant = [](const Curve& c) {
        double peak = 0;
        for (double y : c.y) peak = std::max(peak, std::abs(y));
        for (std::size_t i = 0; i < c.size(); ++i)
            if (std::abs(c.y[i]) >= peak / 3 && std::abs(c.x[i]) > 0) return std::abs(c.y[i] / c.x[i]);
        return 0.0;
    };
    for (const auto& c : r.shrink.curves) {
        if (c.kind != TestKind::Tension) continue;
        ASSERT_FALSE(c.measured.empty()) << c.group;
        const double lab = secant(c.measured);
        EXPECT_LT(std::abs(secant(c.withEffect) / lab - 1), std::abs(secant(c.baseline) / lab - 1)) << c.group;
        EXPECT_LT(secant(c.withEffect), 0.85 * secant(c.baseline)) << c.group;
    }
    EXPECT_EQ(r.toJson().at("held_out_curves").size(), 12u);
    fs::remove_all(study.folder);
}

TEST(DiagnosisWorkflow, AHandednessIsBlamedOnTheHelicalFibres) {
    const Study study = truthStudy(Truth::Handed, 2);
    const DiagnosisResult r = diagnose(study);
    EXPECT_EQ(r.screening.verdict, "helical_fibres");
    EXPECT_FALSE(scoreOf(r, "grip_compliance").beatsScatter);
    expectAHeldOutShrink(r);
    fs::remove_all(study.folder);
}

// One moisture group and one part: the folds are the two halves of each
// group's tests, and the grips' shrink still shows on the half held out.
TEST(DiagnosisWorkflow, WithOneConditionTheShrinkHoldsOutHalfTheTests) {
    const Study study =
        diagnosistest::truthStudy(Truth::Grips, 4, fs::temp_directory_path() / "petiolab_diagnosis_one_group", {"II"});
    const DiagnosisResult r = diagnose(study);
    ASSERT_EQ(r.verdict, "grip_compliance");
    expectAHeldOutShrink(r, 2, "half 1 of the tests");
    fs::remove_all(study.folder);
}

namespace {

// The stand-in with a second grip effect of the same physics under another
// name: no test can tell the two apart (their signatures are one).
class WithTwinGrips : public BeamAndShaftModelWithEffects {
public:
    SimulationResult run(const SimulationRequest& q, Feedback& fb) override {
        SimulationRequest same = q;
        auto& v = same.parameters.values;
        const auto twin = v.find("grip_twin_m_per_N");
        if (twin != v.end()) {
            v["grip_compliance_m_per_N"] += twin->second;  // 0 when absent: operator[] default
            v.erase("grip_twin_m_per_N");
        }
        return BeamAndShaftModelWithEffects::run(same, fb);
    }
    std::vector<ParameterSpec> parameterSpecs() const override {
        auto specs = BeamAndShaftModelWithEffects::parameterSpecs();
        specs.push_back({"grip_twin_m_per_N", "", "m/N", 0.0, 1e-3, 0.0, "the grips again", "grip_twin", 1e-4});
        return specs;
    }
};

}  // namespace

// Two effects the tests cannot tell apart: listed as not separable, and the
// verdict refitted together with its twin closes the held-out gap as far as
// the verdict alone (together they are the same grips).
TEST(DiagnosisWorkflow, AVerdictIsAlsoRefittedWithTheEffectItCannotBeToldFrom) {
    const Study study = truthStudy(Truth::Grips, 2);
    WithTwinGrips model;
    const DiagnosisResult r = diagnose(study, &model);
    ASSERT_EQ(r.screening.notSeparable.size(), 1u);
    ASSERT_TRUE(r.verdict == "grip_compliance" || r.verdict == "grip_twin") << r.verdict;
    ASSERT_TRUE(r.pairShrink.measured()) << r.pairShrink.note;
    EXPECT_EQ(r.pairShrink.effects().size(), 2u);
    EXPECT_GE(r.pairShrink.measure.shrink, 0.5);
    EXPECT_NEAR(r.pairShrink.measure.shrink, r.shrink.measure.shrink, 0.05);
    // Together the two compliances add up to about the truth's 1.5e-4 m/N.
    const auto& p = r.pairShrink.refittedModel.parameters;
    EXPECT_NEAR(p.at("grip_compliance_m_per_N") + p.at("grip_twin_m_per_N"), 1.5e-4, 0.35e-4);
    EXPECT_FALSE(r.toJson().at("shrink_pair").is_null());
    fs::remove_all(study.folder);
}

// Cells the model misses by more than the model-form limit are the model's
// own curve shape: listed, and left out of the screening. With the limit at
// 5 standard errors, the grips' tension slopes (about 10 off) are such
// cells; the screened and the left-out cells make up every testable cell,
// and with the grips' evidence gone the verdict is not the grips.
TEST(DiagnosisWorkflow, CellsBeyondTheModelFormLimitAreLeftOutOfTheScreening) {
    const Study study = truthStudy(Truth::Grips, 2);
    const DiagnosisResult r = diagnose(study, nullptr, 5.0);
    int testable = 0, beyond = 0;
    for (const auto& c : r.gapMap.map.cells) {
        if (!std::isfinite(c.p) || !(c.standardError > 0)) continue;
        ++testable;
        beyond += std::abs(c.gap / c.standardError) > 5.0;
    }
    ASSERT_GT(beyond, 0);
    EXPECT_EQ(static_cast<int>(r.modelFormCells.size()), beyond);
    EXPECT_EQ(r.screenedCells + beyond, testable);
    EXPECT_EQ(r.toJson().at("model_form_cells").size(), static_cast<std::size_t>(beyond));
    EXPECT_NE(r.summary.find("model-form limit"), std::string::npos);
    EXPECT_NE(r.verdict, "grip_compliance");
    fs::remove_all(study.folder);
}
