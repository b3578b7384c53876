#include "core/TestRecord.h"

#include "core/Error.h"
#include "core/Excerpt.h"
#include "core/TestKindTraits.h"

namespace petiolab {

std::string toString(TestKind k) { return traitsOf(k).name; }

TestKind parseTestKind(const std::string& text) {
    std::string t;
    for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (t == "tension" || t == "tensile") return TestKind::Tension;
    if (t == "torsion" || t == "torsional") return TestKind::Torsion;
    if (t == "bending" || t == "three-point-bending" || t == "3pb" || t == "three_point_bending")
        return TestKind::Bending;
    if (t == "compression" || t == "compressive" || t == "uniaxial-compression") return TestKind::Compression;
    throw Error("unknown test kind '" + excerpt(text) + "' (expected " + testKindChoices() + ")");
}

}  // namespace petiolab
