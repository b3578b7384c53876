#include "core/Specimen.h"

#include <algorithm>

#include "core/Error.h"
#include "core/Excerpt.h"

namespace petiolab {

std::string toString(TwistDirection d) {
    switch (d) {
        case TwistDirection::Left: return "left";
        case TwistDirection::Right: return "right";
        case TwistDirection::None: return "";
    }
    return "";
}

TwistDirection parseTwistDirection(const std::string& text) {
    std::string t;
    for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (t.empty() || t == "-" || t == "none") return TwistDirection::None;
    if (t == "left" || t == "l" || t == "ccw" || t == "left-handed") return TwistDirection::Left;
    if (t == "right" || t == "r" || t == "cw" || t == "right-handed") return TwistDirection::Right;
    throw Error("unknown twist direction '" + excerpt(text) + "' (expected left or right)");
}

}  // namespace petiolab
