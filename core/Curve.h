#pragma once
// One measured or simulated curve, in SI. The lab units it was read in are
// kept for display and for writing it back the way the lab wrote it.
#include <string>
#include <vector>

#include "core/Units.h"

namespace petiolab {

struct Axis {
    std::string quantity;  // "angle", "torque", "force", "displacement", "deflection", "time"
    Dimension dimension = Dimension::Dimensionless;
    std::string labUnit;   // unit of the source file, e.g. "°" or "N·mm"
};

struct Curve {
    Axis xAxis;
    Axis yAxis;
    std::vector<double> x;  // SI (rad, m, s)
    std::vector<double> y;  // SI (N·m, N)
    std::string sourceFile; // where it came from; empty for generated curves

    std::size_t size() const { return x.size(); }
    bool empty() const { return x.empty(); }
};

// The curve with |x| and |y|: a left-handed lab torsion runs negative in angle
// and torque while the solver reports a positive twist, so the two are
// compared and shown as magnitudes.
inline Curve magnitudes(Curve c) {
    for (double& v : c.x) v = v < 0 ? -v : v;
    for (double& v : c.y) v = v < 0 ? -v : v;
    return c;
}

}  // namespace petiolab
