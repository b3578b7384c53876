#include "sim/Packing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "core/Error.h"
#include "core/SignificantDigits.h"

namespace petiolab::sim {

std::string toString(PackingKind k) {
    switch (k) {
        case PackingKind::HexagonalClosePacked: return "hcp";
        case PackingKind::SimpleCubic: return "sc";
        case PackingKind::RandomDense: return "random";
    }
    return "hcp";
}

PackingKind parsePackingKind(const std::string& t) {
    if (t == "hcp" || t == "hexagonal") return PackingKind::HexagonalClosePacked;
    if (t == "sc" || t == "cubic" || t == "simple-cubic") return PackingKind::SimpleCubic;
    if (t == "random" || t == "random-dense") return PackingKind::RandomDense;
    throw Error("unknown packing '" + t + "' (known: hcp, sc, random)");
}

namespace {

void lattice(const SectionShape& s, double L, const PackingOptions& o, double inset, Packing& out) {
    const double r = 0.5 * o.diameter_m;
    double y0, y1, z0, z1;
    s.bounds(y0, y1, z0, z1);
    auto keep = [&](const Vec3& c) {
        if (c.x() < r * 0.999 || c.x() > L - r * 0.999) return;
        if (!s.contains(c.y(), c.z(), inset)) return;
        out.centres.push_back(c);
        out.radii.push_back(r);
    };
    if (o.kind == PackingKind::SimpleCubic) {
        const int ny0 = static_cast<int>(std::floor(y0 / o.diameter_m)) - 1, ny1 = static_cast<int>(std::ceil(y1 / o.diameter_m)) + 1;
        const int nz0 = static_cast<int>(std::floor(z0 / o.diameter_m)) - 1, nz1 = static_cast<int>(std::ceil(z1 / o.diameter_m)) + 1;
        const int nx = static_cast<int>(std::floor((L - o.diameter_m) / o.diameter_m + 1e-9)) + 1;
        for (int i = 0; i < nx; ++i)
            for (int k = nz0; k <= nz1; ++k)
                for (int j = ny0; j <= ny1; ++j) keep({r + i * o.diameter_m, j * o.diameter_m, k * o.diameter_m});
        return;
    }
    // Hexagonal close packing (ABAB layers stacked along z): with a = 2r,
    // x = a (i + (j + k mod 2)/2 ... ) written out as the standard HCP coordinates
    // (x, y, z) = r (2i + ((j + k) mod 2), sqrt(3) (j + (k mod 2)/3), 2 sqrt(6)/3 k).
    const double sq3 = std::sqrt(3.0), layer = 2.0 * std::sqrt(6.0) / 3.0;
    const int nk0 = static_cast<int>(std::floor(z0 / (layer * r))) - 1, nk1 = static_cast<int>(std::ceil(z1 / (layer * r))) + 1;
    const int nj0 = static_cast<int>(std::floor(y0 / (sq3 * r))) - 2, nj1 = static_cast<int>(std::ceil(y1 / (sq3 * r))) + 2;
    const int ni = static_cast<int>(std::ceil(L / (2 * r))) + 1;
    for (int k = nk0; k <= nk1; ++k)
        for (int j = nj0; j <= nj1; ++j)
            for (int i = 0; i <= ni; ++i) {
                const int jk = ((j + k) % 2 + 2) % 2, km = (k % 2 + 2) % 2;
                keep({r * (2 * i + jk), r * sq3 * (j + km / 3.0), r * layer * k});
            }
}

void randomDense(const SectionShape& s, double L, const PackingOptions& o, Packing& out) {
    const double r = 0.5 * o.diameter_m;
    const double p = std::clamp(o.polydispersity, 0.0, 0.5);
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    double y0, y1, z0, z1;
    s.bounds(y0, y1, z0, z1);
    // Target solid fraction 0.55: below random close packing (0.64), so the
    // relaxation below reaches an overlap-free state in a few dozen sweeps.
    const double meanVol = 4.0 / 3.0 * std::numbers::pi * r * r * r * (1 + p * p);
    // The region open to centres is the section shrunk by the inset: estimate its
    // area by sampling the bounding box (seeded, so reproducible).
    int hits = 0;
    const int probes = 4000;
    for (int k = 0; k < probes; ++k)
        if (s.contains(y0 + (y1 - y0) * u01(rng), z0 + (z1 - z0) * u01(rng), o.insetFraction * r)) ++hits;
    const double openArea = (y1 - y0) * (z1 - z0) * hits / probes;
    // Solid fraction 0.5 of the region the sphere bodies can occupy (centres' region
    // grown by one radius), below random close packing (0.64) so relaxation succeeds.
    const double grown = std::pow(std::sqrt(openArea) + std::sqrt(std::numbers::pi) * r, 2);
    const int n = static_cast<int>(0.5 * std::min(grown, s.area()) * L / meanVol);
    for (int tries = 0; static_cast<int>(out.centres.size()) < n && tries < 100 * n; ++tries) {
        const double ri = r * (1 + p * (2 * u01(rng) - 1));
        const Vec3 c(ri + (L - 2 * ri) * u01(rng), y0 + (y1 - y0) * u01(rng), z0 + (z1 - z0) * u01(rng));
        if (!s.contains(c.y(), c.z(), o.insetFraction * ri)) continue;
        out.centres.push_back(c);
        out.radii.push_back(ri);
    }
    // Overlap relaxation on a cell grid: each sweep moves every sphere by half of
    // each overlap (Jacobi), refusing moves that leave the outline.
    const int m = static_cast<int>(out.centres.size());
    const double cell = 2 * r * (1 + p);
    const int nx = static_cast<int>(L / cell) + 1, ny = static_cast<int>((y1 - y0) / cell) + 1,
              nz = static_cast<int>((z1 - z0) / cell) + 1;
    std::vector<int> head, next(static_cast<std::size_t>(m));
    std::vector<Vec3> push(static_cast<std::size_t>(m));
    auto cellOf = [&](const Vec3& c, int& ix, int& iy, int& iz) {
        ix = std::clamp(static_cast<int>(c.x() / cell), 0, nx - 1);
        iy = std::clamp(static_cast<int>((c.y() - y0) / cell), 0, ny - 1);
        iz = std::clamp(static_cast<int>((c.z() - z0) / cell), 0, nz - 1);
    };
    for (int sweep = 0; sweep < 1000; ++sweep) {
        head.assign(static_cast<std::size_t>(nx) * ny * nz, -1);
        for (int i = 0; i < m; ++i) {
            int ix, iy, iz;
            cellOf(out.centres[i], ix, iy, iz);
            const std::size_t c = (static_cast<std::size_t>(iz) * ny + iy) * nx + ix;
            next[i] = head[c];
            head[c] = i;
        }
        std::fill(push.begin(), push.end(), Vec3::Zero());
        double worst = 0.0;
        for (int i = 0; i < m; ++i) {
            int ix, iy, iz;
            cellOf(out.centres[i], ix, iy, iz);
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int cx = ix + dx, cy = iy + dy, cz = iz + dz;
                        if (cx < 0 || cy < 0 || cz < 0 || cx >= nx || cy >= ny || cz >= nz) continue;
                        for (int j = head[(static_cast<std::size_t>(cz) * ny + cy) * nx + cx]; j >= 0; j = next[j]) {
                            if (j == i) continue;
                            const Vec3 d = out.centres[i] - out.centres[j];
                            const double dist = d.norm(), rs = out.radii[i] + out.radii[j];
                            if (dist >= rs || dist == 0.0) continue;
                            worst = std::max(worst, (rs - dist) / r);
                            push[i] += 0.5 * (rs - dist) / dist * d;
                        }
                    }
        }
        if (worst < 1e-3) break;
        for (int i = 0; i < m; ++i) {
            // Try the full push, then shorter ones, then only its part along the axis
            // and its part across the radius, so spheres at the outline still move.
            const Vec3 radial = Vec3(0, out.centres[i].y(), out.centres[i].z()).normalized();
            const Vec3 axial(push[i].x(), 0, 0);
            const Vec3 across = push[i] - push[i].dot(radial) * radial;
            for (const Vec3& trial : {Vec3(1.05 * push[i]), Vec3(0.5 * push[i]), Vec3(0.25 * push[i]), across, axial}) {
                Vec3 c = out.centres[i] + trial;
                c.x() = std::clamp(c.x(), out.radii[i], L - out.radii[i]);
                if (s.contains(c.y(), c.z(), o.insetFraction * out.radii[i])) {
                    out.centres[i] = c;
                    break;
                }
            }
        }
    }
    out.bondTolerance = 0.05;  // random: bond near neighbours within 5 % of the radius sum
}

// J / A of the section: mean (y^2 + z^2) over a fine grid of its points,
// about their centroid (the shapes are centred on theirs; the grid's own is
// used so a coarse grid does not shift it).
double polarMomentPerArea(const SectionShape& s) {
    double y0, y1, z0, z1;
    s.bounds(y0, y1, z0, z1);
    const int n = 400;
    double sy = 0, sz = 0, s2 = 0, count = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double y = y0 + (y1 - y0) * (i + 0.5) / n, z = z0 + (z1 - z0) * (j + 0.5) / n;
            if (!s.contains(y, z, 0.0)) continue;
            sy += y, sz += z, s2 += y * y + z * z, count += 1;
        }
    if (count == 0) return 0.0;
    return s2 / count - (sy * sy + sz * sz) / (count * count);
}

