// The run pool and the run cache: a second run does no simulation, a
// corrupted entry is detected and rerun, cancel stops at once, runs share
// the cores without oversubscribing them.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "CalibStandIn.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "fitting/calibration/Calibration.h"
#include "fitting/calibration/RunCache.h"
#include "fitting/calibration/RunPool.h"

using namespace petiolab;
using namespace petiolab::fitting;

namespace {

std::filesystem::path freshFolder(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("petiolab_calib_" + name);
    std::filesystem::remove_all(dir);
    return dir;
}

CalibrationParams params() {
    CalibrationParams p;
    p.factors = calibtest::factors();
    p.targets = {calibtest::target("bending", 11.0)};
    p.base = calibtest::baseParameters();
    return p;
}

// A simulator that blocks until it is cancelled.
class BlockingSimulator : public Simulator {
public:
    SimulationResult run(const SimulationRequest&, Feedback& fb) override {
        ++started;
        for (;;) {
            fb.throwIfCancelled();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }
    std::string version() const override { return "blocking"; }
    std::atomic<int> started{0};
};

class RecordingFeedback : public Feedback {
public:
    RecordingFeedback() { setMinInterval(std::chrono::milliseconds(0)); }
    std::vector<double> values;
protected:
    void onProgress(double f) override { values.push_back(f); }
};

}  // namespace

// FNV-1a 64 test vectors of its authors (Fowler/Noll/Vo reference test
// suite; also draft-eastlake-fnv): "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c.
TEST(CalibCache, HashMatchesPublishedFnvVectors) {
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
}

TEST(CalibCache, KeyCoversEveryInput) {
    SimulationRequest q;
    q.parameters = calibtest::baseParameters();
    const std::string k0 = runKeyText(q, "v1");
    EXPECT_NE(k0, runKeyText(q, "v2"));
    SimulationRequest a = q;
    a.parameters.values["p1"] = 2.0000000001;
    EXPECT_NE(k0, runKeyText(a, "v1"));
    a = q; a.seed = 2;                        EXPECT_NE(k0, runKeyText(a, "v1"));
    a = q; a.preset = "coarse";               EXPECT_NE(k0, runKeyText(a, "v1"));
    a = q; a.specimen.radius_m = 1e-3;        EXPECT_NE(k0, runKeyText(a, "v1"));
    a = q; a.protocol.kind = TestKind::Torsion; EXPECT_NE(k0, runKeyText(a, "v1"));
    a = q; a.parameters.options["bond_law"] = "x"; EXPECT_NE(k0, runKeyText(a, "v1"));
    a = q; a.threads = 8;                     EXPECT_EQ(k0, runKeyText(a, "v1"));  // speed only
}

TEST(CalibCache, SecondCalibrationDoesNoSimulation) {
    const auto dir = freshFolder("rerun");
    calibtest::StandInSimulator sim(0.01);
    NullFeedback fb;
    RunPool first(sim, {2, 2, dir});
    const CalibrationResult a = calibrate(first, params(), fb);
    const int ran = sim.calls.load();
    EXPECT_EQ(first.stats().simulated, ran);
    EXPECT_EQ(first.stats().cached, 0);

    RunPool second(sim, {2, 2, dir});
    const CalibrationResult b = calibrate(second, params(), fb);
    EXPECT_EQ(sim.calls.load(), ran);  // no new simulation
    EXPECT_EQ(second.stats().simulated, 0);
    EXPECT_EQ(second.stats().cached, ran);
    EXPECT_EQ(a.optimum.values, b.optimum.values);
    std::filesystem::remove_all(dir);
}

TEST(CalibCache, CorruptedEntryIsDetectedAndRerun) {
    const auto dir = freshFolder("corrupt");
    calibtest::StandInSimulator sim(0.01);
    NullFeedback fb;
    SimulationRequest q = calibtest::target("bending", 11).request;
    q.parameters = calibtest::baseParameters();
    std::vector<SimulationRequest> qs = {q, q, q};
    qs[1].seed = 2;
    qs[2].seed = 3;
    RunPool pool(sim, {2, 2, dir});
    const auto r1 = pool.run(qs, fb);
    RunCache cache(dir);
    const auto entry = cache.entryPath(runKeyText(qs[1], sim.version()));
    ASSERT_TRUE(std::filesystem::exists(entry));
    // Flip one digit of the stored result: valid JSON, wrong checksum.
    std::string text = readFile(entry);
    const auto pos = text.find("\"peak_force_N\":") + 16;
    text[pos] = text[pos] == '9' ? '8' : '9';
    writeFileAtomically(entry, text);
    // And truncate another.
    const auto entry2 = cache.entryPath(runKeyText(qs[2], sim.version()));
    writeFileAtomically(entry2, readFile(entry2).substr(0, 40));

    const int before = sim.calls.load();
    RunPool again(sim, {2, 2, dir});
    const auto r2 = again.run(qs, fb);
    EXPECT_EQ(sim.calls.load() - before, 2);
    EXPECT_EQ(again.stats().corrupted, 2);
    EXPECT_EQ(again.stats().cached, 1);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(r1[i].features, r2[i].features);  // rerun, same seed, same answer
    std::filesystem::remove_all(dir);
}

TEST(CalibPool, CancelStopsAtOnceAndQueuedRunsNeverStart) {
    BlockingSimulator sim;
    NullFeedback fb;
    RunPool pool(sim, {2, 2, std::nullopt});
    std::vector<SimulationRequest> qs(10);
    for (std::size_t i = 0; i < qs.size(); ++i) qs[i].seed = i + 1;  // identical requests would be one run
    std::thread canceller([&] {
        while (sim.started.load() < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        fb.cancel();
    });
    EXPECT_THROW(pool.run(qs, fb), CancelledError);
    canceller.join();
    EXPECT_EQ(sim.started.load(), 2);  // the 8 queued runs never started
}

TEST(CalibPool, SharesCoresAndReportsMonotoneProgress) {
    calibtest::StandInSimulator sim(0.0);
    RunPool pool(sim, {2, 4, std::nullopt});
    EXPECT_EQ(pool.jobsFor(10), 2);
    EXPECT_EQ(pool.threadsPerRun(2), 2);
    EXPECT_EQ(pool.jobsFor(1), 1);
    RecordingFeedback fb;
    std::vector<SimulationRequest> qs(6);
    for (std::size_t i = 0; i < qs.size(); ++i) {
        qs[i].parameters = calibtest::baseParameters();
        qs[i].seed = i + 1;
    }
    pool.run(qs, fb);
    EXPECT_EQ(sim.lastThreads.load(), 2);  // 4 cores / 2 jobs
    ASSERT_FALSE(fb.values.empty());
    EXPECT_DOUBLE_EQ(fb.values.back(), 1.0);
    for (std::size_t i = 1; i < fb.values.size(); ++i) EXPECT_GE(fb.values[i], fb.values[i - 1]);
    RunPool one(sim, {1, 1, std::nullopt});
    one.run(qs, fb);
    EXPECT_EQ(sim.lastThreads.load(), 1);
}

namespace {

// Counts its runs; says whether the seed matters as told.
class SeedCountingSimulator : public Simulator {
public:
    explicit SeedCountingSimulator(bool usesSeed) : usesSeed_(usesSeed) {}
    SimulationResult run(const SimulationRequest& q, Feedback&) override {
        ++calls;
        SimulationResult r;
        r.features["seed_seen"] = static_cast<double>(q.seed);
        return r;
    }
    std::string version() const override { return "seed counter 1"; }
    bool dependsOnSeed(const SimulationRequest&) const override { return usesSeed_; }
    std::atomic<int> calls{0};

private:
    bool usesSeed_;
};

}  // namespace

TEST(CalibPool, IdenticalRunsAndSeedsTheSimulatorIgnoresAreSimulatedOnce) {
    NullFeedback fb;
    std::vector<SimulationRequest> qs(6);
    for (std::size_t i = 0; i < qs.size(); ++i) qs[i].seed = 1 + i % 3;  // three seeds, each twice
    {
        SeedCountingSimulator sim(true);
        RunPool pool(sim, {2, 2, std::nullopt});
        const auto r = pool.run(qs, fb);
        EXPECT_EQ(sim.calls.load(), 3);  // each (request, seed) once
        EXPECT_EQ(pool.stats().identical, 3);
        for (std::size_t i = 0; i < qs.size(); ++i)
            EXPECT_EQ(r[i].features.at("seed_seen"), static_cast<double>(qs[i].seed));
    }
    {
        SeedCountingSimulator sim(false);  // e.g. a lattice packing
        RunPool pool(sim, {2, 2, std::nullopt});
        const auto r = pool.run(qs, fb);
        EXPECT_EQ(sim.calls.load(), 1);
        EXPECT_EQ(pool.stats().identical, 5);
        for (const auto& x : r) EXPECT_EQ(x.features.at("seed_seen"), r.front().features.at("seed_seen"));
    }
}
