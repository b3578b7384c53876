#include "app/report/SectionOverlayDrawing.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <QPainter>
#include <qcustomplot.h>

#include "app/report/FigureLayout.h"

namespace petiolab::app {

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

// Blue (thin) to red (thick), for the wall-thickness colour map.
QColor thicknessColour(double t, double lo, double hi) {
    const double f = hi > lo ? std::clamp((t - lo) / (hi - lo), 0.0, 1.0) : 0.5;
    return QColor::fromHsvF(static_cast<float>(0.66 * (1.0 - f)), 0.9f, 1.0f);
}

}  // namespace

QImage greyToQImage(const cv::Mat& grey) {
    if (grey.empty()) return {};
    if (grey.type() == CV_16U)
        return QImage(grey.data, grey.cols, grey.rows, static_cast<qsizetype>(grey.step), QImage::Format_Grayscale16).copy();
    cv::Mat g8;
    if (grey.type() == CV_8U) g8 = grey;
    else grey.convertTo(g8, CV_8U);
    return QImage(g8.data, g8.cols, g8.rows, static_cast<qsizetype>(g8.step), QImage::Format_Grayscale8).copy();
}

std::vector<OverlayShape> sectionOverlayShapes(const imaging::SectionResult& r) {
    std::vector<OverlayShape> shapes;
    const double w = std::max(1.0, r.imageSize.width / 600.0);  // pen widths readable at fit-to-view

    for (const auto& c : r.contours)
        shapes.push_back({OverlayLayer::Outline, pathOf(c), QPen(c.isHole ? QColor(255, 200, 0) : QColor(0, 230, 0), 2 * w),
                          QBrush(Qt::NoBrush), {}});
    if (!r.bundleMask.empty()) {
        QImage tint(r.bundleMask.cols, r.bundleMask.rows, QImage::Format_ARGB32);
        tint.fill(Qt::transparent);
        for (int y = 0; y < r.bundleMask.rows; ++y) {
            const auto* row = r.bundleMask.ptr<unsigned char>(y);
            auto* out = reinterpret_cast<QRgb*>(tint.scanLine(y));
            for (int x = 0; x < r.bundleMask.cols; ++x)
                if (row[x]) out[x] = qRgba(255, 0, 200, 110);
        }
        shapes.push_back({OverlayLayer::Bundles, {}, QPen(Qt::NoPen), QBrush(Qt::NoBrush), tint});
    }
    {
        const QPointF c(r.geometry.centroidPx.x, r.geometry.centroidPx.y);
        const double len = 0.35 * std::max(r.imageSize.width, r.imageSize.height);
        // Principal angle is counter-clockwise from +y in the physical frame
        // (y right, z up); on screen z up is -row, hence the minus sign.
        const double a = r.geometry.principalAngle;
        const QPointF d1(std::cos(a), -std::sin(a)), d2(-std::sin(a), -std::cos(a));
        QPainterPath major, minor, dot;
        major.moveTo(c - d1 * len);
        major.lineTo(c + d1 * len);
        minor.moveTo(c - d2 * len * 0.6);
        minor.lineTo(c + d2 * len * 0.6);
        dot.addEllipse(c, 5 * w, 5 * w);
        shapes.push_back({OverlayLayer::Axes, major, QPen(QColor(255, 60, 60), 1.5 * w, Qt::DashLine), QBrush(Qt::NoBrush), {}});
        shapes.push_back({OverlayLayer::Axes, minor, QPen(QColor(60, 160, 255), 1.5 * w, Qt::DashLine), QBrush(Qt::NoBrush), {}});
        shapes.push_back({OverlayLayer::Axes, dot, QPen(Qt::red, 2 * w), QBrush(Qt::yellow), {}});
    }
    shapes.push_back({OverlayLayer::Centreline, pathOf(r.centreline.path), QPen(QColor(0, 200, 255), 2 * w),
                      QBrush(Qt::NoBrush), {}});
    if (!r.centreline.samples.empty()) {
        double lo = r.centreline.samples.front().thickness, hi = lo;
        for (const auto& s : r.centreline.samples) {
            lo = std::min(lo, s.thickness);
            hi = std::max(hi, s.thickness);
        }
        for (const auto& s : r.centreline.samples) {
            QPainterPath dot;
            dot.addEllipse(QPointF(s.px.x, s.px.y), 3 * w, 3 * w);
            shapes.push_back({OverlayLayer::WallThickness, dot, QPen(Qt::NoPen), QBrush(thicknessColour(s.thickness, lo, hi)), {}});
        }
    }
    return shapes;
}

void paintSectionOverlay(QPainter& painter, const std::vector<OverlayShape>& shapes) {
    painter.setRenderHint(QPainter::Antialiasing);
    // Layer order as on screen (the Images page stacks groups by layer).
    for (auto layer : {OverlayLayer::Outline, OverlayLayer::Bundles, OverlayLayer::Axes, OverlayLayer::Centreline,
                       OverlayLayer::WallThickness})
        for (const auto& s : shapes) {
            if (s.layer != layer) continue;
            if (!s.tint.isNull()) {
                painter.drawImage(QPointF(0, 0), s.tint);
                continue;
            }
            painter.setPen(s.pen);
            painter.setBrush(s.brush);
            painter.drawPath(s.path);
        }
}

QImage renderSectionOverlay(const cv::Mat& grey, const imaging::SectionResult& r) {
    QImage picture = greyToQImage(grey).convertToFormat(QImage::Format_RGB32);
    QPainter painter(&picture);
    paintSectionOverlay(painter, sectionOverlayShapes(r));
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
