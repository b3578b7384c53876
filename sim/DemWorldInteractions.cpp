// The force loop of DemWorld (its pairs and bonds; walls, damping and the rest of
// the step are in DemWorld.cpp): split out to keep each file readable. The
// instances for the law combinations DemWorld::initialize() picks are
// instantiated explicitly at the end.
#include <algorithm>
#include <type_traits>

#include "sim/BondLaneBatch.h"
#include "sim/ConstantTorqueRolling.h"
#include "sim/DemWorld.h"
#include "sim/HertzMindlinLaw.h"
#include "sim/HertzPairBatch.h"
#include "sim/ParallelBondLaw.h"
#include "sim/Parallel.h"

namespace petiolab::sim {
// One contact: adds the force on j and the torques on i and j to fj, ti, tj
// (the force on i is -fj); false when the spheres do not touch. `known` says that
// dist and n are already computed (by the pair's bond).
template <class C, class R>
inline bool DemWorld::contactPair(const C& contact, const R& rolling, int i, int j, ContactHistory& h, bool known,
                                  double dist, const Vec3& nKnown, Vec3& fj, Vec3& ti, Vec3& tj) {
    const Particles& p = particles_;
    const double rs = p.radius[i] + p.radius[j];
    Vec3 n = nKnown;
    if (!known) {
        const Vec3 d = p.x[j] - p.x[i];
        const double d2 = d.squaredNorm();
        if (d2 >= rs * rs) {
            h = ContactHistory{};
            return false;
        }
        dist = std::sqrt(d2);
        n = d * (1.0 / dist);
    } else if (dist >= rs) {
        h = ContactHistory{};
        return false;
    }
    if (p.group[i] >= 0 && p.group[i] == p.group[j]) {  // inside one clamp: no contact
        h = ContactHistory{};
        return false;
    }
    const double overlap = rs - dist;
    const Vec3 ci = n * (p.radius[i] - 0.5 * overlap);  // contact point relative to i
    const Vec3 cj = ci - dist * n;                       // ... and to j
    ContactKinematics k;
    k.overlap = overlap;
    k.normal = n;
    k.relVelocity = (p.v[j] + p.w[j].cross(cj)) - (p.v[i] + p.w[i].cross(ci));
    k.relOmega = p.w[j] - p.w[i];
    k.radius = p.radius[i] * p.radius[j] / rs;
    const double im = p.invMass[i] + p.invMass[j];
    k.mass = im > 0.0 ? 1.0 / im : 0.0;
    if constexpr (!std::is_same_v<R, NoRolling>) {  // only rolling laws read the effective inertia
        const double ii = p.invInertia[i] + p.invInertia[j];
        k.inertia = ii > 0.0 ? 1.0 / ii : 0.0;
    }
    k.dt = incrementDt_;
    const PairCoefficients& coef = materials_.pair(p.material[i], p.material[j]);
    ContactResponse r;
    if constexpr (std::is_same_v<C, HertzMindlinLaw>) HertzMindlinLaw::apply(coef, k, h, r);
    else contact.evaluate(coef, k, h, r);
    fj += r.force;
    ti -= ci.cross(r.force);
    tj += cj.cross(r.force);
    if constexpr (!std::is_same_v<R, NoRolling>) {
        const double kn = rolling.needsNormalStiffness() ? contact.normalStiffness(coef, overlap, k.radius) : 0.0;
        const Vec3 roll = rolling.torque(coef, k, r.normalForce, kn, h);
        ti -= roll;
        tj += roll;
    }
    return true;
}

void DemWorld::gatherBondLanes(const int* ks, int count, BondLaneBatch& lb) const {
    const Particles& p = particles_;
    constexpr int W = BondLaneBatch::W;
    // Field by field over the lanes (one array's base pointer live at a time: the
    // copy is load/store bound, and spilling eight base pointers cost more).
    int I[W], J[W];
    const Bond* bond[W];
    for (int l = 0; l < W; ++l) {  // unused lanes repeat lane 0 (finite numbers, ignored)
        bond[l] = &bonds_[static_cast<std::size_t>(ks[l < count ? l : 0])];
        I[l] = bond[l]->i;
        J[l] = bond[l]->j;
    }
    auto copyPair = [&](const Vec3* src, double (&toI)[3][W], double (&toJ)[3][W]) {
        for (int l = 0; l < W; ++l) {
            const Vec3& a = src[I[l]];
            const Vec3& b = src[J[l]];
            toI[0][l] = a[0];
            toI[1][l] = a[1];
            toI[2][l] = a[2];
            toJ[0][l] = b[0];
            toJ[1][l] = b[1];
            toJ[2][l] = b[2];
        }
    };
    copyPair(p.x.data(), lb.xi, lb.xj);
    copyPair(xPrev_.data(), lb.pi, lb.pj);
    copyPair(p.v.data(), lb.vi, lb.vj);
    copyPair(p.w.data(), lb.wi, lb.wj);
    for (int l = 0; l < W; ++l) {
        const Bond& b = *bond[l];
        const int i = I[l], j = J[l];
        for (int a = 0; a < 3; ++a) {
            lb.shearForce[a][l] = b.shearForce[a];
            lb.bendMoment[a][l] = b.bendMoment[a];
            lb.contactShear[a][l] = b.contactShear[a];
        }
        lb.ri[l] = p.radius[i];
        lb.rj[l] = p.radius[j];
        lb.invMassSum[l] = p.invMass[i] + p.invMass[j];
        lb.invInertiaSum[l] = p.invInertia[i] + p.invInertia[j];
        lb.contactAllowed[l] = p.group[i] >= 0 && p.group[i] == p.group[j] ? 0.0 : 1.0;
        lb.intact[l] = b.broken == BondBreakMode::None ? 1.0 : 0.0;
        lb.normalForce[l] = b.normalForce;
        lb.twistMoment[l] = b.twistMoment;
        // One property set and one sphere material (the usual specimen): every lane's
        // key is 0, and the materials are not even read.
        const long nm = materials_.count();
        const long key = uniformBonds_ ? 0 : (static_cast<long>(b.property) * nm + p.material[i]) * nm + p.material[j];
        if (lb.constantsKey[l] == key) continue;
        lb.constantsKey[l] = key;
        const int mi = p.material[i], mj = p.material[j];
        const BondConstants& c = bondConstants_[b.property];
        lb.kn[l] = c.kn;
        lb.kt[l] = c.kt;
        lb.ktw[l] = c.ktw;
        lb.kb[l] = c.kb;
        lb.invArea[l] = c.invArea;
        lb.bendFactor[l] = c.bendFactor;
        lb.twistFactor[l] = c.twistFactor;
        lb.normalStrength[l] = c.props.normalStrength_Pa;
        lb.shearStrength[l] = c.props.shearStrength_Pa;
        const PairCoefficients& pc = materials_.pair(mi, mj);
        lb.youngs[l] = pc.effectiveYoungs_Pa;
        lb.shear[l] = pc.effectiveShear_Pa;
        lb.beta[l] = pc.beta;
        lb.shearRoot[l] = pc.shearToNormalStiffnessRoot;
        lb.friction[l] = pc.friction;
        lb.rollingFriction[l] = pc.rollingFriction;
    }
}

// Writes the lanes' new bond state back and adds their forces in bond order (the
// order of the one-bond-at-a-time path); a lane flagged needsScalar is done by
// `scalarBond` instead, in its place in the order. Returns whether a bond broke.
template <class ScalarBond>
bool DemWorld::scatterBondLanes(const int* ks, int count, const BondLaneBatch& lb, ScalarBond& scalarBond,
                                BondPathCounts& counts) {
    Particles& p = particles_;
    bool broke = false;
    for (int l = 0; l < count; ++l) {
        const int k = ks[l];
        if (lb.needsScalar[l] != 0.0) {
            broke |= scalarBond(k);
            ++counts.scalar;
            continue;
        }
        ++counts.lanes;
        Bond& b = bonds_[static_cast<std::size_t>(k)];
        for (int a = 0; a < 3; ++a) {
            b.shearForce[a] = lb.shearForce[a][l];
            b.bendMoment[a] = lb.bendMoment[a][l];
            b.contactShear[a] = lb.contactShear[a][l];
        }
        b.normalForce = lb.normalForce[l];
        b.twistMoment = lb.twistMoment[l];
        if (lb.broke[l] != 0.0) {
            b.broken = lb.brokeNormal[l] != 0.0 ? BondBreakMode::Normal : BondBreakMode::Shear;
            b.justBroke = 1;
            broke = true;
        }
        const Vec3 fj(lb.fj[0][l], lb.fj[1][l], lb.fj[2][l]);
        p.f[b.i] -= fj;
        p.f[b.j] += fj;
        p.t[b.i] += Vec3(lb.ti[0][l], lb.ti[1][l], lb.ti[2][l]);
        p.t[b.j] += Vec3(lb.tj[0][l], lb.tj[1][l], lb.tj[2][l]);
    }
    return broke;
}

template <class C, class R, class B>
void DemWorld::interactions() {
    const C& contact = static_cast<const C&>(*contact_);
    const R& rolling = static_cast<const R&>(*rolling_);
    const B& bondLaw = static_cast<const B&>(*bondLaw_);
    Particles& p = particles_;
    const auto& rowStart = neighbors_.rowStart();
    const auto& second = neighbors_.secondOf();
    auto& shearHist = neighbors_.shear();
    const bool rollingHistory = !bondRolling_.empty();

    const bool bondDamping = bondNeedsReducedMass();
    auto doBond = [&](int k) -> bool {
        Bond& b = bonds_[static_cast<std::size_t>(k)];
        const int i = b.i, j = b.j;
        double mRed = 0.0, iRed = 0.0;
        if (bondDamping) {
            const double im = p.invMass[i] + p.invMass[j];
            const double ii = p.invInertia[i] + p.invInertia[j];
            mRed = im > 0 ? 1.0 / im : 0.0;
            iRed = ii > 0 ? 1.0 / ii : 0.0;
        }
        const BondKinematics kin{p.x[i], p.x[j], xPrev_[i], xPrev_[j], p.v[i], p.v[j], p.w[i], p.w[j],
                                 p.radius[i], p.radius[j], incrementDt_, mRed, iRed};
        BondResponse r;
        const bool wasIntact = b.broken == BondBreakMode::None;
        if constexpr (std::is_same_v<B, ParallelBondLaw>) bondLaw.apply(b, bondConstants_[b.property], kin, r);
        else bondLaw.update(b, bondConstants_[b.property], kin, r);
        Vec3 fj = Vec3::Zero(), ti = Vec3::Zero(), tj = Vec3::Zero();
        bool any = false;
        if (wasIntact && !r.justBroke) {
            // Lever arms: contact point - xi = leverI n, contact point - xj = -leverJ n.
            const Vec3 nxF = r.normal.cross(r.forceOnJ);
            fj = r.forceOnJ;
            ti = -r.leverI * nxF - r.coupleOnJ;
            tj = -r.leverJ * nxF + r.coupleOnJ;
            any = true;
        }
        // The bonded pair's own contact (the study keeps Hertz-Mindlin between bonded spheres).
        ContactHistory h{b.contactShear, rollingHistory ? bondRolling_[static_cast<std::size_t>(k)] : Vec3::Zero()};
        any |= contactPair(contact, rolling, i, j, h, true, r.distance, r.normal, fj, ti, tj);
        b.contactShear = h.shear;
        if (rollingHistory) bondRolling_[static_cast<std::size_t>(k)] = h.rolling;
        if (any) {
            p.f[i] -= fj;
            p.f[j] += fj;
            p.t[i] += ti;
            p.t[j] += tj;
        }
        if (r.justBroke) b.justBroke = 1;
        return r.justBroke;
    };
    // Sphere i's unbonded neighbour pairs, one at a time.
    auto pairsOf = [&](int i) {
        for (int k = rowStart[i]; k < rowStart[i + 1]; ++k) {
            const int j = second[k];
            Vec3 fj = Vec3::Zero(), ti = Vec3::Zero(), tj = Vec3::Zero();
            ContactHistory h = neighbors_.history(k);
            const bool touching = contactPair(contact, rolling, i, j, h, false, 0.0, Vec3::Zero(), fj, ti, tj);
            neighbors_.setHistory(k, h);
            if (!touching) continue;
            p.f[i] -= fj;
            p.f[j] += fj;
            p.t[i] += ti;
            p.t[j] += tj;
        }
    };

    const auto& start = slabs_.start();
    const auto& items = slabs_.items();
    // The hot combination (Hertz-Mindlin, no rolling law): a slab's neighbour pairs
    // are evaluated in SIMD batches (HertzPairBatch) and scattered in their own
    // order, exactly as pairsOf does one by one.
    const int materialCount = materials_.count();
    const bool oneMaterial = materialCount == 1, anyGroups = !groups_.empty();
    const PairCoefficients* pairTable = &materials_.pair(0, 0);
    auto pairsOfSlabBatched = [&](int slab) {
        constexpr int kLanes = HertzPairBatch::kLanes;
        HertzPairBatch b;
        int laneCoef[kLanes];  // which material pair a lane's coefficients hold (most runs: one for all)
        std::fill(laneCoef, laneCoef + kLanes, -1);
        int lanes = 0;
        // Raw pointers, loaded once: through the lambdas' captured references the
        // compiler would reload every vector's data pointer at every lane.
        const Vec3* const X = p.x.data();
        const Vec3* const V = p.v.data();
        const Vec3* const W = p.w.data();
        const double* const radius = p.radius.data();
        const double* const invMass = p.invMass.data();
        Vec3* const F = p.f.data();
        Vec3* const T = p.t.data();
        const int* const material = p.material.data();
        const int* const group = p.group.data();
        Vec3* const H = shearHist.data();
        const int* const rows = rowStart.data();
        const int* const partners = second.data();
        auto flush = [&] {
            if (lanes == 0) return;
            // Pad to whole vectors with copies of the last pair (results ignored).
            const int padded = std::min(kLanes, (lanes + 7) & ~7);
            for (int l = lanes; l < padded; ++l) {
                copyHertzLane(b, lanes - 1, l);
                laneCoef[l] = laneCoef[lanes - 1];
            }
            computeHertzPairs(b, padded, incrementDt_);
            // Sphere i's force and torque stay in registers over its run of lanes
            // (its partners j > i are other spheres): the same sums in the same order.
            int cur = -1;
            Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
            auto leave = [&] {
                if (cur < 0) return;
                F[cur] = fi;
                T[cur] = ti;
                cur = -1;
            };
            for (int l = 0; l < lanes; ++l) {
                H[b.pair[l]] = {b.spring[0][l], b.spring[1][l], b.spring[2][l]};
                if (b.touching[l] == 0.0) continue;
                const int i = b.i[l], j = b.j[l];
                if (i != cur) {
                    leave();
                    cur = i;
                    fi = F[i];
                    ti = T[i];
                }
                const Vec3 fj(b.fj[0][l], b.fj[1][l], b.fj[2][l]);
                fi -= fj;
                F[j] += fj;
                ti += Vec3(b.ti[0][l], b.ti[1][l], b.ti[2][l]);
                T[j] += Vec3(b.tj[0][l], b.tj[1][l], b.tj[2][l]);
            }
            leave();
            lanes = 0;
        };
        for (int q = start[slab]; q < start[slab + 1]; ++q) {
            const int i = items[q];
            const int kEnd = rows[i + 1];
            if (rows[i] >= kEnd) continue;
            // One material and no clamps (a packing): no material or group reads at all.
            const int coefRow = oneMaterial ? 0 : material[i] * materialCount;
            const int gi = anyGroups ? group[i] : -1;
            // What the pairs read of sphere i, once for its row.
            const Vec3 xi = X[i], vi = V[i], wi = W[i];
            const double ri = radius[i], imi = invMass[i];
            for (int k = rows[i]; k < kEnd; ++k) {
                if (lanes == kLanes) flush();
                const int j = partners[k];
                const int l = lanes++;
                b.i[l] = i;
                b.j[l] = j;
                b.pair[l] = k;
                const Vec3& xj = X[j];
                const Vec3& vj = V[j];
                const Vec3& wj = W[j];
                const Vec3& sh = H[k];
                for (int c = 0; c < 3; ++c) {
                    b.xi[c][l] = xi[c];
                    b.xj[c][l] = xj[c];
                    b.vi[c][l] = vi[c];
                    b.vj[c][l] = vj[c];
                    b.wi[c][l] = wi[c];
                    b.wj[c][l] = wj[c];
                    b.springIn[c][l] = sh[c];
                }
                b.ri[l] = ri;
                b.rj[l] = radius[j];
                b.imi[l] = imi;
                b.imj[l] = invMass[j];
                b.sameClamp[l] = gi >= 0 && gi == group[j] ? 1.0 : 0.0;
                const int coef = oneMaterial ? 0 : coefRow + material[j];
                if (laneCoef[l] != coef) {
                    const PairCoefficients& pc = pairTable[coef];
                    b.youngs[l] = pc.effectiveYoungs_Pa;
                    b.shear[l] = pc.effectiveShear_Pa;
                    b.beta[l] = pc.beta;
                    b.shearRoot[l] = pc.shearToNormalStiffnessRoot;
                    b.friction[l] = pc.friction;
                    laneCoef[l] = coef;
                }
            }
        }
        flush();
    };

    // The hot bond laws run a slab's bonds through SIMD lanes, a chunk at a time.
    constexpr bool laneLaws = std::is_same_v<C, HertzMindlinLaw> && std::is_same_v<B, ParallelBondLaw> &&
                              (std::is_same_v<R, NoRolling> || std::is_same_v<R, ConstantTorqueRolling>);
    BondLaneSettings laneSettings;
    laneSettings.dt = incrementDt_;
    laneSettings.constantTorqueRolling = std::is_same_v<R, ConstantTorqueRolling>;
    if constexpr (std::is_same_v<B, ParallelBondLaw>) laneSettings.dampingRatio = bondLaw.dampingRatio();
    // GCC 12 does not vectorise the loop with both bond damping and rolling (the
    // lanes then run one at a time, slower than the reference): Auto skips it.
    const bool lanesVectorised = !(laneSettings.dampingRatio > 0.0 && laneSettings.constantTorqueRolling);
    const bool bondLanes = laneLaws && !rollingHistory &&
                           (settings_.bondPath == BondPath::Lanes ||
                            (settings_.bondPath == BondPath::Auto && lanesVectorised && bondLanesPay()));
    // Per thread: its lanes (scratch) and how its bonds were updated.
    struct ThreadScratch {
        BondLaneBatch lanes;
        BondPathCounts counts;
    };
    auto bondsOfSlab = [&](int s, ThreadScratch& scratch) -> bool {
        bool broke = false;
        const int* ks = slabBonds_.data();
        const int first = slabBondStart_[static_cast<std::size_t>(s)], last = slabBondStart_[static_cast<std::size_t>(s + 1)];
        if (bondLanes) {
            BondLaneBatch& lb = scratch.lanes;
            for (int q = first; q < last; q += BondLaneBatch::W) {
                const int count = std::min(BondLaneBatch::W, last - q);
                gatherBondLanes(ks + q, count, lb);
                evaluateBondLanes(lb, laneSettings);
                broke |= scatterBondLanes(ks + q, count, lb, doBond, scratch.counts);
            }
        } else {
            for (int q = first; q < last; ++q) broke |= doBond(ks[q]);
            scratch.counts.scalar += last - first;
        }
        return broke;
    };
    // A slab: its spheres' neighbour pairs, then its bonds.
    auto doSlab = [&](int s, ThreadScratch& scratch) -> int {
        if constexpr (std::is_same_v<C, HertzMindlinLaw> && std::is_same_v<R, NoRolling>) {
            pairsOfSlabBatched(s);
        } else {
            for (int q = start[s]; q < start[s + 1]; ++q) pairsOf(items[q]);
        }
        return bondsOfSlab(s, scratch) ? 1 : 0;
    };
    auto addCounts = [&](const BondPathCounts& c) {
        bondPaths_.lanes += c.lanes;
        bondPaths_.scalar += c.scalar;
    };
    const int slabs = slabs_.slabCount();
    const bool parallelWorth = settings_.threads > 1 && p.size() >= settings_.parallelThreshold && slabs >= 3;
    int broke = 0;
    if (parallelWorth) {
        for (int colour = 0; colour < 3; ++colour) {
            PETIOLAB_OMP(omp parallel num_threads(settings_.threads))
            {
                ThreadScratch scratch;
                PETIOLAB_OMP(omp for schedule(dynamic, 1) reduction(| : broke))
                for (int s = colour; s < slabs; s += 3) broke |= doSlab(s, scratch);
                PETIOLAB_OMP(omp critical(petiolab_bond_counts))
                addCounts(scratch.counts);
            }
        }
    } else {
        // One thread: the slabs as a wavefront 0 | 3 1 | 6 4 2 | 9 7 5 ..., which
        // visits each sphere's three source slabs (its own and the two beside it) in
        // the order of their colours, as the colour-by-colour sweep does: the same
        // sums in the same order, with the data of neighbouring slabs still in cache
        // (the sweep streams the whole system through the cache three times).
        ThreadScratch scratch;
        for (int wave = 0; 3 * wave - 4 < slabs; ++wave)
            for (const int s : {3 * wave, 3 * wave - 2, 3 * wave - 4})
                if (s >= 0 && s < slabs) broke |= doSlab(s, scratch);
        addCounts(scratch.counts);
    }
    for (int k : bondTail_) broke |= doBond(k) ? 1 : 0;
    bondPaths_.scalar += static_cast<long>(bondTail_.size());
    anyBroke_ = broke != 0;
}

template void DemWorld::interactions<ContactLaw, RollingLaw, BondLaw>();
template void DemWorld::interactions<HertzMindlinLaw, NoRolling, ParallelBondLaw>();
template void DemWorld::interactions<HertzMindlinLaw, ConstantTorqueRolling, ParallelBondLaw>();

}  // namespace petiolab::sim
