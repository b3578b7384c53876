#pragma once
// Sphere packings that fill an extruded section: x along the specimen, (y, z)
// the section. Regular lattices (hexagonal close-packed, simple cubic) or a
// seeded random dense packing (random placement, then overlap relaxation).
#include <cstdint>
#include <string>
#include <vector>

#include "sim/SectionShape.h"
#include "sim/Vec3.h"

namespace petiolab::sim {

enum class PackingKind { HexagonalClosePacked, SimpleCubic, RandomDense };

std::string toString(PackingKind k);
PackingKind parsePackingKind(const std::string& text);  // "hcp", "sc", "random"; throws Error

struct PackingOptions {
    PackingKind kind = PackingKind::HexagonalClosePacked;
    double diameter_m = 1e-3;     // the model's resolution
    std::uint64_t seed = 1;       // random packing only
    double polydispersity = 0.1;  // random packing: radii uniform in r (1 +- p)
    double insetFraction = 0.5;   // centres at least this many radii inside the outline
    // Lattices: instead of insetFraction, the inset (from -0.5 to +1.5 radii)
    // whose kept centres have the section's own polar second moment per area,
    // mean(y^2 + z^2) = J / A. A few spheres across, centres kept 0.5 radii
    // inside a circle sit nearer the axis than its area does (mean r^2 of a
    // 3.5-across packing 27 % short), so the model's bending and torsion were
    // softer than its tension predicts by that much: a discretisation error,
    // not physics. Matching J / A removes most of it.
    bool matchSecondMoment = true;
};

struct Packing {
    std::vector<Vec3> centres;
    std::vector<double> radii;
    // Distance tolerance for bonding touching spheres: |xi - xj| <= (ri + rj)(1 + tol).
    double bondTolerance = 0.01;
};

Packing packExtrudedSection(const SectionShape& section, double length_m, const PackingOptions& options);

}  // namespace petiolab::sim
