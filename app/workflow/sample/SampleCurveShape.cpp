#include "app/workflow/sample/SampleCurveShape.h"

#include <algorithm>
#include <cmath>

#include "app/workflow/sample/SampleRandom.h"

namespace petiolab::app {

namespace {
double amplitude(const SampleCurveShape& s) {
    return (s.peak - s.linearFraction * s.peak) / (1.0 - std::exp(-s.saturationUnits));
}
double roundTo(double v, int decimals) {
    const double scale = std::pow(10.0, decimals);
    return std::round(v * scale) / scale;
}
}  // namespace

double SampleCurveShape::linearEnd() const { return 0.5 * toe + linearFraction * peak / slope; }

double SampleCurveShape::peakPosition() const { return linearEnd() + saturationUnits * amplitude(*this) / slope; }

double SampleCurveShape::valueAt(double x) const {
    if (x <= 0.0) return 0.0;
    if (x < toe) return slope * x * x / (2.0 * toe);
    const double xy = linearEnd();
    if (x <= xy) return slope * (x - 0.5 * toe);
    const double xf = peakPosition();
    const double a = amplitude(*this);
    if (x <= xf) return linearFraction * peak + a * (1.0 - std::exp(-slope * (x - xy) / a));
    // Plastic softening: starts flat at the peak, falls as a power 1.5 law.
    const double u = std::min(1.0, (x - xf) / (softenLength * xf));
    return peak - (peak - softenTo * peak) * std::pow(u, 1.5);
}

double pickSampleRate(double xPeak, double xPerSecond, std::initializer_list<double> ratesHz, double minSamples) {
    double chosen = 0.0;
    for (double f : ratesHz) {
        chosen = f;
        if (xPeak / (xPerSecond / f) >= minSamples) break;
    }
    return chosen;
}

SampledCurve sampleCurve(const SampleCurveShape& shape, double xPerSecond, double rateHz, double noiseSd,
                         int xDecimals, int yDecimals, SampleRandom& random) {
    SampledCurve c;
    const double dt = 1.0 / rateHz;
    const double xf = shape.peakPosition();
    const double xEnd = shape.sharpDrop ? xf : xf * (1.0 + shape.softenLength);
    auto push = [&](double t, double x, double y) {
        c.t_s.push_back(roundTo(t, 4));
        c.x.push_back(roundTo(x, xDecimals));
        c.y.push_back(roundTo(y, yDecimals));
    };
    std::size_t k = 0;
    for (;; ++k) {
        const double t = static_cast<double>(k) * dt;
        const double x = t * xPerSecond;
        if (x > xEnd) break;
        push(t, x, shape.valueAt(x) + noiseSd * random.normal());
    }
    c.failureX = xEnd;
    if (shape.sharpDrop) {
        // Fracture: two samples to fall to a residual 5-20 % (fibres still
        // holding), then a short decaying tail until the tester stops.
        const double residual = shape.peak * random.uniform(0.05, 0.20);
        const double firstStep = shape.peak * random.uniform(0.30, 0.55);
        const int tail = 15 + static_cast<int>(random.uniform(0.0, 25.0));
        for (int i = 0; i < tail + 1; ++i, ++k) {
            const double t = static_cast<double>(k) * dt;
            const double y = i == 0 ? firstStep : residual * std::exp(-0.08 * (i - 1));
            push(t, t * xPerSecond, y + noiseSd * random.normal());
        }
    }
    const auto it = std::max_element(c.y.begin(), c.y.end());
    c.measuredPeak = *it;
    c.measuredPeakX = c.x[static_cast<std::size_t>(it - c.y.begin())];
    return c;
}

}  // namespace petiolab::app
