#include "imaging/ImageHeader.h"

#include <cctype>

#include "core/Error.h"

namespace petiolab::imaging {

namespace {

std::uint32_t be16(const std::string& b, std::size_t at) {
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) << 8) | static_cast<unsigned char>(b[at + 1]);
}
std::uint32_t be32(const std::string& b, std::size_t at) { return (be16(b, at) << 16) | be16(b, at + 2); }
std::int64_t le32s(const std::string& b, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
    return static_cast<std::int32_t>(v);
}
std::uint32_t le16(const std::string& b, std::size_t at) {
    return static_cast<unsigned char>(b[at]) | (static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 8);
}

std::optional<ImageHeader> png(const std::string& b, const std::string& name) {
    // Signature, then the IHDR chunk first (PNG spec 11.2.2): length, "IHDR", width, height.
    if (b.size() < 24 || b.compare(12, 4, "IHDR") != 0) throw Error("PNG without an IHDR header (truncated or corrupt)", name);
    return ImageHeader{"png", be32(b, 16), be32(b, 20)};
}

std::optional<ImageHeader> jpeg(const std::string& b, const std::string& name) {
    // Walk the marker segments to the first start-of-frame (ITU T.81 B.2.2).
    std::size_t at = 2;
    while (at + 4 <= b.size()) {
        if (static_cast<unsigned char>(b[at]) != 0xFF) throw Error("JPEG with a broken marker sequence", name);
        const auto marker = static_cast<unsigned char>(b[at + 1]);
        if (marker == 0xFF) {  // fill byte
            ++at;
            continue;
        }
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
            at += 2;
            continue;
        }
        const std::uint32_t length = be16(b, at + 2);
        if (length < 2) throw Error("JPEG with a broken segment length", name);
        const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (sof) {
            if (at + 9 > b.size()) break;
            return ImageHeader{"jpeg", be16(b, at + 7), be16(b, at + 5)};
        }
        if (marker == 0xD9 || marker == 0xDA) break;  // end of image, or scan data before any frame
        at += 2 + length;
    }
    throw Error("JPEG without a frame header (truncated or corrupt)", name);
}

std::optional<ImageHeader> bmp(const std::string& b, const std::string& name) {
    if (b.size() < 26) throw Error("BMP header truncated", name);
    const std::int64_t infoSize = le32s(b, 14);
    if (infoSize == 12) return ImageHeader{"bmp", le16(b, 18), le16(b, 20)};  // BITMAPCOREHEADER
    const std::int64_t w = le32s(b, 18), h = le32s(b, 22);
    // A negative height is a top-down bitmap.
    return ImageHeader{"bmp", w < 0 ? -w : w, h < 0 ? -h : h};
}

std::optional<ImageHeader> pnm(const std::string& b, const std::string& name) {
    // "P5", then width and height as decimal text, with # comments between.
    std::size_t at = 2;
    std::int64_t values[2] = {0, 0};
    for (auto& v : values) {
        for (;;) {
            while (at < b.size() && std::isspace(static_cast<unsigned char>(b[at]))) ++at;
            if (at < b.size() && b[at] == '#') {
                while (at < b.size() && b[at] != '\n') ++at;
                continue;
            }
            break;
        }
        if (at >= b.size() || !std::isdigit(static_cast<unsigned char>(b[at]))) throw Error("PNM header broken", name);
        while (at < b.size() && std::isdigit(static_cast<unsigned char>(b[at]))) {
            v = v * 10 + (b[at] - '0');
            if (v > (std::int64_t{1} << 40)) throw Error("PNM header broken (a size beyond 2^40)", name);
            ++at;
        }
    }
    return ImageHeader{"pnm", values[0], values[1]};
}

}  // namespace

std::optional<ImageHeader> ImageHeaderReader::read(const std::string& b, const std::string& name) {
    if (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return png(b, name);
    if (b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8 &&
        static_cast<unsigned char>(b[2]) == 0xFF)
        return jpeg(b, name);
    if (b.size() >= 2 && b[0] == 'B' && b[1] == 'M') return bmp(b, name);
    if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6' && std::isspace(static_cast<unsigned char>(b[2])))
        return pnm(b, name);
    return std::nullopt;
}

}  // namespace petiolab::imaging
