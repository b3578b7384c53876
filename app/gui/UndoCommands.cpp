#include "app/gui/UndoCommands.h"

#include "app/gui/StudyDocument.h"

namespace petiolab::app {

SetWindowCommand::SetWindowCommand(StudyDocument& doc, std::string testId, Window before, Window after)
    : doc_(doc), testId_(std::move(testId)), before_(before), after_(after) {
    setText(after_ ? QObject::tr("Set linear window of %1").arg(QString::fromStdString(testId_))
                   : QObject::tr("Automatic linear window of %1").arg(QString::fromStdString(testId_)));
}
void SetWindowCommand::undo() { doc_.setWindowOverride(testId_, before_); }
void SetWindowCommand::redo() { doc_.setWindowOverride(testId_, after_); }

AddTestCommand::AddTestCommand(StudyDocument& doc, TestRecord test) : doc_(doc), test_(std::move(test)) {
    setText(QObject::tr("Import curve %1").arg(QString::fromStdString(test_.id)));
}
void AddTestCommand::undo() { doc_.removeTest(test_.id); }
void AddTestCommand::redo() {
    // The file is written once; redo after undo finds it in place.
    doc_.addTest(test_, !written_);
    written_ = true;
}

SetTitleCommand::SetTitleCommand(StudyDocument& doc, std::string before, std::string after)
    : doc_(doc), before_(std::move(before)), after_(std::move(after)) {
    setText(QObject::tr("Rename study"));
}
void SetTitleCommand::undo() { doc_.setTitle(before_); }
void SetTitleCommand::redo() { doc_.setTitle(after_); }

SetResultEntryCommand::SetResultEntryCommand(StudyDocument& doc, std::string group, std::string id, Entry before,
                                             Entry after, const QString& text)
    : QUndoCommand(text), doc_(doc), group_(std::move(group)), id_(std::move(id)), before_(std::move(before)),
      after_(std::move(after)) {}
void SetResultEntryCommand::undo() { doc_.setResultEntry(group_, id_, before_); }
void SetResultEntryCommand::redo() { doc_.setResultEntry(group_, id_, after_); }

}  // namespace petiolab::app
