#include "imaging/TiffIO.h"

#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "imaging/ImageLoader.h"

namespace petiolab::imaging {

namespace {

// ---- vendor tags: registered once, chained to any earlier extender ----------

TIFFExtendProc g_parentExtender = nullptr;

void vendorTagExtender(TIFF* tif) {
    static const TIFFFieldInfo fields[] = {
        {static_cast<ttag_t>(kTagZeissSem), -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, const_cast<char*>("ZeissSEM")},
        {static_cast<ttag_t>(kTagFeiSfeg), -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, const_cast<char*>("FEI_SFEG")},
        {static_cast<ttag_t>(kTagFeiHelios), -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, const_cast<char*>("FEI_HELIOS")},
    };
    TIFFMergeFieldInfo(tif, fields, sizeof(fields) / sizeof(fields[0]));
    if (g_parentExtender != nullptr) g_parentExtender(tif);
}

void registerVendorTags() {
    static std::once_flag once;
    std::call_once(once, [] { g_parentExtender = TIFFSetTagExtender(vendorTagExtender); });
}

// ---- errors: collected per handle instead of printed on stderr --------------

struct ErrorSink {
    std::string first;
};

int collectError(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
    auto* sink = static_cast<ErrorSink*>(user);
    if (sink != nullptr && sink->first.empty()) {
        char buf[512];
        std::vsnprintf(buf, sizeof buf, fmt, ap);
        sink->first = std::string(module ? module : "libtiff") + ": " + buf;
    }
    return 1;  // handled: libtiff must not print it too
}

int ignoreWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

// ---- a memory stream for TIFFClientOpen -------------------------------------

// Writes grow `data`; reads come from `source` when set (no copy of a file
// already in memory), else from `data`.
struct MemoryStream {
    std::string data;
    toff_t pos = 0;
    const std::string* source = nullptr;
    const std::string& bytes() const { return source != nullptr ? *source : data; }
};

tmsize_t memRead(thandle_t h, void* buf, tmsize_t size) {
    auto* m = static_cast<MemoryStream*>(h);
    const std::string& d = m->bytes();
    if (m->pos >= d.size()) return 0;
    const auto n = static_cast<tmsize_t>(std::min<toff_t>(static_cast<toff_t>(size), d.size() - m->pos));
    std::memcpy(buf, d.data() + m->pos, static_cast<size_t>(n));
    m->pos += static_cast<toff_t>(n);
    return n;
}

tmsize_t memWrite(thandle_t h, void* buf, tmsize_t size) {
    auto* m = static_cast<MemoryStream*>(h);
    const auto end = m->pos + static_cast<toff_t>(size);
    if (end > m->data.size()) m->data.resize(end);
    std::memcpy(m->data.data() + m->pos, buf, static_cast<size_t>(size));
    m->pos = end;
    return size;
}

toff_t memSeek(thandle_t h, toff_t off, int whence) {
    auto* m = static_cast<MemoryStream*>(h);
    toff_t base = 0;
    if (whence == SEEK_CUR) base = m->pos;
    else if (whence == SEEK_END) base = m->bytes().size();
    m->pos = base + off;
    return m->pos;
}

int memClose(thandle_t) { return 0; }
toff_t memSize(thandle_t h) { return static_cast<MemoryStream*>(h)->bytes().size(); }
int memMap(thandle_t, void**, toff_t*) { return 0; }
void memUnmap(thandle_t, void*, toff_t) {}

struct TiffHandle {
    TIFF* tif = nullptr;
    ~TiffHandle() {
        if (tif != nullptr) TIFFClose(tif);
    }
};

TIFF* openMemory(MemoryStream& stream, const char* mode, ErrorSink& sink, const std::string& name) {
    registerVendorTags();
    TIFFOpenOptions* opts = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(opts, collectError, &sink);
    TIFFOpenOptionsSetWarningHandlerExtR(opts, ignoreWarning, nullptr);
    TIFF* tif = TIFFClientOpenExt(name.c_str(), mode, &stream, memRead, memWrite, memSeek, memClose, memSize,
                                  memMap, memUnmap, opts);
    TIFFOpenOptionsFree(opts);
    return tif;
}

[[noreturn]] void fail(const std::string& name, const std::string& what, const ErrorSink& sink) {
    throw Error(what + (sink.first.empty() ? std::string() : " (" + sink.first + ")"), name);
}

}  // namespace

TiffImage readTiff(const std::filesystem::path& path, int page, std::int64_t maxPixels) {
    return readTiffFromMemory(readFile(path), path.string(), page, maxPixels);
}

TiffImage readTiffFromMemory(const std::string& bytes, const std::string& name, int page, std::int64_t maxPixels) {
    if (bytes.size() < 8) throw Error("not a TIFF file: only " + std::to_string(bytes.size()) + " bytes", name);
    MemoryStream stream;
    stream.source = &bytes;
    ErrorSink sink;
    TiffHandle h{openMemory(stream, "rm", sink, name)};
    if (h.tif == nullptr) fail(name, "cannot open as TIFF", sink);

    TiffImage out;
    out.pageCount = static_cast<int>(TIFFNumberOfDirectories(h.tif));
    if (page < 0 || page >= out.pageCount)
        throw Error("page " + std::to_string(page) + " requested but the TIFF has " + std::to_string(out.pageCount), name);
    if (!TIFFSetDirectory(h.tif, static_cast<tdir_t>(page))) fail(name, "cannot read TIFF page", sink);

    uint32_t width = 0, height = 0;
    uint16_t bps = 1, spp = 1, planar = PLANARCONFIG_CONTIG, format = SAMPLEFORMAT_UINT, photometric = PHOTOMETRIC_MINISBLACK;
    TIFFGetField(h.tif, TIFFTAG_IMAGEWIDTH, &width);
    TIFFGetField(h.tif, TIFFTAG_IMAGELENGTH, &height);
    TIFFGetFieldDefaulted(h.tif, TIFFTAG_BITSPERSAMPLE, &bps);
    TIFFGetFieldDefaulted(h.tif, TIFFTAG_SAMPLESPERPIXEL, &spp);
    TIFFGetFieldDefaulted(h.tif, TIFFTAG_PLANARCONFIG, &planar);
    TIFFGetFieldDefaulted(h.tif, TIFFTAG_SAMPLEFORMAT, &format);
    TIFFGetField(h.tif, TIFFTAG_PHOTOMETRIC, &photometric);
    if (width == 0 || height == 0) throw Error("TIFF image has zero size", name);
    checkImagePixels(width, height, maxPixels, name);
    // cv::Mat indexes rows and columns with int.
    if (width > 1'000'000'000u || height > 1'000'000'000u) throw Error("TIFF image is implausibly large", name);
    if (bps != 8 && bps != 16)
        throw Error("unsupported TIFF bit depth " + std::to_string(bps) + " (8 or 16 bits per sample)", name);
    if (format != SAMPLEFORMAT_UINT) throw Error("unsupported TIFF sample format (unsigned integers only)", name);
    if (photometric == PHOTOMETRIC_PALETTE) throw Error("palette TIFF is not supported; save as grey", name);
    if (spp < 1 || spp > 4) throw Error("unsupported samples per pixel: " + std::to_string(spp), name);
    if (planar != PLANARCONFIG_CONTIG && spp > 1) throw Error("planar (separate-plane) colour TIFF is not supported", name);
    if (TIFFIsTiled(h.tif)) throw Error("tiled TIFF is not supported; save with strips", name);

    const int depth = bps == 8 ? CV_8U : CV_16U;
    cv::Mat raw(static_cast<int>(height), static_cast<int>(width), CV_MAKETYPE(depth, spp));
    const tmsize_t lineBytes = TIFFScanlineSize(h.tif);
    if (lineBytes != static_cast<tmsize_t>(raw.step[0]))
        throw Error("unexpected TIFF scanline size", name);
    for (uint32_t row = 0; row < height; ++row) {
        if (TIFFReadScanline(h.tif, raw.ptr(static_cast<int>(row)), row, 0) < 0)
            fail(name, "truncated or corrupt TIFF at row " + std::to_string(row + 1) + " of " + std::to_string(height), sink);
    }
    if (photometric == PHOTOMETRIC_MINISWHITE && spp == 1) cv::bitwise_not(raw, raw);

    if (spp == 1) out.pixels = raw;
    else if (spp == 2) {  // grey + alpha
        cv::extractChannel(raw, out.pixels, 0);
    } else {
        cv::cvtColor(raw, out.pixels, spp == 4 ? cv::COLOR_RGBA2BGR : cv::COLOR_RGB2BGR);
    }

    for (std::uint32_t tag : {kTagZeissSem, kTagFeiSfeg, kTagFeiHelios}) {
        char* text = nullptr;
        if (TIFFGetField(h.tif, tag, &text) == 1 && text != nullptr) out.vendorTags[tag] = text;
    }
    return out;
}

std::string encodeTiff(const cv::Mat& image, const std::map<std::uint32_t, std::string>& vendorTags) {
    return encodeTiffPages({image}, vendorTags);
}

std::string encodeTiffPages(const std::vector<cv::Mat>& pages, const std::map<std::uint32_t, std::string>& vendorTags) {
    if (pages.empty()) throw Error("cannot write a TIFF without pages");
    MemoryStream stream;
    ErrorSink sink;
    TIFF* tif = openMemory(stream, "w", sink, "<memory>");
    if (tif == nullptr) throw Error("cannot create TIFF in memory: " + sink.first);
    TiffHandle h{tif};
    for (const cv::Mat& image : pages) {
        if (image.empty()) throw Error("cannot write an empty image as TIFF");
        const int depth = image.depth();
        if (depth != CV_8U && depth != CV_16U) throw Error("TIFF writer takes 8- or 16-bit images");
        if (image.channels() != 1 && image.channels() != 3) throw Error("TIFF writer takes 1 or 3 channels");
        cv::Mat pixels = image;
        if (image.channels() == 3) cv::cvtColor(image, pixels, cv::COLOR_BGR2RGB);
        if (!pixels.isContinuous()) pixels = pixels.clone();
        TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, static_cast<uint32_t>(pixels.cols));
        TIFFSetField(tif, TIFFTAG_IMAGELENGTH, static_cast<uint32_t>(pixels.rows));
        TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, static_cast<uint16_t>(depth == CV_8U ? 8 : 16));
        TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, static_cast<uint16_t>(pixels.channels()));
        TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, pixels.channels() == 1 ? PHOTOMETRIC_MINISBLACK : PHOTOMETRIC_RGB);
        TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
        TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_NONE);
        TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, TIFFDefaultStripSize(tif, 0));
        for (const auto& [tag, text] : vendorTags) TIFFSetField(tif, tag, text.c_str());
        for (int row = 0; row < pixels.rows; ++row) {
            if (TIFFWriteScanline(tif, pixels.ptr(row), static_cast<uint32_t>(row), 0) < 0)
                throw Error("TIFF encoding failed: " + sink.first);
        }
        if (!TIFFWriteDirectory(tif)) throw Error("TIFF encoding failed: " + sink.first);
    }
    TIFFClose(h.tif);
    h.tif = nullptr;
    return stream.data;
}

void writeTiff(const std::filesystem::path& path, const cv::Mat& image,
               const std::map<std::uint32_t, std::string>& vendorTags) {
    writeFileAtomically(path, encodeTiff(image, vendorTags));
}

}  // namespace petiolab::imaging
