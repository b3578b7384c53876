#include "app/gui/SectionOverlay.h"

#include <QGraphicsItemGroup>
#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QPixmap>

namespace petiolab::app {

std::map<OverlayLayer, QGraphicsItemGroup*> addSectionOverlay(QGraphicsScene& scene, const SectionOverlayData& d) {
    // QPixmap::fromImage of an image already in the raster pixmap's format
    // shares its data: no per-pixel work here.
    if (!d.image.isNull()) scene.addPixmap(QPixmap::fromImage(d.image, Qt::NoFormatConversion));
    std::map<OverlayLayer, QGraphicsItemGroup*> layers;
    for (auto l : {OverlayLayer::Outline, OverlayLayer::Bundles, OverlayLayer::Axes, OverlayLayer::Centreline,
                   OverlayLayer::WallThickness})
        layers[l] = scene.createItemGroup({});
    // Shapes, pens and brushes as prepared (the report paints the same ones).
    for (const auto& [path, hole] : d.contours)
        layers[OverlayLayer::Outline]->addToGroup(scene.addPath(path, hole ? d.holePen : d.outlinePen));
    if (!d.bundleTint.isNull())
        layers[OverlayLayer::Bundles]->addToGroup(scene.addPixmap(QPixmap::fromImage(d.bundleTint, Qt::NoFormatConversion)));
    auto* g = layers[OverlayLayer::Axes];
    g->addToGroup(scene.addLine(d.axis1, d.axis1Pen));
    g->addToGroup(scene.addLine(d.axis2, d.axis2Pen));
    g->addToGroup(scene.addEllipse(d.centroidDot(), d.centroidPen, d.centroidBrush));
    layers[OverlayLayer::Centreline]->addToGroup(scene.addPath(d.centreline, d.centrelinePen));
    for (const auto& [colour, path] : d.thickness)
        layers[OverlayLayer::WallThickness]->addToGroup(scene.addPath(path, QPen(Qt::NoPen), QBrush(colour)));
    for (auto& [layer, group] : layers) group->setZValue(1 + static_cast<int>(layer));
    return layers;
}

}  // namespace petiolab::app
