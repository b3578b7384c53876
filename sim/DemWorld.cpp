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
