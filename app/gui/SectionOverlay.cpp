#include "app/gui/SectionOverlay.h"

#include <algorithm>
#include <cmath>

#include <QGraphicsItemGroup>
#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QPen>
#include <QPixmap>

namespace petiolab::app {

QImage toQImage(const cv::Mat& grey) {
    if (grey.empty()) return {};
    if (grey.type() == CV_16U)
        return QImage(grey.data, grey.cols, grey.rows, static_cast<qsizetype>(grey.step), QImage::Format_Grayscale16).copy();
    cv::Mat g8;
    if (grey.type() == CV_8U) g8 = grey;
    else grey.convertTo(g8, CV_8U);
    return QImage(g8.data, g8.cols, g8.rows, static_cast<qsizetype>(g8.step), QImage::Format_Grayscale8).copy();
}

namespace {

QPainterPath pathOf(const imaging::Polyline& p) {
    QPainterPath path;
    for (std::size_t i = 0; i < p.px.size(); ++i) {
        const QPointF q(p.px[i].x, p.px[i].y);
        if (i == 0) path.moveTo(q);
        else path.lineTo(q);
    }
    if (p.closed) path.closeSubpath();
    return path;
}

// Blue (thin) to red (thick), for the wall-thickness colour map, in kBands
// steps so the dots of one band share one path item.
constexpr int kBands = 24;
QColor bandColour(int band) {
    const double f = (band + 0.5) / kBands;
    return QColor::fromHsvF(static_cast<float>(0.66 * (1.0 - f)), 0.9f, 1.0f);
}

}  // namespace

SectionOverlayData prepareSectionOverlay(const imaging::SectionResult& r, const cv::Mat& grey) {
    SectionOverlayData d;
    d.image = toQImage(grey).convertToFormat(QImage::Format_RGB32);
    const double w = std::max(1.0, r.imageSize.width / 600.0);
    d.penWidth = w;
    for (const auto& c : r.contours) d.contours.emplace_back(pathOf(c), c.isHole);
    if (!r.bundleMask.empty()) {
        QImage tint(r.bundleMask.cols, r.bundleMask.rows, QImage::Format_ARGB32_Premultiplied);
        tint.fill(Qt::transparent);
        const QRgb magenta = qPremultiply(qRgba(255, 0, 200, 110));
        for (int y = 0; y < r.bundleMask.rows; ++y) {
            const auto* row = r.bundleMask.ptr<unsigned char>(y);
            auto* out = reinterpret_cast<QRgb*>(tint.scanLine(y));
            for (int x = 0; x < r.bundleMask.cols; ++x)
                if (row[x]) out[x] = magenta;
        }
        d.bundleTint = std::move(tint);
    }
    d.centroid = QPointF(r.geometry.centroidPx.x, r.geometry.centroidPx.y);
    const double len = 0.35 * std::max(r.imageSize.width, r.imageSize.height);
    // Principal angle is counter-clockwise from +y in the physical frame
    // (y right, z up); on screen z up is -row, hence the minus sign.
    const double a = r.geometry.principalAngle;
    const QPointF d1(std::cos(a), -std::sin(a)), d2(-std::sin(a), -std::cos(a));
    d.axis1 = QLineF(d.centroid - d1 * len, d.centroid + d1 * len);
    d.axis2 = QLineF(d.centroid - d2 * len * 0.6, d.centroid + d2 * len * 0.6);
    d.centreline = pathOf(r.centreline.path);
    if (!r.centreline.samples.empty()) {
        double lo = r.centreline.samples.front().thickness, hi = lo;
        for (const auto& s : r.centreline.samples) {
            lo = std::min(lo, s.thickness);
            hi = std::max(hi, s.thickness);
        }
        std::vector<QPainterPath> bands(kBands);
        for (const auto& s : r.centreline.samples) {
            const double f = hi > lo ? std::clamp((s.thickness - lo) / (hi - lo), 0.0, 1.0) : 0.5;
            const int b = std::min(kBands - 1, static_cast<int>(f * kBands));
            bands[static_cast<std::size_t>(b)].addEllipse(QPointF(s.px.x, s.px.y), 3 * w, 3 * w);
        }
        for (int b = 0; b < kBands; ++b)
            if (!bands[static_cast<std::size_t>(b)].isEmpty())
                d.thickness.emplace_back(bandColour(b), std::move(bands[static_cast<std::size_t>(b)]));
    }
    return d;
}

std::map<OverlayLayer, QGraphicsItemGroup*> addSectionOverlay(QGraphicsScene& scene, const SectionOverlayData& d) {
    // QPixmap::fromImage of an image already in the raster pixmap's format
    // shares its data: no per-pixel work here.
    if (!d.image.isNull()) scene.addPixmap(QPixmap::fromImage(d.image, Qt::NoFormatConversion));
    std::map<OverlayLayer, QGraphicsItemGroup*> layers;
    for (auto l : {OverlayLayer::Outline, OverlayLayer::Bundles, OverlayLayer::Axes, OverlayLayer::Centreline,
                   OverlayLayer::WallThickness})
        layers[l] = scene.createItemGroup({});
    const double w = d.penWidth;
    for (const auto& [path, hole] : d.contours)
        layers[OverlayLayer::Outline]->addToGroup(scene.addPath(path, QPen(hole ? QColor(255, 200, 0) : QColor(0, 230, 0), 2 * w)));
    if (!d.bundleTint.isNull())
        layers[OverlayLayer::Bundles]->addToGroup(scene.addPixmap(QPixmap::fromImage(d.bundleTint, Qt::NoFormatConversion)));
    auto* g = layers[OverlayLayer::Axes];
    g->addToGroup(scene.addLine(d.axis1, QPen(QColor(255, 60, 60), 1.5 * w, Qt::DashLine)));
    g->addToGroup(scene.addLine(d.axis2, QPen(QColor(60, 160, 255), 1.5 * w, Qt::DashLine)));
    g->addToGroup(scene.addEllipse(d.centroid.x() - 5 * w, d.centroid.y() - 5 * w, 10 * w, 10 * w, QPen(Qt::red, 2 * w),
                                   QBrush(Qt::yellow)));
    layers[OverlayLayer::Centreline]->addToGroup(scene.addPath(d.centreline, QPen(QColor(0, 200, 255), 2 * w)));
    for (const auto& [colour, path] : d.thickness)
        layers[OverlayLayer::WallThickness]->addToGroup(scene.addPath(path, QPen(Qt::NoPen), QBrush(colour)));
    for (auto& [layer, group] : layers) group->setZValue(1 + static_cast<int>(layer));
    return layers;
}

}  // namespace petiolab::app
