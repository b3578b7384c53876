// DEM throughput: particle-steps and bond-steps per second for a bonded petiole
// of about 2k, 20k and 200k spheres, and for an unbonded Hertz packing of 32k
// spheres; the same unbonded packing is run side by side in LAMMPS
// (pair_style gran/hertz/history) when `lmp` is installed, and a bonded beam in
// Yade (CohFrictMat) when `yade` is installed. Figures are printed, never asserted.
// Usage: dem_throughput_bench [threads] [--quick]
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "sim/BondLaneBatch.h"
#include "sim/DemModel.h"
#include "sim/LawRegistry.h"
#include "sim/Parallel.h"

using namespace petiolab;
using namespace petiolab::sim;
namespace fs = std::filesystem;

namespace {

double seconds(std::chrono::steady_clock::time_point a) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

bool have(const char* exe) {
    const std::string cmd = std::string("command -v ") + exe + " >/dev/null 2>&1";
    return std::system(cmd.c_str()) == 0;
}

struct Rate {
    double particleSteps = 0, bondSteps = 0, bytesPerParticle = 0, rssPerParticle = 0;
    double dt = 0;
    long steps = 0;
};

// Resident set size now (measured: /proc/self/statm, pages in RAM).
double residentBytes() {
    std::ifstream f("/proc/self/statm");
    long size = 0, resident = 0;
    f >> size >> resident;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// The repository's scripts/ folder, searched upwards from the working directory.
fs::path scriptsDir() {
    for (fs::path p = fs::current_path(); !p.empty(); p = p.parent_path()) {
        if (fs::exists(p / "scripts" / "bench_yade_beam.py")) return p / "scripts";
        if (p == p.parent_path()) break;
    }
    return {};
}

// A bonded cylinder of length 70 mm whose radius is chosen for about n spheres (HCP, d = 1 mm).
Rate bondedPetiole(int target, int threads, long steps, const fs::path& dumpTo = {}) {
    const double rss0 = residentBytes();
    ModelParameters m;
    SpecimenGeometry g;
    g.length_m = 0.070;
    const double d = 1e-3;
    g.radius_m = std::sqrt(target * (std::numbers::pi / 6 * d * d * d) / 0.74 / (std::numbers::pi * g.length_m)) + 0.5 * d;
    PackingOptions po;
    po.diameter_m = d;
    DemModel dm = buildDemModel(m, g, po, 1.0, threads);
    DemWorld& w = *dm.world;
    if (!dumpTo.empty()) {  // the same spheres for the Yade run
        std::ofstream f(dumpTo);
        f.precision(17);
        for (int i = 0; i < w.particles().size(); ++i)
            f << w.particles().x[i].x() << ' ' << w.particles().x[i].y() << ' ' << w.particles().x[i].z() << ' '
              << w.particles().radius[i] << '\n';
    }
    // Load it: every sphere gets a small random velocity so bonds and contacts work.
    std::mt19937_64 rng(1);
    std::normal_distribution<double> n01(0.0, 1e-3);
    for (auto& v : w.particles().v) v = {n01(rng), n01(rng), n01(rng)};
    w.initialize();
    w.run(5);
    const auto t0 = std::chrono::steady_clock::now();
    w.run(steps);
    const double s = seconds(t0);
    Rate r;
    r.particleSteps = w.particles().size() * steps / s;
    r.bondSteps = static_cast<double>(w.bonds().size()) * steps / s;
    r.bytesPerParticle = static_cast<double>(w.memoryBytes()) / w.particles().size();
    r.rssPerParticle = (residentBytes() - rss0) / w.particles().size();
    r.dt = w.timeStep();
    r.steps = steps;
    char rss[64];
    if (r.rssPerParticle > 0) std::snprintf(rss, sizeof rss, "%5.0f B/sphere measured (RSS growth)", r.rssPerParticle);
    else std::snprintf(rss, sizeof rss, "RSS growth n/a (memory of an earlier run reused)");
    std::printf("bonded petiole   %7d spheres %8zu bonds  %9.3g particle-steps/s  %9.3g bond-steps/s  "
                "memory %s, %5.0f B/sphere in the solver's arrays\n",
                w.particles().size(), w.bonds().size(), r.particleSteps, r.bondSteps, rss, r.bytesPerParticle);
    return r;
}

// 32^3 spheres (r = 0.5 mm) on a simple cubic lattice compressed by 0.1 %, random velocities.
struct Packing32k {
    std::vector<Vec3> x, v;
    double r = 0.5e-3, rho = 862.0, E = 3.4e6, nu = 0.27;
};

Packing32k makePacking() {
    Packing32k p;
    std::mt19937_64 rng(2);
    std::normal_distribution<double> n01(0.0, 1e-2);
    const double a = 2 * p.r * 0.999;
    for (int k = 0; k < 32; ++k)
        for (int j = 0; j < 32; ++j)
            for (int i = 0; i < 32; ++i) {
                p.x.push_back({i * a, j * a, k * a});
                p.v.push_back({n01(rng), n01(rng), n01(rng)});
            }
    return p;
}

double oursOnPacking(const Packing32k& pk, int threads, long steps, double dt) {
    MaterialTable mt;
    const int id = mt.add(Material{"petiole", pk.E, pk.nu, pk.rho});
    mt.setInteraction(id, id, InteractionCoefficients{0.3, 0.5, 0.0});
    WorldSettings s;
    s.timeStep_s = dt;
    s.threads = threads;
    DemWorld w(std::move(mt), makeContactLaw("hertz-mindlin"), makeRollingLaw("none"), makeBondLaw("bonding-v2"), s);
    for (std::size_t i = 0; i < pk.x.size(); ++i) {
        w.particles().add(pk.x[i], pk.r, pk.rho, 0);
        w.particles().v[i] = pk.v[i];
    }
    w.initialize();
    w.run(5);
    const auto t0 = std::chrono::steady_clock::now();
    w.run(steps);
    const double rate = pk.x.size() * steps / seconds(t0);
    std::printf("hertz packing    %7zu spheres %8d pairs  %9.3g particle-steps/s  (ours, %d thread%s)\n", pk.x.size(),
                w.contactPairCount(), rate, threads, threads == 1 ? "" : "s");
    return rate;
}

// The same packing in LAMMPS: gran/hertz/history with the same E*, damping off
// (rate comparison), the same time step and skin. Returns 0 when not available.
double lammpsOnPacking(const Packing32k& pk, int threads, long steps, double dt) {
    if (!have("lmp")) {
        std::printf("LAMMPS: not installed (apt-get install lammps) - no comparison\n");
        return 0.0;
    }
    const fs::path dir = fs::temp_directory_path() / "petiolab_bench_lammps";
    fs::create_directories(dir);
    {
        std::ofstream d(dir / "packing.data");
        d << "petiolab 32k packing\n\n" << pk.x.size() << " atoms\n1 atom types\n\n";
        d << "-0.01 0.05 xlo xhi\n-0.01 0.05 ylo yhi\n-0.01 0.05 zlo zhi\n\nAtoms # sphere\n\n";
        for (std::size_t i = 0; i < pk.x.size(); ++i)
            d << i + 1 << " 1 " << 2 * pk.r << ' ' << pk.rho << ' ' << pk.x[i].x() << ' ' << pk.x[i].y() << ' '
              << pk.x[i].z() << '\n';
        d << "\nVelocities\n\n";
        for (std::size_t i = 0; i < pk.x.size(); ++i)
            d << i + 1 << ' ' << pk.v[i].x() << ' ' << pk.v[i].y() << ' ' << pk.v[i].z() << " 0 0 0\n";
    }
    const double Estar = pk.E / (2 * (1 - pk.nu * pk.nu));
    const double kn = 4.0 / 3.0 * Estar, kt = 2.0 / 7.0 * kn;
    {
        std::ofstream in(dir / "in.packing");
        in << "units si\natom_style sphere\nboundary f f f\ncomm_modify vel yes\nread_data packing.data\n"
           << "pair_style gran/hertz/history " << kn << ' ' << kt << " 0.0 NULL 0.5 0\npair_coeff * *\n"
           << "neighbor " << 0.3 * pk.r << " bin\nneigh_modify delay 0\nfix 1 all nve/sphere\n"
           << "timestep " << dt << "\nthermo 0\nrun 5\nrun " << steps << "\n";
    }
    const std::string cmd = "cd " + dir.string() + " && OMP_NUM_THREADS=1 mpirun --allow-run-as-root -np " +
                            std::to_string(threads) + " lmp -in in.packing -log log.txt -screen none >/dev/null 2>&1 || " +
                            "(cd " + dir.string() + " && lmp -in in.packing -log log.txt -screen none >/dev/null 2>&1)";
    if (std::system(cmd.c_str()) != 0) {
        std::printf("LAMMPS: run failed (see %s/log.txt)\n", dir.c_str());
        return 0.0;
    }
    std::ifstream log(dir / "log.txt");
    std::string line, last;
    while (std::getline(log, line))
        if (line.rfind("Loop time of", 0) == 0) last = line;
    double t = 0;
    int procs = 0;
    long nsteps = 0;
    if (std::sscanf(last.c_str(), "Loop time of %lf on %d procs for %ld steps", &t, &procs, &nsteps) != 3 || t <= 0) {
        std::printf("LAMMPS: could not read its loop time\n");
        return 0.0;
    }
    const double rate = pk.x.size() * nsteps / t;
    std::printf("hertz packing    %7zu spheres                 %9.3g particle-steps/s  (LAMMPS gran/hertz/history, %d proc%s)\n",
                pk.x.size(), rate, procs, procs == 1 ? "" : "s");
    return rate;
}

}  // namespace

int main(int argc, char** argv) {
    const int threads = argc > 1 ? std::max(1, std::atoi(argv[1])) : availableThreads();
    const bool quick = argc > 2 && std::string(argv[2]) == "--quick";
    std::printf("PetioLab DEM throughput, %d thread(s)%s\n", threads, quick ? " (quick)" : "");
    // The bonded figures depend on it: the bond lanes run only where the CPU has AVX-512.
    std::printf("bond update: %s\n", bondLanesPay() ? "SIMD lanes (AVX-512 on this CPU)"
                                                    : "one bond at a time (no AVX-512 on this CPU: the lanes would not pay)");
    double load[1] = {0.0};
    std::printf("(figures measured on whatever else the machine is running: under load, compare ratios, not rates; "
                "load average now %.2f)\n", getloadavg(load, 1) == 1 ? load[0] : -1.0);
    const fs::path yadeDir = fs::temp_directory_path() / "petiolab_bench_yade";
    fs::create_directories(yadeDir);
    const Rate beam1 = bondedPetiole(2000, 1, quick ? 200 : 2000, yadeDir / "beam.txt");
    if (threads > 1) bondedPetiole(2000, threads, quick ? 200 : 2000);
    // Threads: the same 20k petiole on one thread and on all of them.
    const Rate p20one = bondedPetiole(20000, 1, quick ? 20 : 200);
    if (threads > 1) {
        const Rate p20all = bondedPetiole(20000, threads, quick ? 20 : 200);
        const double gain = p20all.particleSteps / p20one.particleSteps;
        std::printf("speed-up of %d threads over 1 on the 20k bonded petiole: %.2f  target > 1.2 (threads help): %s\n",
                    threads, gain, gain > 1.2 ? "MET" : "NOT MET");
    }
    Rate big;
    if (!quick) big = bondedPetiole(200000, threads, 20);
    const Packing32k pk = makePacking();
    const double dt = 2e-6;
    const long steps = quick ? 20 : 200;
    // On a loaded machine a single timing mostly measures the load: ours and the
    // peer run alternately, three times each, and the best of each is compared.
    const int reps = quick ? 1 : 3;
    double ours1 = 0, lmp1 = 0;
    for (int rep = 0; rep < reps; ++rep) {
        ours1 = std::max(ours1, oursOnPacking(pk, 1, steps, dt));
        lmp1 = std::max(lmp1, lammpsOnPacking(pk, 1, steps, dt));
    }
    if (reps > 1) std::printf("best of %d: ours %.3g, LAMMPS %.3g particle-steps/s\n", reps, ours1, lmp1);
    if (lmp1 > 0) std::printf("ratio ours/LAMMPS per core (unbonded Hertz): %.2f\n", ours1 / lmp1);
    if (threads > 1) oursOnPacking(pk, threads, steps, dt);
    if (lmp1 > 0)
        std::printf("target ours >= LAMMPS per core on the unbonded packing: %s\n", ours1 >= lmp1 ? "MET" : "NOT MET");
    // Yade: the same 2k bonded beam (same spheres; bonds between touching pairs), one thread.
    const fs::path script = scriptsDir() / "bench_yade_beam.py";
    if (!have("yade")) {
        std::printf("Yade: not installed (apt-get install yade) - no bonded-beam comparison\n");
    } else if (!fs::exists(script)) {
        std::printf("Yade: scripts/bench_yade_beam.py not found from the working directory - no comparison\n");
    } else {
        char dt[32];
        std::snprintf(dt, sizeof dt, "%.6g", beam1.dt);
        const long ysteps = quick ? 200 : 2000;
        const std::string cmd = "cd " + yadeDir.string() + " && PETIOLAB_BEAM=beam.txt PETIOLAB_STEPS=" +
                                std::to_string(ysteps) + " PETIOLAB_DT=" + dt + " OMP_NUM_THREADS=1 yade -n -x " +
                                script.string() + " 2>/dev/null | grep '^yade' > yade.txt";
        double yRate = 0, oursRate = beam1.particleSteps;
        for (int rep = 0; rep < reps; ++rep) {  // alternately, best of each (see above)
            if (rep > 0) oursRate = std::max(oursRate, bondedPetiole(2000, 1, quick ? 200 : 2000).particleSteps);
            if (std::system(cmd.c_str()) != 0) continue;
            std::ifstream f(yadeDir / "yade.txt");
            std::string line;
            std::getline(f, line);
            std::printf("%s\n", line.c_str());
            const auto at = line.find(" s ");
            if (at != std::string::npos) yRate = std::max(yRate, std::atof(line.c_str() + at + 3));
        }
        if (reps > 1) std::printf("best of %d: ours %.3g, Yade %.3g particle-steps/s\n", reps, oursRate, yRate);
        if (yRate > 0) {
            const double ratio = oursRate / yRate;
            std::printf("ratio ours/Yade per core (bonded beam, 1 thread each): %.2f  target >= 5: %s\n", ratio,
                        ratio >= 5 ? "MET" : "NOT MET");
        } else {
            std::printf("Yade: run failed or its output could not be read\n");
        }
    }
    if (!quick)
        std::printf("memory per particle (200k bonded, RSS growth measured): %.0f B  target < 1 KB: %s\n",
                    big.rssPerParticle, big.rssPerParticle < 1024 ? "MET" : "NOT MET");
    return 0;
}
