#pragma once
// The state of one DEM simulation and its time stepping: spheres, bonds,
// analytic walls and kinematic groups (clamps), advanced by velocity Verlet for
// translation and rotation (spheres: isotropic inertia, no orientation needed).
//
// One step: half kick, drift, prescribed motion of groups and walls, neighbour
// check, forces (contacts, bonds, walls, gravity, optional Cundall damping),
// half kick. Forces use the half-step velocities, so the incremental bond and
// tangential springs grow by exactly the drift of the step: an undamped bonded
// system conserves energy to the accuracy of Verlet.
//
// Forces are scattered straight into the spheres' force and torque arrays, in
// parallel over slabs of three colours (SlabColouring): no data race, and every
// sphere sums its contributions in one fixed order, so the result is the same on
// any thread count. Bonded pairs are not in the neighbour list: each bond
// evaluates its own pair's Hertz-Mindlin contact too. Walls keep a short list of
// the spheres near them (rebuilt with the neighbour list). The laws are called
// without virtual calls for the registered hot combinations (Hertz-Mindlin with
// no / constant-torque rolling and bonding-v2). For those, a slab's unbonded
// Hertz-Mindlin pairs (no rolling law) are evaluated in SIMD batches
// (HertzPairBatch) and then its bonds eight at a time in SIMD lanes
// (BondLaneBatch, where the CPU makes that pay), each scattered in its own fixed
// order: the same bits as one pair and one bond at a time. On one thread the slabs
// are visited as a wavefront that keeps each sphere's summation order (see
// interactions()). Nothing is allocated in the step loop except at a
// neighbour-list rebuild.
#include <memory>
#include <vector>

#include "sim/Bond.h"
#include "sim/BondLaneBatch.h"
#include "sim/BondLaw.h"
#include "sim/ContactLaw.h"
#include "sim/KinematicGroup.h"
#include "sim/Material.h"
#include "sim/NeighborList.h"
#include "sim/Particles.h"
#include "sim/RollingLaw.h"
#include "sim/SlabColouring.h"
#include "sim/Wall.h"

namespace petiolab::sim {

enum class BondPath { Auto, Lanes, OneAtATime };

struct WorldSettings {
    double timeStep_s = 0.0;        // required, > 0
    Vec3 gravity{0, 0, 0};          // m/s^2
    double skinFraction = 0.3;      // Verlet skin as a fraction of the largest radius
    double localDamping = 0.0;      // Cundall non-viscous damping alpha (0 = off, the default)
    int threads = 1;
    // Below this many items a loop runs on one thread (fork/join and spinning cost
    // more than they save); the results do not depend on it.
    int parallelThreshold = 4096;
    // How the hot laws (Hertz-Mindlin, no or constant-torque rolling, bonding-v2)
    // update bonds: eight at a time in SIMD lanes (BondLaneBatch) or one at a time
    // (the reference path the lanes are tested against). Both give the same
    // numbers bit for bit, so Auto picks the faster for the CPU: lanes where it has
    // AVX-512 (measured 2.5x faster), else one at a time (AVX2 lanes gain ~1.2x,
    // baseline SSE2 lanes lose).
    BondPath bondPath = BondPath::Auto;
};

// How many bond updates (bonds x steps) went through the SIMD lanes and how many
// one at a time (other laws, the one-at-a-time path chosen, bonds longer than a
// slab, the lanes' fallback for large spins).
struct BondPathCounts {
    long lanes = 0;
    long scalar = 0;
};

struct EnergyReport {
    double translational = 0.0;  // kinetic, free spheres only (J)
    double rotational = 0.0;
    double bondStrain = 0.0;
    double contactStrain = 0.0;
    double gravity = 0.0;        // potential, relative to the origin
    double externalWork = 0.0;   // done by clamps and walls on the system since the start
    double kinetic() const { return translational + rotational; }
    double mechanical() const { return translational + rotational + bondStrain + contactStrain + gravity; }
};

class DemWorld {
public:
    DemWorld(MaterialTable materials, std::unique_ptr<ContactLaw> contact, std::unique_ptr<RollingLaw> rolling,
             std::unique_ptr<BondLaw> bond, WorldSettings settings);

    Particles& particles() { return particles_; }
    const Particles& particles() const { return particles_; }
    std::vector<Bond>& bonds() { return bonds_; }
    const std::vector<Bond>& bonds() const { return bonds_; }
    const MaterialTable& materials() const { return materials_; }
    const ContactLaw& contactLaw() const { return *contact_; }

    int addWall(const Wall& wall);
    Wall& wall(int id) { return walls_[static_cast<std::size_t>(id)]; }
    const Wall& wall(int id) const { return walls_[static_cast<std::size_t>(id)]; }
    int wallCount() const { return static_cast<int>(walls_.size()); }
    Vec3 wallReaction(int id) const { return wallReaction_[static_cast<std::size_t>(id)]; }  // force ON the wall

    // Members become kinematic; returns the group id.
    int addGroup(KinematicGroup group);
    KinematicGroup& group(int id) { return groups_[static_cast<std::size_t>(id)]; }
    const KinematicGroup& group(int id) const { return groups_[static_cast<std::size_t>(id)]; }
    int groupCount() const { return static_cast<int>(groups_.size()); }

