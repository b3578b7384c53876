// The gap map of a study against a model (app/workflow/diagnosis), without the
// DEM: the study comes from the continuum truth (beam and shaft theory with
// the lab's specimen scatter and sensor noise, ContinuumTruthStudy.h) and the
// "calibrated model" is a stand-in that draws the same theory's curves,
// noiseless, at the nominal material (linear to the peak, then a drop):
//   tension  k = E A / L_g,  F_max = sigma_t A
//   bending  1/k = S^3 / (48 E I) + S / (4 kappa G A),  F_max = 4 sigma_t I / (r S)
//   torsion  b = G J / L_g,  T_max = tau_s J / r,  G = E / 2(1 + nu)
// with each group's own geometry from its request. So the model matches the
// lab exactly where the truth has no effect, and the gap map must find:
//  - nothing beyond the false discovery rate on the plain truth;
//  - the handedness where the lab's left torsion specimens carry 30 % more
//    torque than the right ones at the same twist (the model has none): the
//    left/right contrast of the slope and the peak in every moisture group,
//    and no tension or bending cell. With 8 specimens a side and the truth's
//    scatter (peak torque: strength 6 % and r^3 6 %, about 8.5 % in all) the
//    contrast's standard error is 0.085 sqrt(2/8) = 0.043 against ln 1.3 =
//    0.26: about 6 standard errors, so every group must show it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "app/workflow/diagnosis/GapMapWorkflow.h"
#include "app/workflow/sample/ContinuumTruthStudy.h"
#include "core/StudyIO.h"
#include "tests/app/DiagnosisStandIn.h"

using namespace petiolab;
using namespace petiolab::app;
namespace fs = std::filesystem;

namespace {

// The stand-in's effects stay off: the gap map alone is under test.
using diagnosistest::BeamAndShaftModelWithEffects;
using diagnosistest::nominal;

Study truthStudy(const std::string& name, double leftTorqueFactor, std::uint64_t seed, int torsionPerGroup = 5) {
    ContinuumTruthParameters p;
    p.seed = seed;
    p.tensionPerGroup = p.bendingPerGroup = 5;
    p.torsionPerGroupAndDirection = torsionPerGroup;
    NullFeedback fb;
    ContinuumTruthStudy s = generateContinuumTruthStudy(p, fb);
    for (std::size_t i = 0; i < s.study.tests.size(); ++i) {
        const Specimen* sp = s.study.findSpecimen(s.study.tests[i].specimenId);
        if (s.study.tests[i].kind == TestKind::Torsion && sp->direction == TwistDirection::Left)
            for (double& y : s.curves[i].y) y *= leftTorqueFactor;
    }
    const fs::path folder = fs::temp_directory_path() / ("petiolab_gapmap_" + name);
    fs::remove_all(folder);
    writeContinuumTruthStudy(s, p, folder);
    return loadStudy(folder, true);
}

GapMapWorkflowResult gapMapOf(const Study& study) {
    GapMapWorkflowOptions o;
    o.parameters = nominal();
    o.phases = {"slope", "peak"};
    o.replicates = 1;
    o.jobs = 2;
    BeamAndShaftModelWithEffects model;
    NullFeedback fb;
    return runGapMap(study, model, {}, o, fb);
}

}  // namespace

