#include "fitting/curves/CurveAnalysis.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <iomanip>
#include <sstream>

#include "core/Error.h"

namespace petiolab::fitting {

namespace {

// Points the full-curve models are fitted on, at most (see analyse()).
constexpr std::size_t kMaxModelPoints = 20000;

std::string fmt(double v, int precision = 4) {
    std::ostringstream s;
    s << std::setprecision(precision) << v;
    return s.str();
}

// Local-linear smooth of y over [0, last], half-width h points, evaluated at
// each x_i; windows are cut at 0 and last. O(n) with prefix sums.
std::vector<double> localLinearSmooth(const std::vector<double>& x, const std::vector<double>& y,
                                      std::size_t last, std::size_t h) {
    const std::size_t n = last + 1;
    std::vector<long double> s1(n + 1, 0), sx(n + 1, 0), sy(n + 1, 0), sxx(n + 1, 0), sxy(n + 1, 0);
    const long double x0 = x[0];
    for (std::size_t i = 0; i < n; ++i) {
        const long double xi = x[i] - x0, yi = y[i];
        s1[i + 1] = s1[i] + 1;
        sx[i + 1] = sx[i] + xi;
        sy[i + 1] = sy[i] + yi;
        sxx[i + 1] = sxx[i] + xi * xi;
        sxy[i + 1] = sxy[i] + xi * yi;
    }
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t a = i >= h ? i - h : 0;
        const std::size_t b = std::min(last, i + h);
        const long double m = s1[b + 1] - s1[a];
        const long double mx = (sx[b + 1] - sx[a]) / m, my = (sy[b + 1] - sy[a]) / m;
        const long double cxx = (sxx[b + 1] - sxx[a]) - m * mx * mx;
        const long double cxy = (sxy[b + 1] - sxy[a]) - m * mx * my;
        const long double slope = cxx > 0 ? cxy / cxx : 0.0L;
        out[i] = static_cast<double>(my + slope * ((x[i] - x0) - mx));
    }
    return out;
}

void checkCurve(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size())
        throw Error("curve analysis: the curve has " + std::to_string(x.size()) + " abscissae but " +
                    std::to_string(y.size()) + " ordinates");
    if (x.size() < 10)
        throw Error("curve analysis: the curve has " + std::to_string(x.size()) +
                    " points; at least 10 are needed");
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw Error("curve analysis: point " + std::to_string(i + 1) + " is not finite");
}

// The knee (CurveFeatures.h): two points in a row more than kKneeDeviation
// below the linear window's line, searched from the window's end to the peak.
// Two, so that one noisy point does not make a knee.
constexpr double kKneeDeviation = 0.05;
constexpr double kPostPeakFloor = 0.1;

void markKnee(const std::vector<double>& x, const std::vector<double>& y, std::size_t peak, CurveFeatures& f) {
    f.kneeX = f.peakX;
    f.kneeY = f.peakY;
    const LineFit& line = f.linear.fit;
    if (!(line.slope > 0)) return;
    for (std::size_t i = f.linear.last + 1; i + 1 <= peak; ++i) {
        const auto below = [&](std::size_t k) {
            const double onLine = line.slope * x[k] + line.intercept;
            return onLine > 0 && y[k] < (1.0 - kKneeDeviation) * onLine;
        };
        if (below(i) && below(i + 1)) {
            f.kneeX = x[i];
            f.kneeY = y[i];
            return;
        }
    }
}

// The steps below are numbered as in CurveAnalysis.h.

// Before step 1: the abscissa along the loading (mirrored when it ran
// negative, see CurveAnalysis.h), checked to advance.
std::vector<double> loadingAbscissa(const std::vector<double>& xIn, CurveFeatures& f) {
    std::vector<double> x = xIn;
    if (x.back() < x.front()) {
        f.abscissaSign = -1;
        for (double& v : x) v = -v;
    }
    for (std::size_t i = 1; i < x.size(); ++i)
        if (x[i] < x[i - 1])
            throw Error("curve analysis: the abscissa runs backwards at point " + std::to_string(i + 1));
    if (!(x.back() > x.front())) throw Error("curve analysis: the abscissa does not advance");
    f.startX = x.front();
    return x;
}

