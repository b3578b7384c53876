#include "app/gui/SpecimenView.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace petiolab::app {

SpecimenView::SpecimenView(QWidget* parent)
    : QCustomPlot(parent), scale_(new QCPColorScale(this)), bonds_(nullptr) {
    // Viridis-like (dark blue, teal, green, yellow): no red in it, so the red
    // broken bonds stand out over the most displaced spheres.
    gradient_.clearColorStops();
    gradient_.setColorStopAt(0.0, QColor(68, 1, 84));
    gradient_.setColorStopAt(0.25, QColor(59, 82, 139));
    gradient_.setColorStopAt(0.5, QColor(33, 145, 140));
    gradient_.setColorStopAt(0.75, QColor(94, 201, 98));
    gradient_.setColorStopAt(1.0, QColor(253, 231, 37));
    setObjectName("specimenView");
    xAxis->setLabel(tr("x along the specimen (mm)"));
    yAxis->setLabel(tr("z (mm)"));
    plotLayout()->addElement(0, 1, scale_);
    scale_->setType(QCPAxis::atRight);
    scale_->setGradient(gradient_);
    scale_->axis()->setLabel(tr("|x − x₀| (mm)"));
    scale_->setDataRange(QCPRange(0, 1));
    // The scale's height follows the plot's axis rect.
    auto* group = new QCPMarginGroup(this);
    axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    scale_->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    for (int b = 0; b < kBins; ++b) {
        QCPGraph* g = addGraph();
        g->setLineStyle(QCPGraph::lsNone);
        g->setAdaptiveSampling(false);  // every sphere is drawn, none merged
        bins_.push_back(g);
    }
    bonds_ = new QCPCurve(xAxis, yAxis);
    bonds_->setPen(QPen(QColor(230, 0, 0), 2.5));
    bonds_->setName(tr("broken bonds"));
    xAxis->setRange(0, 20);
    yAxis->setRange(-5, 5);
}

void SpecimenView::clearFrame() {
    for (QCPGraph* g : bins_) g->data()->clear();
    bonds_->data()->clear();
    for (QCPItemEllipse* e : fixtures_) removeItem(e);
    fixtures_.clear();
    shownParticles_ = shownBonds_ = 0;
    dispMax_ = 0.0;
    replot(QCustomPlot::rpQueuedReplot);
}

void SpecimenView::showFrame(const SimLiveFrame& f) {
    if (!f.hasParticles) return;
    const std::size_t n = f.px_mm.size();
    double dmax = 0.0, rmax = 0.0;
    double zlo = std::numeric_limits<double>::max(), zhi = -zlo;
    for (std::size_t i = 0; i < n; ++i) {
        dmax = std::max(dmax, f.displacement_mm[i]);
        rmax = std::max(rmax, f.radius_mm[i]);
        zlo = std::min(zlo, f.pz_mm[i] - f.radius_mm[i]);
        zhi = std::max(zhi, f.pz_mm[i] + f.radius_mm[i]);
    }
    for (const auto& c : f.fixtures) {
        zlo = std::min(zlo, c.z_mm - c.radius_mm);
        zhi = std::max(zhi, c.z_mm + c.radius_mm);
    }
    dispMax_ = dmax;
    const double top = dmax > 0 ? dmax : 1e-6;
    scale_->setDataRange(QCPRange(0, top));

    // Ranges first: the dot size follows the sphere diameter in pixels.
    // Equal scales on both axes (circles stay circles): the scale that fits
    // both the length and the height, each range centred.
    const double len = f.length_mm > 0 ? f.length_mm : 20.0;
    if (n == 0) zlo = -1, zhi = 1;
    const double xSpan = 1.1 * len, zSpan = (zhi - zlo) * 1.2 + 1.0;
    const double w = std::max(50, axisRect()->width()), h = std::max(30, axisRect()->height());
    const double pxPerMm = std::min(w / xSpan, h / zSpan);
    const double xMid = 0.5 * len, zMid = 0.5 * (zlo + zhi);
    xAxis->setRange(xMid - 0.5 * w / pxPerMm, xMid + 0.5 * w / pxPerMm);
    yAxis->setRange(zMid - 0.5 * h / pxPerMm, zMid + 0.5 * h / pxPerMm);
    const double dot = std::clamp(2.0 * rmax * pxPerMm, 2.0, 30.0);

    std::vector<QVector<double>> bx(kBins), bz(kBins);
    for (std::size_t i = 0; i < n; ++i) {
        const int b = std::clamp(static_cast<int>(f.displacement_mm[i] / top * kBins), 0, kBins - 1);
        bx[b].push_back(f.px_mm[i]);
        bz[b].push_back(f.pz_mm[i]);
    }
    for (int b = 0; b < kBins; ++b) {
        const QColor c = gradient_.color((b + 0.5) / kBins * top, QCPRange(0, top));
        bins_[b]->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, c, c, dot));
        bins_[b]->setData(bx[b], bz[b], true);
    }
    // Broken bonds: one curve, segments separated by NaN gaps.
    QVector<double> t, x, z;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < f.bondX1_mm.size(); ++k) {
        const double i0 = static_cast<double>(3 * k);
        t << i0 << i0 + 1 << i0 + 2;
        x << f.bondX1_mm[k] << f.bondX2_mm[k] << nan;
        z << f.bondZ1_mm[k] << f.bondZ2_mm[k] << nan;
    }
    bonds_->setData(t, x, z, true);
    shownParticles_ = static_cast<int>(n);
    shownBonds_ = static_cast<int>(f.bondX1_mm.size());

    for (QCPItemEllipse* e : fixtures_) removeItem(e);
    fixtures_.clear();
    for (const auto& c : f.fixtures) {
        auto* e = new QCPItemEllipse(this);
        e->topLeft->setCoords(c.x_mm - c.radius_mm, c.z_mm + c.radius_mm);
        e->bottomRight->setCoords(c.x_mm + c.radius_mm, c.z_mm - c.radius_mm);
        e->setPen(QPen(QColor(90, 90, 90), 1.5));
        e->setBrush(QColor(160, 160, 160, 90));
        fixtures_.push_back(e);
    }
    replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace petiolab::app
