#include "app/gui/FormUndo.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>
#include <QWidget>

namespace petiolab::app {

namespace {

class FormEditCommand : public QUndoCommand {
public:
    FormEditCommand(FormUndo& form, FormUndo::State before, FormUndo::State after, const QString& text)
        : QUndoCommand(text), form_(form), before_(std::move(before)), after_(std::move(after)) {}
    void undo() override { form_.restore(before_); }
    void redo() override { form_.restore(after_); }

private:
    FormUndo& form_;
    FormUndo::State before_, after_;
};

}  // namespace

FormUndo::FormUndo(QWidget* form, QUndoStack& stack, QString label, QObject* parent)
    : QObject(parent), stack_(stack), label_(std::move(label)) {
    for (auto* s : form->findChildren<QAbstractSpinBox*>()) {
        spins_.emplace_back(s);
        connect(s, &QAbstractSpinBox::editingFinished, this, &FormUndo::commitSoon);
    }
    for (auto* c : form->findChildren<QComboBox*>()) {
        combos_.emplace_back(c);
        // Deferred: the page's own reaction to the choice (a preset filling the
        // fields) runs first and becomes part of the same step.
        connect(c, &QComboBox::activated, this, &FormUndo::commitSoon);
    }
    committed_ = capture();
}

FormUndo::State FormUndo::capture() const {
    State s;
    for (const auto& p : spins_) {
        if (auto* d = qobject_cast<QDoubleSpinBox*>(p.data())) s.spins.push_back(d->value());
        else if (auto* i = qobject_cast<QSpinBox*>(p.data())) s.spins.push_back(i->value());
        else s.spins.push_back(0.0);
    }
    for (const auto& c : combos_) s.combos.push_back(c ? c->currentIndex() : -1);
    return s;
}

void FormUndo::restore(const State& state) {
    restoring_ = true;
    // Combos first: their handlers may fill fields (a preset), which the
    // stored spin values then overwrite.
    for (std::size_t k = 0; k < combos_.size() && k < state.combos.size(); ++k)
        if (combos_[k] && state.combos[k] < combos_[k]->count()) combos_[k]->setCurrentIndex(state.combos[k]);
    for (std::size_t k = 0; k < spins_.size() && k < state.spins.size(); ++k) {
        if (auto* d = qobject_cast<QDoubleSpinBox*>(spins_[k].data())) d->setValue(state.spins[k]);
        else if (auto* i = qobject_cast<QSpinBox*>(spins_[k].data())) i->setValue(static_cast<int>(state.spins[k]));
    }
    committed_ = capture();
    restoring_ = false;
}

void FormUndo::commitSoon() {
    if (restoring_ || pending_) return;
    pending_ = true;
    QTimer::singleShot(0, this, &FormUndo::commit);
}

void FormUndo::commit() {
    pending_ = false;
    const State now = capture();
    if (now == committed_) return;
    // push() calls redo(), which restores `now`: the form already shows it.
    stack_.push(new FormEditCommand(*this, committed_, now, label_));
}

}  // namespace petiolab::app