// Step 1: the raw peak (largest magnitude, its index in pRaw) and the
// ordinate as magnitudes along the peak's sign.
std::vector<double> loadingMagnitudes(const std::vector<double>& yIn, CurveFeatures& f, std::size_t& pRaw) {
    pRaw = 0;
    for (std::size_t i = 1; i < yIn.size(); ++i)
        if (std::abs(yIn[i]) > std::abs(yIn[pRaw])) pRaw = i;
    f.sign = yIn[pRaw] < 0 ? -1 : 1;
    std::vector<double> y(yIn.size());
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = f.sign * yIn[i];
    f.peakYRaw = y[pRaw];
    if (!(f.peakYRaw > 0)) throw Error("curve analysis: the curve is zero everywhere");
    return y;
}

// Step 3: the reported peak, up to `end` (the failure or the last point);
// sets peakY, peakIndex and peakX and returns the peak's index.
std::size_t locatePeak(const std::vector<double>& x, const std::vector<double>& y, std::size_t pRaw, std::size_t end,
                       CurveFeatures& f) {
    const double sigma = estimateNoiseSigma(y, end);
    std::size_t p = pRaw;
    f.peakY = f.peakYRaw;
    if (sigma > 1e-3 * f.peakYRaw) {
        const std::size_t h = std::max<std::size_t>(2, (end + 1) / 100);
        const std::vector<double> s = localLinearSmooth(x, y, end, h);
        // Near the ends the fit is one-sided and twice as noisy, so a noisy
        // plateau would put its maximum there. Search the points with a full
        // window first; only when the curve still rises into the end (a ramp
        // to fracture) look at the one-sided points, where local-linear
        // extrapolation is unbiased on a ramp.
        auto argmaxIn = [&s](std::size_t a, std::size_t b) {
            return static_cast<std::size_t>(
                std::max_element(s.begin() + static_cast<std::ptrdiff_t>(a), s.begin() + static_cast<std::ptrdiff_t>(b + 1)) -
                s.begin());
        };
        if (end >= 2 * h) {
            p = argmaxIn(h, end - h);
            if (p == end - h) {
                // Rising into the end only when the last 2h+1 points have a
                // clearly positive slope (3 SE), not a noise wiggle.
                const LineFit tail = fitLine(x, y, end - 2 * h, end);
                if (tail.slope > 3.0 * tail.slopeSe) p = argmaxIn(end - h, end);
            }
        } else {
            p = argmaxIn(0, end);
        }
        f.peakY = s[p];
    }
    f.peakIndex = p;
    f.peakX = x[p];
    if (p + 1 == y.size())
        f.warnings.push_back("the curve ends at its maximum: the peak may lie beyond the recorded range");
    return p;
}

// Step 4 with the user's window: checked, and read as magnitudes on a curve
// that runs negative.
void useGivenWindow(const std::vector<double>& xIn, const std::vector<double>& x, const std::vector<double>& y,
                    std::size_t p, double windowFrom, double windowTo, const LabAxes& axes, CurveFeatures& f) {
    // The output prints window bounds as magnitudes along the loading
    // (positive for a left-handed torsion curve too), so the same numbers
    // given back must select the same window: on a curve that runs to
    // negative values, bounds of either sign are taken as magnitudes.
    double from = windowFrom * f.abscissaSign, to = windowTo * f.abscissaSign;
    if (f.abscissaSign < 0 && windowFrom >= 0 && windowTo >= 0) {
        from = windowFrom;
        to = windowTo;
    }
    const double lo = std::min(from, to), hi = std::max(from, to);
    std::size_t inside = 0;
    for (double v : x) inside += (v >= lo && v <= hi) ? 1 : 0;
    if (!(to > from) || inside < 3)
        throw Error("linear window [" + fmt(windowFrom * axes.xFromSi) + ", " +
                    fmt(windowTo * axes.xFromSi) + "] " + axes.xSymbol + " must run along the loading (from below to) and hold at least 3 points (it holds " +
                    std::to_string(inside) + "); the curve spans " + fmt(xIn.front() * axes.xFromSi) +
                    " to " + fmt(xIn.back() * axes.xFromSi) + " " + axes.xSymbol);
    f.linear = linearWindowFromRange(x, y, lo, hi);
    if (f.linear.last > p)
        f.warnings.push_back("the user's linear window reaches past the peak");
}