    // Adds a bond between i and j with the given properties (radius etc.).
    int addBond(int i, int j, const BondProperties& props);
    // The distinct bond property sets; Bond::property indexes this table.
    const std::vector<BondConstants>& bondConstants() const { return bondConstants_; }
    const BondConstants& bondConstants(const Bond& b) const { return bondConstants_[b.property]; }

    void setTimeStep(double dt);
    double timeStep() const { return settings_.timeStep_s; }
    const WorldSettings& settings() const { return settings_; }
    void setThreads(int threads);
    // See WorldSettings::bondPath.
    void setBondPath(BondPath path) { settings_.bondPath = path; }
    // Loops with fewer items run on one thread (see WorldSettings); 0 = always parallel.
    void setParallelThreshold(int items);

    // Builds neighbour lists and the first forces; called by step() if needed.
    void initialize();
    void step();
    void run(long steps) { for (long s = 0; s < steps; ++s) step(); }

    double time() const { return time_; }
    long stepCount() const { return steps_; }
    int neighborRebuilds() const { return neighbors_.rebuilds(); }
    int contactPairCount() const { return neighbors_.pairCount(); }  // unbonded pairs in the neighbour list
    int activeContactCount() const;  // touching pairs, bonded or not
    int intactBondCount() const;
    const BondPathCounts& bondPathCounts() const { return bondPaths_; }
    const std::vector<BondBreakEvent>& breakEvents() const { return events_; }
    EnergyReport energies() const;
    // The two figures the quasi-static check samples, without the strain sums of energies().
    double kineticEnergy() const;
    double externalWork() const { return externalWork_; }
    // Memory held by the solver's arrays (bytes), for the benchmark's per-particle figure.
    std::size_t memoryBytes() const;

private:
    struct WallContacts {  // spheres near one wall, ascending, with their contact history
        std::vector<int> sphere;
        std::vector<ContactHistory> history;
        std::vector<Vec3> force;  // on the sphere, this step
    };
    void rebuildNeighbours();
    // Whether anything moved skin/2 since the last build; step() passes whether it
    // already tested the free spheres in its drift pass, and the answer.
    bool needsRebuild(bool freeSpheresChecked, bool freeSphereMoved) const;
    void computeForces();
    void resetForces();
    template <class C, class R, class B>
    void interactions();
    void gatherBondLanes(const int* bondIds, int count, BondLaneBatch& lanes) const;
    template <class ScalarBond>
    bool scatterBondLanes(const int* bondIds, int count, const BondLaneBatch& lanes, ScalarBond& scalarBond,
                          BondPathCounts& counts);
    void wallForces();
    void finishForces();
    void recordBreaks();
    void applyKinematics(double dt);
    void measureReactions();
    template <class C, class R>
    bool contactPair(const C& contact, const R& rolling, int i, int j, ContactHistory& h, bool known, double dist,
                     const Vec3& n, Vec3& fj, Vec3& ti, Vec3& tj);
    bool bondNeedsReducedMass() const;

    MaterialTable materials_;
    std::unique_ptr<ContactLaw> contact_;
    std::unique_ptr<RollingLaw> rolling_;
    std::unique_ptr<BondLaw> bondLaw_;
    WorldSettings settings_;
    Particles particles_;
    std::vector<Bond> bonds_;
    std::vector<BondConstants> bondConstants_;
    std::vector<Wall> walls_;
    std::vector<KinematicGroup> groups_;
    NeighborList neighbors_;
    SlabColouring slabs_;
    bool initialized_ = false;
    void (DemWorld::*interact_)() = nullptr;  // the interactions<...> instance for the laws in use
    // Time step the incremental springs advance by: 0 while initialize() evaluates
    // the first forces, so that evaluation adds no increment.
    double incrementDt_ = 0.0;
    double time_ = 0.0;
    long steps_ = 0;
    double externalWork_ = 0.0;
    std::vector<double> lastPower_;  // per group then per wall, for the trapezoidal work integral
    std::vector<Vec3> xPrev_;        // positions of the previous step (the bonds' previous axes)
    // Bonds by their lower sphere: bondRowStart_[i] .. [i+1]-1 index bondOrder_ (or
    // the bonds themselves when they are stored sorted, the builders' order).
    std::vector<int> bondRowStart_, bondOrder_;
    bool bondsSorted_ = true;
    std::vector<int> bondTail_;     // bonds whose spheres are labelled > 1 slab apart (run serially)
    std::vector<int> slabBondStart_, slabBonds_;  // the other bonds, slab by slab (slabBonds_[slabBondStart_[s]..])
    std::vector<Vec3> bondRolling_; // rolling springs of bonded contacts, only for a law that keeps one
    bool anyBroke_ = false;
    bool uniformBonds_ = false;  // one bond property set, one sphere material: lanes' constants never change
    BondPathCounts bondPaths_;
    std::vector<WallContacts> wallContacts_;
    std::vector<Vec3> wallPointAtBuild_;
    std::vector<Vec3> wallReaction_;
    std::vector<BondBreakEvent> events_;
};

}  // namespace petiolab::sim
