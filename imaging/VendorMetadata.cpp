#include "imaging/VendorMetadata.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Excerpt.h"
#include "imaging/TiffIO.h"

namespace petiolab::imaging {

namespace {

std::string trim(const std::string& s) {
    size_t b = 0, e = s.size();
    while (b < e && (std::isspace(static_cast<unsigned char>(s[b])) || s[b] == '\0')) ++b;
    while (e > b && (std::isspace(static_cast<unsigned char>(s[e - 1])) || s[e - 1] == '\0')) --e;
    return s.substr(b, e - b);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::string line;
    for (char c : text) {
        if (c == '\n' || c == '\r') {
            lines.push_back(line);
            line.clear();
        } else {
            line += c;
        }
    }
    lines.push_back(line);
    return lines;
}

// Strict number parse: the whole token must be a finite number.
std::optional<double> parseNumber(const std::string& token) {
    const std::string t = trim(token);
    if (t.empty()) return std::nullopt;
    try {
        size_t used = 0;
        const double v = std::stod(t, &used);
        if (used != t.size() || !std::isfinite(v)) return std::nullopt;
        return v;
    } catch (...) {
        return std::nullopt;
    }
}

// INI sections: section name (lower-case) -> key (lower-case) -> value.
std::map<std::string, std::map<std::string, std::string>> parseIni(const std::string& text) {
    std::map<std::string, std::map<std::string, std::string>> ini;
    std::string section;
    for (const std::string& raw : splitLines(text)) {
        const std::string line = trim(raw);
        if (line.empty() || line[0] == ';' || line[0] == '#') continue;
        if (line.front() == '[' && line.back() == ']') {
            section = lower(trim(line.substr(1, line.size() - 2)));
            continue;
        }
        const auto eq = line.find('=');
        if (eq == std::string::npos) continue;
        ini[section][lower(trim(line.substr(0, eq)))] = trim(line.substr(eq + 1));
    }
    return ini;
}

}  // namespace

std::optional<double> lengthToMetres(double value, const std::string& unitIn) {
    const std::string u = trim(unitIn);
    if (u == "m") return value;
    if (u == "mm") return value * 1e-3;
    if (u == "um" || u == "µm" || u == "\xB5m" || u == "μm") return value * 1e-6;  // micro sign, Latin-1 µ, Greek mu
    if (u == "nm") return value * 1e-9;
    if (u == "pm") return value * 1e-12;
    return std::nullopt;
}

HitachiSidecar parseHitachiSidecar(const std::string& text) {
    HitachiSidecar out;
    const auto ini = parseIni(text);
    const auto sec = ini.find("semimagefile");
    if (sec == ini.end()) {
        out.problem = "no [SemImageFile] section";
        return out;
    }
    const auto& keys = sec->second;
    if (auto it = keys.find("imagename"); it != keys.end()) out.imageName = it->second;
    if (auto it = keys.find("datasize"); it != keys.end()) {
        const auto x = it->second.find('x');
        if (x != std::string::npos) {
            const auto w = parseNumber(it->second.substr(0, x));
            const auto hgt = parseNumber(it->second.substr(x + 1));
            if (w && hgt && *w > 0 && *hgt > 0) out.dataSize = cv::Size(static_cast<int>(*w), static_cast<int>(*hgt));
        }
    }
    const auto ps = keys.find("pixelsize");
    if (ps == keys.end()) {
        out.problem = "no PixelSize key in [SemImageFile]";
        return out;
    }
    const auto v = parseNumber(ps->second);
    if (!v || *v <= 0.0) {
        out.problem = "PixelSize '" + ps->second + "' is not a positive number";
        return out;
    }
    out.pixelSize_nm = *v;
    return out;
}

std::optional<PixelScale> parseFeiMetadata(const std::string& text) {
    const auto ini = parseIni(text);
    const auto sec = ini.find("scan");
    if (sec == ini.end()) return std::nullopt;
    const auto w = sec->second.find("pixelwidth");
    if (w == sec->second.end()) return std::nullopt;
    const auto dx = parseNumber(w->second);
    if (!dx || *dx <= 0.0) return std::nullopt;
    std::optional<double> dy = dx;
    if (auto h = sec->second.find("pixelheight"); h != sec->second.end()) dy = parseNumber(h->second);
    if (!dy || *dy <= 0.0) return std::nullopt;
    PixelScale s;
    s.dx_m = *dx;
    s.dy_m = *dy;
    s.source = "fei-tiff";
    s.detail = "[Scan] PixelWidth=" + w->second;
    return s;
}

std::optional<PixelScale> parseZeissMetadata(const std::string& text) {
    const auto lines = splitLines(text);
    for (size_t i = 0; i < lines.size(); ++i) {
        const std::string key = trim(lines[i]);
        if (key != "AP_IMAGE_PIXEL_SIZE" && key != "AP_PIXEL_SIZE") continue;
        // The value is on the next non-empty line: "Image Pixel Size = 2.233 nm".
        for (size_t j = i + 1; j < lines.size(); ++j) {
            const std::string line = trim(lines[j]);
            if (line.empty()) continue;
            const auto eq = line.find('=');
            if (eq == std::string::npos) break;
            std::istringstream value(line.substr(eq + 1));
            std::string number, unit;
            value >> number >> unit;
            const auto v = parseNumber(number);
            if (!v || *v <= 0.0) break;
            const auto m = lengthToMetres(*v, unit);
            if (!m) break;
            PixelScale s;
            s.dx_m = s.dy_m = *m;
            s.source = "zeiss-tiff";
            s.detail = key + ": " + line;
            return s;
        }
    }
    return std::nullopt;
}

std::optional<PixelScale> pixelScaleFromMetadata(const std::filesystem::path& imagePath,
                                                 const std::map<std::uint32_t, std::string>& tiffTags,
                                                 cv::Size imageSize, std::vector<std::string>& warnings) {
    namespace fs = std::filesystem;
    for (const char* ext : {".txt", ".TXT"}) {
        fs::path sidecar = imagePath;
        sidecar.replace_extension(ext);
        std::error_code ec;
        if (!fs::is_regular_file(sidecar, ec)) continue;
        std::string text;
        try {
            text = readTextFile(sidecar);
        } catch (const Error& e) {
            warnings.push_back(std::string("sidecar unreadable: ") + e.what());
            break;
        }
        const HitachiSidecar h = parseHitachiSidecar(text);
        if (!h.problem.empty()) {
            warnings.push_back("sidecar " + sidecar.filename().string() + " ignored: " + h.problem);
            break;
        }
        if (!h.imageName.empty() && h.imageName != imagePath.filename().string()) {
            warnings.push_back("sidecar " + sidecar.filename().string() + " names image '" + excerpt(h.imageName) +
                               "', not '" + imagePath.filename().string() + "'; ignored");
            break;
        }
        if (h.dataSize && *h.dataSize != imageSize) {
            warnings.push_back("sidecar " + sidecar.filename().string() + " describes a " +
                               std::to_string(h.dataSize->width) + "x" + std::to_string(h.dataSize->height) +
                               " image but the image is " + std::to_string(imageSize.width) + "x" +
                               std::to_string(imageSize.height) + "; ignored");
            break;
        }
        PixelScale s;
        s.dx_m = s.dy_m = *h.pixelSize_nm * 1e-9;
        s.source = "hitachi-sidecar";
        s.detail = sidecar.filename().string();
        try {
            s.validate();
            return s;
        } catch (const Error& e) {
            warnings.push_back("sidecar " + sidecar.filename().string() + ": " + e.what() + "; ignored");
        }
        break;
    }
    for (std::uint32_t tag : {kTagFeiHelios, kTagFeiSfeg}) {
        const auto it = tiffTags.find(tag);
        if (it == tiffTags.end()) continue;
        if (auto s = parseFeiMetadata(it->second)) {
            try {
                s->validate();
                return s;
            } catch (const Error& e) {
                warnings.push_back(std::string("FEI metadata: ") + e.what() + "; ignored");
            }
        } else {
            warnings.push_back("FEI TIFF tag " + std::to_string(tag) + " has no usable [Scan] PixelWidth");
        }
    }
    if (auto it = tiffTags.find(kTagZeissSem); it != tiffTags.end()) {
        if (auto s = parseZeissMetadata(it->second)) {
            try {
                s->validate();
                return s;
            } catch (const Error& e) {
                warnings.push_back(std::string("Zeiss metadata: ") + e.what() + "; ignored");
            }
        } else {
            warnings.push_back("Zeiss TIFF tag 34118 has no usable AP_IMAGE_PIXEL_SIZE");
        }
    }
    return std::nullopt;
}

std::string makeHitachiSidecar(const std::string& imageName, cv::Size size, double pixelSize_nm,
                               const std::string& instrument) {
    std::ostringstream s;
    s.precision(10);
    s << "[SemImageFile]\r\n"
      << "InstructName=" << instrument << "\r\n"
      << "ImageName=" << imageName << "\r\n"
      << "DataSize=" << size.width << "x" << size.height << "\r\n"
      << "PixelSize=" << pixelSize_nm << "\r\n"
      << "SignalName=SE\r\n"
      << "AcceleratingVoltage=15000 Volt\r\n";
    return s.str();
}

}  // namespace petiolab::imaging
