// Fuzz target: the image loader with vendor metadata (imaging/ImageLoader.h,
// TiffIO.h, ImageHeader.h, VendorMetadata.h). The input is split into a
// Hitachi-style sidecar text (its length in the first two bytes, at most
// 2047) and the image bytes; both are written beside each
// other, the image is loaded under a 1-megapixel limit, its scale read from
// the sidecar and the TIFF vendor tags, and a small image is analysed. Only
// petiolab::Error may come out.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/Error.h"
#include "core/Feedback.h"
#include "fuzz/FuzzSupport.h"
#include "imaging/ImageLoader.h"
#include "imaging/SectionAnalyzer.h"
#include "imaging/VendorMetadata.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace petiolab::imaging;
    const std::string all(reinterpret_cast<const char*>(data), size);
    const std::size_t n = size >= 2 ? std::min<std::size_t>(size - 2, (data[0] | (data[1] << 8)) & 0x7FF) : 0;
    const std::string sidecar = size >= 2 ? all.substr(2, n) : std::string();
    const std::string image = size >= 2 ? all.substr(2 + n) : all;
    const auto path = petiolab::fuzz::writeScratch("img/section.tif", image);
    petiolab::fuzz::writeScratch("img/section.txt", sidecar);
    try {
        (void)parseHitachiSidecar(sidecar);
        (void)parseFeiMetadata(sidecar);
        (void)parseZeissMetadata(sidecar);
        const LoadedImage img = loadImage(path, 0, 1 << 20);
        std::vector<std::string> warnings;
        const auto scale = pixelScaleFromMetadata(path, img.tiffTags, img.grey.size(), warnings);
        for (const auto& [tag, text] : img.tiffTags) {
            (void)parseFeiMetadata(text);
            (void)parseZeissMetadata(text);
        }
        if (img.grey.total() <= 128 * 128) {
            SectionAnalyzerOptions o;
            o.torsionMaxCells = 4000;
            petiolab::NullFeedback fb;
            (void)SectionAnalyzer(o).analyze(img.grey, scale ? *scale : PixelScale::unknown(), fb, "fuzz");
        }
    } catch (const petiolab::Error&) {
    }
    return 0;
}