// With no gap at all, the procedure's false alarms stay at its rate: under the
// global null, Benjamini-Hochberg at 5 % flags any cell of a study in at most
// 5 % of studies. Over 8 truths (seeds 1-8) that allows 0 or 1 (binomial: 2 or
// more has probability 5.7 %, 3 or more 0.6 %; 2 is tolerated, 3 fails).
TEST(GapMapWorkflow, AModelOfTheTruthsOwnMechanicsLeavesNoGap) {
    int studiesWithAnAlarm = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        const Study study = truthStudy("plain", 1.0, seed);
        const GapMapWorkflowResult r = gapMapOf(study);
        // tension, bending x 3 moisture groups; torsion x 3 x 2 directions;
        // slope and peak each, the left/right contrasts of torsion, and the
        // trend across the moisture groups (recorded 60, 70, 80 %) of tension,
        // bending and each torsion direction.
        EXPECT_EQ(r.groups.size(), 12u);
        EXPECT_EQ(r.map.tested, 12 * 2 + 3 * 2 + 4 * 2);
        studiesWithAnAlarm += r.map.discrepant > 0;
        if (r.map.discrepant > 0) std::cout << "seed " << seed << ": " << r.summary;
        if (seed == 1) {
            const auto j = r.toJson();
            EXPECT_TRUE(j.contains("gap_map") && j.contains("not_testable"));
            // Each group's run carries its specimens' moisture (an effect of
            // moisture reads it): the truth's 60, 70 and 80 %.
            for (const auto& t : r.inputs.targets) {
                const double w = t.request.protocol.moisturePct;
                EXPECT_TRUE(w == 60.0 || w == 70.0 || w == 80.0) << t.test << ": " << w;
            }
        }
        fs::remove_all(study.folder);
    }
    EXPECT_LE(studiesWithAnAlarm, 2);
}

TEST(GapMapWorkflow, AHandednessTheModelLacksShowsInTheLeftRightContrast) {
    const Study study = truthStudy("handed", 1.3, 3, 8);
    const GapMapWorkflowResult r = gapMapOf(study);
    int contrasts = 0, otherAlarms = 0;
    for (const auto& c : r.map.cells) {
        if (c.group.kind != "torsion") {
            otherAlarms += c.discrepant;
            continue;
        }
        if (c.contrast != "left_vs_right") continue;
        ++contrasts;
        EXPECT_TRUE(c.discrepant) << c.group.label() << " " << c.feature << " q = " << c.q;
        // log(left / right), within three standard errors.
        EXPECT_NEAR(c.labMean, std::log(1.3), 3 * 0.043) << c.group.label() << " " << c.feature;
        EXPECT_NEAR(c.modelMean, 0.0, 0.005);  // the model's curves differ only by their sampling
    }
    EXPECT_EQ(contrasts, 6);  // slope and peak in three moisture groups
    EXPECT_LE(otherAlarms, 1) << r.summary;  // tension and bending: at most a false alarm
    fs::remove_all(study.folder);
}

// What a study's design cannot inform: one kind at one speed leaves the rate
// untestable, kinds at different speeds strain at different rates; torsion
// in one direction leaves a handedness untestable; no clamped test, the grips.
TEST(GapMapWorkflow, EffectsTheDesignCannotInform) {
    const std::vector<ParameterSpec> specs = {{"rate_exponent", "", "1", 0, 0.2, 0, "", "rate", 0.05},
                                              {"helical_gain", "", "1", 0, 1, 0, "", "helical_fibres", 0.2},
                                              {"grip_c", "", "m/N", 0, 1e-3, 0, "", "grip_compliance", 1e-4}};
    Study s;
    Specimen a;
    a.id = "A";
    a.direction = TwistDirection::Left;
    s.specimens.push_back(a);
    TestRecord t;
    t.id = "t1";
    t.specimenId = "A";
    t.kind = TestKind::Bending;
    t.rateSi = 5e-3;
    s.tests.push_back(t);
    auto names = [&] {
        std::vector<std::string> out;
        for (const auto& n : effectsNotTestable(s, specs)) out.push_back(n.effect);
        return out;
    };
    EXPECT_EQ(names(), (std::vector<std::string>{"rate", "helical_fibres", "grip_compliance"}));
    t.id = "t2";
    t.kind = TestKind::Torsion;
    t.rateSi = 0.1;
    s.tests.push_back(t);
    EXPECT_EQ(names(), (std::vector<std::string>{"helical_fibres"}));  // torsion, but left only
}
