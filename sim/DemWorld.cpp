#include "sim/DemWorld.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <type_traits>

#include "core/Error.h"
#include "sim/ConstantTorqueRolling.h"
#include "sim/BondLaneBatch.h"
#include "sim/HertzMindlinLaw.h"
#include "sim/HertzPairBatch.h"
#include "sim/ParallelBondLaw.h"
#include "sim/Parallel.h"

namespace petiolab::sim {

DemWorld::DemWorld(MaterialTable materials, std::unique_ptr<ContactLaw> contact, std::unique_ptr<RollingLaw> rolling,
                   std::unique_ptr<BondLaw> bond, WorldSettings settings)
    : materials_(std::move(materials)),
      contact_(std::move(contact)),
      rolling_(rolling ? std::move(rolling) : std::make_unique<NoRolling>()),
      bondLaw_(bond ? std::move(bond) : std::make_unique<ParallelBondLaw>()),
      settings_(settings) {
    if (!contact_) throw Error("a DEM world needs a contact law");
    if (materials_.count() == 0) throw Error("a DEM world needs at least one material");
    setThreads(settings_.threads);
}

void DemWorld::setThreads(int threads) {
    settings_.threads = std::max(1, threads);
    neighbors_.setThreads(settings_.threads);
    neighbors_.setParallelThreshold(settings_.parallelThreshold);
}

void DemWorld::setParallelThreshold(int items) {
    settings_.parallelThreshold = std::max(0, items);
    neighbors_.setParallelThreshold(settings_.parallelThreshold);
}

void DemWorld::setTimeStep(double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) throw Error("the time step must be positive");
    settings_.timeStep_s = dt;
    if (initialized_) incrementDt_ = dt;
}

int DemWorld::addWall(const Wall& wall) {
    materials_.material(wall.material);
    walls_.push_back(wall);
    initialized_ = false;
    return wallCount() - 1;
}

int DemWorld::addGroup(KinematicGroup group) {
    const int id = groupCount();
    group.axis.normalize();
    for (int m : group.members) {
        if (m < 0 || m >= particles_.size()) throw Error("kinematic group '" + group.name + "' names a missing sphere");
        if (particles_.group[m] >= 0) throw Error("a sphere cannot belong to two kinematic groups");
        particles_.group[m] = id;
    }
    groups_.push_back(std::move(group));
    initialized_ = false;
    return id;
}

int DemWorld::addBond(int i, int j, const BondProperties& props) {
    if (i == j || i < 0 || j < 0 || i >= particles_.size() || j >= particles_.size())
        throw Error("a bond needs two different existing spheres");
    if (!(props.radius_m > 0.0)) throw Error("a bond needs a positive radius");
    Bond b;
    b.i = std::min(i, j);
    b.j = std::max(i, j);
    // Property sets repeat (one per material and radius): the last few are the
    // likely match, and a miss only costs a table entry.
    std::size_t k = bondConstants_.size();
    for (std::size_t back = 0; back < std::min<std::size_t>(8, bondConstants_.size()); ++back)
        if (bondConstants_[bondConstants_.size() - 1 - back].props == props) {
            k = bondConstants_.size() - 1 - back;
            break;
        }
    if (k == bondConstants_.size()) bondConstants_.push_back(BondConstants::from(props));
    b.property = static_cast<std::uint32_t>(k);
    if (!bonds_.empty()) {
        const Bond& last = bonds_.back();
        if (b.i < last.i || (b.i == last.i && b.j <= last.j)) bondsSorted_ = false;
    }
    bonds_.push_back(b);
    initialized_ = false;
    return static_cast<int>(bonds_.size()) - 1;
}

