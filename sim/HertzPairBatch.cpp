// Compiled (sim/CMakeLists.txt) without contraction of a*b + c into one fused
// multiply-add (AVX-512 brings FMA with it): a fused operation rounds once instead
// of twice, and the lanes must give the scalar contact path's result bit for bit
// on every instruction set. And without trapping math: the branch-free loop
// computes every alternative (1/m* of an immovable pair, the Coulomb cut of a
// lane that does not slide) and selects; nothing in the solver traps on
// floating-point exceptions, and the selected values are the same IEEE results.

#include "sim/HertzPairBatch.h"

#include <cmath>

#include "sim/Parallel.h"

namespace petiolab::sim {

// Each statement mirrors one of DemWorld::contactPair (unknown normal) or
// HertzMindlinLaw::apply, with the branches turned into selects. Eigen evaluates
// a 3-vector dot product as (a0 b0 + a1 b1) + a2 b2 and a cross product
// component as a_p b_q - a_q b_p: so do the lines below.
// Runtime dispatch (the build has no -march): AVX-512, AVX2 or baseline SSE2.
__attribute__((target_clones("avx512f", "avx2", "default")))
void computeHertzPairs(HertzPairBatch& b, int count, double dt) {
    constexpr double kSqrt56 = 0.91287092917527685576;  // sqrt(5/6), as in HertzMindlinLaw
    PETIOLAB_OMP(omp simd)
    for (int l = 0; l < count; ++l) {
        const double ri = b.ri[l], rj = b.rj[l];
        const double rs = ri + rj;
        const double dx = b.xj[0][l] - b.xi[0][l];
        const double dy = b.xj[1][l] - b.xi[1][l];
        const double dz = b.xj[2][l] - b.xi[2][l];
        const double d2 = (dx * dx + dy * dy) + dz * dz;
        const bool touching = !(d2 >= rs * rs) & (b.sameClamp[l] == 0.0);
        const double dist = std::sqrt(d2);
        const double inv = 1.0 / dist;
        const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
        const double overlap = rs - dist;
        const double lever = ri - 0.5 * overlap;
        const double cix = nx * lever, ciy = ny * lever, ciz = nz * lever;  // contact point - xi
        const double cjx = cix - dist * nx, cjy = ciy - dist * ny, cjz = ciz - dist * nz;  // ... - xj
        // (vj + wj x cj) - (vi + wi x ci)
        const double wjx = b.wj[0][l], wjy = b.wj[1][l], wjz = b.wj[2][l];
        const double wix = b.wi[0][l], wiy = b.wi[1][l], wiz = b.wi[2][l];
        const double rvx = (b.vj[0][l] + (wjy * cjz - wjz * cjy)) - (b.vi[0][l] + (wiy * ciz - wiz * ciy));
        const double rvy = (b.vj[1][l] + (wjz * cjx - wjx * cjz)) - (b.vi[1][l] + (wiz * cix - wix * ciz));
        const double rvz = (b.vj[2][l] + (wjx * cjy - wjy * cjx)) - (b.vi[2][l] + (wix * ciy - wiy * cix));
        const double radius = ri * rj / rs;
        const double im = b.imi[l] + b.imj[l];
        const double invIm = 1.0 / im;
        const double mass = im > 0.0 ? invIm : 0.0;

        // HertzMindlinLaw::apply
        const double E = b.youngs[l];
        const double sqrtRd = std::sqrt(radius * overlap);
        const double sn = 2.0 * E * sqrtRd;
        const double st = 8.0 * b.shear[l] * sqrtRd;
        const double fnElastic = (4.0 / 3.0) * E * sqrtRd * overlap;
        const double vn = (rvx * nx + rvy * ny) + rvz * nz;
        const double dampRoot = 2.0 * kSqrt56 * b.beta[l] * std::sqrt(sn * mass);
        const double fn = fnElastic + dampRoot * vn;
        const double vtx = rvx - vn * nx, vty = rvy - vn * ny, vtz = rvz - vn * nz;
        // projectOntoTangentPlane: the stored spring keeps its length in the new tangent plane.
        double sx = b.springIn[0][l], sy = b.springIn[1][l], sz = b.springIn[2][l];
        const double len2 = (sx * sx + sy * sy) + sz * sz;
        const double sd = (sx * nx + sy * ny) + sz * nz;
        const double px = sx - sd * nx, py = sy - sd * ny, pz = sz - sd * nz;
        const double newLen2 = (px * px + py * py) + pz * pz;
        const double rescale = std::sqrt(len2 / newLen2);
        const bool project = len2 != 0.0;
        const bool scaled = newLen2 > 0.0;
        const double qx = px * rescale, qy = py * rescale, qz = pz * rescale;
        sx = project ? (scaled ? qx : px) : sx;
        sy = project ? (scaled ? qy : py) : sy;
        sz = project ? (scaled ? qz : pz) : sz;
        const double stdt = st * dt;
        sx = sx - stdt * vtx;
        sy = sy - stdt * vty;
        sz = sz - stdt * vtz;
        const double dampT = dampRoot * b.shearRoot[l];
        double ftx = sx + dampT * vtx, fty = sy + dampT * vty, ftz = sz + dampT * vtz;
        const double limit = b.friction[l] * (fnElastic < 0.0 ? 0.0 : fnElastic);
        const double ft2 = (ftx * ftx + fty * fty) + ftz * ftz;
        // Sliding: the spring holds exactly the Coulomb force (or, with no spring, the
        // damping force is cut to it).
        const bool sliding = ft2 > limit * limit;
        const double spring2 = (sx * sx + sy * sy) + sz * sz;
        const bool haveSpring = spring2 > 0.0;
        const double springCut = limit / std::sqrt(spring2);
        const double forceCut = limit / std::sqrt(ft2);
        const double ux = sx * springCut, uy = sy * springCut, uz = sz * springCut;
        const double csx = haveSpring ? ux : 0.0;
        const double csy = haveSpring ? uy : 0.0;
        const double csz = haveSpring ? uz : 0.0;
        const double gx = ftx * forceCut, gy = fty * forceCut, gz = ftz * forceCut;
        ftx = sliding ? (haveSpring ? csx : gx) : ftx;
        fty = sliding ? (haveSpring ? csy : gy) : fty;
        ftz = sliding ? (haveSpring ? csz : gz) : ftz;
        sx = sliding ? csx : sx;
        sy = sliding ? csy : sy;
        sz = sliding ? csz : sz;
        const double Fx = fn * nx + ftx, Fy = fn * ny + fty, Fz = fn * nz + ftz;

        // contactPair's accumulators start at zero: fj = 0 + F, ti = 0 - ci x F, tj = 0 + cj x F.
        const double ox = 0.0 + Fx, oy = 0.0 + Fy, oz = 0.0 + Fz;
        const double tix = 0.0 - (ciy * Fz - ciz * Fy), tiy = 0.0 - (ciz * Fx - cix * Fz), tiz = 0.0 - (cix * Fy - ciy * Fx);
        const double tjx = 0.0 + (cjy * Fz - cjz * Fy), tjy = 0.0 + (cjz * Fx - cjx * Fz), tjz = 0.0 + (cjx * Fy - cjy * Fx);
        b.fj[0][l] = touching ? ox : 0.0;
        b.fj[1][l] = touching ? oy : 0.0;
        b.fj[2][l] = touching ? oz : 0.0;
        b.ti[0][l] = touching ? tix : 0.0;
        b.ti[1][l] = touching ? tiy : 0.0;
        b.ti[2][l] = touching ? tiz : 0.0;
        b.tj[0][l] = touching ? tjx : 0.0;
        b.tj[1][l] = touching ? tjy : 0.0;
        b.tj[2][l] = touching ? tjz : 0.0;
        b.spring[0][l] = touching ? sx : 0.0;  // apart: the history is forgotten
        b.spring[1][l] = touching ? sy : 0.0;
        b.spring[2][l] = touching ? sz : 0.0;
        b.touching[l] = touching ? 1.0 : 0.0;
    }
}

}  // namespace petiolab::sim
