#include "app/gui/SimulationPage.h"

#include "app/gui/FormUndo.h"
#include "app/gui/UndoCommands.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QTemporaryDir>
#include <QThread>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include "app/gui/JobManager.h"
#include "app/gui/SimLiveCapture.h"
#include "app/gui/SimVtkRecorder.h"
#include "app/gui/SpecimenView.h"
#include "app/gui/StudyDocument.h"
#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"
#include "core/TestKindTraits.h"
#include "core/Units.h"
#include "fitting/curves/CurveSimilarity.h"
#include "imaging/SectionResult.h"
#include "sim/ModelParameters.h"
#include "sim/VirtualTest.h"
#include "app/workflow/simulation/LabSimulationRequest.h"

namespace petiolab::app {

namespace {

QDoubleSpinBox* spin(double lo, double hi, int decimals, const QString& suffix) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setSuffix(suffix);
    s->setKeyboardTracking(false);
    return s;
}

// The five bond factors of the study's Table 3 as the page shows them:
// parameter name, display unit factor (value_SI = shown × factor).
struct Factor {
    const char* key;
    double factor;
};
constexpr Factor kFactors[] = {{"bond_normal_stiffness_N_per_m3", 1e9},
                               {"bond_shear_stiffness_N_per_m3", 1e9},
                               {"bond_normal_strength_Pa", 1e6},
                               {"bond_shear_strength_Pa", 1e6},
                               {"bond_disk_scale", 1.0}};
constexpr const char* kPresetNames[] = {"study-calibrated", "study-screening-low", "study-screening-high",
                                        "breakable-demo"};

// Copies a file the run left in the page's temporary folder to where the user
// wants it: the bytes as written, replaced atomically (DESIGN.md section 3).
void copyAtomically(const std::filesystem::path& from, const std::filesystem::path& to) {
    if (!std::filesystem::exists(from)) throw Error("the run did not write this file", from.string());
    writeFileAtomically(to, readFile(from));
}

double peakOf(const Curve& c) {
    double p = 0.0;
    for (double v : c.y) p = std::max(p, std::abs(v));
    return p;
}

// "Deflection (mm)": an axis of a test (core/TestKindTraits) for the plot.
QString axisLabel(const Axis& a) {
    QString q = QString::fromStdString(a.quantity);
    if (!q.isEmpty()) q[0] = q[0].toUpper();
    return QString("%1 (%2)").arg(q, QString::fromStdString(a.labUnit));
}

}  // namespace

