#include "app/gui/SimLiveCapture.h"

#include <cmath>

#include <QMetaObject>
#include <QObject>

#include "core/Units.h"

namespace petiolab::app {

SimLiveCapture::SimLiveCapture(QObject* receiver, Deliver deliver, Options options)
    : receiver_(receiver), deliver_(std::move(deliver)), o_(options) {}

void SimLiveCapture::onSample(const sim::DemWorld& world, const Curve& curve) {
    ++samples_;
    if (curve.empty()) return;
    if (xToLab_ == 0.0) {
        // The solver's curve names its lab units (mm or °; N or N·mm).
        xToLab_ = 1.0 / parseUnit(curve.xAxis.labUnit).toSI;
        yToLab_ = 1.0 / parseUnit(curve.yAxis.labUnit).toSI;
    }
    const auto now = std::chrono::steady_clock::now();
    // The protocol's abscissa is prescribed (clamp or indenter travel), so the
    // sample that reaches the end displacement is the last one of the run.
    const bool final = o_.endDisplacement > 0 && curve.x.back() >= o_.endDisplacement * (1.0 - 1e-9);
    const bool first = curve.size() == 1;
    const bool particles = final || first || now - lastParticles_ >= o_.particleInterval;
    if (!particles && now - lastCurve_ < o_.curveInterval) return;
    lastCurve_ = now;
    if (particles) lastParticles_ = now;
    SimLiveFrame frame = capture(world, curve, particles, final);
    if (particles) {
        std::lock_guard lock(mutex_);
        lastParticles_frame_ = frame;
    }
    post(std::move(frame));
}

SimLiveFrame SimLiveCapture::capture(const sim::DemWorld& world, const Curve& curve, bool particles, bool final) const {
    SimLiveFrame f;
    f.run = o_.run;
    f.final = final;
    f.length_mm = o_.length_m * 1e3;
    f.x_lab.reserve(curve.size());
    f.y_lab.reserve(curve.size());
    for (std::size_t i = 0; i < curve.size(); ++i) {
        f.x_lab.push_back(curve.x[i] * xToLab_);
        f.y_lab.push_back(curve.y[i] * yToLab_);
    }
    if (!particles) return f;
    f.hasParticles = true;
    const sim::Particles& p = world.particles();
    const int n = p.size();
    f.px_mm.resize(n);
    f.pz_mm.resize(n);
    f.radius_mm.resize(n);
    f.displacement_mm.resize(n);
    for (int i = 0; i < n; ++i) {
        f.px_mm[i] = p.x[i].x() * 1e3;
        f.pz_mm[i] = p.x[i].z() * 1e3;
        f.radius_mm[i] = p.radius[i] * 1e3;
        f.displacement_mm[i] = (p.x[i] - p.x0[i]).norm() * 1e3;
    }
    for (const sim::Bond& b : world.bonds()) {
        if (b.broken == sim::BondBreakMode::None) continue;
        f.bondX1_mm.push_back(p.x[b.i].x() * 1e3);
        f.bondZ1_mm.push_back(p.x[b.i].z() * 1e3);
        f.bondX2_mm.push_back(p.x[b.j].x() * 1e3);
        f.bondZ2_mm.push_back(p.x[b.j].z() * 1e3);
    }
    for (int w = 0; w < world.wallCount(); ++w) {
        const sim::Wall& wall = world.wall(w);
        if (wall.shape != sim::WallShape::Cylinder) continue;
        f.fixtures.push_back({wall.point.x() * 1e3, wall.point.z() * 1e3, wall.radius * 1e3});
    }
    return f;
}

void SimLiveCapture::post(SimLiveFrame frame) {
    std::lock_guard lock(mutex_);
    mailbox_ = std::move(frame);
    // receiver_ outlives every post: SimulationPage's destructor cancels its
    // run and waits for it before the page goes.
    if (pending_ || receiver_.isNull()) return;
    pending_ = true;
    ++posted_;
    // The functor keeps this object alive until it has run (or been dropped
    // with the receiver).
    QMetaObject::invokeMethod(receiver_.data(), [self = shared_from_this()] { self->take(); }, Qt::QueuedConnection);
}

void SimLiveCapture::take() {
    std::optional<SimLiveFrame> frame;
    {
        std::lock_guard lock(mutex_);
        frame.swap(mailbox_);
        pending_ = false;
    }
    if (frame && deliver_) deliver_(std::move(*frame));
}

SimLiveFrame SimLiveCapture::lastParticleFrame() const {
    std::lock_guard lock(mutex_);
    return lastParticles_frame_;
}

int SimLiveCapture::postedCount() const {
    std::lock_guard lock(mutex_);
    return posted_;
}

int SimLiveCapture::sampleCount() const { return samples_; }

}  // namespace petiolab::app
