#pragma once
// Undo for a form of parameters (the Simulation page): every finished user
// edit of a spin box or a combo box inside the form becomes one command
// holding the values of the whole form before and after, so a preset choice
// that fills five fields is one step, and undo puts back exactly what was
// there. Only user edits count (editingFinished, activated): values the page
// sets itself ride along with the user edit that caused them.
#include <QObject>
#include <QPointer>
#include <QString>
#include <vector>

class QAbstractSpinBox;
class QComboBox;
class QUndoStack;
class QWidget;

namespace petiolab::app {

class FormUndo : public QObject {
    Q_OBJECT
public:
    struct State {
        std::vector<double> spins;
        std::vector<int> combos;
        bool operator==(const State&) const = default;
    };

    FormUndo(QWidget* form, QUndoStack& stack, QString label, QObject* parent = nullptr);
    State capture() const;
    void restore(const State& state);
    // Takes the form as it is now as the state the next edit starts from
    // (after the page changed it on its own, e.g. on opening a study).
    void resync() { committed_ = capture(); }

private:
    void commitSoon();
    void commit();

    QUndoStack& stack_;
    QString label_;
    std::vector<QPointer<QAbstractSpinBox>> spins_;
    std::vector<QPointer<QComboBox>> combos_;
    State committed_;
    bool restoring_ = false;
    bool pending_ = false;
};

}  // namespace petiolab::app
