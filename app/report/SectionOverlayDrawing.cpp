#include "app/report/SectionOverlayDrawing.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <QPainter>
#include <qcustomplot.h>

#include "app/report/FigureLayout.h"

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

QRectF SectionOverlayData::centroidDot() const {
    return QRectF(centroid.x() - 5 * penWidth, centroid.y() - 5 * penWidth, 10 * penWidth, 10 * penWidth);
}

SectionOverlayData prepareSectionOverlay(const imaging::SectionResult& r, const cv::Mat& grey) {
    SectionOverlayData d;
    d.image = toQImage(grey).convertToFormat(QImage::Format_RGB32);
    const double w = std::max(1.0, r.imageSize.width / 600.0);
    d.penWidth = w;
    d.outlinePen = QPen(QColor(0, 230, 0), 2 * w);
    d.holePen = QPen(QColor(255, 200, 0), 2 * w);
    d.axis1Pen = QPen(QColor(255, 60, 60), 1.5 * w, Qt::DashLine);
    d.axis2Pen = QPen(QColor(60, 160, 255), 1.5 * w, Qt::DashLine);
    d.centroidPen = QPen(Qt::red, 2 * w);
    d.centroidBrush = QBrush(Qt::yellow);
    d.centrelinePen = QPen(QColor(0, 200, 255), 2 * w);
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

void paintSectionOverlay(QPainter& painter, const SectionOverlayData& d) {
    // Layer order as on screen (the Images page stacks its groups by layer).
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setBrush(Qt::NoBrush);
    for (const auto& [path, hole] : d.contours) {
        painter.setPen(hole ? d.holePen : d.outlinePen);
        painter.drawPath(path);
    }
    if (!d.bundleTint.isNull()) painter.drawImage(QPointF(0, 0), d.bundleTint);
    painter.setPen(d.axis1Pen);
    painter.drawLine(d.axis1);
    painter.setPen(d.axis2Pen);
    painter.drawLine(d.axis2);
    painter.setPen(d.centroidPen);
    painter.setBrush(d.centroidBrush);
    painter.drawEllipse(d.centroidDot());
    painter.setPen(d.centrelinePen);
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(d.centreline);
    painter.setPen(Qt::NoPen);
    for (const auto& [colour, path] : d.thickness) {
        painter.setBrush(colour);
        painter.drawPath(path);
    }
}

QImage renderSectionOverlay(const cv::Mat& grey, const imaging::SectionResult& r) {
    const SectionOverlayData d = prepareSectionOverlay(r, grey);
    QImage picture = d.image;
    QPainter painter(&picture);
    paintSectionOverlay(painter, d);
    painter.end();
    return picture;
}
void drawSectionOverlayFigure(QCustomPlot& plot, const QImage& overlay, const imaging::SectionResult& r) {
    resetFigureLayout(plot, std::filesystem::path(r.image).filename().string() + ": section analysis overlay");
    const bool mm = r.scaleKnown && r.scale.isKnown();
    const double W = overlay.width() * (mm ? r.scale.dx_m * 1e3 : 1.0), H = overlay.height() * (mm ? r.scale.dy_m * 1e3 : 1.0);
    auto* item = new QCPItemPixmap(&plot);
    item->setPixmap(QPixmap::fromImage(overlay));
    item->setScaled(true, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    item->topLeft->setCoords(0, H);
    item->bottomRight->setCoords(W, 0);
    plot.xAxis->setRange(0, W);
    plot.yAxis->setRange(0, H);
    const QString unit = mm ? "mm" : "px (no scale)";
    plot.xAxis->setLabel("y (" + unit + ")");
    plot.yAxis->setLabel("z (" + unit + ")");
    plot.replot();
}

}  // namespace petiolab::app
