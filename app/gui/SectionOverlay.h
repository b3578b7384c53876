#pragma once
// Draws a section result over its SEM image in a QGraphicsScene: outline,
// bundles, centroid and principal axes, centre-line, wall thickness as a
// colour map. Each layer is one item group so the Images page can toggle it.
//
// Two halves, so a 4096 × 3072 result does not stall the GUI thread: every
// per-pixel and per-point job (the image converted to the raster engine's own
// format, the bundle tint, the paths of contours, centre-line and thickness
// dots) is done by prepareSectionOverlay(), which touches no widget and runs on
// the analysis worker (QImage and QPainterPath are thread-safe values); the GUI
// thread only wraps the images in pixmaps (no conversion, no copy) and adds a
// few dozen items in addSectionOverlay().
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <QColor>
#include <QImage>
#include <QLineF>
#include <QPainterPath>

#include "imaging/SectionResult.h"

class QGraphicsScene;
class QGraphicsItemGroup;

namespace petiolab::app {

enum class OverlayLayer { Outline, Bundles, Axes, Centreline, WallThickness };

// The SEM image as a displayable QImage (8- or 16-bit grey).
QImage toQImage(const cv::Mat& grey);

struct SectionOverlayData {
    QImage image;        // the SEM image, Format_RGB32 (what a raster QPixmap holds)
    QImage bundleTint;   // Format_ARGB32_Premultiplied, transparent off the bundles; null without bundles
    double penWidth = 1.0;  // readable at fit-to-view
    std::vector<std::pair<QPainterPath, bool>> contours;  // path, is a hole
    QLineF axis1, axis2;
    QPointF centroid;
    QPainterPath centreline;
    std::vector<std::pair<QColor, QPainterPath>> thickness;  // dots grouped by colour band
};

// Any thread: everything that costs time in proportion to pixels or points.
SectionOverlayData prepareSectionOverlay(const imaging::SectionResult& r, const cv::Mat& grey);

// GUI thread: the image and the layers into scene (cleared by the caller).
std::map<OverlayLayer, QGraphicsItemGroup*> addSectionOverlay(QGraphicsScene& scene, const SectionOverlayData& d);

}  // namespace petiolab::app
