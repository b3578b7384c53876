#include "core/TestKindTraits.h"

#include "core/Units.h"

namespace petiolab {

double LabQuantity::si() const { return parseUnit(unit).toSi(value); }

namespace {

// Speeds and extents: DESIGN.md section 1 (tension 0.05 mm/s to 3 mm, torsion
// 360 °/min to 90 °, bending 5 mm/s to 8 mm; compression, for Poisson's ratio,
// 3 mm/min to 5 mm).
const TestKindTraits kTraits[] = {
    {TestKind::Tension, "tension", "Tension", {"displacement", Dimension::Length, "mm"},
     {"force", Dimension::Force, "N"}, false, true, false, {0.05, "mm/s"}, {3.0, "mm"}, 70.0, 0.0,
     {"displacement", "extension", "elongation", "stroke", "position", "deformation"}, {"force", "load", "tensile force"}},
    {TestKind::Torsion, "torsion", "Torsion", {"angle", Dimension::Angle, "°"},
     {"torque", Dimension::Torque, "N·mm"}, true, true, false, {360.0, "°/min"}, {90.0, "°"}, 70.0, 0.0,
     {"angle", "rotation", "twist", "twist angle", "rotation angle", "theta"}, {"torque", "moment", "torsional moment"}},
    {TestKind::Bending, "bending", "Three-point bending", {"deflection", Dimension::Length, "mm"},
     {"force", Dimension::Force, "N"}, false, false, true, {5.0, "mm/s"}, {8.0, "mm"}, 70.0, 0.0,
     {"deflection", "displacement", "stroke", "position", "deformation"}, {"force", "load", "bending force"}},
    {TestKind::Compression, "compression", "Uniaxial compression", {"displacement", Dimension::Length, "mm"},
     {"force", Dimension::Force, "N"}, false, false, false, {3.0, "mm/min"}, {5.0, "mm"}, 0.0, 2.0,
     {"displacement", "compression", "shortening", "stroke", "position", "deformation"},
     {"force", "load", "compressive force"}},
};

}  // namespace

const TestKindTraits& traitsOf(TestKind kind) {
    for (const TestKindTraits& t : kTraits)
        if (t.kind == kind) return t;
    return kTraits[0];  // unreachable: every enumerator has a row (checked by the tests)
}

const std::vector<TestKind>& allTestKinds() {
    static const std::vector<TestKind> kinds = [] {
        std::vector<TestKind> v;
        for (const TestKindTraits& t : kTraits) v.push_back(t.kind);
        return v;
    }();
    return kinds;
}

std::string testKindChoices() {
    std::string s;
    const auto& kinds = allTestKinds();
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        if (i > 0) s += i + 1 == kinds.size() ? " or " : ", ";
        s += traitsOf(kinds[i]).name;
    }
    return s;
}

}  // namespace petiolab
