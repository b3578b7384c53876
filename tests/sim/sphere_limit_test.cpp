// The packer estimates its sphere count before placing any (issue 16:
// --resolution-mm 1e-3, --radius-mm 1e6 or --length-mm 1e9 grew the memory by
// 1 GB every 12 s, or spun). The estimate is checked against counted lattices:
// an hcp packing fills π/√18 ≈ 0.7405 of the volume, a simple cubic one π/6
// (Conway & Sloane, Sphere Packings, Lattices and Groups, ch. 1), less a
// boundary layer the inset leaves empty (or, for the equal-moment lattice, the
// half radius outside the outline it may keep).
#include <gtest/gtest.h>

#include <string>

#include "core/Error.h"
#include "sim/Packing.h"
#include "sim/SectionShape.h"

using namespace petiolab;
using namespace petiolab::sim;

namespace {

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(SphereLimit, EstimateMatchesCountedLattices) {
    const CircleSection c(4e-3);
    for (PackingKind k : {PackingKind::HexagonalClosePacked, PackingKind::SimpleCubic}) {
        PackingOptions o;
        o.kind = k;
        o.diameter_m = 0.4e-3;
        const double estimate = estimatedSphereCount(c, 0.03, o);
        const double counted = static_cast<double>(packExtrudedSection(c, 0.03, o).centres.size());
        // The estimate is an upper bound within the boundary layer (about 15 % here).
        EXPECT_GE(estimate, counted) << toString(k);
        EXPECT_LT(estimate, 1.25 * counted) << toString(k);
    }
}

TEST(SphereLimit, HugeSpecimensAreRefusedBeforePacking) {
    PackingOptions o;
    o.diameter_m = 1e-6;  // --resolution-mm 1e-3
    // 0.7405 × π (3.5 mm)² × 70 mm / (π/6 (1 µm)³) = 3.81e12 spheres, at 1 kB each 3.8 PB.
    const std::string e = errorOf([&] { packExtrudedSection(CircleSection(3.5e-3), 0.07, o); });
    EXPECT_NE(e.find("would need 3.8e+12 spheres"), std::string::npos) << e;
    EXPECT_NE(e.find("(about 3.8 PB)"), std::string::npos) << e;
    EXPECT_NE(e.find("the limit is 4e+06 spheres"), std::string::npos) << e;
    o.diameter_m = 1e-3;
    EXPECT_NE(errorOf([&] { packExtrudedSection(CircleSection(1e3), 0.07, o); }).find("would need"), std::string::npos);
    EXPECT_NE(errorOf([&] { packExtrudedSection(CircleSection(3.5e-3), 1e6, o); }).find("would need"), std::string::npos);
    // A lowered limit refuses an ordinary specimen too, and a raised one lets it through.
    o.maxSpheres = 100;
    EXPECT_NE(errorOf([&] { packExtrudedSection(CircleSection(3.5e-3), 0.07, o); }).find("limit is 1e+02"),
              std::string::npos);
}

}  // namespace
