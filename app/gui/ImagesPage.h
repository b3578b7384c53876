#pragma once
// The Images page: the SEM image (zoom with the wheel, pan by dragging) with
// toggleable overlays, the analysis options beside it (changes re-run the
// analysis after a short pause, on a worker thread), the scale from metadata,
// typed, or drawn as a line over the scale bar, a batch run over all images
// of the study with progress, and the results table (copy, export CSV).
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <QWidget>

#include "app/gui/SectionOverlay.h"
#include "imaging/SectionOptions.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGraphicsScene;
class QGraphicsView;
class QLabel;
class QListWidget;
class QTableWidget;
class QTimer;
class QPushButton;

namespace petiolab::app {

class JobManager;
class StudyDocument;

class ImagesPage : public QWidget {
    Q_OBJECT
public:
    ImagesPage(StudyDocument& doc, JobManager& jobs, QWidget* parent = nullptr);

    void showImage(const std::string& imageId);
    // Analyses an image already in memory (e.g. one just acquired); the
    // result replaces the view's. Returns the job id.
    int analyseImage(const cv::Mat& grey, const imaging::PixelScale& scale, const std::string& label);
    int analyseAll();  // batch over the study's images; returns the job id

    const imaging::SectionResult* result() const { return result_.get(); }
    QTableWidget* resultsTable() const { return table_; }
    QGraphicsView* view() const { return view_; }
    QComboBox* thresholdCombo() const { return method_; }
    void setLayerVisible(OverlayLayer layer, bool visible);
    imaging::SectionAnalyzerOptions options() const;

signals:
    void resultChanged();

private:
    void scheduleAnalysis();
    void analyseCurrent();
    // What the worker prepares for display besides the result itself.
    struct ShownResult {
        SectionOverlayData overlay;
        nlohmann::json json;
    };
    static void prepareShown(const imaging::SectionResult& r, const cv::Mat& grey, ShownResult& out);
    void showResult(std::shared_ptr<imaging::SectionResult> r, std::shared_ptr<ShownResult> shown);
    void fillResults();
    void exportCsv();
    bool eventFilter(QObject* watched, QEvent* event) override;

    StudyDocument& doc_;
    JobManager& jobs_;
    std::string current_;
    std::shared_ptr<imaging::SectionResult> result_;
    std::map<std::string, nlohmann::json> batch_;  // image id -> section JSON
    QListWidget* list_;
    QGraphicsScene* scene_;
    QGraphicsView* view_;
    QComboBox* method_;
    QComboBox* bundles_;
    QDoubleSpinBox* pixelUm_;
    QDoubleSpinBox* barUm_;
    QPushButton* drawBar_;
    std::map<OverlayLayer, QCheckBox*> toggles_;
    std::map<OverlayLayer, QGraphicsItemGroup*> layers_;
    QTableWidget* table_;
    QLabel* status_;
    QTimer* debounce_;
    std::optional<imaging::PixelScale> drawnScale_;
    std::optional<QPointF> barStart_;
    int job_ = 0;
};

}  // namespace petiolab::app
