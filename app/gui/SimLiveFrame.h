#pragma once
// What the Simulation page shows of a running DEM test, copied out of the
// solver's world on the worker thread so the GUI thread never reads solver
// state: the curve so far (lab units) and, on some frames, a side view of the
// specimen (x along the specimen, z up, in mm), each sphere's displacement
// magnitude |x - x0|, the broken bonds and the fixtures.
#include <vector>

namespace petiolab::app {

struct SimFixtureCircle {
    double x_mm = 0.0, z_mm = 0.0, radius_mm = 0.0;  // a cylinder seen end-on (bending supports, indenter)
};

struct SimLiveFrame {
    int run = 0;                   // which run of the page it belongs to (stale frames are dropped)
    bool final = false;            // the last curve sample of a run that reached its end
    std::vector<double> x_lab, y_lab;  // the curve so far, lab units (mm or °; N or N·mm)
    bool hasParticles = false;
    std::vector<double> px_mm, pz_mm, radius_mm, displacement_mm;
    std::vector<double> bondX1_mm, bondZ1_mm, bondX2_mm, bondZ2_mm;  // broken bonds, end to end
    std::vector<SimFixtureCircle> fixtures;
    double length_mm = 0.0;        // specimen length, for the view's range
};

}  // namespace petiolab::app
