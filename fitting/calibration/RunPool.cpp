#include "fitting/calibration/RunPool.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "core/Error.h"

namespace petiolab::fitting {

namespace {

// Per-run feedback: its progress feeds the overall fraction; messages go to
// the parent prefixed with the run number; the pool cancels it from outside.
class RunFeedback : public Feedback {
public:
    RunFeedback(Feedback& parent, std::function<void()> onUpdate, int index)
        : parent_(parent), onUpdate_(std::move(onUpdate)), index_(index) {
        setMinInterval(std::chrono::milliseconds(0));
    }

protected:
    void onProgress(double) override { onUpdate_(); }
    void onMessage(const std::string& text, bool isWarning) override {
        const std::string line = "run " + std::to_string(index_ + 1) + ": " + text;
        if (isWarning) parent_.warning(line); else parent_.message(line);
    }

private:
    Feedback& parent_;
    std::function<void()> onUpdate_;
    int index_;
};

}  // namespace

RunPool::RunPool(Simulator& simulator, RunPoolOptions options, SimulatorFactory factory)
    : simulator_(simulator), options_(std::move(options)), factory_(std::move(factory)) {
    if (options_.cacheFolder) cache_.emplace(*options_.cacheFolder);
}

int RunPool::jobsFor(int runs) const {
    const int cores = options_.cores > 0 ? options_.cores : std::max(1u, std::thread::hardware_concurrency());
    const int jobs = options_.jobs > 0 ? options_.jobs : cores;
    return std::max(1, std::min(jobs, runs));
}

int RunPool::threadsPerRun(int jobs) const {
    const int cores = options_.cores > 0 ? options_.cores : std::max(1u, std::thread::hardware_concurrency());
    return std::max(1, cores / std::max(1, jobs));
}

std::vector<SimulationResult> RunPool::run(const std::vector<SimulationRequest>& requests, Feedback& feedback) {
    const int n = static_cast<int>(requests.size());
    std::vector<SimulationResult> results(n);
    stats_.requested += n;
    if (n == 0) return results;
    feedback.throwIfCancelled();

    const Plan p = plan(requests, results, feedback);
    stats_.identical += static_cast<int>(p.copies.size());
    if (!p.todo.empty()) simulate(requests, p, results, feedback);
    for (const auto& [i, from] : p.copies) results[i] = results[from];
    feedback.setProgress(1.0);
    return results;
}

RunPool::Plan RunPool::plan(const std::vector<SimulationRequest>& requests, std::vector<SimulationResult>& results,
                            Feedback& feedback) {
    const int n = static_cast<int>(requests.size());
    Plan p;
    std::vector<std::string>& keys = p.keys;
    std::vector<int>& todo = p.todo;
    std::vector<std::pair<int, int>>& copies = p.copies;
    keys.resize(n);
    const std::string version = simulator_.version();
    std::map<std::string, int> firstWithKey;
    for (int i = 0; i < n; ++i) {
        if (simulator_.dependsOnSeed(requests[i])) {
            keys[i] = runKeyText(requests[i], version);
        } else {
            SimulationRequest q = requests[i];
            q.seed = 0;  // every seed gives this run
            keys[i] = runKeyText(q, version);
        }
        if (const auto [it, inserted] = firstWithKey.emplace(keys[i], i); !inserted) {
            copies.emplace_back(i, it->second);
            continue;
        }
        if (cache_) {
            std::string problem;
            if (auto hit = cache_->load(keys[i], &problem)) {
                results[i] = std::move(*hit);
                ++stats_.cached;
                continue;
            }
            if (!problem.empty()) {
                feedback.warning(problem);
                ++stats_.corrupted;
            }
        }
        todo.push_back(i);
    }
    return p;
}

void RunPool::simulate(const std::vector<SimulationRequest>& requests, const Plan& plan,
                       std::vector<SimulationResult>& results, Feedback& feedback) {
    const int n = static_cast<int>(requests.size());
    const std::vector<std::string>& keys = plan.keys;
    const std::vector<int>& todo = plan.todo;
    const int cachedHere = n - static_cast<int>(todo.size());
    const int jobs = jobsFor(static_cast<int>(todo.size()));
    const int threads = threadsPerRun(jobs);

    std::mutex mutex;
    std::condition_variable wake;
    std::atomic<int> next{0};
    int finished = 0;
    int running = jobs;
    std::exception_ptr firstError;
    std::vector<std::unique_ptr<RunFeedback>> runFeedbacks(todo.size());

    auto overall = [&]() {
        // Called with `mutex` not held by the caller's thread.
        double sum = cachedHere;
        std::lock_guard<std::mutex> lock(mutex);
        sum += finished;
        for (const auto& f : runFeedbacks)
            if (f) sum += std::min(f->progress(), 0.999);
        feedback.setProgress(sum / n);
    };
    // The per-run progress would call overall() from inside the worker; to
    // keep lock order simple it only wakes the coordinator.
    auto update = [&]() { wake.notify_all(); };

    for (std::size_t t = 0; t < todo.size(); ++t) {
        runFeedbacks[t] = std::make_unique<RunFeedback>(feedback, update, todo[t]);
    }

    auto worker = [&]() {
        std::unique_ptr<Simulator> own = factory_ ? factory_() : nullptr;
        Simulator& sim = own ? *own : simulator_;
        for (;;) {
            const int t = next.fetch_add(1);
            if (t >= static_cast<int>(todo.size())) break;
            {
                std::lock_guard<std::mutex> lock(mutex);
                if (firstError || feedback.isCancelled()) break;
            }
            const int i = todo[t];
            try {
                SimulationRequest q = requests[i];
                q.threads = threads;
                SimulationResult r = sim.run(q, *runFeedbacks[t]);
                if (runFeedbacks[t]->isCancelled()) throw CancelledError();
                if (cache_) cache_->store(keys[i], r);
                std::lock_guard<std::mutex> lock(mutex);
                results[i] = std::move(r);
                ++finished;
                ++stats_.simulated;
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!firstError) firstError = std::current_exception();
                break;
            }
            wake.notify_all();
        }
        std::lock_guard<std::mutex> lock(mutex);
        --running;
        wake.notify_all();
    };

    std::vector<std::thread> pool;
    pool.reserve(jobs);
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);

    // Coordinator: forwards cancel into every run at once and reports progress.
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(mutex);
            wake.wait_for(lock, std::chrono::milliseconds(20));
            if (feedback.isCancelled() || firstError)
                for (auto& f : runFeedbacks) f->cancel();
            if (running == 0) break;
        }
        overall();
    }
    for (auto& th : pool) th.join();

    if (feedback.isCancelled()) throw CancelledError();
    if (firstError) std::rethrow_exception(firstError);
}

}  // namespace petiolab::fitting
