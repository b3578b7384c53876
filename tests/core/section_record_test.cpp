// The typed section record (issue 15): study.json's results.sections and an
// analysed image's section JSON read in SI, with the rules the analysis and
// the calibration relied on when they read the keys themselves. Values are
// hand-worked (mm^4 -> m^4 is 1e-12; a 10 mm x 0.5 mm U is 5 mm^2).
#include <gtest/gtest.h>

#include "core/SectionRecord.h"

using namespace petiolab;

TEST(SectionRecord, ReadsEveryConstantInSi) {
    const auto r = sectionRecordFromJson({{"K_mm4", 48.7},
                                          {"K_saint_venant_mm4", 50.0},
                                          {"K_thin_mm4", 12.5},
                                          {"J_mm4", 180.0},
                                          {"area_mm2", 20.0},
                                          {"image_id", "tip-1"}});
    EXPECT_DOUBLE_EQ(*r.K_m4, 48.7e-12);
    EXPECT_DOUBLE_EQ(*r.K_saintVenant_m4, 50.0e-12);
    EXPECT_DOUBLE_EQ(*r.K_thinWall_m4, 12.5e-12);
    EXPECT_DOUBLE_EQ(*r.J_m4, 180.0e-12);
    EXPECT_DOUBLE_EQ(*r.area(), 20.0e-6);
    EXPECT_EQ(r.imageId, "tip-1");
}

TEST(SectionRecord, AreaFallsBackToTheThinWallU) {
    const auto u = sectionRecordFromJson({{"U_mm", 10.0}, {"t_mm", 0.5}});
    EXPECT_FALSE(u.area_m2.has_value());
    EXPECT_DOUBLE_EQ(*u.area(), 5.0e-6);
    // The record's own area wins over U x t.
    EXPECT_DOUBLE_EQ(*sectionRecordFromJson({{"U_mm", 10.0}, {"t_mm", 0.5}, {"area_mm2", 7.0}}).area(), 7.0e-6);
    EXPECT_FALSE(sectionRecordFromJson({{"U_mm", 10.0}}).area().has_value());
}

TEST(SectionRecord, OnlyFinitePositiveNumbersCount) {
    const auto r = sectionRecordFromJson({{"K_mm4", "x"}, {"K_thin_mm4", 0.0}, {"J_mm4", -1.0}, {"area_mm2", nullptr}});
    EXPECT_FALSE(r.K_m4.has_value());
    EXPECT_FALSE(r.K_thinWall_m4.has_value());  // 0: a compact section, no thin-wall K
    EXPECT_FALSE(r.J_m4.has_value());
    EXPECT_FALSE(r.area().has_value());
    EXPECT_FALSE(sectionRecordFromJson(nlohmann::json::array({1, 2})).K_m4.has_value());
}

TEST(SectionRecord, StoredRecordsOfAStudyByKey) {
    Study study;
    EXPECT_TRUE(storedSectionRecords(study).empty());
    study.results["sections"] = {{"S1", {{"K_mm4", 40.0}}}, {"part:tip", {{"area_mm2", 9.0}}}};
    const auto stored = storedSectionRecords(study);
    ASSERT_EQ(stored.size(), 2u);
    EXPECT_DOUBLE_EQ(*stored.at("S1").K_m4, 40.0e-12);
    EXPECT_DOUBLE_EQ(*stored.at("part:tip").area(), 9.0e-6);
    EXPECT_DOUBLE_EQ(*storedSectionRecord(study, "S1")->K_m4, 40.0e-12);
    EXPECT_FALSE(storedSectionRecord(study, "S2").has_value());
    study.results["sections"] = nlohmann::json::array();
    EXPECT_TRUE(storedSectionRecords(study).empty());
}