SimulationPage::SimulationPage(StudyDocument& doc, JobManager& jobs, QWidget* parent)
    : QWidget(parent),
      doc_(doc),
      jobs_(jobs),
      preset_(new QComboBox),
      sn_(spin(0.001, 1000, 3, " ×10⁹ N/m³")),
      st_(spin(0.001, 1000, 3, " ×10⁹ N/m³")),
      sigma_(spin(0.001, 1e7, 3, " MPa")),
      tau_(spin(0.001, 1e7, 3, " MPa")),
      scale_(spin(0.1, 3, 3, "")),
      test_(new QComboBox),
      speed_(spin(0.001, 100000, 3, "")),
      direction_(new QComboBox),
      span_(spin(1, 1000, 2, " mm")),
      grip_(spin(0, 500, 2, " mm")),
      end_(spin(0, 3600, 3, "")),
      ramp_(spin(-0.01, 0.95, 2, "")),
      length_(spin(0, 1000, 2, " mm")),
      specimen_(new QComboBox),
      radius_(spin(0.1, 20, 3, " mm")),
      quality_(new QComboBox),
      seed_(new QSpinBox),
      threads_(new QSpinBox),
      run_(new QPushButton(tr("Run"))),
      cancel_(new QPushButton(tr("Cancel"))),
      exportCsv_(new QPushButton(tr("Export curve CSV…"))),
      exportJson_(new QPushButton(tr("Export summary JSON…"))),
      exportVtk_(new QPushButton(tr("Export VTK series…"))),
      measured_(new QComboBox),
      similarity_(new QLabel),
      status_(new QLabel),
      plot_(new QCustomPlot),
      view_(new SpecimenView) {
    setObjectName("SimulationPage");
    status_->setObjectName("simulationStatus");
    similarity_->setObjectName("simulationSimilarity");
    plot_->setObjectName("simulationCurve");
    run_->setObjectName("simulationRun");
    cancel_->setObjectName("simulationCancel");
    status_->setWordWrap(true);
    similarity_->setWordWrap(true);

    // Presets: the shipped parameter files, so the page and `petiolab simulate
    // --preset NAME` start from the same numbers. Without the folder, the
    // solver's own defaults (the study's calibrated values) stand in.
    for (const char* name : kPresetNames) {
        try {
            presets_.push_back(sim::loadPreset(name));
        } catch (const Error&) {
        }
    }
    if (presets_.empty()) presets_.push_back(sim::ModelParameters{}.toParameterSet("built-in defaults"));
    for (const auto& p : presets_) preset_->addItem(QString::fromStdString(p.name));
    // Every registered test; the item data is its name (parseTestKind).
    for (const TestKind k : allTestKinds())
        test_->addItem(QString::fromUtf8(traitsOf(k).title), QString::fromUtf8(traitsOf(k).name));
    test_->setCurrentIndex(test_->findData(QString::fromUtf8(traitsOf(TestKind::Bending).name)));
    direction_->addItems({tr("left-handed"), tr("right-handed")});
    specimen_->addItem(tr("circle of the radius below"));
    quality_->addItems({"coarse", "default", "fine"});
    quality_->setCurrentIndex(1);
    seed_->setRange(0, 1 << 30);
    seed_->setValue(1);
    threads_->setRange(1, std::max(1, QThread::idealThreadCount()));
    threads_->setValue(1);
    end_->setSpecialValueText(tr("protocol default"));
    // `petiolab simulate --ramp`: the minimum stands for its default.
    ramp_->setSingleStep(0.05);
    ramp_->setValue(ramp_->minimum());
    ramp_->setSpecialValueText(tr("one natural period"));
    ramp_->setToolTip(tr("Fraction of the loading over which the clamp or indenter speeds up from rest (0 = jump start)"));
    // The defaults of `petiolab simulate`, from the one place they are written.
    // 0 stands for the test's own specimen, as `petiolab simulate` without --length-mm.
    length_->setSpecialValueText(tr("the test's own (70 mm; compression two diameters)"));
    length_->setValue(0.0);
    span_->setValue(LabSimulationRequest{}.span_mm);
    grip_->setSpecialValueText(tr("a seventh of the length, at most 10 mm"));
    grip_->setToolTip(tr("Length held in each grip (tension, torsion): the free length is the rest"));
    radius_->setValue(LabSimulationRequest::kDefaultRadius_mm);

    auto* form = new QFormLayout;
    form->addRow(tr("Parameter preset"), preset_);
    form->addRow(tr("Normal stiffness per area S_n"), sn_);
    form->addRow(tr("Shear stiffness per area S_t"), st_);
    form->addRow(tr("Normal strength σ_max"), sigma_);
    form->addRow(tr("Shear strength τ_max"), tau_);
    form->addRow(tr("Bonded disk scale R_B / r"), scale_);
    form->addRow(tr("Specimen"), specimen_);
    form->addRow(tr("Radius"), radius_);
    form->addRow(tr("Length"), length_);
    form->addRow(tr("Test"), test_);
    form->addRow(tr("Speed"), speed_);
    form->addRow(tr("Direction (torsion)"), direction_);
    form->addRow(tr("Span (bending)"), span_);
    form->addRow(tr("Grips (tension, torsion)"), grip_);
    form->addRow(tr("End"), end_);
    form->addRow(tr("Start-up ramp"), ramp_);
    form->addRow(tr("Resolution"), quality_);
    form->addRow(tr("Seed"), seed_);
    form->addRow(tr("Threads"), threads_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    // The form scrolls; Run, Cancel and the status stay in sight below it.
    auto* formWidget = new QWidget;
    formWidget->setLayout(form);
    auto* scroll = new QScrollArea;
    scroll->setWidget(formWidget);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(formWidget->sizeHint().width() + 24);
    auto* side = new QWidget;
    auto* sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(0, 0, 0, 0);
    sideLayout->addWidget(scroll, 1);
    sideLayout->addLayout(buttons);
    sideLayout->addWidget(status_);

    simGraph_ = plot_->addGraph();
    simGraph_->setPen(QPen(QColor(0, 90, 200), 2));
    simGraph_->setName(tr("simulated"));
    measGraph_ = plot_->addGraph();
    measGraph_->setPen(QPen(QColor(230, 120, 0), 1.5));
    measGraph_->setName(tr("measured"));
    plot_->legend->setVisible(true);
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    plot_->setMinimumHeight(220);
    view_->setMinimumHeight(200);

    auto* overlay = new QHBoxLayout;
    overlay->addWidget(new QLabel(tr("Measured test")));
    overlay->addWidget(measured_, 1);
    auto* exports = new QHBoxLayout;
    exports->addStretch();
    exports->addWidget(exportCsv_);
    exports->addWidget(exportJson_);
    exports->addWidget(exportVtk_);
    auto* right = new QWidget;
    auto* rightLayout = new QVBoxLayout(right);
    auto* plots = new QSplitter(Qt::Vertical);
    plots->addWidget(plot_);
    plots->addWidget(view_);
    rightLayout->addWidget(plots, 1);
    rightLayout->addLayout(overlay);
    rightLayout->addWidget(similarity_);
    rightLayout->addLayout(exports);
    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(side);
    split->addWidget(right);
    split->setStretchFactor(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(split);

    // Every parameter edit is undoable (one step per finished edit); the
    // measured-curve choice is a view setting and lies outside the form.
    formUndo_ = new FormUndo(formWidget, doc_.undoStack(), tr("Edit simulation parameters"), this);

    connect(preset_, &QComboBox::currentIndexChanged, this, &SimulationPage::applyPreset);
    connect(test_, &QComboBox::currentIndexChanged, this, &SimulationPage::testKindChanged);
    connect(run_, &QPushButton::clicked, this, [this] { run(); });
    connect(cancel_, &QPushButton::clicked, this, &SimulationPage::cancel);
    connect(exportCsv_, &QPushButton::clicked, this, [this] { exportDialog(0); });
    connect(exportJson_, &QPushButton::clicked, this, [this] { exportDialog(1); });
    connect(exportVtk_, &QPushButton::clicked, this, [this] { exportDialog(2); });
    connect(measured_, &QComboBox::currentIndexChanged, this, &SimulationPage::drawMeasured);
    connect(&jobs_, &JobManager::jobFinished, this, &SimulationPage::jobEnded);
    connect(&doc_, &StudyDocument::studyOpened, this, &SimulationPage::refillMeasured);
    connect(&doc_, &StudyDocument::studyChanged, this, &SimulationPage::refillMeasured);

    applyPreset(0);
    testKindChanged(0);
    setButtons();
    status_->setText(tr("Set the specimen and the test, then Run. The curve and the specimen view update while "
                        "the solver runs; progress and Cancel are also in the job dock."));
}

SimulationPage::~SimulationPage() {
    // A run still going must not post into a page that is gone: stop it first.
    if (job_ != 0) {
        jobs_.cancel(job_);
        jobs_.waitForAll(30000);
    }
}

void SimulationPage::applyPreset(int index) {
    const ParameterSet& p = presets_[static_cast<std::size_t>(std::clamp(index, 0, static_cast<int>(presets_.size()) - 1))];
    QDoubleSpinBox* boxes[] = {sn_, st_, sigma_, tau_, scale_};
    for (int i = 0; i < 5; ++i) boxes[i]->setValue(p.get(kFactors[i].key, 0.0) / kFactors[i].factor);
}

void SimulationPage::testKindChanged(int) {
    // The study's speeds (DESIGN.md section 1) in the lab's units.
    const TestKindTraits& k = traitsOf(kind());
    const LabQuantity& speed = k.studySpeed;
    const LabQuantity& end = k.studyEnd;
    speed_->setSuffix(QString(" ") + QString::fromUtf8(speed.unit));
    speed_->setValue(speed.value);
    end_->setSuffix(QString(" ") + QString::fromUtf8(end.unit));
    end_->setToolTip(tr("Stop after this displacement or angle; 0 = %1 %2").arg(end.value).arg(QString::fromUtf8(end.unit)));
    direction_->setEnabled(k.angular);
    span_->setEnabled(k.spanned);
    grip_->setEnabled(k.gripped);
    plot_->xAxis->setLabel(axisLabel(k.x));
    plot_->yAxis->setLabel(axisLabel(k.y));
    refillMeasured();
}

TestKind SimulationPage::kind() const {
    const QString name = test_->currentData().toString();
    return name.isEmpty() ? TestKind::Bending : parseTestKind(name.toStdString());
}

LabSimulationRequest SimulationPage::request() const {
    LabSimulationRequest q;
    const int pi = std::clamp(preset_->currentIndex(), 0, static_cast<int>(presets_.size()) - 1);
    q.parameters = presets_[static_cast<std::size_t>(pi)];
    // A factor the user left at the preset's shown value keeps the preset's
    // exact SI value: 3.12 × 1e9 in floating point need not be the file's 3.12e9,
    // and the page must give the same numbers as `petiolab simulate --preset`.
    const QDoubleSpinBox* boxes[] = {sn_, st_, sigma_, tau_, scale_};
    bool edited = false;
    for (int i = 0; i < 5; ++i) {
        const double exact = q.parameters.get(kFactors[i].key, 0.0);
        const double shownPreset = std::round(exact / kFactors[i].factor * 1000.0) / 1000.0;
        if (std::abs(boxes[i]->value() - shownPreset) < 0.5e-3) continue;
        q.parameters.values[kFactors[i].key] = boxes[i]->value() * kFactors[i].factor;
        edited = true;
    }
    if (edited) q.parameters.name += " (edited)";

    q.test = kind();
    q.length_mm = length_->value();
    if (specimen_->currentIndex() == 1 && !section_.empty()) {
        q.sectionPolygon_m = section_;
        q.sectionLabel = sectionLabel_.toStdString();
    } else {
        q.radius_mm = radius_->value();
    }
    q.direction = direction_->currentIndex() == 1 ? TwistDirection::Right : TwistDirection::Left;
    q.span_mm = span_->value();
    if (traitsOf(q.test).gripped) q.grip_mm = grip_->value();
    // In the units the boxes show (the request's defaults: mm/s or °/min, mm or °).
    q.speed = speed_->value();
    q.end = end_->value();
    q.settings.preset = quality_->currentText().toStdString();
    q.settings.rampFraction = ramp_->value() <= ramp_->minimum() ? -1.0 : ramp_->value();
    q.settings.seed = static_cast<std::uint64_t>(seed_->value());
    q.settings.threads = threads_->value();
    return q;
}

SimulationPage::Inputs SimulationPage::inputs() const { return assembleRun(request()); }

int SimulationPage::run() {
    if (job_ != 0) return 0;
    LabSimulationRequest request;
    Inputs in;
    try {
        request = this->request();
        in = assembleRun(request);
    } catch (const std::exception& e) {
        status_->setText(tr("cannot run: %1").arg(QString::fromStdString(e.what())));
        return 0;
    }
    // The files of a run: runDemTest's outDir (curve CSV, bond breaks, summary
    // JSON, exactly as `petiolab simulate --out` writes them) and the VTK
    // series, in a temporary folder that lives as long as the run's result.
    auto folder = std::make_shared<QTemporaryDir>();
    if (!folder->isValid()) {
        status_->setText(tr("cannot run: no temporary folder (%1)").arg(folder->errorString()));
        return 0;
    }
    const std::filesystem::path outDir = std::filesystem::path(folder->path().toStdString()) / "run";
    const std::filesystem::path vtkDir = outDir / "vtk";
    request.settings.outDir = outDir;
    const double end = in.protocol.endDisplacement > 0 ? in.protocol.endDisplacement
                                                       : sim::VirtualTestOptions::defaultEndDisplacement(in.protocol.kind);
    const int serial = ++serial_;
    SimLiveCapture::Options co;
    co.run = serial;
    co.endDisplacement = end;
    co.length_m = in.geometry.length_m;
    auto capture = std::make_shared<SimLiveCapture>(this, [this](SimLiveFrame f) { showLive(f); }, co);
    auto vtk = std::make_shared<SimVtkRecorder>(vtkDir, end);
    request.settings.onSample = [capture, vtk](const sim::DemWorld& world, const Curve& soFar) {
        capture->onSample(world, soFar);
        vtk->onSample(world, soFar);
    };

    result_.reset();  // nothing of an earlier run is shown as this one's
    liveFrames_ = 0;
    shownX_.clear();
    shownY_.clear();
    simGraph_->data()->clear();
    simGraph_->setName(tr("simulated (running)"));
    view_->clearFrame();
    similarity_->clear();
    const TestKindTraits& a = traitsOf(in.protocol.kind);
    plot_->xAxis->setLabel(axisLabel(a.x));
    plot_->yAxis->setLabel(axisLabel(a.y));
    drawMeasured();

    // The run `petiolab simulate` makes of the same request (runLabSimulation).
    auto outcome = std::make_shared<LabSimulationOutcome>();
    const QString title = tr("Simulate %1 (%2)").arg(test_->currentText(), quality_->currentText());
    job_ = jobs_.start(
        title, [request, outcome](Feedback& fb) { *outcome = runLabSimulation(request, fb); },
        [this, outcome, folder, outDir, vtkDir, capture] {
            auto r = std::make_shared<FinishedRun>();
            r->report = outcome->report;
            r->lab = outcome->lab;
            r->inputs = outcome->run;
            r->inputs.settings.onSample = nullptr;
            r->folder = folder;
            r->outDir = outDir;
            r->vtkDir = vtkDir;
            r->finalFrame = capture->lastParticleFrame();
            finish(r);
        },
        [this](const QString& e) { status_->setText(tr("simulation failed: %1").arg(e)); });
    status_->setText(tr("running %1…").arg(title));
    setButtons();
    return job_;
}

void SimulationPage::cancel() {
    if (job_ != 0) jobs_.cancel(job_);
}

void SimulationPage::jobEnded(int id) {
    if (id != job_ || job_ == 0) return;
    const JobManager::Job* j = jobs_.job(id);
    job_ = 0;
    setButtons();
    if (j && j->state == JobManager::State::Cancelled) {
        // The partial curve stays visible, labelled as such; there is no result.
        simGraph_->setName(tr("simulated (cancelled, partial)"));
        plot_->replot(QCustomPlot::rpQueuedReplot);
        status_->setText(tr("cancelled: the run was stopped; nothing to export (the partial curve is not a result)"));
        emit runFinished(false);
    } else if (j && j->state == JobManager::State::Failed) {
        simGraph_->setName(tr("simulated (failed)"));
        plot_->replot(QCustomPlot::rpQueuedReplot);
        emit runFinished(false);
    }
}

void SimulationPage::showLive(const SimLiveFrame& f) {
    if (f.run != serial_ || job_ == 0) return;  // a frame of an older run, or one after the end
    ++liveFrames_;
    showCurve(f.x_lab, f.y_lab);
    if (f.hasParticles) view_->showFrame(f);
}

void SimulationPage::showCurve(const std::vector<double>& x, const std::vector<double>& y) {
    shownX_ = x;
    shownY_ = y;
    simGraph_->setData(QVector<double>(x.begin(), x.end()), QVector<double>(y.begin(), y.end()), true);
    plot_->rescaleAxes();
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

void SimulationPage::finish(const std::shared_ptr<FinishedRun>& r) {
    result_ = r;
    const Curve& c = r->report.test.curve;
    const double xf = 1.0 / parseUnit(c.xAxis.labUnit).toSI, yf = 1.0 / parseUnit(c.yAxis.labUnit).toSI;
    std::vector<double> x(c.x.size()), y(c.y.size());
    for (std::size_t i = 0; i < c.x.size(); ++i) x[i] = c.x[i] * xf;
    for (std::size_t i = 0; i < c.y.size(); ++i) y[i] = c.y[i] * yf;
    simGraph_->setName(tr("simulated"));
    showCurve(x, y);
    view_->showFrame(r->finalFrame);
    const auto& rep = r->report;
    QString text = tr("%1 spheres, %2 bonds (%3 broken), %4 steps, speed-up %5, %6 s")
                       .arg(rep.info.particles)
                       .arg(rep.info.bonds)
                       .arg(rep.events.size())
                       .arg(static_cast<long>(rep.diagnostics.at("steps")))
                       .arg(rep.speedup, 0, 'g', 4)
                       .arg(rep.wall_s, 0, 'f', 2);
    // The lab's analysis first: it is what calibration compares with the tests.
    if (r->lab.ok) {
        text += "\n" + tr("the lab's curve analysis (what calibration compares):");
        for (const auto& [k, v] : r->lab.features)
            text += QString("\n  %1 = %2").arg(QString::fromStdString(k)).arg(v, 0, 'g', 5);
    } else {
        text += "\n" + tr("the lab's curve analysis could not read this curve: %1").arg(QString::fromStdString(r->lab.why));
    }
    text += "\n" + tr("the solver's quick reads (raw maximum, fixed window):");
    for (const auto& [k, v] : rep.test.features) text += QString("\n  %1 = %2").arg(QString::fromStdString(k)).arg(v, 0, 'g', 5);
    text += rep.test.quasiStatic ? tr("\nquasi-static: yes") : tr("\nquasi-static: NO");
    for (const auto& w : rep.test.warnings) text += "\n" + tr("warning: ") + QString::fromStdString(w);
    text += "\n" + tr("specimen: %1").arg(QString::fromStdString(r->inputs.geometry.radiusKind));
    status_->setText(text);
    drawMeasured();
    setButtons();
    recordInStudy(*r);
    emit runFinished(true);
}

void SimulationPage::recordInStudy(const FinishedRun& r) {
    // A finished run becomes part of the study (results.simulations), as an
    // undoable edit: what was run, with what, and what came out. The curve
    // and VTK files stay exportable from the page; the record keeps the numbers.
    if (!doc_.isOpen()) return;
    const auto& all = doc_.study().results;
    int n = 1;
    auto idOf = [](int k) { return "simulation-" + std::to_string(k); };
    while (all.is_object() && all.contains("simulations") && all["simulations"].contains(idOf(n))) ++n;
    const auto& in = r.inputs;
    nlohmann::json rec;
    rec["test"] = toString(in.protocol.kind);
    rec["parameter_set"] = in.parameters.name;
    rec["parameters"] = in.parameters.values;
    rec["options"] = in.parameters.options;
    rec["resolution_preset"] = in.settings.preset;
    rec["seed"] = in.settings.seed;
    rec["threads"] = in.settings.threads;
    rec["specimen"] = {{"length_mm", in.geometry.length_m * 1e3},
                       {"radius_mm", in.geometry.radius_m * 1e3},
                       {"section_polygon_vertices", in.geometry.sectionPolygon_m.size()},
                       {"radius_kind", in.geometry.radiusKind}};
    rec["features"] = r.report.test.features;
    if (r.lab.ok) rec["lab_analysis_features"] = r.lab.features;
    else rec["lab_analysis_error"] = r.lab.why;
    rec["quasi_static"] = r.report.test.quasiStatic;
    rec["warnings"] = r.report.test.warnings;
    rec["particles"] = r.report.info.particles;
    rec["bonds"] = r.report.info.bonds;
    rec["broken_bonds"] = r.report.events.size();
    const std::string id = idOf(n);
    doc_.undoStack().push(new SetResultEntryCommand(doc_, "simulations", id, std::nullopt, rec,
                                                    tr("Record %1").arg(QString::fromStdString(id))));
}

void SimulationPage::setButtons() {
    const bool running = job_ != 0;
    run_->setEnabled(!running);
    cancel_->setEnabled(running);
    const bool done = result_ != nullptr;
    exportCsv_->setEnabled(done);
    exportJson_->setEnabled(done);
    exportVtk_->setEnabled(done);
}

void SimulationPage::setSectionFrom(const imaging::SectionResult* r) {
    section_.clear();
    sectionLabel_.clear();
    if (r != nullptr && r->scaleKnown && !r->contours.empty() && !r->contours.front().isHole) {
        const auto& outline = r->contours.front().m;
        // At most 512 vertices (every k-th point of the outline): the solver
        // tests every candidate sphere against every edge, and pixel outlines of
        // large images have thousands of points a few µm apart.
        const std::size_t step = std::max<std::size_t>(1, (outline.size() + 511) / 512);
        for (std::size_t i = 0; i < outline.size(); i += step)
            section_.emplace_back(outline[i].x - r->geometry.centroid.x, outline[i].y - r->geometry.centroid.y);
        sectionLabel_ = QString::fromStdString(r->image);
    }
    while (specimen_->count() > 1) specimen_->removeItem(1);
    if (!section_.empty())
        specimen_->addItem(tr("section of %1 (%2 vertices, %3 mm²)")
                               .arg(sectionLabel_)
                               .arg(section_.size())
                               .arg(r->geometry.area * 1e6, 0, 'g', 4));
    if (formUndo_) formUndo_->resync();  // a new section is not a user edit
}

void SimulationPage::refillMeasured() {
    const QString keep = measured_->currentData().toString();
    measured_->blockSignals(true);
    measured_->clear();
    measured_->addItem(tr("(none)"), QString());
    if (doc_.isOpen()) {
        for (const auto& t : doc_.study().tests) {
            if (t.kind != kind() || t.curve.empty()) continue;
            QString label = QString::fromStdString(t.id);
            if (const Specimen* s = doc_.study().findSpecimen(t.specimenId))
                label += QString(" (%1, %2)").arg(QString::fromStdString(s->part), QString::fromStdString(s->moistureGroup));
            measured_->addItem(label, QString::fromStdString(t.id));
        }
    }
    const int i = measured_->findData(keep);
    measured_->setCurrentIndex(i >= 0 ? i : 0);
    measured_->blockSignals(false);
    drawMeasured();
}

bool SimulationPage::setMeasuredTest(const std::string& testId) {
    const int i = measured_->findData(QString::fromStdString(testId));
    if (i < 0) return false;
    measured_->setCurrentIndex(i);
    drawMeasured();
    return true;
}

void SimulationPage::drawMeasured() {
    measGraph_->data()->clear();
    similarity_->clear();
    const std::string id = measured_->currentData().toString().toStdString();
    const TestRecord* t = id.empty() ? nullptr : doc_.test(id);
    if (t == nullptr || t->curve.empty()) {
        plot_->replot(QCustomPlot::rpQueuedReplot);
        return;
    }
    // Shown in the solver's lab units so the two curves share the axes.
    const TestKindTraits& a = traitsOf(t->kind);
    const Unit ux = unitOf(a.x.labUnit), uy = unitOf(a.y.labUnit);
    const Curve meas = a.angular ? magnitudes(t->curve) : t->curve;
    QVector<double> x, y;
    for (std::size_t i = 0; i < meas.size(); ++i) {
        x << ux.fromSi(meas.x[i]);
        y << uy.fromSi(meas.y[i]);
    }
    measGraph_->setData(x, y, true);
    measGraph_->setName(tr("measured %1").arg(QString::fromStdString(id)));
    plot_->rescaleAxes();
    plot_->replot(QCustomPlot::rpQueuedReplot);
    if (!result_ || result_->inputs.protocol.kind != t->kind) return;
    // DESIGN.md section 1: R_k over the 500 points before the maximum, R_f of the peaks.
    const Curve& sim = result_->report.test.curve;
    const double pm = peakOf(meas), ps = peakOf(sim);
    QString text;
    try {
        const fitting::CurveSimilarity s = fitting::curveSimilarity(meas, magnitudes(sim));
        text = tr("R_k = %1 (%2 points before the peak)").arg(s.rk, 0, 'f', 3).arg(s.points);
    } catch (const std::exception& e) {
        text = tr("R_k: n/a (%1)").arg(QString::fromStdString(e.what()));
    }
    try {
        text += tr("; R_f = %1 % (peak measured %2, simulated %3 %4)")
                    .arg(fitting::relativeErrorPercent(pm, ps), 0, 'f', 2)
                    .arg(uy.fromSi(pm), 0, 'g', 4)
                    .arg(uy.fromSi(ps), 0, 'g', 4)
                    .arg(QString::fromStdString(a.y.labUnit));
    } catch (const std::exception& e) {
        text += tr("; R_f: n/a (%1)").arg(QString::fromStdString(e.what()));
    }
    similarity_->setText(text);
}

void SimulationPage::exportCurveCsv(const std::filesystem::path& file) const {
    if (!result_) throw Error("no finished simulation to export");
    copyAtomically(result_->outDir / (toString(result_->inputs.protocol.kind) + "_curve.csv"), file);
}

void SimulationPage::exportSummaryJson(const std::filesystem::path& file) const {
    if (!result_) throw Error("no finished simulation to export");
    // The CLI's summary (sim::summaryJson), with the files it lists named
    // without the page's temporary folder, which goes with the next run.
    sim::DemRunReport rep = result_->report;
    for (auto& f : rep.files) f = std::filesystem::path(f).filename().string();
    writeFileAtomically(file, app::simulatedRunSummaryJson(rep, result_->inputs.geometry, result_->inputs.protocol,
                                                           result_->inputs.parameters.name, result_->lab));
}

std::vector<std::filesystem::path> SimulationPage::exportVtk(const std::filesystem::path& folder) const {
    if (!result_) throw Error("no finished simulation to export");
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw Error("cannot create the export folder: " + ec.message(), folder.string());
    std::vector<std::filesystem::path> written;
    if (!std::filesystem::is_directory(result_->vtkDir)) throw Error("the run wrote no VTK frames", result_->vtkDir.string());
    // The .pvd collections name their .vtp files relative to themselves: copy flat.
    for (const auto& e : std::filesystem::directory_iterator(result_->vtkDir)) {
        const auto ext = e.path().extension();
        if (ext != ".vtp" && ext != ".pvd") continue;
        copyAtomically(e.path(), folder / e.path().filename());
        written.push_back(folder / e.path().filename());
    }
    const auto breaks = result_->outDir / (toString(result_->inputs.protocol.kind) + "_bond_breaks.csv");
    if (std::filesystem::exists(breaks)) {
        copyAtomically(breaks, folder / breaks.filename());
        written.push_back(folder / breaks.filename());
    }
    std::sort(written.begin(), written.end());
    return written;
}

void SimulationPage::exportDialog(int what) {
    try {
        if (what == 2) {
            const QString dir = QFileDialog::getExistingDirectory(this, tr("Export the VTK series to"));
            if (dir.isEmpty()) return;
            const auto files = exportVtk(dir.toStdString());
            status_->setText(tr("wrote %1 files to %2").arg(files.size()).arg(dir));
            return;
        }
        const QString f = QFileDialog::getSaveFileName(this, what == 0 ? tr("Export the curve") : tr("Export the summary"),
                                                       QString(), what == 0 ? tr("CSV (*.csv)") : tr("JSON (*.json)"));
        if (f.isEmpty()) return;
        if (what == 0) exportCurveCsv(f.toStdString());
        else exportSummaryJson(f.toStdString());
        status_->setText(tr("wrote %1").arg(f));
    } catch (const std::exception& e) {
        status_->setText(tr("export failed: %1").arg(QString::fromStdString(e.what())));
    }
}

}  // namespace petiolab::app
