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
    // Refuse a packing estimated to hold more spheres than this before placing
    // any (issue 16: --resolution-mm 1e-3 or --length-mm 1e9 grew the memory
    // by 1 GB every 12 s). A sphere with its ~6 bonds, neighbour-list entries
    // and history takes about kBytesPerSphere in the solver (measured 0.7 kB).
    double maxSpheres = kDefaultMaxSpheres;
    static constexpr double kDefaultMaxSpheres = 4e6;
    static constexpr double kBytesPerSphere = 1000.0;
    // Lattices: instead of insetFraction, the inset (from -0.5 to +1.5 radii)
    // whose kept centres have the section's own polar second moment per area,
    // mean(y^2 + z^2) = J / A. A few spheres across, centres kept 0.5 radii
    // inside a circle sit nearer the axis than its area does (mean r^2 of a
    // 3.5-across packing 27 % short), so the model's bending and torsion were
    // softer than its tension predicts by that much: a discretisation error,
    // not physics. Matching J / A removes most of it.
    bool matchSecondMoment = true;
};

// Spheres the packing would hold: solid fraction (hcp 0.74, sc 0.52, random
// 0.5) × section area × length / sphere volume. Computed before any is placed.
double estimatedSphereCount(const SectionShape& section, double length_m, const PackingOptions& options);

struct Packing {
    std::vector<Vec3> centres;
    std::vector<double> radii;
    // Distance tolerance for bonding touching spheres: |xi - xj| <= (ri + rj)(1 + tol).
    double bondTolerance = 0.01;
};

// Throws Error (with the estimated count and memory) beyond options.maxSpheres.
Packing packExtrudedSection(const SectionShape& section, double length_m, const PackingOptions& options);

}  // namespace petiolab::sim
