// Images are measured on their header before anything is decoded (issue 16:
// a 30000² PNG took 24 s and 4.5 GB, a 40000² one aborted the batch with an
// OpenCV assertion). The headers below are written byte by byte from the
// format specifications (PNG 11.2.2 IHDR; JPEG ITU T.81 B.2.2 SOF0; BMP
// BITMAPINFOHEADER), so they claim a size no decoder has checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "imaging/ImageHeader.h"
#include "imaging/ImageLoader.h"
#include "imaging/TiffIO.h"

using namespace petiolab::imaging;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
    const fs::path d = fs::path(PETIOLAB_BINARY_DIR) / "test-tmp" / "imaging" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string be32(std::uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string pngClaiming(std::uint32_t w, std::uint32_t h) {
    // Signature, IHDR length 13, "IHDR", width, height, depth 8, grey, and a
    // body that is not there: the size alone must refuse it.
    return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" + be32(w) + be32(h) + std::string("\x08\x00\x00\x00\x00", 5) +
           be32(0);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const petiolab::Error& e) {
        return e.what();
    }
    return "";
}

TEST(ImageLimits, HeadersGiveTheClaimedSize) {
    const auto p = ImageHeaderReader::read(pngClaiming(30000, 20000), "x.png");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->format, "png");
    EXPECT_EQ(p->width, 30000);
    EXPECT_EQ(p->height, 20000);
    // JPEG: SOI, an APP0 segment of 16 bytes, SOF0 with precision 8, height 4000, width 6000.
    const std::string jpg = std::string("\xFF\xD8\xFF\xE0\x00\x10", 6) + std::string(14, 'j') +
                            std::string("\xFF\xC0\x00\x0B\x08\x0F\xA0\x17\x70\x01\x01\x11\x00", 13);
    const auto j = ImageHeaderReader::read(jpg, "x.jpg");
    ASSERT_TRUE(j);
    EXPECT_EQ(j->width, 6000);
    EXPECT_EQ(j->height, 4000);
    // BMP: 14-byte file header, BITMAPINFOHEADER (40) with width 5000, height -3000 (top-down).
    std::string bmp = "BM" + std::string(12, '\0');
    const std::int32_t info[] = {40, 5000, -3000};
    for (std::int32_t v : info)
        for (int k = 0; k < 4; ++k) bmp += static_cast<char>((static_cast<std::uint32_t>(v) >> (8 * k)) & 0xFF);
    const auto b = ImageHeaderReader::read(bmp, "x.bmp");
    ASSERT_TRUE(b);
    EXPECT_EQ(b->width, 5000);
    EXPECT_EQ(b->height, 3000);
    const auto n = ImageHeaderReader::read("P5\n# a comment\n640 480\n255\n", "x.pgm");
    ASSERT_TRUE(n);
    EXPECT_EQ(n->width, 640);
    EXPECT_EQ(n->height, 480);
    EXPECT_FALSE(ImageHeaderReader::read("GIF89a....", "x.gif"));
}

TEST(ImageLimits, ImagesOverTheLimitAreRefusedBeforeDecoding) {
    const fs::path d = tempDir("limits");
    petiolab::writeFileAtomically(d / "bomb.png", pngClaiming(40000, 40000));
    const std::string e = errorOf([&] { loadImage(d / "bomb.png"); });
    EXPECT_NE(e.find("bomb.png"), std::string::npos) << e;
    EXPECT_NE(e.find("40000 × 40000 px"), std::string::npos) << e;
    EXPECT_NE(e.find("--max-megapixels"), std::string::npos) << e;
    // A real image: under the default limit it loads, under a lowered one it does not.
    std::vector<uchar> png;
    cv::imencode(".png", cv::Mat(300, 400, CV_8U, cv::Scalar(7)), png);
    petiolab::writeFileAtomically(d / "ok.png", std::string(png.begin(), png.end()));
    EXPECT_EQ(loadImage(d / "ok.png").grey.size(), cv::Size(400, 300));
    EXPECT_NE(errorOf([&] { loadImage(d / "ok.png", 0, 100000); }).find("over the limit"), std::string::npos);
    // TIFF: checked on the page's tags before its strips are read.
    petiolab::writeFileAtomically(d / "ok.tif", encodeTiff(cv::Mat(300, 400, CV_8U, cv::Scalar(7))));
    EXPECT_NE(errorOf([&] { loadImage(d / "ok.tif", 0, 100000); }).find("over the limit"), std::string::npos);
    EXPECT_EQ(loadImage(d / "ok.tif").grey.size(), cv::Size(400, 300));
}

TEST(ImageLimits, FoldersAndDevicesAreNotImages) {
    const fs::path d = tempDir("not-files");
    EXPECT_NE(errorOf([&] { loadImage(d); }).find("expected a file, found a folder"), std::string::npos);
    EXPECT_NE(errorOf([&] { loadImage("/dev/zero"); }).find("not a regular file"), std::string::npos);
    EXPECT_NE(errorOf([&] { loadImage(d / "missing.png"); }).find("file not found"), std::string::npos);
}

}  // namespace
