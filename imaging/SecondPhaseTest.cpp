#include "imaging/SecondPhaseTest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "imaging/Thresholds.h"

namespace petiolab::imaging {

namespace {
struct ClassStats {
    double n = 0, mean = 0, m2 = 0;  // Welford: large interiors of near-equal values stay exact
    void add(double v) {
        n += 1;
        const double d = v - mean;
        mean += d / n;
        m2 += d * (v - mean);
    }
    double variance() const { return n > 0 ? m2 / n : 0.0; }
};

std::string fixed(double v, int digits) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(digits);
    s << v;
    return s.str();
}
}  // namespace

SecondPhase SecondPhaseTest::evaluate(const cv::Mat& image, const cv::Mat& interior, double sectionContrast,
                                      double minSeparation, double minContrast) {
    CV_Assert(image.type() == CV_32F && interior.type() == CV_8U && image.size() == interior.size());
    SecondPhase out;
    double lo = 0, hi = 0;
    cv::minMaxLoc(image, &lo, &hi, nullptr, nullptr, interior);
    // A spread below a millionth of the section's contrast is rounding of a
    // blur over a flat region, not tissue.
    const double contrastRef = std::max(sectionContrast, 1e-12);
    if (!(hi - lo > 1e-6 * contrastRef)) {
        out.note = "the section's interior is uniform (one grey level, e.g. a binary mask): no second phase, so no "
                   "vascular bundles (bundle count 0, ratio 0)";
        return out;
    }
    out.threshold = otsuThreshold(image, interior);
    ClassStats low, high;
    for (int r = 0; r < image.rows; ++r) {
        const float* p = image.ptr<float>(r);
        const uchar* m = interior.ptr(r);
        for (int c = 0; c < image.cols; ++c) {
            if (!m[c]) continue;
            if (p[c] > out.threshold) high.add(p[c]);
            else low.add(p[c]);
        }
    }
    const double n = low.n + high.n;
    if (low.n == 0 || high.n == 0 || n == 0) {
        out.note = "the section's interior has a single grey-level class: no vascular bundles";
        return out;
    }
    const double d = std::abs(high.mean - low.mean);
    const double pooled = std::sqrt((low.n * low.variance() + high.n * high.variance()) / n);
    out.separation = pooled > 0 ? d / pooled : std::numeric_limits<double>::infinity();
    out.contrast = d / contrastRef;
    out.minorityFraction = std::min(low.n, high.n) / n;
    out.present = out.separation >= minSeparation && out.contrast >= minContrast;
    if (!out.present) {
        std::string why;
        if (out.separation < minSeparation)
            why = "its grey levels are one population (class separation " + fixed(out.separation, 2) + " sd, at least " +
                  fixed(minSeparation, 2) + " needed)";
        else
            why = "its two grey-level classes differ by only " + fixed(100.0 * out.contrast, 2) +
                  " % of the section-to-background contrast (at least " + fixed(100.0 * minContrast, 1) + " % needed)";
        out.note = "no second phase inside the section: " + why + "; no vascular bundles (bundle count 0, ratio 0)";
    }
    return out;
}

}  // namespace petiolab::imaging
