#pragma once
// Loads an SEM image as one grey channel (8- or 16-bit kept as they are) with
// whatever vendor metadata the file carries.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace petiolab::imaging {

struct LoadedImage {
    cv::Mat grey;  // CV_8U or CV_16U, one channel
    int pageCount = 1;
    int page = 0;
    std::map<std::uint32_t, std::string> tiffTags;
    std::vector<std::string> warnings;  // e.g. "colour image converted to grey"
};

// The largest image loaded by default: 100 megapixels (10000 × 10000; an SEM
// frame is up to about 6144 × 4608). Analysing one takes about 20 bytes per
// pixel at its peak, so 2 GB here. Checked on the header, before decoding;
// `petiolab section --max-megapixels` raises it.
constexpr std::int64_t kDefaultMaxImagePixels = 100'000'000;

// TIFF (8/16-bit, single or multi-page; `page` picks one) through libtiff;
// PNG, JPEG, BMP and PNM through OpenCV. Throws Error naming the file when it
// cannot be read (missing, not a regular file, empty, truncated, unknown
// format, or more than maxPixels pixels).
LoadedImage loadImage(const std::filesystem::path& path, int page = 0,
                      std::int64_t maxPixels = kDefaultMaxImagePixels);

// The Error for an image of width × height over maxPixels (shared with TiffIO).
void checkImagePixels(std::int64_t width, std::int64_t height, std::int64_t maxPixels, const std::string& name);

// Colour (BGR/BGRA) to grey, keeping the bit depth; grey passes through.
cv::Mat toGrey(const cv::Mat& image);

}  // namespace petiolab::imaging
