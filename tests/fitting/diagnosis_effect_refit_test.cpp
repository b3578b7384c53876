// The refit behind the shrink (fitting/diagnosis/EffectRefit.h) and the
// shrink itself (HeldOutShrink.h), on hand-worked linear cases: a gap made of
// known base and effect directions must be refitted to exactly the amounts
// that made it; a held-out cell is not used, and is closed only when the
// effect's direction reaches it.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.h"
#include "fitting/diagnosis/EffectRefit.h"
#include "fitting/diagnosis/HeldOutShrink.h"

using namespace petiolab;
using namespace petiolab::fitting;

namespace {

// Cells 0, 1 move with the base parameter, cells 2, 3 with the effect (twice
// as much in cell 3). The gap the model leaves is what -0.2 of the base and
// -1.5 typicals of the effect would make: z = -(0.2 B + 1.5 s).
struct LinearCase {
    Eigen::MatrixXd base{{1.0}, {1.0}, {0.0}, {0.0}};
    Eigen::VectorXd effect{{0.0, 0.0, 1.0, 2.0}};
    Eigen::VectorXd z = -(base.col(0) * 0.2 + effect * 1.5);
};

}  // namespace

TEST(EffectRefit, RecoversTheAmountsThatMadeTheGap) {
    const LinearCase c;
    const EffectRefitStep s = refitWithEffect(c.z, c.base, c.effect, {0, 1, 2, 3}, 10.0);
    ASSERT_EQ(s.baseLogStep.size(), 1);
    EXPECT_NEAR(s.baseLogStep(0), 0.2, 1e-12);
    EXPECT_NEAR(s.magnitude, 1.5, 1e-12);
    EXPECT_FALSE(s.magnitudeClipped);
    EXPECT_EQ(s.fittedCells, 4);
}

// Cell 3 held out: the effect's amount comes from cell 2 alone, and the
// refitted model then closes cell 3 too (-3 + 2 x 1.5 = 0).
TEST(EffectRefit, AHeldOutCellIsPredictedNotFitted) {
    LinearCase c;
    c.z(3) = 5.0;  // whatever it holds must not change the step
    const EffectRefitStep s = refitWithEffect(c.z, c.base, c.effect, {0, 1, 2}, 10.0);
    EXPECT_NEAR(s.magnitude, 1.5, 1e-12);
    EXPECT_NEAR(-3.0 + c.effect(3) * s.magnitude, 0.0, 1e-12);
}

TEST(EffectRefit, TheMagnitudeStaysWithinZeroAndItsReach) {
    const LinearCase c;
    const EffectRefitStep capped = refitWithEffect(c.z, c.base, c.effect, {0, 1, 2, 3}, 1.0);
    EXPECT_DOUBLE_EQ(capped.magnitude, 1.0);
    EXPECT_TRUE(capped.magnitudeClipped);
    EXPECT_NEAR(capped.baseLogStep(0), 0.2, 1e-12);  // re-solved with m held
    ASSERT_FALSE(capped.notes.empty());
    // A gap pointing against the effect would need it reversed: held at 0.
    const EffectRefitStep reversed = refitWithEffect(-c.z, c.base, c.effect, {0, 1, 2, 3}, 10.0);
    EXPECT_DOUBLE_EQ(reversed.magnitude, 0.0);
    EXPECT_NEAR(reversed.baseLogStep(0), -0.2, 1e-12);
}

// Fitted on cells 2, 3 only, nothing determines the base parameter: it gets
// no step (minimum norm), not an arbitrary one.
TEST(EffectRefit, AnUndeterminedBaseParameterIsNotMoved) {
    const LinearCase c;
    const EffectRefitStep s = refitWithEffect(c.z, c.base, c.effect, {2, 3}, 10.0);
    EXPECT_NEAR(s.baseLogStep(0), 0.0, 1e-12);
    EXPECT_NEAR(s.magnitude, 1.5, 1e-12);
}

TEST(EffectRefit, ABaseStepIsCappedAndNamed) {
    LinearCase c;
    c.z = -(c.base.col(0) * 0.8 + c.effect * 1.5);
    const EffectRefitStep s = refitWithEffect(c.z, c.base, c.effect, {0, 1, 2, 3}, 10.0, {}, {"bond_normal_stiffness"});
    EXPECT_NEAR(s.baseLogStep(0), 0.4, 1e-12);
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_NE(s.notes.front().find("bond_normal_stiffness"), std::string::npos);
}

TEST(EffectRefit, SizesThatDisagreeOrNoFittedCellAreRefused) {
    const LinearCase c;
    EXPECT_THROW(refitWithEffect(c.z, c.base, Eigen::VectorXd::Zero(3), {0}, 1.0), Error);
    EXPECT_THROW(refitWithEffect(c.z, c.base, c.effect, {}, 1.0), Error);
    EXPECT_THROW(refitWithEffect(c.z, c.base, c.effect, {7}, 1.0), Error);
}

