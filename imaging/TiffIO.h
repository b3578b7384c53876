#pragma once
// TIFF reading and writing through libtiff, in memory. Reading ourselves
// (rather than through cv::imread) gives us the vendor tags, every page, and
// a clear error for a truncated or corrupt file instead of a silent partial
// image; writing in memory lets the file land atomically.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "imaging/ImageLoader.h"

namespace petiolab::imaging {

// The private SEM vendor tags we read (DESIGN.md section 3).
constexpr std::uint32_t kTagZeissSem = 34118;   // Zeiss SmartSEM "CZ_SEM" text
constexpr std::uint32_t kTagFeiSfeg = 34680;    // FEI/Thermo legacy INI text
constexpr std::uint32_t kTagFeiHelios = 34682;  // FEI/Thermo INI text ([Scan] PixelWidth)

struct TiffImage {
    cv::Mat pixels;     // CV_8U or CV_16U, 1 or 3 channels (BGR), page 0 unless asked
    int pageCount = 0;
    std::map<std::uint32_t, std::string> vendorTags;  // of the page read
};

// Reads one page. Throws Error naming the file for a missing, truncated or
// unsupported file (bit depth other than 8/16, floating point, ...).
// maxPixels: the page's width × height is checked before any strip is read.
TiffImage readTiff(const std::filesystem::path& path, int page = 0, std::int64_t maxPixels = kDefaultMaxImagePixels);
TiffImage readTiffFromMemory(const std::string& bytes, const std::string& nameForErrors, int page = 0,
                             std::int64_t maxPixels = kDefaultMaxImagePixels);

// Encodes an 8- or 16-bit, 1- or 3-channel image as an uncompressed TIFF,
// with the given vendor tags as ASCII text.
std::string encodeTiff(const cv::Mat& image, const std::map<std::uint32_t, std::string>& vendorTags = {});
// Several pages in one file (e.g. SE and BSE frames); the tags go on every page.
std::string encodeTiffPages(const std::vector<cv::Mat>& pages,
                            const std::map<std::uint32_t, std::string>& vendorTags = {});
// encodeTiff + writeFileAtomically.
void writeTiff(const std::filesystem::path& path, const cv::Mat& image,
               const std::map<std::uint32_t, std::string>& vendorTags = {});

}  // namespace petiolab::imaging