void DemWorld::initialize() {
    if (!(settings_.timeStep_s > 0.0)) throw Error("set a positive time step before running");
    const int n = particles_.size();
    const std::size_t nb = bonds_.size();
    // Bonds by their lower sphere, each run sorted by the upper one.
    bondRowStart_.assign(static_cast<std::size_t>(n + 1), 0);
    for (const Bond& b : bonds_) ++bondRowStart_[static_cast<std::size_t>(b.i + 1)];
    for (int i = 0; i < n; ++i) bondRowStart_[i + 1] += bondRowStart_[i];
    bondOrder_.clear();
    if (!bondsSorted_) {
        bondOrder_.resize(nb);
        for (std::size_t k = 0; k < nb; ++k) bondOrder_[k] = static_cast<int>(k);
        std::stable_sort(bondOrder_.begin(), bondOrder_.end(), [&](int a, int b) {
            return bonds_[a].i != bonds_[b].i ? bonds_[a].i < bonds_[b].i : bonds_[a].j < bonds_[b].j;
        });
        bondOrder_.shrink_to_fit();
    }
    bondRolling_.assign(rolling_->keepsHistory() ? nb : 0, Vec3::Zero());
    uniformBonds_ = bondConstants_.size() <= 1 &&
                    std::adjacent_find(particles_.material.begin(), particles_.material.end(), std::not_equal_to<>()) ==
                        particles_.material.end();
    xPrev_ = particles_.x;
    wallReaction_.assign(walls_.size(), Vec3::Zero());
    if (wallContacts_.size() != walls_.size()) wallContacts_.assign(walls_.size(), WallContacts{});
    lastPower_.assign(groups_.size() + walls_.size(), 0.0);
    neighbors_.setSkin(settings_.skinFraction * particles_.maxRadius());
    neighbors_.setKeepsRolling(rolling_->keepsHistory());
    neighbors_.setParallelThreshold(settings_.parallelThreshold);
    // The laws in use, called without virtual calls where they are the registered hot ones.
    interact_ = &DemWorld::interactions<ContactLaw, RollingLaw, BondLaw>;
    if (dynamic_cast<const HertzMindlinLaw*>(contact_.get()) && dynamic_cast<const ParallelBondLaw*>(bondLaw_.get())) {
        if (dynamic_cast<const NoRolling*>(rolling_.get()))
            interact_ = &DemWorld::interactions<HertzMindlinLaw, NoRolling, ParallelBondLaw>;
        else if (dynamic_cast<const ConstantTorqueRolling*>(rolling_.get()))
            interact_ = &DemWorld::interactions<HertzMindlinLaw, ConstantTorqueRolling, ParallelBondLaw>;
    }
    initialized_ = true;
    applyKinematics(0.0);
    rebuildNeighbours();
    incrementDt_ = 0.0;
    resetForces();
    computeForces();
    incrementDt_ = settings_.timeStep_s;
    measureReactions();
}

void DemWorld::rebuildNeighbours() {
    const Particles& p = particles_;
    const int n = p.size();
    PairExclusions ex;
    ex.rowStart = &bondRowStart_;
    if (bondsSorted_) ex.partner = [this](int s) { return bonds_[static_cast<std::size_t>(s)].j; };
    else ex.partner = [this](int s) { return bonds_[static_cast<std::size_t>(bondOrder_[static_cast<std::size_t>(s)])].j; };
    neighbors_.build(p, ex);
    // Slabs as wide as the longest unbonded interaction; longer bonds run serially.
    slabs_.build(p.x, 2.0 * p.maxRadius() + neighbors_.skin());
    bondTail_.clear();
    for (std::size_t k = 0; k < bonds_.size(); ++k) {
        bonds_[k].serial = slabs_.adjacent(bonds_[k].i, bonds_[k].j) ? 0 : 1;
        if (bonds_[k].serial) bondTail_.push_back(static_cast<int>(k));
    }
    // Each slab's bonds in one run (by lower sphere in the slab's order, then by
    // upper sphere), so the bond update can take them in chunks (BondLaneBatch).
    {
        const auto& start = slabs_.start();
        const auto& items = slabs_.items();
        const int slabs = slabs_.slabCount();
        slabBondStart_.assign(static_cast<std::size_t>(slabs + 1), 0);
        slabBonds_.clear();
        slabBonds_.reserve(bonds_.size() - bondTail_.size());
        for (int sl = 0; sl < slabs; ++sl) {
            for (int q = start[sl]; q < start[sl + 1]; ++q) {
                const int i = items[q];
                for (int r = bondRowStart_[i]; r < bondRowStart_[i + 1]; ++r) {
                    const int k = bondsSorted_ ? r : bondOrder_[static_cast<std::size_t>(r)];
                    if (!bonds_[static_cast<std::size_t>(k)].serial) slabBonds_.push_back(k);
                }
            }
            slabBondStart_[static_cast<std::size_t>(sl + 1)] = static_cast<int>(slabBonds_.size());
        }
    }
    // Spheres near each wall, with the history of those that stay near carried over.
    const double skin = neighbors_.skin();
    wallPointAtBuild_.resize(walls_.size());
    for (std::size_t w = 0; w < walls_.size(); ++w) {
        WallContacts& wc = wallContacts_[w];
        WallContacts next;
        std::size_t old = 0;
        Wall grown = walls_[w];  // near = touching once everything has moved skin/2
        grown.halfLength += skin;
        for (int i = 0; i < n; ++i) {
            if (!wallContact(grown, p.x[i], p.radius[i] + skin).touching) continue;
            next.sphere.push_back(i);
            while (old < wc.sphere.size() && wc.sphere[old] < i) ++old;
            next.history.push_back(old < wc.sphere.size() && wc.sphere[old] == i ? wc.history[old] : ContactHistory{});
        }
        next.force.assign(next.sphere.size(), Vec3::Zero());
        wc = std::move(next);
        wallPointAtBuild_[w] = walls_[w].point;
    }
}

