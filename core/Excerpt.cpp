#include "core/Excerpt.h"

#include <cstdio>

namespace petiolab {

std::string excerpt(std::string_view text, std::size_t maxChars) {
    std::string out;
    std::size_t chars = 0, i = 0;
    for (; i < text.size() && chars < maxChars; ++chars) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7f) {
            if (c == '\n') out += "\\n";
            else if (c == '\r') out += "\\r";
            else if (c == '\t') out += "\\t";
            else {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\x%02X", c);
                out += buf;
            }
            ++i;
            continue;
        }
        // One UTF-8 character: the lead byte and its continuation bytes.
        std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 1;
        if (i + len > text.size()) len = text.size() - i;
        out.append(text.substr(i, len));
        i += len;
    }
    if (i < text.size()) out += "… (" + std::to_string(text.size()) + " bytes)";
    return out;
}

std::string quotedExcerpt(std::string_view text, std::size_t maxChars) { return "\"" + excerpt(text, maxChars) + "\""; }

}  // namespace petiolab
