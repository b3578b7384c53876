// Pixel size from each vendor's metadata, with fixtures made here:
//  - Hitachi: a .txt sidecar, section [SemImageFile], PixelSize in nm
//    (format as read by Bio-Formats' HitachiReader, S-4800/S-3400 files);
//  - FEI/Thermo: TIFF tag 34682, INI text, [Scan] PixelWidth in metres
//    (as read by pynxtools-em's FEI TIFF parser and ImageJ's FEI reader);
//  - Zeiss: TIFF tag 34118, "AP_IMAGE_PIXEL_SIZE" followed by
//    "Image Pixel Size = 2.233 nm" (as read by sem_io / zeiss_tiff_meta).
// The expected values are the numbers written into the fixtures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Feedback.h"
#include "imaging/ImageLoader.h"
#include "imaging/SectionAnalyzer.h"
#include "imaging/TiffIO.h"
#include "imaging/VendorMetadata.h"
#include "shape_images.h"

using namespace petiolab::imaging;
using namespace petiolab::imaging::test;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
    const fs::path d = fs::path(PETIOLAB_BINARY_DIR) / "test-tmp" / "imaging" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

cv::Mat diskImage() { return render({200, 160}, 1.0, 1.0, ring(100, 80, 50)); }

TEST(PixelScale, HitachiSidecarText) {
    const HitachiSidecar h = parseHitachiSidecar(
        "[SemImageFile]\r\nInstructName=S-4800\r\nImageName=a.tif\r\nDataSize=1280x960\r\nPixelSize=99.21875\r\n");
    ASSERT_TRUE(h.pixelSize_nm);
    EXPECT_DOUBLE_EQ(*h.pixelSize_nm, 99.21875);
    EXPECT_EQ(h.imageName, "a.tif");
    ASSERT_TRUE(h.dataSize);
    EXPECT_EQ(*h.dataSize, cv::Size(1280, 960));
    EXPECT_TRUE(h.problem.empty());
    EXPECT_FALSE(parseHitachiSidecar("[Other]\nPixelSize=3\n").problem.empty());
    EXPECT_FALSE(parseHitachiSidecar("[SemImageFile]\nPixelSize=abc\n").problem.empty());
}

TEST(PixelScale, FeiAndZeissText) {
    const auto fei = parseFeiMetadata("[User]\r\nDate=01/02/2020\r\n[Scan]\r\nPixelWidth=1.5625e-08\r\nPixelHeight=1.5625e-08\r\n");
    ASSERT_TRUE(fei);
    EXPECT_DOUBLE_EQ(fei->dx_m, 1.5625e-8);
    EXPECT_EQ(fei->source, "fei-tiff");
    using namespace std::string_literals;  // the tag text starts with NUL bytes
    const auto zeiss = parseZeissMetadata("\0\0AP_WD\r\nWD = 8.5 mm\r\nAP_IMAGE_PIXEL_SIZE\r\nImage Pixel Size = 2.233 nm\r\n"s);
    ASSERT_TRUE(zeiss);
    EXPECT_NEAR(zeiss->dx_m, 2.233e-9, 1e-15);
    const auto zeissUm = parseZeissMetadata("AP_IMAGE_PIXEL_SIZE\r\nImage Pixel Size = 1.5 µm\r\n");
    ASSERT_TRUE(zeissUm);
    EXPECT_NEAR(zeissUm->dx_m, 1.5e-6, 1e-15);
    EXPECT_FALSE(parseZeissMetadata("AP_IMAGE_PIXEL_SIZE\r\nImage Pixel Size = 2 furlong\r\n"));
}

TEST(PixelScale, HitachiSidecarFileIsUsed) {
    const fs::path d = tempDir("hitachi");
    writeTiff(d / "sec.tif", diskImage());
    petiolab::writeFileAtomically(d / "sec.txt", makeHitachiSidecar("sec.tif", {200, 160}, 2500.0));
    petiolab::NullFeedback fb;
    const SectionResult r = SectionAnalyzer().analyzeFile(d / "sec.tif", std::nullopt, fb);
    EXPECT_EQ(r.scale.source, "hitachi-sidecar");
    EXPECT_NEAR(r.scale.dx_m, 2.5e-6, 1e-15);
    EXPECT_NEAR(r.geometry.area, kPi * 50 * 50 * 2.5e-6 * 2.5e-6, 0.02 * kPi * 50 * 50 * 2.5e-6 * 2.5e-6);
}

TEST(PixelScale, WrongSidecarIsAWarningNotAScale) {
    const fs::path d = tempDir("wrong-sidecar");
    writeTiff(d / "sec.tif", diskImage());
    petiolab::NullFeedback fb;
    // names another image
    petiolab::writeFileAtomically(d / "sec.txt", makeHitachiSidecar("other.tif", {200, 160}, 2500.0));
    SectionResult r = SectionAnalyzer().analyzeFile(d / "sec.tif", std::nullopt, fb);
    EXPECT_FALSE(r.scaleKnown);
    EXPECT_EQ(r.scale.source, "none");
    // describes another size
    petiolab::writeFileAtomically(d / "sec.txt", makeHitachiSidecar("sec.tif", {640, 480}, 2500.0));
    r = SectionAnalyzer().analyzeFile(d / "sec.tif", std::nullopt, fb);
    EXPECT_FALSE(r.scaleKnown);
    // garbage
    petiolab::writeFileAtomically(d / "sec.txt", "hello\n");
    r = SectionAnalyzer().analyzeFile(d / "sec.tif", std::nullopt, fb);
    EXPECT_FALSE(r.scaleKnown);
    bool mentioned = false;
    for (const auto& w : r.warnings) mentioned |= w.find("sec.txt") != std::string::npos;
    EXPECT_TRUE(mentioned);
    // absurd value: 5 m per pixel
    petiolab::writeFileAtomically(d / "sec.txt", makeHitachiSidecar("sec.tif", {200, 160}, 5e9));
    r = SectionAnalyzer().analyzeFile(d / "sec.tif", std::nullopt, fb);
    EXPECT_FALSE(r.scaleKnown);
}

