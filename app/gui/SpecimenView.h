#pragma once
// Side view of the DEM specimen (x along the specimen, z up, mm): every sphere
// a dot coloured by its displacement magnitude |x - x0| with a colour scale,
// broken bonds as red segments, bending supports and indenter as circles.
//
// QCustomPlot has no per-point colour for scatters, so the spheres are split
// into kBins graphs by displacement, each drawn in its bin's gradient colour:
// a few thousand points cost a few milliseconds on the GUI thread.
#include <vector>

#include <qcustomplot.h>

#include "app/gui/SimLiveFrame.h"

namespace petiolab::app {

class SpecimenView : public QCustomPlot {
    Q_OBJECT
public:
    static constexpr int kBins = 16;
    explicit SpecimenView(QWidget* parent = nullptr);

    void showFrame(const SimLiveFrame& frame);
    void clearFrame();

    int shownParticles() const { return shownParticles_; }
    int shownBrokenBonds() const { return shownBonds_; }
    double displacementMax_mm() const { return dispMax_; }
    QCPColorScale* colorScale() const { return scale_; }

private:
    QCPColorScale* scale_;
    QCPColorGradient gradient_;
    std::vector<QCPGraph*> bins_;
    QCPCurve* bonds_;
    std::vector<QCPItemEllipse*> fixtures_;
    int shownParticles_ = 0;
    int shownBonds_ = 0;
    double dispMax_ = 0.0;
};

}  // namespace petiolab::app
