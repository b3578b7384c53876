#include "core/TestKindTraits.h"

#include "core/Units.h"

namespace petiolab {

double LabQuantity::si() const { return parseUnit(unit).toSi(value); }

namespace {

// Speeds, extents and the span: DESIGN.md section 1 (tension 0.05 mm/s to
// 3 mm, torsion 360 °/min to 90 °, bending 5 mm/s to 8 mm over a 50 mm span;
// compression, for Poisson's ratio, 3 mm/min to 5 mm; the petioles 70 mm).
// Built on first use, not at load time: the defaults of other types read it
// (SpecimenGeometry, SimulationProtocol), and a static object of one of them
// in another file could otherwise be initialised before this table.
const std::vector<TestKindTraits>& table() {
    static const std::vector<TestKindTraits> kTraits = {
        {TestKind::Tension, "tension", "Tension", {"displacement", Dimension::Length, "mm"},
         {"force", Dimension::Force, "N"}, false, true, false, {0.05, "mm/s"}, {3.0, "mm"}, 70.0, 0.0, 0.0,
         {"displacement", "extension", "elongation", "stroke", "position", "deformation"}, {"force", "load", "tensile force"}},
        {TestKind::Torsion, "torsion", "Torsion", {"angle", Dimension::Angle, "°"},
         {"torque", Dimension::Torque, "N·mm"}, true, true, false, {360.0, "°/min"}, {90.0, "°"}, 70.0, 0.0, 0.0,
         {"angle", "rotation", "twist", "twist angle", "rotation angle", "theta"}, {"torque", "moment", "torsional moment"}},
        {TestKind::Bending, "bending", "Three-point bending", {"deflection", Dimension::Length, "mm"},
         {"force", Dimension::Force, "N"}, false, false, true, {5.0, "mm/s"}, {8.0, "mm"}, 70.0, 0.0, 50.0,
         {"deflection", "displacement", "stroke", "position", "deformation"}, {"force", "load", "bending force"}},
        {TestKind::Compression, "compression", "Uniaxial compression", {"displacement", Dimension::Length, "mm"},
         {"force", Dimension::Force, "N"}, false, false, false, {3.0, "mm/min"}, {5.0, "mm"}, 0.0, 2.0, 0.0,
         {"displacement", "compression", "shortening", "stroke", "position", "deformation"},
         {"force", "load", "compressive force"}},
    };
    return kTraits;
}

}  // namespace

const TestKindTraits& traitsOf(TestKind kind) {
    for (const TestKindTraits& t : table())
        if (t.kind == kind) return t;
    return table().front();  // unreachable: every enumerator has a row (checked by the tests)
}

const std::vector<TestKind>& allTestKinds() {
    static const std::vector<TestKind> kinds = [] {
        std::vector<TestKind> v;
        for (const TestKindTraits& t : table()) v.push_back(t.kind);
        return v;
    }();
    return kinds;
}

double studyLength_m() { return traitsOf(TestKind::Tension).defaultLength_mm * 1e-3; }
double studySpan_m() { return traitsOf(TestKind::Bending).studySpan_mm * 1e-3; }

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
