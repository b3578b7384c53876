#include "app/gui/SimVtkRecorder.h"

#include <algorithm>
#include <cmath>

#include "sim/RunOutputs.h"

namespace petiolab::app {

SimVtkRecorder::SimVtkRecorder(std::filesystem::path folder, double endDisplacement, int frames)
    : folder_(std::move(folder)), end_(endDisplacement), frames_(std::max(1, frames)) {}

SimVtkRecorder::~SimVtkRecorder() = default;

void SimVtkRecorder::onSample(const sim::DemWorld& world, const Curve& curve) {
    if (curve.empty() || !(end_ > 0) || next_ > frames_) return;
    // How many frame positions the loading has passed (1e-9: the last sample
    // lands on the end displacement up to rounding).
    const double reached = curve.x.back() / end_ * frames_ + 1e-9;
    if (reached < next_) return;
    if (!series_) series_ = std::make_unique<sim::VtkSeries>(folder_);  // creates the folder
    series_->addFrame(world);
    ++written_;
    next_ = std::min(frames_, static_cast<int>(std::floor(reached))) + 1;
}

}  // namespace petiolab::app
