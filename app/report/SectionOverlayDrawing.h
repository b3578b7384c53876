#pragma once
// What a section result looks like drawn over its SEM image: outline (holes
// in another colour), bundles tinted, centroid and principal axes,
// centre-line, wall thickness as a colour map. ONE definition of the shapes,
// pens and colours, used by the GUI's Images page (app/gui/SectionOverlay
// turns it into QGraphicsItems it can toggle per layer) and by the report
// (painted into a picture), so the screen and the report draw one overlay.
//
// prepareSectionOverlay() does every per-pixel and per-point job (the image
// in the raster engine's own format, the bundle tint, the paths) and touches
// no widget, so the GUI runs it on the analysis worker (QImage and
// QPainterPath are thread-safe values) and a 4096 × 3072 result does not
// stall the GUI thread.
#include <utility>
#include <vector>

#include <QBrush>
#include <QColor>
#include <QImage>
#include <QLineF>
#include <QPainterPath>
#include <QPen>

#include "imaging/SectionResult.h"

class QCustomPlot;
class QPainter;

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
    // The pens and brushes of every layer (one place for the screen and the report).
    QPen outlinePen, holePen, axis1Pen, axis2Pen, centroidPen, centrelinePen;
    QBrush centroidBrush;
    QRectF centroidDot() const;  // the centroid marker's ellipse
};

// Any thread: everything that costs time in proportion to pixels or points.
SectionOverlayData prepareSectionOverlay(const imaging::SectionResult& r, const cv::Mat& grey);

// Paints the layers over what the painter already holds (image coordinates).
void paintSectionOverlay(QPainter& painter, const SectionOverlayData& d);

// The SEM image with every layer drawn, as an RGB picture.
QImage renderSectionOverlay(const cv::Mat& grey, const imaging::SectionResult& r);

// A report figure of that picture: the image fills the axis rect, axes in mm
// when the scale is known (pixels otherwise).
void drawSectionOverlayFigure(QCustomPlot& plot, const QImage& overlay, const imaging::SectionResult& r);

}  // namespace petiolab::app