// Step 4: the linear window, the user's or the detected one.
void chooseLinearWindow(const std::vector<double>& xIn, const std::vector<double>& x, const std::vector<double>& y,
                        std::size_t p, std::optional<double> windowFrom, std::optional<double> windowTo,
                        const CurveAnalysisOptions& options, const LabAxes& axes, CurveFeatures& f) {
    if (windowFrom.has_value() != windowTo.has_value())
        throw Error("linear window: give both ends (from and to) or neither");
    if (windowFrom) {
        useGivenWindow(xIn, x, y, p, *windowFrom, *windowTo, axes, f);
    } else {
        f.linear = detectLinearWindow(x, y, p, options.window);
        if (!f.linear.consistent)
            f.warnings.push_back("no clearly linear initial region: the window with the least "
                                 "curvature was used; check the curve or give the window");
    }
    if (!(f.linear.fit.slope > 0))
        f.warnings.push_back("the slope of the linear window is not positive");
}

// Step 5 and the phases: work to the peak, the knee, the work after the peak.
void measureWork(const std::vector<double>& x, const std::vector<double>& y, std::size_t p, CurveFeatures& f) {
    for (std::size_t i = 0; i < p; ++i)
        f.workToPeak += 0.5 * (y[i] + y[i + 1]) * (x[i + 1] - x[i]);
    markKnee(x, y, p, f);
    for (std::size_t i = p; i + 1 < y.size() && y[i] >= kPostPeakFloor * f.peakY; ++i)
        f.workAfterPeak += 0.5 * (y[i] + y[i + 1]) * (x[i + 1] - x[i]);
}

// Step 6: the full-curve models on points [0, end], on a subsample when the
// curve is long.
void fitModelsUpTo(const std::vector<double>& x, const std::vector<double>& y, std::size_t p, std::size_t end,
                   const CurveAnalysisOptions& options, CurveFeatures& f) {
    NonlinearFitOptions fitOptions;
    fitOptions.confidence = options.confidence;
    try {
        // A 2-million-row curve took 45 s in the nonlinear fits (2.7 s
        // without them). The models have at most five parameters: a
        // regular subsample that keeps the peak and the last point fits
        // the same shape in a fraction of the time.
        if (end + 1 > kMaxModelPoints) {
            const std::size_t stride = (end + kMaxModelPoints) / kMaxModelPoints;
            std::vector<double> xs, ys;
            std::size_t ps = 0;
            for (std::size_t i = 0; i <= end; ++i) {
                if (i % stride != 0 && i != p && i != end) continue;
                if (i == p) ps = xs.size();
                xs.push_back(x[i]);
                ys.push_back(y[i]);
            }
            f.models = fitCurveModels(xs, ys, ps, xs.size() - 1, f.linear.fit.slope, fitOptions);
            f.warnings.push_back("full-curve models fitted on every " + std::to_string(stride) + "th point (" +
                                 std::to_string(xs.size()) + " of " + std::to_string(end + 1) +
                                 "; their standard errors are those of the subsample); slope, peak and "
                                 "failure use every point");
        } else {
            f.models = fitCurveModels(x, y, p, end, f.linear.fit.slope, fitOptions);
        }
    } catch (const Error& e) {
        f.warnings.push_back("full-curve models not fitted: " + e.message());
    }
}

// Step 6's check: the best model's initial slope against the window's.
void checkModelSlope(const CurveAnalysisOptions& options, const LabAxes& axes, CurveFeatures& f) {
    const ModelFit* best = f.models->best();
    if (!best) {
        f.warnings.push_back("no full-curve model could be fitted: " + f.models->reason);
    } else {
        const double d = best->initialSlope - f.linear.fit.slope;
        const double se = std::hypot(best->initialSlopeSe, f.linear.fit.slopeSe);
        const double z = se > 0 ? std::abs(d) / se : std::numeric_limits<double>::infinity();
        if (!(z <= options.slopeAgreementZ)) {
            f.warnings.push_back(
                "initial slope of the " + best->name + " model (" +
                fmt(best->initialSlope * axes.slopeFromSi) + " ± " +
                fmt(best->initialSlopeSe * axes.slopeFromSi, 2) + " " + axes.slopeSymbol +
                ") and the linear-window slope (" + fmt(f.linear.fit.slope * axes.slopeFromSi) +
                " ± " + fmt(f.linear.fit.slopeSe * axes.slopeFromSi, 2) + " " + axes.slopeSymbol +
                ") differ by more than their uncertainties (" + fmt(z, 3) + " combined SE)");
        }
    }
}

}  // namespace

