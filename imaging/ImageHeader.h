#pragma once
// The size of an image read from its header alone, before anything is
// decoded (issue 16: an 875 KB PNG of 30000 × 30000 px took 24 s and 4.5 GB
// before it was skipped, and at 40000² OpenCV aborted the batch with a raw
// assertion). PNG, JPEG, BMP and PNM are read here; TIFF by TiffIO, which
// checks its page's size before reading strips.
#include <cstdint>
#include <optional>
#include <string>

namespace petiolab::imaging {

struct ImageHeader {
    std::string format;  // "png", "jpeg", "bmp", "pnm"
    std::int64_t width = 0, height = 0;
};

class ImageHeaderReader {
public:
    // nullopt when the bytes are none of the formats above; throws Error
    // (naming `name`) when they start like one but the header is broken.
    static std::optional<ImageHeader> read(const std::string& bytes, const std::string& name);
};

}  // namespace petiolab::imaging
