#pragma once
// What a section result looks like drawn over its SEM image: outline (holes
// in another colour), bundles tinted, centroid and principal axes,
// centre-line, wall thickness as a colour map. ONE definition of the shapes,
// pens and colours, used by the GUI's Images page (as QGraphicsItems it can
// toggle per layer, app/gui/SectionOverlay) and by the report (painted into
// a picture), so the screen and the report draw the same overlay.
#include <vector>

#include <QBrush>
#include <QImage>
#include <QPainterPath>
#include <QPen>

#include "imaging/SectionResult.h"

class QCustomPlot;
class QPainter;

namespace petiolab::app {

enum class OverlayLayer { Outline, Bundles, Axes, Centreline, WallThickness };

struct OverlayShape {
    OverlayLayer layer = OverlayLayer::Outline;
    QPainterPath path;   // in image pixel coordinates
    QPen pen = QPen(Qt::NoPen);
    QBrush brush = QBrush(Qt::NoBrush);
    QImage tint;         // when not null: an image-sized picture drawn at (0, 0) instead of the path
};

// The SEM image as a displayable QImage (8- or 16-bit grey).
QImage greyToQImage(const cv::Mat& grey);

// Every shape of every layer, in drawing order.
std::vector<OverlayShape> sectionOverlayShapes(const imaging::SectionResult& r);

// Paints the shapes of the layers given (all by default) over the picture.
void paintSectionOverlay(QPainter& painter, const std::vector<OverlayShape>& shapes);

// The SEM image with every layer drawn, as an RGB picture.
QImage renderSectionOverlay(const cv::Mat& grey, const imaging::SectionResult& r);

// A report figure of that picture: the image fills the axis rect at its own
// aspect ratio, axes in mm when the scale is known (pixels otherwise).
void drawSectionOverlayFigure(QCustomPlot& plot, const QImage& overlay, const imaging::SectionResult& r);

}  // namespace petiolab::app
