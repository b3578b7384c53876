#include "imaging/ImageLoader.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Excerpt.h"
#include "imaging/ImageHeader.h"
#include "imaging/TiffIO.h"

namespace petiolab::imaging {

namespace {
bool looksLikeTiff(const std::string& head) {
    return head.size() >= 4 && ((head[0] == 'I' && head[1] == 'I' && head[2] == 42 && head[3] == 0) ||
                                (head[0] == 'M' && head[1] == 'M' && head[2] == 0 && head[3] == 42));
}
}  // namespace

cv::Mat toGrey(const cv::Mat& image) {
    if (image.channels() == 1) return image;
    cv::Mat grey;
    if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4) cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
    else throw Error("unsupported number of channels: " + std::to_string(image.channels()));
    return grey;
}

void checkImagePixels(std::int64_t width, std::int64_t height, std::int64_t maxPixels, const std::string& name) {
    if (width <= 0 || height <= 0) throw Error("image has zero size", name);
    if (static_cast<double>(width) * static_cast<double>(height) <= static_cast<double>(maxPixels)) return;
    std::ostringstream s;
    s.precision(3);
    s << "the image is " << width << " × " << height << " px (" << width * 1e-6 * height
      << " megapixels), over the limit of " << maxPixels * 1e-6
      << " megapixels; raise it with --max-megapixels if this machine has the memory (about 20 bytes per pixel)";
    throw Error(s.str(), name);
}

LoadedImage loadImage(const std::filesystem::path& path, int page, std::int64_t maxPixels) {
    const std::string name = path.string();
    const std::string bytes = readFile(path);  // regular files only ("expected a file, found a folder", ...)
    if (bytes.empty()) throw Error("image file is empty (0 bytes)", name);

    LoadedImage out;
    cv::Mat pixels;
    if (looksLikeTiff(bytes)) {
        TiffImage t = readTiffFromMemory(bytes, name, page, maxPixels);
        pixels = t.pixels;
        out.pageCount = t.pageCount;
        out.page = page;
        out.tiffTags = std::move(t.vendorTags);
        if (t.pageCount > 1)
            out.warnings.push_back("multi-page TIFF (" + std::to_string(t.pageCount) + " pages): page " +
                                   std::to_string(page) + " (0-based) analysed");
    } else {
        if (page != 0) throw Error("only TIFF files have pages", name);
        // The header first: the decoder allocates the whole frame before it
        // finds out whether the rest of the file is there.
        const auto header = ImageHeaderReader::read(bytes, name);
        if (!header) throw Error("unknown image format (TIFF, PNG, JPEG, BMP or PNM expected)", name);
        checkImagePixels(header->width, header->height, maxPixels, name);
        const std::vector<uchar> buf(bytes.begin(), bytes.end());
        try {
            pixels = cv::imdecode(buf, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
        } catch (const cv::Exception& e) {
            throw Error("cannot decode image: " + excerpt(e.err), name);
        }
        if (pixels.empty()) throw Error("cannot decode image (unknown format, or a truncated or corrupt file)", name);
        if (pixels.cols != header->width || pixels.rows != header->height)
            throw Error("the decoded image does not have its header's size (corrupt file)", name);
    }
    if (pixels.depth() != CV_8U && pixels.depth() != CV_16U)
        throw Error("unsupported pixel depth (8- or 16-bit integer images only)", name);
    if (pixels.channels() > 1) out.warnings.push_back("colour image converted to grey");
    out.grey = toGrey(pixels);
    if (out.grey.empty() || out.grey.rows == 0 || out.grey.cols == 0) throw Error("image has zero size", name);
    return out;
}

}  // namespace petiolab::imaging