// Two effects refitted together (a pair the tests cannot tell apart), each
// in its own cell: both amounts come back; one beyond its reach is held there
// while the other is still fitted.
TEST(EffectRefit, TwoEffectsAreRefittedTogetherWithinTheirReaches) {
    const Eigen::MatrixXd base{{1.0}, {1.0}, {0.0}, {0.0}};
    const Eigen::MatrixXd effects{{0.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}, {0.0, 2.0}};
    const Eigen::VectorXd z = -(base.col(0) * 0.2 + effects.col(0) * 1.5 + effects.col(1) * 0.5);
    const EffectRefitStep s = refitWithEffects(z, base, effects, {0, 1, 2, 3}, {10.0, 10.0});
    ASSERT_EQ(s.magnitudes.size(), 2);
    EXPECT_NEAR(s.magnitudes(0), 1.5, 1e-12);
    EXPECT_NEAR(s.magnitudes(1), 0.5, 1e-12);
    EXPECT_NEAR(s.baseLogStep(0), 0.2, 1e-12);
    const EffectRefitStep held = refitWithEffects(z, base, effects, {0, 1, 2, 3}, {10.0, 0.3});
    EXPECT_DOUBLE_EQ(held.magnitudes(1), 0.3);
    EXPECT_NEAR(held.magnitudes(0), 1.5, 1e-12);
    EXPECT_TRUE(held.magnitudeClipped);
    EXPECT_THROW(refitWithEffects(z, base, effects, {0, 1, 2, 3}, {10.0}), Error);
    // No effect: the base parameters alone (the refit's control).
    const EffectRefitStep alone = refitWithEffects(z, base, Eigen::MatrixXd(4, 0), {0, 1, 2, 3}, {});
    EXPECT_EQ(alone.magnitudes.size(), 0);
    EXPECT_NEAR(alone.baseLogStep(0), 0.2, 1e-12);
}

// The capped square: z^2 within the cap, cap^2 beyond.
TEST(HeldOutShrink, CappedLossByHand) {
    EXPECT_DOUBLE_EQ(cappedLoss(3.0, 10.0), 9.0);
    EXPECT_DOUBLE_EQ(cappedLoss(20.0, 10.0), 100.0);
    EXPECT_DOUBLE_EQ(cappedLoss(-1061.0, 10.0), 100.0);
}

// A cell far beyond the cap before and after (the model's own curve shape,
// moved 1 % by the refit) leaves the shrink to the other cells: before
// (2, -2, 1061), after (1, 0, 1050): 1 - (1 + 100)/(8 + 100).
TEST(HeldOutShrink, ACellBeyondTheCapCannotDecideAShrink) {
    const Eigen::VectorXd before{{2.0, -2.0, 1061.0}}, after{{1.0, 0.0, 1050.0}};
    EXPECT_NEAR(measureShrink(before, after, Eigen::MatrixXd(0, 3)).shrink, 1.0 - 101.0 / 108.0, 1e-12);
}

// Before (2, -2): loss 8; after (1, 0): loss 1; shrink 1 - 1/8 = 0.875.
// Bootstrap replicates shifting the lab by (0, 0) and (1, -1): the second
// gives before (1, -1), after (0, 1), shrink 0.5; the 50 % interval of the
// two is their 25th and 75th percentiles, 0.59375 and 0.78125.
TEST(HeldOutShrink, ShrinkAndItsBootstrapIntervalByHand) {
    const Eigen::VectorXd before{{2.0, -2.0}}, after{{1.0, 0.0}};
    const ShrinkMeasure plain = measureShrink(before, after, Eigen::MatrixXd(0, 2));
    EXPECT_DOUBLE_EQ(plain.shrink, 0.875);
    EXPECT_DOUBLE_EQ(plain.lossBefore, 8.0);
    EXPECT_DOUBLE_EQ(plain.chiSquareAfter, 1.0);
    EXPECT_EQ(plain.replicates, 0);
    ShrinkOptions o;
    o.level = 0.5;
    const ShrinkMeasure boot = measureShrink(before, after, Eigen::MatrixXd{{0.0, 0.0}, {1.0, -1.0}}, o);
    EXPECT_EQ(boot.replicates, 2);
    EXPECT_NEAR(boot.low, 0.59375, 1e-12);
    EXPECT_NEAR(boot.high, 0.78125, 1e-12);
    // An effect that makes the gap worse shrinks it negatively.
    EXPECT_LT(measureShrink(after, before, Eigen::MatrixXd(0, 2)).shrink, 0.0);
    EXPECT_THROW(measureShrink(before, Eigen::VectorXd::Zero(3), Eigen::MatrixXd(0, 2)), Error);
    EXPECT_THROW(measureShrink(Eigen::VectorXd(0), Eigen::VectorXd(0), Eigen::MatrixXd(0, 0)), Error);
}

// The same cells before (2, -2); the control leaves (1, 0), loss 1; the
// effect (0.5, 0), loss 0.25: it closes 1 - 0.25/1 = 75 % of what the
// control leaves. Replicates (0, 0) and (1, -1): the control's after
// (0, 1), loss 1, the effect's (-0.5, 1), loss 1.25: gain -0.25. The 50 %
// interval of (0.75, -0.25): 0 and 0.5, paired replicate by replicate.
TEST(HeldOutShrink, BeyondTheControlPairedByHand) {
    const Eigen::VectorXd before{{2.0, -2.0}}, control{{1.0, 0.0}}, effect{{0.5, 0.0}};
    const Eigen::MatrixXd shift{{0.0, 0.0}, {1.0, -1.0}};
    const ShrinkMeasure c = measureShrink(before, control, shift), e = measureShrink(before, effect, shift);
    ASSERT_EQ(e.replicateLossAfter.size(), 2u);
    EXPECT_DOUBLE_EQ(e.replicateLossAfter[1], 1.25);
    const ControlComparison x = compareWithControl(e, c, 0.5);
    EXPECT_TRUE(x.paired);
    EXPECT_DOUBLE_EQ(x.gain, 0.75);
    EXPECT_NEAR(x.low, 0.0, 1e-12);
    EXPECT_NEAR(x.high, 0.5, 1e-12);
    // Without common replicates: the gain alone, not paired.
    const ControlComparison unpaired =
        compareWithControl(measureShrink(before, effect, Eigen::MatrixXd(0, 2)), c, 0.5);
    EXPECT_FALSE(unpaired.paired);
    EXPECT_DOUBLE_EQ(unpaired.gain, 0.75);
}
