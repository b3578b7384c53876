#include "fitting/calibration/CurveShapeGate.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/SignificantDigits.h"
#include "fitting/curves/CurveSimilarity.h"

namespace petiolab::fitting {

namespace {

// y at x by linear interpolation on a curve whose x rises (NaN outside it).
double at(const Curve& c, double x) {
    if (c.x.empty() || x < c.x.front() || x > c.x.back()) return std::numeric_limits<double>::quiet_NaN();
    const auto it = std::lower_bound(c.x.begin(), c.x.end(), x);
    const std::size_t i = static_cast<std::size_t>(it - c.x.begin());
    if (i == 0) return c.y.front();
    const double x0 = c.x[i - 1], x1 = c.x[i];
    const double w = x1 > x0 ? (x - x0) / (x1 - x0) : 0.0;
    return c.y[i - 1] + w * (c.y[i] - c.y[i - 1]);
}

// Magnitudes with x made monotone (a jitter back is dropped), for interpolation.
Curve monotone(const Curve& c) {
    const Curve m = magnitudes(c);
    Curve out = m;
    out.x.clear();
    out.y.clear();
    for (std::size_t i = 0; i < m.x.size(); ++i)
        if (out.x.empty() || m.x[i] > out.x.back()) {
            out.x.push_back(m.x[i]);
            out.y.push_back(m.y[i]);
        }
    return out;
}

double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

double curveDistance(const Curve& measured, const Curve& simulated, int points, double* coveredFraction) {
    const Curve m = monotone(measured), s = monotone(simulated);
    if (m.x.size() < 2 || s.x.size() < 2) throw Error("curve distance: a curve has fewer than 2 points");
    const auto peak = std::max_element(m.y.begin(), m.y.end());
    const double yPeak = *peak, xPeak = m.x[static_cast<std::size_t>(peak - m.y.begin())];
    if (!(yPeak > 0.0) || !(xPeak > m.x.front())) throw Error("curve distance: the measured curve has no rise to a peak");
    const double to = std::min(xPeak, s.x.back());
    if (coveredFraction) *coveredFraction = (to - m.x.front()) / (xPeak - m.x.front());
    double sum = 0.0;
    int n = 0;
    for (int k = 0; k < points; ++k) {
        const double x = m.x.front() + (to - m.x.front()) * k / std::max(1, points - 1);
        const double a = at(m, x), b = at(s, x);
        if (!std::isfinite(a) || !std::isfinite(b)) continue;
        sum += (b - a) * (b - a);
        ++n;
    }
    if (n < 2) throw Error("curve distance: the curves do not overlap");
    return std::sqrt(sum / n) / yPeak;
}

CurveShapeVerdict checkCurveShape(const std::vector<Curve>& measured, const Curve& simulated,
                                  const CurveShapeGateParams& p) {
    CurveShapeVerdict v;
    std::vector<double> rks, distances, covered;
    std::string lastError;
    for (const auto& m : measured) {
        if (static_cast<int>(rks.size()) >= p.maxCurves) break;
        try {
            double cover = 0.0;
            const double d = curveDistance(m, simulated, p.points, &cover);
            const double rk = curveSimilarity(magnitudes(m), magnitudes(simulated)).rk;
            rks.push_back(rk);
            distances.push_back(d);
            covered.push_back(cover);
        } catch (const Error& e) {
            lastError = e.message();
        }
    }
    v.curves = static_cast<int>(rks.size());
    if (rks.empty()) {
        v.reason = "no measured curve could be compared" + (lastError.empty() ? std::string() : ": " + lastError);
        return v;
    }
    v.rk = median(rks);
    v.distance = median(distances);
    const double cover = median(covered);
    std::vector<std::string> why;
    if (v.rk < p.minCorrelation) why.push_back("R_k " + significantDigits(v.rk) + " < " + significantDigits(p.minCorrelation));
    if (v.distance > p.maxDistance)
        why.push_back("curve distance " + significantDigits(100.0 * v.distance) + " % of the peak > " + significantDigits(100.0 * p.maxDistance) + " %");
    if (cover < 0.95) why.push_back("the simulated curve stops at " + significantDigits(100.0 * cover) + " % of the way to the measured peak");
    for (std::size_t i = 0; i < why.size(); ++i) v.reason += (i ? "; " : "") + why[i];
    v.pass = why.empty();
    return v;
}

nlohmann::json CurveShapeVerdict::toJson() const {
    nlohmann::json j = {{"R_k", rk}, {"curve_distance", distance}, {"curves_compared", curves}, {"pass", pass}};
    if (!reason.empty()) j["reason"] = reason;
    return j;
}

}  // namespace petiolab::fitting
