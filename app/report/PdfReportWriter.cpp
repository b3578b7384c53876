#include "app/report/PdfReportWriter.h"

#include <algorithm>

#include <QBuffer>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

#include "app/report/FigureImage.h"
#include "core/Error.h"

namespace petiolab::app {

namespace {

// Lays blocks out top to bottom, figures side by side when two fit, and
// starts a new page when the next block does not fit.
class PdfLayout {
public:
    PdfLayout(QPdfWriter& writer, QPainter& painter) : writer_(writer), painter_(painter) {
        // Device units (writer resolution); fonts given in points are
        // resolved by the writer itself. pt() turns layout spacing in points
        // into device units.
        page_ = painter_.viewport();
        scale_ = writer_.resolution() / 72.0;
        width_ = page_.width();
        height_ = page_.height();
    }

    void heading(const std::string& text, int level) {
        flushRow();
        QFont f("sans", level <= 1 ? 15 : 12, QFont::Bold);
        text_(text, f, pt(level <= 1 ? 10 : 6));
    }
    void paragraph(const std::string& text) {
        flushRow();
        text_(text, QFont("sans", 9), pt(6));
    }
    void table(const ReportTable& t) {
        flushRow();
        if (!t.title.empty()) text_(t.title, QFont("sans", 10, QFont::Bold), pt(3));
        const QFont font("sans", 6);
        painter_.setFont(font);
        const QFontMetricsF fm(font, &writer_);
        const std::size_t cols = t.headers.size();
        if (cols == 0) return;
        // Column widths proportional to their longest cell, scaled to the page.
        std::vector<double> w(cols, 0.0);
        auto measure = [&](const std::vector<std::string>& r) {
            for (std::size_t c = 0; c < cols && c < r.size(); ++c)
                w[c] = std::max(w[c], fm.horizontalAdvance(QString::fromStdString(r[c])) + pt(6));
        };
        measure(t.headers);
        for (const auto& r : t.rows) measure(r);
        double total = 0;
        for (double v : w) total += v;
        const double k = std::min(1.0, width_ / total);
        for (double& v : w) v *= k;
        const double rowH = fm.height() + pt(3);
        auto row = [&](const std::vector<std::string>& r, bool header) {
            if (y_ + rowH > height_) newPage();
            double x = 0;
            if (header) painter_.fillRect(QRectF(0, y_, total * k, rowH), QColor(230, 230, 230));
            for (std::size_t c = 0; c < cols; ++c) {
                const QRectF cell(x, y_, w[c], rowH);
                painter_.setPen(QColor(180, 180, 180));
                painter_.drawRect(cell);
                painter_.setPen(Qt::black);
                painter_.drawText(cell.adjusted(pt(3), 0, -pt(1), 0), Qt::AlignVCenter | Qt::AlignLeft,
                                  c < r.size() ? QString::fromStdString(r[c]) : QString());
                x += w[c];
            }
            y_ += rowH;
        };
        row(t.headers, true);
        for (const auto& r : t.rows) row(r, false);
        y_ += pt(10);
    }
    void figure(const ReportBlock& b) {
        // Two figures per row: each gets half the text width.
        const double w = width_ / 2.0 - pt(6);
        const double h = w * b.heightPx / b.widthPx;
        // Captions wrap within the figure's width (a long one was cut at both ends).
        painter_.setFont(QFont("sans", 7));
        const int capFlags = Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap;
        const QString caption = QString::fromStdString(b.text);
        const double capH = painter_.boundingRect(QRectF(0, 0, w, height_), capFlags, caption).height() + pt(3);
        if (rowX_ + w > width_ + pt(1)) flushRow();
        if (y_ + h + capH > height_) {
            flushRow();
            newPage();
        }
        const QImage img = renderFigure(b, 2.5);
        painter_.drawImage(QRectF(rowX_, y_, w, h), img);
        painter_.setFont(QFont("sans", 7));
        painter_.setPen(QColor(80, 80, 80));
        painter_.drawText(QRectF(rowX_, y_ + h, w, capH), capFlags, caption);
        painter_.setPen(Qt::black);
        rowX_ += w + pt(12);
        rowH_ = std::max(rowH_, h + capH + pt(6));
    }
    void flushRow() {
        if (rowX_ > 0) y_ += rowH_;
        rowX_ = 0;
        rowH_ = 0;
    }

private:
    double pt(double points) const { return points * scale_; }
    void text_(const std::string& s, const QFont& f, double after) {
        painter_.setFont(f);
        const QRectF bound = painter_.boundingRect(QRectF(0, 0, width_, height_), Qt::TextWordWrap,
                                                   QString::fromStdString(s));
        if (y_ + bound.height() > height_) newPage();
        painter_.drawText(QRectF(0, y_, width_, bound.height()), Qt::TextWordWrap, QString::fromStdString(s));
        y_ += bound.height() + after;
    }
    void newPage() {
        if (!writer_.newPage()) throw Error("could not start a new PDF page");
        y_ = 0;
    }

    QPdfWriter& writer_;
    QPainter& painter_;
    QRect page_;
    double scale_ = 1, width_ = 0, height_ = 0, y_ = 0, rowX_ = 0, rowH_ = 0;
};

}  // namespace

QByteArray renderPdfReport(const ReportDocument& doc, Feedback& feedback) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setTitle(QString::fromStdString(doc.title));
        writer.setCreator("PetioLab");
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(15, 15, 15, 15),
                                         QPageLayout::Millimeter));
        writer.setResolution(300);
        QPainter painter(&writer);
        if (!painter.isActive()) throw Error("could not start the PDF writer");
        PdfLayout layout(writer, painter);
        layout.heading(doc.title, 1);
        const double n = static_cast<double>(doc.blocks.size());
        for (std::size_t i = 0; i < doc.blocks.size(); ++i) {
            feedback.throwIfCancelled();
            feedback.setProgress(static_cast<double>(i) / n);
            const ReportBlock& b = doc.blocks[i];
            switch (b.kind) {
                case ReportBlock::Kind::Heading: layout.heading(b.text, b.level); break;
                case ReportBlock::Kind::Paragraph: layout.paragraph(b.text); break;
                case ReportBlock::Kind::Table: layout.table(b.table); break;
                case ReportBlock::Kind::Figure: layout.figure(b); break;
            }
        }
        layout.flushRow();
        painter.end();
    }
    feedback.setProgress(1.0);
    return bytes;
}

}  // namespace petiolab::app
