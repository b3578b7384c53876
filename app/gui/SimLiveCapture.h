#pragma once
// The live view's half on the worker thread: DemRunSettings::onSample calls
// onSample() after every curve sample; it copies what the page shows into a
// SimLiveFrame and hands it to the GUI thread through a one-slot mailbox.
//
// Why a mailbox: a queued call is posted only when the previous one has been
// taken, and a newer frame simply replaces an untaken one, so however fast the
// solver samples there is at most one pending event for the page: the GUI
// thread is never flooded. On top of that the copy itself is throttled (curve
// at most every curveInterval, particles every particleInterval), and the last
// sample of a run is always delivered with its particles (the final view).
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include <QPointer>

#include "app/gui/SimLiveFrame.h"
#include "core/Curve.h"
#include "sim/DemWorld.h"

class QObject;

namespace petiolab::app {

class SimLiveCapture : public std::enable_shared_from_this<SimLiveCapture> {
public:
    struct Options {
        int run = 0;
        double endDisplacement = 0.0;  // SI (m or rad): a sample at it is the run's last
        double length_m = 0.0;
        std::chrono::milliseconds curveInterval{50};
        std::chrono::milliseconds particleInterval{200};
    };
    using Deliver = std::function<void(SimLiveFrame frame)>;

    // deliver runs on receiver's thread (the GUI thread), never after receiver is gone.
    SimLiveCapture(QObject* receiver, Deliver deliver, Options options);

    // Worker thread.
    void onSample(const sim::DemWorld& world, const Curve& curveSoFar);

    // The last frame copied with particles (the final one when the run reached
    // its end). Read it after the run has returned.
    SimLiveFrame lastParticleFrame() const;
    int postedCount() const;   // queued calls made
    int sampleCount() const;   // onSample calls seen

private:
    SimLiveFrame capture(const sim::DemWorld& world, const Curve& curve, bool particles, bool final) const;
    void post(SimLiveFrame frame);
    void take();

    QPointer<QObject> receiver_;
    Deliver deliver_;
    Options o_;
    double xToLab_ = 0.0, yToLab_ = 0.0;  // SI -> lab factors, from the curve's axes
    std::chrono::steady_clock::time_point lastCurve_{}, lastParticles_{};
    mutable std::mutex mutex_;
    std::optional<SimLiveFrame> mailbox_;
    bool pending_ = false;
    SimLiveFrame lastParticles_frame_;
    int posted_ = 0;
    std::atomic<int> samples_{0};
};

}  // namespace petiolab::app