bool DemWorld::needsRebuild(bool freeSpheresChecked, bool freeSphereMoved) const {
    const double limit2 = 0.25 * neighbors_.skin() * neighbors_.skin();
    for (std::size_t w = 0; w < walls_.size(); ++w)
        if ((walls_[w].point - wallPointAtBuild_[w]).squaredNorm() > limit2) return true;
    if (!freeSpheresChecked) return neighbors_.needsRebuild(particles_);
    // step() tested the free spheres in its drift pass; the clamps' spheres moved since.
    if (freeSphereMoved) return true;
    const auto& xb = neighbors_.positionsAtBuild();
    for (const auto& g : groups_)
        for (int m : g.members)
            if ((particles_.x[m] - xb[static_cast<std::size_t>(m)]).squaredNorm() > limit2) return true;
    return false;
}

void DemWorld::applyKinematics(double dt) {
    for (auto& g : groups_) {
        g.displacement += g.velocity * dt;
        g.angle += g.angularSpeed * dt;
        const Vec3 c = g.centre();
        const Eigen::Matrix3d R = Eigen::AngleAxisd(g.angle, g.axis).toRotationMatrix();
        const Vec3 omega = g.angularSpeed * g.axis;
        for (int m : g.members) {
            particles_.x[m] = c + R * (particles_.x0[m] - g.centre0);
            particles_.v[m] = g.velocity + omega.cross(particles_.x[m] - c);
            particles_.w[m] = omega;
        }
    }
    for (auto& w : walls_) {
        w.point += w.velocity * dt;
        w.displacement += w.velocity * dt;
    }
}

void DemWorld::step() {
    if (!initialized_) initialize();
    const double dt = settings_.timeStep_s;
    const int n = particles_.size();
    Particles& p = particles_;
    const bool parallelWorth = n >= settings_.parallelThreshold;
    const Vec3 g = settings_.gravity;
    // Only bonds read the previous positions, and gravity may be off: a run
    // without them moves less memory per step (the same numbers either way).
    const bool keepPrevious = !bonds_.empty();
    const bool gravity = g != Vec3::Zero();
    // The neighbour list's displacement test, fused into the drift (one pass over x).
    const auto& xBuild = neighbors_.positionsAtBuild();
    const bool fuseCheck = static_cast<int>(xBuild.size()) == n;
    const double limit2 = 0.25 * neighbors_.skin() * neighbors_.skin();
    int moved = 0;
    // Half kick and drift; the force arrays are read for the last time here, so
    // they are reset to the external loads in the same pass.
    PETIOLAB_OMP(omp parallel for schedule(static) reduction(max : moved) num_threads(settings_.threads) if(parallelWorth))
    for (int i = 0; i < n; ++i) {
        if (keepPrevious) xPrev_[i] = p.x[i];
        if (p.group[i] < 0) {
            p.v[i] += (0.5 * dt * p.invMass[i]) * p.f[i];
            p.w[i] += (0.5 * dt * p.invInertia[i]) * p.t[i];
            p.x[i] += dt * p.v[i];
            if (fuseCheck && (p.x[i] - xBuild[static_cast<std::size_t>(i)]).squaredNorm() > limit2) moved = 1;
        }
        if (gravity) p.f[i] = p.mass[i] * g + p.fext[i];
        else p.f[i] = p.fext[i];
        p.t[i] = p.text[i];
    }
    applyKinematics(dt);
    time_ += dt;
    ++steps_;
    if (needsRebuild(fuseCheck, moved != 0)) rebuildNeighbours();
    computeForces();
    PETIOLAB_OMP(omp parallel for schedule(static) num_threads(settings_.threads) if(parallelWorth))
    for (int i = 0; i < n; ++i) {
        if (p.group[i] >= 0) continue;
        p.v[i] += (0.5 * dt * p.invMass[i]) * p.f[i];
        p.w[i] += (0.5 * dt * p.invInertia[i]) * p.t[i];
    }
    measureReactions();
}

