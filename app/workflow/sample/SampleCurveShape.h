#pragma once
// The shape of a generated test curve, in lab units (x in ° or mm, y in N·mm
// or N), and its sampling with noise. One shape serves all three tests:
//
//   toe (optional)   y = k x² / (2 x_t)              for 0 <= x < x_t
//   linear           y = k (x - x_t/2)               up to y = f P
//   saturation       y = f P + A (1 - exp(-k (x - x_y) / A)), reaching P at x_f
//   after the peak   sharp drop (torsion, tension: epidermis and bundles break)
//                    or plastic softening (three-point bending)
//
// The toe joins the line with the same slope, the saturation starts with
// slope k, so the initial slope of the linear part is exactly k and the
// noiseless maximum is exactly P at x_f.
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace petiolab::app {

class SampleRandom;

struct SampleCurveShape {
    double slope = 1.0;            // k, y per x unit in the linear part
    double peak = 1.0;             // P, noiseless maximum
    double linearFraction = 0.8;   // f: the line ends at y = f P
    double toe = 0.0;              // x_t; 0 = no toe
    double saturationUnits = 4.0;  // u_f: plateau length in units of A / k
    bool sharpDrop = true;         // false: plastic softening after the peak
    double softenTo = 0.85;        // softening: y falls to this fraction of P ...
    double softenLength = 0.3;     // ... over this fraction of x_f

    double linearStart() const { return toe; }
    double linearEnd() const;      // x_y
    double peakPosition() const;   // x_f
    double valueAt(double x) const;  // noiseless, up to the end of softening
};

struct SampledCurve {
    std::vector<double> t_s;  // time of each sample
    std::vector<double> x;    // lab units
    std::vector<double> y;    // lab units, with noise
    double measuredPeak = 0.0;  // max of y as written
    double measuredPeakX = 0.0;
    double failureX = 0.0;      // where the drop (or the end of softening) lies
};

// Samples the shape at `rateHz` with the x rate `xPerSecond`: white noise of
// standard deviation noiseSd, y rounded to `yDecimals` decimals, x to
// `xDecimals`. The tail after a sharp drop has `tailSamples` samples.
SampledCurve sampleCurve(const SampleCurveShape& shape, double xPerSecond, double rateHz, double noiseSd,
                         int xDecimals, int yDecimals, SampleRandom& random);

// The slowest of the tester's rates that still gives `minSamples` samples up
// to the peak: a lab sets the rate so that a curve is well resolved.
double pickSampleRate(double xPeak, double xPerSecond, std::initializer_list<double> ratesHz, double minSamples);

}  // namespace petiolab::app
