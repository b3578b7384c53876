#pragma once
// Runs many simulations concurrently (issue 6): a pool of `jobs` worker
// threads, each run given threads = max(1, cores / jobs) so the machine is not
// oversubscribed; finished runs come from / go to the RunCache; progress is
// reported per run (as messages) and overall (setProgress); cancel stops at
// once: running simulations are cancelled, queued ones never start, and the
// runs already finished stay cached so a re-run resumes.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Feedback.h"
#include "core/Simulator.h"
#include "fitting/calibration/RunCache.h"

namespace petiolab::fitting {

// Makes one simulator per worker thread, for simulators that keep per-run
// state (a shared Simulator& must then not be used concurrently).
using SimulatorFactory = std::function<std::unique_ptr<Simulator>()>;

struct RunPoolOptions {
    int jobs = 0;        // concurrent runs; 0 = number of cores
    int cores = 0;       // cores to share out; 0 = std::thread::hardware_concurrency()
    std::optional<std::filesystem::path> cacheFolder;  // none = no cache
};

struct RunPoolStats {
    int requested = 0;
    int simulated = 0;   // actually run
    int cached = 0;      // served from the cache
    int corrupted = 0;   // cache entries found broken and rerun
    int identical = 0;   // served by an identical run of the same batch (a seed the simulator ignores)
};

class RunPool {
public:
    // `simulator` must be safe to call from several threads unless `factory`
    // is given (then each worker uses its own instance from the factory).
    RunPool(Simulator& simulator, RunPoolOptions options, SimulatorFactory factory = {});

    // Results in the order of `requests`. Throws CancelledError when
    // cancelled, or the first run's Error (after all workers stopped).
    std::vector<SimulationResult> run(const std::vector<SimulationRequest>& requests, Feedback& feedback);

    const RunPoolStats& stats() const { return stats_; }  // cumulative over calls
    int jobsFor(int runs) const;
    int threadsPerRun(int jobs) const;
    Simulator& simulator() { return simulator_; }

private:
    // Which requests need a run: the others come from the cache (filled into
    // `results`) or repeat an earlier request of the same call.
    struct Plan {
        std::vector<std::string> keys;            // every request's cache key
        std::vector<int> todo;                    // to simulate, in order
        std::vector<std::pair<int, int>> copies;  // (i, the earlier request it is identical to)
    };
    Plan plan(const std::vector<SimulationRequest>& requests, std::vector<SimulationResult>& results, Feedback& feedback);
    // Runs plan.todo on the workers, cancellable, with progress over all n.
    void simulate(const std::vector<SimulationRequest>& requests, const Plan& plan, std::vector<SimulationResult>& results,
                  Feedback& feedback);

    Simulator& simulator_;
    RunPoolOptions options_;
    SimulatorFactory factory_;
    std::optional<RunCache> cache_;
    RunPoolStats stats_;
};

}  // namespace petiolab::fitting
