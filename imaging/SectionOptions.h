#pragma once
// Everything the section analysis can be told. One struct: the GUI edits it,
// the CLI parses it, a study file can store it (DESIGN.md section 2).
#include <optional>

namespace petiolab::imaging {

enum class Polarity { Auto, Brighter, Darker };  // of the section against its background
enum class BundlePolarity { Brighter, Darker };  // of the bundles against the parenchyma
enum class ThresholdMethod { Otsu, Triangle };

struct SectionAnalyzerOptions {
    // Section segmentation.
    Polarity sectionPolarity = Polarity::Auto;  // Auto: the class that owns the image border is background
    ThresholdMethod thresholdMethod = ThresholdMethod::Otsu;
    std::optional<double> threshold;  // grey level in the image's own range (0..255 or 0..65535)
    double smoothSigma_px = 1.0;      // pre-threshold Gaussian against SEM noise; 0 = none
    // Background regions enclosed by the section smaller than this fraction of
    // the section's area are pores of the tissue and are filled; larger ones
    // (the lumen of a hollow stem) stay open. An open U's groove is never a hole.
    double fillHoleMaxFraction = 0.02;
    bool detectDataBar = true;        // exclude the SEM data bar at the bottom

    // Vascular bundles.
    bool analyseBundles = true;
    BundlePolarity bundles = BundlePolarity::Brighter;
    std::optional<double> bundleThreshold;  // grey level; default Otsu inside the section
    double bundleSmoothSigma_um = 12.0;     // averages the parenchyma honeycomb away
    double minBundleArea_um2 = 1500.0;      // smaller bright blobs are noise (µm², never px)
    bool separateTouchingBundles = true;    // distance-transform watershed
    int radialRings = 5;                    // rings from the outline inwards
    // A second phase must be there before bundles are looked for (see
    // SecondPhaseTest.h): the class means inside the section this many pooled
    // standard deviations apart (noise of any amplitude gives 2.64; the
    // synthetic tip, middle and end sections 5.5 to 6), and at least this
    // fraction of the section-to-background contrast (they: 0.39 to 0.52; a
    // shaded or skewed single tissue, which can pass the first test, fails
    // this one). Ignored with an explicit bundleThreshold.
    double minBundleSeparation = 3.0;
    double minBundleContrast = 0.1;

    // Centre-line and torsion.
    bool analyseCentreline = true;
    bool analyseTorsion = true;
    int workingMaxSide_px = 1024;    // skeleton, wall thickness and bundle labels run at most this large
    int torsionMaxCells = 160000;    // Saint-Venant grid: the mask is resampled to at most this many cells
    double thinWallMaxRatio = 0.1;   // warn when t / U exceeds this (thin-wall formula poor)
};

}  // namespace petiolab::imaging
