#include "app/gui/StudyBrowser.h"

#include <QTreeWidget>

#include "app/gui/StudyDocument.h"
#include "app/report/CalibrationResults.h"

namespace petiolab::app {

namespace {
enum Role { KindRole = Qt::UserRole + 1, IdRole };
}

StudyBrowser::StudyBrowser(StudyDocument& doc, QWidget* parent)
    : QDockWidget(tr("Study"), parent), doc_(doc), tree_(new QTreeWidget) {
    setObjectName("StudyBrowser");
    tree_->setObjectName("studyTree");
    tree_->setHeaderLabels({tr("Item"), tr("Details")});
    setWidget(tree_);
    connect(&doc_, &StudyDocument::studyOpened, this, &StudyBrowser::rebuild);
    connect(&doc_, &StudyDocument::studyChanged, this, &StudyBrowser::rebuild);
    connect(tree_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item, int) {
        const QString kind = item->data(0, KindRole).toString();
        const QString id = item->data(0, IdRole).toString();
        if (kind == "test") emit testActivated(id);
        else if (kind == "image") emit imageActivated(id);
        else if (kind == "simulation" || kind == "calibration") emit pageRequested(kind);
    });
    connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item, QTreeWidgetItem*) {
        if (item != nullptr && item->data(0, KindRole).toString() == "test")
            emit testActivated(item->data(0, IdRole).toString());
    });
}

void StudyBrowser::rebuild() {
    tree_->clear();
    if (!doc_.isOpen()) return;
    const Study& s = doc_.study();
    auto group = [this](const QString& name, int n) {
        auto* g = new QTreeWidgetItem(tree_, {name, QString::number(n)});
        g->setExpanded(n <= 30);
        return g;
    };
    auto leaf = [](QTreeWidgetItem* parent, const QString& kind, const std::string& id, const QString& details) {
        auto* item = new QTreeWidgetItem(parent, {QString::fromStdString(id), details});
        item->setData(0, KindRole, kind);
        item->setData(0, IdRole, QString::fromStdString(id));
        return item;
    };
    auto* specimens = group(tr("Specimens"), static_cast<int>(s.specimens.size()));
    for (const auto& sp : s.specimens)
        leaf(specimens, "specimen", sp.id,
             QString::fromStdString(sp.part + " / " + sp.moistureGroup +
                                    (sp.direction == TwistDirection::None ? "" : " / " + toString(sp.direction))));
    auto* images = group(tr("Images"), static_cast<int>(s.images.size()));
    for (const auto& im : s.images) leaf(images, "image", im.id, QString::fromStdString(im.file));
    auto* tests = group(tr("Tests"), static_cast<int>(s.tests.size()));
    for (const auto& t : s.tests)
        leaf(tests, "test", t.id, QString::fromStdString(toString(t.kind) + ", " + t.specimenId));
    const bool sims = s.results.is_object() && s.results.contains("simulations");
    // `petiolab calibrate` and the Calibration page write <study>/calibration/.
    const bool cals = (s.results.is_object() && s.results.contains("calibration")) || calibrationFolderOf(s).has_value();
    auto* simulations = group(tr("Simulations"), sims ? static_cast<int>(s.results["simulations"].size()) : 0);
    if (sims)
        for (const auto& [id, rec] : s.results["simulations"].items()) {
            QString details = QString::fromStdString(rec.value("test", std::string()));
            const auto f = rec.find("features");
            if (f != rec.end() && f->is_object()) {
                if (f->contains("peak_force_N"))
                    details += tr(", peak %1 N").arg((*f)["peak_force_N"].get<double>(), 0, 'g', 4);
                else if (f->contains("peak_torque_Nmm"))
                    details += tr(", peak %1 N·mm").arg((*f)["peak_torque_Nmm"].get<double>(), 0, 'g', 4);
            }
            leaf(simulations, "simulation", id, details);
        }
    leaf(simulations, "simulation", tr("Simulation page").toStdString(), QString());
    auto* calibrations = group(tr("Calibrations"), cals ? 1 : 0);
    leaf(calibrations, "calibration", tr("Calibration page").toStdString(), QString());
    tree_->resizeColumnToContents(0);
}

}  // namespace petiolab::app
