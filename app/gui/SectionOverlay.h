#pragma once
// Draws a section result over its SEM image in a QGraphicsScene: outline,
// bundles, centroid and principal axes, centre-line, wall thickness as a
// colour map. Each layer is one item group so the Images page can toggle it.
//
// Two halves, so a 4096 × 3072 result does not stall the GUI thread: every
// per-pixel and per-point job is done by prepareSectionOverlay()
// (app/report/SectionOverlayDrawing.h, which also defines the pens and
// colours and paints the same overlay for the report), on the analysis
// worker; the GUI thread only wraps the images in pixmaps (no conversion, no
// copy) and adds a few dozen items in addSectionOverlay().
#include <map>

#include "app/report/SectionOverlayDrawing.h"

class QGraphicsScene;
class QGraphicsItemGroup;

namespace petiolab::app {

// GUI thread: the image and the layers into scene (cleared by the caller).
std::map<OverlayLayer, QGraphicsItemGroup*> addSectionOverlay(QGraphicsScene& scene, const SectionOverlayData& d);

}  // namespace petiolab::app