TEST(PixelScale, FeiTiffTag) {
    const fs::path d = tempDir("fei");
    writeTiff(d / "fei.tif", diskImage(), {{kTagFeiHelios, "[Scan]\r\nPixelWidth=4e-06\r\nPixelHeight=5e-06\r\n"}});
    petiolab::NullFeedback fb;
    const SectionResult r = SectionAnalyzer().analyzeFile(d / "fei.tif", std::nullopt, fb);
    EXPECT_EQ(r.scale.source, "fei-tiff");
    EXPECT_NEAR(r.scale.dx_m, 4e-6, 1e-15);
    EXPECT_NEAR(r.scale.dy_m, 5e-6, 1e-15);
    const nlohmann::json j = r;
    ASSERT_TRUE(j["pixel_size_um"].is_array());  // non-square: [dx, dy]
    EXPECT_NEAR(j["pixel_size_um"][1].get<double>(), 5.0, 1e-9);
}

TEST(PixelScale, ZeissTiffTag) {
    const fs::path d = tempDir("zeiss");
    writeTiff(d / "z.tif", diskImage(), {{kTagZeissSem, "AP_IMAGE_PIXEL_SIZE\r\nImage Pixel Size = 750 nm\r\n"}});
    const TiffImage t = readTiff(d / "z.tif");
    ASSERT_EQ(t.vendorTags.count(kTagZeissSem), 1u);
    petiolab::NullFeedback fb;
    const SectionResult r = SectionAnalyzer().analyzeFile(d / "z.tif", std::nullopt, fb);
    EXPECT_EQ(r.scale.source, "zeiss-tiff");
    EXPECT_NEAR(r.scale.dx_m, 0.75e-6, 1e-15);
}

TEST(PixelScale, UserValueOverridesAndSaysSo) {
    const fs::path d = tempDir("override");
    writeTiff(d / "z.tif", diskImage(), {{kTagZeissSem, "AP_IMAGE_PIXEL_SIZE\r\nImage Pixel Size = 750 nm\r\n"}});
    petiolab::NullFeedback fb;
    const SectionResult r = SectionAnalyzer().analyzeFile(d / "z.tif", PixelScale::fromMicrometres(2.0), fb);
    EXPECT_EQ(r.scale.source, "user");
    EXPECT_NEAR(r.scale.dx_m, 2e-6, 1e-15);
    bool said = false;
    for (const auto& w : r.warnings) said |= w.find("overrides") != std::string::npos;
    EXPECT_TRUE(said);
}

TEST(PixelScale, ScaleBarLineAndAbsurdValues) {
    // 400 px drawn over a 1 mm bar: 2.5 µm per pixel.
    const PixelScale s = PixelScale::fromScaleBar({100, 50}, {340, 370}, 1e-3);
    EXPECT_NEAR(s.dx_m, 1e-3 / 400.0, 1e-15);
    EXPECT_EQ(s.source, "scale-bar");
    EXPECT_THROW(PixelScale::fromMicrometres(5e6), petiolab::Error);   // 5 m per pixel
    EXPECT_THROW(PixelScale::fromMicrometres(0.0), petiolab::Error);
    EXPECT_THROW(PixelScale::fromMicrometres(-1.0), petiolab::Error);
    EXPECT_THROW(PixelScale::fromScaleBar({1, 1}, {1, 1}, 1e-3), petiolab::Error);
}

TEST(TiffIO, SixteenBitMultiPageRoundTripAndColourToGrey) {
    const fs::path d = tempDir("tiff");
    cv::Mat img16(30, 40, CV_16U);
    cv::randu(img16, 0, 65535);
    writeTiff(d / "a.tif", img16);
    const TiffImage t = readTiff(d / "a.tif");
    EXPECT_EQ(t.pixels.type(), CV_16U);
    EXPECT_EQ(cv::norm(t.pixels, img16, cv::NORM_INF), 0.0);
    // Two pages: the second is read when asked for, and counted.
    cv::Mat second(10, 12, CV_8U, cv::Scalar(77));
    petiolab::writeFileAtomically(d / "m.tif", encodeTiffPages({img16, second}));
    const LoadedImage p1 = loadImage(d / "m.tif", 1);
    EXPECT_EQ(p1.pageCount, 2);
    EXPECT_EQ(p1.grey.size(), cv::Size(12, 10));
    EXPECT_EQ(p1.grey.at<uchar>(3, 3), 77);
    // The note names the page as the user gave it (--page 1 is 0-based; it
    // said "page 2 analysed", issue 16).
    ASSERT_EQ(p1.warnings.size(), 1u);
    EXPECT_NE(p1.warnings[0].find("page 1 (0-based) analysed"), std::string::npos) << p1.warnings[0];
    EXPECT_EQ(loadImage(d / "m.tif", 0).grey.type(), CV_16U);
    EXPECT_THROW(loadImage(d / "m.tif", 2), petiolab::Error);
    cv::Mat colour(20, 20, CV_8UC3, cv::Scalar(10, 20, 30));
    writeTiff(d / "c.tif", colour);
    const LoadedImage li = loadImage(d / "c.tif");
    EXPECT_EQ(li.grey.channels(), 1);
    // ITU-R BT.601 luma of (R, G, B) = (30, 20, 10): 0.299·30 + 0.587·20 + 0.114·10 = 21.85
    EXPECT_NEAR(li.grey.at<uchar>(5, 5), 22, 1);
}

}  // namespace
