#pragma once
// Vascular bundles inside the section: the distinct tissue class (brighter,
// i.e. denser, than the parenchyma by default), with noise below a size
// limit given in µm² removed, and touching bundles separated for counting by
// a distance-transform watershed.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "imaging/SectionOptions.h"
#include "imaging/SectionResult.h"
#include "imaging/WorkingGrid.h"

namespace petiolab::imaging {

struct BundleSegmentation {
    cv::Mat mask;          // CV_8U 0/255, image size
    double threshold = 0.0;
    double areaRatio = 0.0;  // bundle area / section area (full resolution)
    double separation = 0.0, contrast = 0.0;  // of the second-phase test (SecondPhaseTest.h), 0 when not run
    cv::Mat labels;        // CV_32S on the working grid: 0 none, 1..n bundles
    std::vector<Bundle> bundles;
    std::vector<RadialRing> rings;
    std::vector<std::string> warnings;
};

class BundleSegmenter {
public:
    // grey: the image; section: its mask (image size); dx, dy: pixel size in m
    // (scaleKnown false: pixel units, the µm options then fall back to pixel
    // defaults with a warning); grid: the working grid of the section;
    // sectionContrast: |mean(section) − mean(background)| in grey levels.
    // Without a second phase inside the section (SecondPhaseTest), or with a
    // smoothing kernel wider than the section (implausible pixel size), the
    // result has no bundles, a ratio of 0 and a warning saying why.
    static BundleSegmentation segment(const cv::Mat& grey, const cv::Mat& section, double dx, double dy,
                                      bool scaleKnown, const WorkingGrid& grid, double sectionContrast,
                                      const SectionAnalyzerOptions& options);
};

}  // namespace petiolab::imaging
