#include "app/gui/ImagesPage.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGraphicsPixmapItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMouseEvent>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>

#include "app/gui/FormUndo.h"
#include "app/gui/JobManager.h"
#include "app/gui/StudyDocument.h"
#include "app/gui/TableFill.h"
#include "app/report/ReportTable.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "imaging/ImageLoader.h"
#include "imaging/SectionAnalyzer.h"

namespace petiolab::app {

namespace {
// The numbers the lab reads, in the order of `petiolab section --json`.
const char* kKeys[] = {"pixel_size_um", "pixel_size_source", "area_mm2", "Iy_mm4", "Iz_mm4", "Iyz_mm4", "I1_mm4",
                       "I2_mm4", "principal_angle_deg", "J_mm4", "r_eq_mm", "perimeter_mm", "bundle_area_ratio",
                       "bundle_count", "centreline_mm", "wall_thickness_mm", "wall_thickness_sd_mm", "K_thin_mm4",
                       "K_saint_venant_mm4", "quality"};

std::string cellOf(const nlohmann::json& j, const char* key) {
    if (!j.contains(key) || j[key].is_null()) return "–";
    if (j[key].is_number()) return formatNumber(j[key].get<double>(), 5);
    if (j[key].is_string()) return j[key].get<std::string>();
    return j[key].dump();
}
}  // namespace

ImagesPage::ImagesPage(StudyDocument& doc, JobManager& jobs, QWidget* parent)
    : QWidget(parent),
      doc_(doc),
      jobs_(jobs),
      list_(new QListWidget),
      scene_(new QGraphicsScene(this)),
      view_(new QGraphicsView),
      method_(new QComboBox),
      bundles_(new QComboBox),
      pixelUm_(new QDoubleSpinBox),
      barUm_(new QDoubleSpinBox),
      drawBar_(new QPushButton(tr("Draw scale line"))),
      table_(new QTableWidget),
      status_(new QLabel),
      debounce_(new QTimer(this)) {
    setObjectName("ImagesPage");
    list_->setObjectName("imageList");
    view_->setObjectName("imageView");
    table_->setObjectName("sectionTable");
    status_->setObjectName("imageStatus");
    status_->setWordWrap(true);
    view_->setScene(scene_);
    view_->setDragMode(QGraphicsView::ScrollHandDrag);
    view_->setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    view_->viewport()->installEventFilter(this);
    method_->addItems({"Otsu", "Triangle"});
    bundles_->addItems({tr("brighter"), tr("darker")});
    pixelUm_->setRange(0, 1000);
    pixelUm_->setDecimals(4);
    pixelUm_->setSpecialValueText(tr("from metadata"));
    pixelUm_->setSuffix(" µm/px");
    barUm_->setRange(1, 100000);
    barUm_->setValue(1000);
    barUm_->setSuffix(" µm");
    drawBar_->setCheckable(true);
    drawBar_->setToolTip(tr("Click the two ends of the scale bar on the image"));

    auto* options = new QFormLayout;
    options->addRow(tr("Threshold"), method_);
    options->addRow(tr("Bundles are"), bundles_);
    options->addRow(tr("Pixel size"), pixelUm_);
    auto* barRow = new QHBoxLayout;
    barRow->addWidget(barUm_);
    barRow->addWidget(drawBar_);
    options->addRow(tr("Scale bar"), barRow);
    const std::pair<OverlayLayer, QString> names[] = {{OverlayLayer::Outline, tr("Section outline")},
                                                       {OverlayLayer::Bundles, tr("Bundles")},
                                                       {OverlayLayer::Axes, tr("Centroid and principal axes")},
                                                       {OverlayLayer::Centreline, tr("Centre-line")},
                                                       {OverlayLayer::WallThickness, tr("Wall thickness (colour)")}};
    for (const auto& [layer, name] : names) {
        auto* box = new QCheckBox(name);
        box->setChecked(true);
        connect(box, &QCheckBox::toggled, this, [this, layer = layer](bool on) { setLayerVisible(layer, on); });
        toggles_[layer] = box;
        options->addRow(box);
    }
    auto* batch = new QPushButton(tr("Analyse all images"));
    auto* copy = new QPushButton(tr("Copy"));
    auto* csv = new QPushButton(tr("Export CSV…"));
    connect(batch, &QPushButton::clicked, this, [this] { analyseAll(); });
    connect(copy, &QPushButton::clicked, this, [this] { copyTable(*table_); });
    connect(csv, &QPushButton::clicked, this, &ImagesPage::exportCsv);

    auto* side = new QWidget;
    auto* sideLayout = new QVBoxLayout(side);
    sideLayout->addWidget(list_, 1);
    sideLayout->addLayout(options);
    sideLayout->addWidget(batch);
    sideLayout->addWidget(status_);
    // The analysis options are parameters: each finished edit is one undo step
    // (undo re-runs the analysis with the restored options).
    new FormUndo(side, doc_.undoStack(), tr("Edit image analysis options"), this);

    auto* bottom = new QWidget;
    auto* bottomLayout = new QVBoxLayout(bottom);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch();
    buttons->addWidget(copy);
    buttons->addWidget(csv);
    bottomLayout->addWidget(table_);
    bottomLayout->addLayout(buttons);

    auto* top = new QSplitter(Qt::Horizontal);
    top->addWidget(side);
    top->addWidget(view_);
    top->setStretchFactor(1, 1);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(top);
    split->addWidget(bottom);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(split);

    // Live, debounced: a burst of option changes starts one analysis.
    debounce_->setSingleShot(true);
    debounce_->setInterval(400);
    connect(debounce_, &QTimer::timeout, this, &ImagesPage::analyseCurrent);
    connect(method_, &QComboBox::currentIndexChanged, this, &ImagesPage::scheduleAnalysis);
    connect(bundles_, &QComboBox::currentIndexChanged, this, &ImagesPage::scheduleAnalysis);
    connect(pixelUm_, &QDoubleSpinBox::valueChanged, this, [this] {
        drawnScale_.reset();
        scheduleAnalysis();
    });
    connect(list_, &QListWidget::currentTextChanged, this, [this](const QString& id) {
        if (!id.isEmpty()) showImage(id.toStdString());
    });
    connect(&doc_, &StudyDocument::studyOpened, this, [this] {
        list_->clear();
        batch_.clear();
        result_.reset();
        scene_->clear();
        layers_.clear();
        for (const auto& im : doc_.study().images) list_->addItem(QString::fromStdString(im.id));
        status_->setText(doc_.study().images.empty() ? tr("This study has no SEM images.") : QString());
        fillResults();
        // The first image with its overlay, as soon as the study is open: the
        // outline and bundles are not stored in the study, so the image is
        // analysed again (in the background) with the page's options.
        if (list_->count() > 0) list_->setCurrentRow(0);
    });
    // The section results of the study's own analysis (the one `study analyse`
    // runs, started when the study opens) are listed without pressing anything;
    // an image analysed on this page keeps the page's result.
    connect(&doc_, &StudyDocument::analysisChanged, this, [this] {
        const auto analysis = doc_.analysis();
        if (!analysis || !analysis->sections.is_object()) return;
        bool added = false;
        for (const auto& [key, rec] : analysis->sections.items()) {
            if (!rec.is_object() || !rec.contains("image_id") || !rec["image_id"].is_string()) continue;
            const std::string id = rec["image_id"].get<std::string>();
            if (batch_.count(id)) continue;
            batch_[id] = rec;
            added = true;
        }
        if (added) fillResults();
    });
}

imaging::SectionAnalyzerOptions ImagesPage::options() const {
    imaging::SectionAnalyzerOptions o;
    o.thresholdMethod = method_->currentIndex() == 1 ? imaging::ThresholdMethod::Triangle : imaging::ThresholdMethod::Otsu;
    o.bundles = bundles_->currentIndex() == 1 ? imaging::BundlePolarity::Darker : imaging::BundlePolarity::Brighter;
    return o;
}

void ImagesPage::setLayerVisible(OverlayLayer layer, bool visible) {
    if (const auto it = layers_.find(layer); it != layers_.end()) it->second->setVisible(visible);
    if (toggles_.count(layer) && toggles_[layer]->isChecked() != visible) toggles_[layer]->setChecked(visible);
}

void ImagesPage::showImage(const std::string& imageId) {
    current_ = imageId;
    const auto found = list_->findItems(QString::fromStdString(imageId), Qt::MatchExactly);
    if (!found.isEmpty() && list_->currentItem() != found.front()) {
        list_->blockSignals(true);
        list_->setCurrentItem(found.front());
        list_->blockSignals(false);
    }
    analyseCurrent();
}

void ImagesPage::scheduleAnalysis() {
    if (!current_.empty()) debounce_->start();
}

void ImagesPage::analyseCurrent() {
    const ImageRecord* rec = nullptr;
    for (const auto& im : doc_.study().images)
        if (im.id == current_) rec = &im;
    if (rec == nullptr) return;
    const std::filesystem::path path = doc_.folder() / rec->file;
    std::optional<imaging::PixelScale> scale;
    if (drawnScale_) scale = drawnScale_;
    else if (pixelUm_->value() > 0) scale = imaging::PixelScale::fromMicrometres(pixelUm_->value());
    else if (rec->pixelSize_m) scale = imaging::PixelScale::fromMicrometres(*rec->pixelSize_m * 1e6);
    const imaging::SectionAnalyzer analyzer(options());
    auto result = std::make_shared<imaging::SectionResult>();
    auto shown = std::make_shared<ShownResult>();
    if (job_ != 0) jobs_.cancel(job_);
    status_->setText(tr("analysing %1…").arg(QString::fromStdString(current_)));
    job_ = jobs_.start(
        tr("Section %1").arg(QString::fromStdString(current_)),
        [analyzer, path, scale, result, shown](Feedback& fb) {
            const cv::Mat grey = imaging::loadImage(path).grey;
            *result = analyzer.analyzeFile(path, scale, fb);
            prepareShown(*result, grey, *shown);
        },
        [this, result, shown] { showResult(result, shown); },
        [this](const QString& e) { status_->setText(tr("analysis failed: %1").arg(e)); });
}

int ImagesPage::analyseImage(const cv::Mat& grey, const imaging::PixelScale& scale, const std::string& label) {
    const imaging::SectionAnalyzer analyzer(options());
    auto result = std::make_shared<imaging::SectionResult>();
    auto shown = std::make_shared<ShownResult>();
    const cv::Mat image = grey.clone();  // the worker owns its copy
    current_ = label;
    job_ = jobs_.start(
        tr("Section %1").arg(QString::fromStdString(label)),
        [analyzer, image, scale, result, label, shown](Feedback& fb) {
            *result = analyzer.analyze(image, scale, fb, label);
            prepareShown(*result, image, *shown);
        },
        [this, result, shown] { showResult(result, shown); },
        [this](const QString& e) { status_->setText(tr("analysis failed: %1").arg(e)); });
    return job_;
}

int ImagesPage::analyseAll() {
    struct Item {
        std::string id;
        std::filesystem::path path;
        std::optional<imaging::PixelScale> scale;
    };
    std::vector<Item> items;
    for (const auto& im : doc_.study().images)
        items.push_back({im.id, doc_.folder() / im.file,
                         im.pixelSize_m ? std::optional(imaging::PixelScale::fromMicrometres(*im.pixelSize_m * 1e6))
                                        : std::nullopt});
    const imaging::SectionAnalyzer analyzer(options());
    auto out = std::make_shared<std::map<std::string, nlohmann::json>>();
    return jobs_.start(
        tr("Analyse %n image(s)", nullptr, static_cast<int>(items.size())),
        [items, analyzer, out](Feedback& fb) {
            for (std::size_t i = 0; i < items.size(); ++i) {
                SubFeedback sub(fb, static_cast<double>(i) / items.size(), static_cast<double>(i + 1) / items.size());
                try {
                    nlohmann::json j = analyzer.analyzeFile(items[i].path, items[i].scale, sub);
                    (*out)[items[i].id] = j;
                } catch (const CancelledError&) {
                    throw;
                } catch (const std::exception& e) {
                    // A broken file is reported and the batch goes on.
                    (*out)[items[i].id] = nlohmann::json{{"error", e.what()}};
                    fb.warning(items[i].id + ": " + e.what());
                }
            }
        },
        [this, out] {
            batch_ = *out;
            fillResults();
        });
}

void ImagesPage::prepareShown(const imaging::SectionResult& r, const cv::Mat& grey, ShownResult& out) {
    out.overlay = prepareSectionOverlay(r, grey);
    out.json = r;
}

void ImagesPage::showResult(std::shared_ptr<imaging::SectionResult> r, std::shared_ptr<ShownResult> shown) {
    // Only item and pixmap assignment here: the worker prepared the images,
    // paths and JSON (prepareShown), so the event loop keeps turning.
    result_ = std::move(r);
    scene_->clear();
    layers_.clear();
    layers_ = addSectionOverlay(*scene_, shown->overlay);
    for (const auto& [layer, box] : toggles_) setLayerVisible(layer, box->isChecked());
    view_->fitInView(scene_->itemsBoundingRect(), Qt::KeepAspectRatio);
    batch_[current_] = std::move(shown->json);
    QString text = tr("%1: quality %2, scale from %3").arg(QString::fromStdString(current_),
                                                           QString::fromStdString(result_->quality),
                                                           QString::fromStdString(result_->scale.source));
    for (const auto& w : result_->warnings) text += "\n" + QString::fromStdString(w);
    status_->setText(text);
    fillResults();
    emit resultChanged();
}

void ImagesPage::fillResults() {
    ReportTable t;
    t.headers = {"image"};
    for (const char* k : kKeys) t.headers.push_back(k);
    for (const auto& [id, j] : batch_) {
        std::vector<std::string> row{id};
        if (j.contains("error")) {
            row.push_back("error: " + j["error"].get<std::string>());
        } else {
            for (const char* k : kKeys) row.push_back(cellOf(j, k));
        }
        t.rows.push_back(std::move(row));
    }
    fillTable(*table_, t);
}

void ImagesPage::exportCsv() {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export section results"), QString(), tr("CSV (*.csv)"));
    if (f.isEmpty()) return;
    std::string csv;
    // Appended piecewise: `"," + std::string` trips a GCC 12 -Wstringop-overflow false positive.
    for (int c = 0; c < table_->columnCount(); ++c) {
        if (c) csv += ',';
        csv += table_->horizontalHeaderItem(c)->text().toStdString();
    }
    csv += "\n";
    for (int r = 0; r < table_->rowCount(); ++r) {
        for (int c = 0; c < table_->columnCount(); ++c) {
            if (c) csv += ',';
            if (table_->item(r, c)) csv += table_->item(r, c)->text().toStdString();
        }
        csv += "\n";
    }
    writeFileAtomically(f.toStdString(), csv);
}

bool ImagesPage::eventFilter(QObject* watched, QEvent* event) {
    if (watched == view_->viewport()) {
        if (event->type() == QEvent::Wheel) {
            const auto* w = static_cast<QWheelEvent*>(event);
            const double f = w->angleDelta().y() > 0 ? 1.25 : 0.8;
            view_->scale(f, f);
            return true;
        }
        if (event->type() == QEvent::MouseButtonPress && drawBar_->isChecked()) {
            const auto* m = static_cast<QMouseEvent*>(event);
            const QPointF p = view_->mapToScene(m->position().toPoint());
            if (!barStart_) {
                barStart_ = p;
                status_->setText(tr("now click the other end of the scale bar"));
            } else {
                try {
                    drawnScale_ = imaging::PixelScale::fromScaleBar({barStart_->x(), barStart_->y()}, {p.x(), p.y()},
                                                                    barUm_->value() * 1e-6);
                    status_->setText(tr("scale from the drawn bar: %1 µm/px").arg(drawnScale_->dx_m * 1e6));
                    analyseCurrent();
                } catch (const std::exception& e) {
                    status_->setText(QString::fromStdString(e.what()));
                }
                barStart_.reset();
                drawBar_->setChecked(false);
            }
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace petiolab::app