void DemWorld::resetForces() {
    Particles& p = particles_;
    for (int i = 0; i < p.size(); ++i) {
        p.f[i] = p.mass[i] * settings_.gravity + p.fext[i];
        p.t[i] = p.text[i];
    }
}

bool DemWorld::bondNeedsReducedMass() const {
    // Only bond damping reads the reduced mass and inertia (two divisions per bond and step otherwise).
    const auto* pb = dynamic_cast<const ParallelBondLaw*>(bondLaw_.get());
    return !pb || pb->dampingRatio() > 0.0;
}

void DemWorld::computeForces() {
    (this->*interact_)();
    wallForces();
    finishForces();
    if (anyBroke_) recordBreaks();
}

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
    lb.count = count;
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
        // One property set and one sphere material (the usual specimen): every lane's key is 0.
        if (uniformBonds_ && lb.constantsKey[l] == 0) continue;
        const int mi = p.material[i], mj = p.material[j];
        const long key = uniformBonds_ ? 0 : (static_cast<long>(b.property) * materials_.count() + mi) * materials_.count() + mj;
        if (lb.constantsKey[l] == key) continue;
        lb.constantsKey[l] = key;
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

void DemWorld::wallForces() {
    Particles& p = particles_;
    for (int wi = 0; wi < wallCount(); ++wi) {
        const Wall& w = walls_[wi];
        WallContacts& wc = wallContacts_[wi];
        const int m = static_cast<int>(wc.sphere.size());
        const bool parallelWorth = m >= settings_.parallelThreshold;
        // Each sphere is at most once in a wall's list: no race within one wall.
        PETIOLAB_OMP(omp parallel for schedule(static) num_threads(settings_.threads) if(parallelWorth))
        for (int q = 0; q < m; ++q) {
            const int i = wc.sphere[q];
            const WallContactGeometry g = wallContact(w, p.x[i], p.radius[i]);
            if (!g.touching) {
                wc.history[q] = ContactHistory{};
                wc.force[q].setZero();
                continue;
            }
            // The wall is body i of the pair, the sphere body j (normal from wall to sphere).
            const Vec3 arm = -g.normal * (p.radius[i] - 0.5 * g.overlap);  // contact point - centre
            ContactKinematics kin;
            kin.overlap = g.overlap;
            kin.normal = g.normal;
            kin.relVelocity = p.v[i] + p.w[i].cross(arm) - w.velocity;
            kin.relOmega = p.w[i];
            kin.radius = g.wallCurvatureRadius > 0.0
                             ? p.radius[i] * g.wallCurvatureRadius / (p.radius[i] + g.wallCurvatureRadius)
                             : p.radius[i];
            kin.mass = p.mass[i];
            kin.inertia = p.inertia[i];
            kin.dt = incrementDt_;
            const PairCoefficients& coef = materials_.pair(w.material, p.material[i]);
            ContactResponse r;
            contact_->evaluate(coef, kin, wc.history[q], r);
            const double kn = rolling_->needsNormalStiffness() ? contact_->normalStiffness(coef, g.overlap, kin.radius) : 0.0;
            const Vec3 roll = rolling_->torque(coef, kin, r.normalForce, kn, wc.history[q]);
            wc.force[q] = r.force;
            p.f[i] += r.force;
            p.t[i] += arm.cross(r.force) + roll;
        }
    }
}

