#pragma once
// Does the section's interior hold a second phase (vascular bundles against
// parenchyma) at all? A threshold always splits a histogram in two, even the
// flat interior of a binary mask or the noise of a uniform grey disc; without
// this test those gave one bundle covering 96 % of a mask, or 1544 "bundles"
// of noise (issue 16). Two conditions, both scale-free:
//  - separation: the distance between the two class means in units of the
//    pooled within-class standard deviation. Splitting one Gaussian at its
//    mean gives 2√(2/π)/√(1−2/π) ≈ 2.65 whatever its width; two tissues d
//    noise widths apart give about d. Skewed or flat single populations
//    (uniform 3.46, log-normal 4.1) can pass this test, hence the second.
//  - contrast: the same distance as a fraction of the contrast between the
//    section and its background, so that a difference of a few thousandths
//    of a grey level in a blurred mask does not count as a tissue.
#include <string>

#include <opencv2/core.hpp>

namespace petiolab::imaging {

struct SecondPhase {
    bool present = false;
    double threshold = 0.0;   // the Otsu level inside the section (when not uniform)
    double separation = 0.0;  // |m1 − m0| / pooled within-class sd
    double contrast = 0.0;    // |m1 − m0| / section-to-background contrast
    double minorityFraction = 0.0;  // share of the interior in the smaller class
    std::string note;         // why no second phase was found (empty when present)
};

class SecondPhaseTest {
public:
    // image: CV_32F; interior: CV_8U mask of the pixels to test (same size);
    // sectionContrast: |mean(section) − mean(background)| in the same grey levels.
    static SecondPhase evaluate(const cv::Mat& image, const cv::Mat& interior, double sectionContrast,
                                double minSeparation, double minContrast);
};

}  // namespace petiolab::imaging