std::optional<FailurePoint> detectFailure(const std::vector<double>& x, const std::vector<double>& y,
                                          std::size_t peakIndex, double dropFraction,
                                          double dropSpanFraction) {
    const std::size_t n = x.size();
    if (peakIndex + 1 >= n) return std::nullopt;
    const double peak = y[peakIndex];
    double span = dropSpanFraction * (x[peakIndex] - x.front());
    if (!(span > 0)) span = dropSpanFraction * (x.back() - x.front());
    const double needed = dropFraction * peak;
    // Sliding minimum of y over (x_i, x_i + span] (always at least the next
    // point) with a monotone deque: O(n) however dense the sampling.
    std::deque<std::size_t> window;  // indices with increasing y
    std::size_t next = peakIndex + 1;
    for (std::size_t i = peakIndex; i + 1 < n; ++i) {
        while (!window.empty() && window.front() <= i) window.pop_front();
        while (next < n && (x[next] <= x[i] + span || next == i + 1)) {
            while (!window.empty() && y[window.back()] >= y[next]) window.pop_back();
            window.push_back(next++);
        }
        if (window.empty()) continue;
        const std::size_t jMin = window.front();
        if (y[i] - y[jMin] >= needed) {
            // The onset: last point before the steepest single step in the fall.
            std::size_t k = i;
            for (std::size_t m = i; m < jMin; ++m)
                if (y[m] - y[m + 1] > y[k] - y[k + 1]) k = m;
            return FailurePoint{k, x[k], y[k]};
        }
    }
    return std::nullopt;
}

CurveFeatures analyseCurveFeatures(const std::vector<double>& xIn, const std::vector<double>& yIn,
                                   std::optional<double> windowFrom, std::optional<double> windowTo,
                                   const CurveAnalysisOptions& options, const LabAxes& axes,
                                   Feedback& feedback) {
    checkCurve(xIn, yIn);
    CurveFeatures f;
    f.points = xIn.size();

    const std::vector<double> x = loadingAbscissa(xIn, f);
    std::size_t pRaw = 0;
    const std::vector<double> y = loadingMagnitudes(yIn, f, pRaw);

    f.failure = detectFailure(x, y, pRaw, options.dropFraction, options.dropSpanFraction);
    const std::size_t end = f.failure ? f.failure->index : y.size() - 1;

    const std::size_t p = locatePeak(x, y, pRaw, end, f);
    feedback.throwIfCancelled();

    chooseLinearWindow(xIn, x, y, p, windowFrom, windowTo, options, axes, f);

    measureWork(x, y, p, f);
    feedback.setProgress(0.3);
    feedback.throwIfCancelled();

    if (options.fitModels) {
        fitModelsUpTo(x, y, p, end, options, f);
        if (f.models) checkModelSlope(options, axes, f);
    }
    feedback.setProgress(1.0);
    return f;
}

TorsionFeatures analyseTorsion(const Curve& curve, const CurveAnalysisOptions& options) {
    NullFeedback none;
    return analyseTorsion(curve, options, none);
}

TorsionFeatures analyseTorsion(const Curve& curve, const CurveAnalysisOptions& options,
                               Feedback& feedback) {
    TorsionFeatures out;
    out.curve = analyseCurveFeatures(curve.x, curve.y, options.angleWindowFrom_rad,
                                     options.angleWindowTo_rad, options, LabAxes::torsion(), feedback);
    if (options.length_m.has_value() != options.K_m4.has_value())
        out.curve.warnings.push_back("the torsional modulus needs both the length and K; only one was given");
    if (options.length_m && options.K_m4)
        out.modulus = torsionalModulus(*options.length_m, out.curve.linear.fit.slope,
                                       out.curve.linear.fit.slopeSe, *options.K_m4, options.kLabel);
    return out;
}

ForceFeatures analyseForce(const Curve& curve, TestKind kind, const CurveAnalysisOptions& options) {
    NullFeedback none;
    return analyseForce(curve, kind, options, none);
}

ForceFeatures analyseForce(const Curve& curve, TestKind kind, const CurveAnalysisOptions& options,
                           Feedback& feedback) {
    if (kind == TestKind::Torsion)
        throw Error("force analysis: a torsion curve goes to analyseTorsion");
    ForceFeatures out;
    out.kind = kind;
    out.curve = analyseCurveFeatures(curve.x, curve.y, options.displacementWindowFrom_m,
                                     options.displacementWindowTo_m, options, LabAxes::force(), feedback);
    return out;
}

}  // namespace petiolab::fitting
