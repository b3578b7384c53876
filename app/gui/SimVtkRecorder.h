#pragma once
// The VTK series of a run started from the Simulation page, written while it
// runs (from DemRunSettings::onSample, on the worker thread) with the solver's
// own writer, sim::VtkSeries: a frame at the start and then whenever the
// loading has travelled another 1/frames of the end displacement, so the last
// frame is the final state. Export copies these files; a run is never repeated
// to export it.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/Curve.h"
#include "sim/DemWorld.h"

namespace petiolab::sim {
class VtkSeries;
}

namespace petiolab::app {

class SimVtkRecorder {
public:
    SimVtkRecorder(std::filesystem::path folder, double endDisplacement, int frames = 20);
    ~SimVtkRecorder();
    void onSample(const sim::DemWorld& world, const Curve& curveSoFar);
    const std::filesystem::path& folder() const { return folder_; }
    int frameCount() const { return written_; }

private:
    std::filesystem::path folder_;
    double end_;
    int frames_;
    int next_ = 0;     // index of the next frame position (fraction next_/frames_ of the end)
    int written_ = 0;
    std::unique_ptr<sim::VtkSeries> series_;
};

}  // namespace petiolab::app