void DemWorld::finishForces() {
    const double alpha = settings_.localDamping;
    if (!(alpha > 0.0)) return;
    Particles& p = particles_;
    const int n = p.size();
    const bool parallelWorth = n >= settings_.parallelThreshold;
    PETIOLAB_OMP(omp parallel for schedule(static) num_threads(settings_.threads) if(parallelWorth))
    for (int i = 0; i < n; ++i) {
        if (p.group[i] >= 0) continue;
        // Cundall's local non-viscous damping: each component of the unbalanced
        // force loses alpha |F| against the direction of motion.
        for (int a = 0; a < 3; ++a) {
            p.f[i][a] -= alpha * std::abs(p.f[i][a]) * (p.v[i][a] > 0 ? 1.0 : (p.v[i][a] < 0 ? -1.0 : 0.0));
            p.t[i][a] -= alpha * std::abs(p.t[i][a]) * (p.w[i][a] > 0 ? 1.0 : (p.w[i][a] < 0 ? -1.0 : 0.0));
        }
    }
}

void DemWorld::recordBreaks() {
    // In bond order, whatever thread broke them.
    const Particles& p = particles_;
    for (std::size_t k = 0; k < bonds_.size(); ++k) {
        Bond& b = bonds_[k];
        if (!b.justBroke) continue;
        b.justBroke = 0;
        const BondConstants& c = bondConstants_[b.property];
        const Vec3 d = p.x[b.j] - p.x[b.i];
        BondBreakEvent e;
        e.bond = static_cast<int>(k);
        e.i = b.i;
        e.j = b.j;
        e.time_s = time_;
        e.position = p.x[b.i] + d * (p.radius[b.i] / (p.radius[b.i] + p.radius[b.j]));
        e.mode = b.broken;
        e.normalStress_Pa = bondNormalStress(b, c);
        e.shearStress_Pa = bondShearStress(b, c);
        events_.push_back(e);
    }
    anyBroke_ = false;
}

void DemWorld::measureReactions() {
    const Particles& p = particles_;
    const double dt = settings_.timeStep_s;
    std::size_t slot = 0;
    for (auto& g : groups_) {
        Vec3 F = Vec3::Zero(), T = Vec3::Zero();
        double power = 0.0;
        const Vec3 c = g.centre();
        for (int m : g.members) {
            F += p.f[m];
            T += (p.x[m] - c).cross(p.f[m]) + p.t[m];
            power -= p.f[m].dot(p.v[m]) + p.t[m].dot(p.w[m]);
        }
        g.reactionForce = F;
        g.reactionTorque = T;
        const double dW = steps_ > 0 ? 0.5 * dt * (power + lastPower_[slot]) : 0.0;
        g.work += dW;
        externalWork_ += dW;
        lastPower_[slot++] = power;
    }
    for (int wi = 0; wi < wallCount(); ++wi) {
        Vec3 F = Vec3::Zero();
        for (const Vec3& f : wallContacts_[wi].force) F += f;  // in sphere order: the same on any thread count
        wallReaction_[wi] = -F;
        const double power = F.dot(walls_[wi].velocity);
        const double dW = steps_ > 0 ? 0.5 * dt * (power + lastPower_[slot]) : 0.0;
        externalWork_ += dW;
        lastPower_[slot++] = power;
    }
}

int DemWorld::activeContactCount() const {
    int c = 0;
    const Particles& p = particles_;
    auto touching = [&](int i, int j) {
        const double rs = p.radius[i] + p.radius[j];
        return (p.x[j] - p.x[i]).squaredNorm() < rs * rs;
    };
    const auto& rowStart = neighbors_.rowStart();
    const auto& second = neighbors_.secondOf();
    for (int i = 0; i + 1 < static_cast<int>(rowStart.size()); ++i)
        for (int k = rowStart[i]; k < rowStart[i + 1]; ++k) c += touching(i, second[k]);
    for (const Bond& b : bonds_) c += touching(b.i, b.j);
    return c;
}