double meanSquaredRadius(const Packing& p) {
    double sy = 0, sz = 0, s2 = 0;
    for (const Vec3& c : p.centres) sy += c.y(), sz += c.z(), s2 += c.y() * c.y() + c.z() * c.z();
    const double n = static_cast<double>(p.centres.size());
    return n > 0 ? s2 / n - (sy * sy + sz * sz) / (n * n) : 0.0;
}

}  // namespace

double estimatedSphereCount(const SectionShape& section, double length_m, const PackingOptions& o) {
    const double fraction = o.kind == PackingKind::HexagonalClosePacked ? std::numbers::pi / std::sqrt(18.0)
                            : o.kind == PackingKind::SimpleCubic         ? std::numbers::pi / 6.0
                                                                         : 0.5;
    const double sphere = std::numbers::pi / 6.0 * o.diameter_m * o.diameter_m * o.diameter_m;
    // The equal-moment lattice may keep centres up to half a radius outside
    // the outline (an inset of -0.5 radii): grow the equal-area circle by that
    // much, so the estimate stays an upper bound.
    double grow = 1.0;
    if (o.kind != PackingKind::RandomDense && o.matchSecondMoment && section.area() > 0.0) {
        const double reach = std::sqrt(section.area() / std::numbers::pi);
        grow = std::pow(1.0 + 0.25 * o.diameter_m / reach, 2);
    }
    return fraction * section.area() * grow * length_m / sphere;
}