int DemWorld::intactBondCount() const {
    return static_cast<int>(std::count_if(bonds_.begin(), bonds_.end(),
                                          [](const Bond& b) { return b.broken == BondBreakMode::None; }));
}

double DemWorld::kineticEnergy() const {
    const Particles& p = particles_;
    double translational = 0.0, rotational = 0.0;
    for (int i = 0; i < p.size(); ++i) {
        if (p.group[i] >= 0) continue;
        translational += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        rotational += 0.5 * p.inertia[i] * p.w[i].squaredNorm();
    }
    return translational + rotational;
}

EnergyReport DemWorld::energies() const {
    EnergyReport e;
    const Particles& p = particles_;
    for (int i = 0; i < p.size(); ++i) {
        if (p.group[i] >= 0) continue;
        e.translational += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        e.rotational += 0.5 * p.inertia[i] * p.w[i].squaredNorm();
        e.gravity -= p.mass[i] * settings_.gravity.dot(p.x[i]);
    }
    auto contactEnergy = [&](int i, int j, const ContactHistory& h) {
        const double rs = p.radius[i] + p.radius[j];
        const double overlap = rs - (p.x[j] - p.x[i]).norm();
        if (overlap <= 0.0 || (p.group[i] >= 0 && p.group[i] == p.group[j])) return 0.0;
        const double R = p.radius[i] * p.radius[j] / rs;
        return contact_->storedEnergy(materials_.pair(p.material[i], p.material[j]), overlap, R, h);
    };
    for (const Bond& b : bonds_) {
        e.bondStrain += bondStoredEnergy(b, bondConstants_[b.property]);
        e.contactStrain += contactEnergy(b.i, b.j, ContactHistory{b.contactShear, Vec3::Zero()});
    }
    const auto& rowStart = neighbors_.rowStart();
    const auto& second = neighbors_.secondOf();
    for (int i = 0; i + 1 < static_cast<int>(rowStart.size()); ++i)
        for (int k = rowStart[i]; k < rowStart[i + 1]; ++k)
            e.contactStrain += contactEnergy(i, second[k], neighbors_.history(k));
    for (int wi = 0; wi < wallCount(); ++wi) {
        const WallContacts& wc = wallContacts_[wi];
        for (std::size_t q = 0; q < wc.sphere.size(); ++q) {
            const int i = wc.sphere[q];
            const WallContactGeometry g = wallContact(walls_[wi], p.x[i], p.radius[i]);
            if (!g.touching) continue;
            const double R = g.wallCurvatureRadius > 0 ? p.radius[i] * g.wallCurvatureRadius /
                                                             (p.radius[i] + g.wallCurvatureRadius)
                                                       : p.radius[i];
            e.contactStrain +=
                contact_->storedEnergy(materials_.pair(walls_[wi].material, p.material[i]), g.overlap, R, wc.history[q]);
        }
    }
    e.externalWork = externalWork_;
    return e;
}

std::size_t DemWorld::memoryBytes() const {
    // Capacities, not sizes: what the arrays actually hold.
    const Particles& p = particles_;
    auto vec = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    std::size_t bytes = vec(p.x) + vec(p.v) + vec(p.w) + vec(p.f) + vec(p.t) + vec(p.x0) + vec(p.fext) + vec(p.text) +
                        vec(p.radius) + vec(p.mass) + vec(p.invMass) + vec(p.inertia) + vec(p.invInertia) +
                        vec(p.material) + vec(p.group);
    bytes += vec(bonds_) + vec(bondConstants_) + vec(bondRowStart_) + vec(bondOrder_) + vec(bondTail_) + vec(bondRolling_) +
             vec(slabBonds_) + vec(slabBondStart_);
    bytes += vec(xPrev_) + neighbors_.memoryBytes() + slabs_.memoryBytes();
    for (const auto& wc : wallContacts_) bytes += vec(wc.sphere) + vec(wc.history) + vec(wc.force);
    return bytes;
}

}  // namespace petiolab::sim