namespace {
std::string roughly(double v) { return significantDigits(v, 2); }

std::string bytes(double b) {
    const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
    int u = 0;
    while (b >= 1000.0 && u < 6) {
        b /= 1000.0;
        ++u;
    }
    return roughly(b) + " " + units[u];
}
}  // namespace

Packing packExtrudedSection(const SectionShape& section, double length_m, const PackingOptions& o) {
    if (!(o.diameter_m > 0.0) || !std::isfinite(o.diameter_m))
        throw Error("the particle diameter (resolution) must be a positive finite number");
    if (!std::isfinite(length_m) || !std::isfinite(section.area()) || !(section.area() > 0.0))
        throw Error("the specimen's length and section area must be positive finite numbers");
    if (!(length_m > 2 * o.diameter_m)) throw Error("the specimen must be longer than two particle diameters");
    const double estimate = estimatedSphereCount(section, length_m, o);
    if (!(estimate <= o.maxSpheres))
        throw Error("the specimen would need " + roughly(estimate) + " spheres (about " +
                    bytes(estimate * PackingOptions::kBytesPerSphere) + "); the limit is " + roughly(o.maxSpheres) +
                    " spheres (about " + bytes(o.maxSpheres * PackingOptions::kBytesPerSphere) +
                    "): use a coarser resolution (particle diameter " + roughly(o.diameter_m * 1e3) +
                    " mm now) or a smaller specimen");
    Packing out;
    const double r = 0.5 * o.diameter_m;
    if (o.kind == PackingKind::RandomDense) {
        randomDense(section, length_m, o, out);
    } else if (!o.matchSecondMoment) {
        lattice(section, length_m, o, o.insetFraction * r, out);
    } else {
        // The inset whose centres come closest to the section's J / A; the
        // usual half radius wins ties (it keeps the spheres inside the outline).
        const double target = polarMomentPerArea(section);
        double bestError = 0;
        bool first = true;
        for (int k = 0; k <= 40; ++k) {
            const double f = k <= 20 ? 0.5 - 0.05 * k : 0.5 + 0.05 * (k - 20);  // 0.5 first, then out, then in
            if (f < -0.5 - 1e-9 || f > 1.5 + 1e-9) continue;
            Packing trial;
            lattice(section, length_m, o, f * r, trial);
            if (trial.centres.size() < 2) continue;
            const double err = std::abs(meanSquaredRadius(trial) - target);
            if (first || err < bestError - 1e-12 * target) {
                bestError = err;
                out = std::move(trial);
                first = false;
            }
        }
    }
    if (out.centres.size() < 2)
        throw Error("the section is too small for the resolution: fewer than two spheres fit");
    return out;
}

}  // namespace petiolab::sim
