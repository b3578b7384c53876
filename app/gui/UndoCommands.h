#pragma once
// Small undo commands, one per kind of edit (Tiled's habit): each holds the
// before and after state and calls one StudyDocument setter.
#include <optional>
#include <string>
#include <utility>

#include <QUndoCommand>

#include <nlohmann/json.hpp>

#include "core/TestRecord.h"

namespace petiolab::app {

class StudyDocument;

// The linear window of one test: a user range [from, to] (SI) or automatic (nullopt).
class SetWindowCommand : public QUndoCommand {
public:
    using Window = std::optional<std::pair<double, double>>;
    SetWindowCommand(StudyDocument& doc, std::string testId, Window before, Window after);
    void undo() override;
    void redo() override;

private:
    StudyDocument& doc_;
    std::string testId_;
    Window before_, after_;
};

// A curve imported into the study (undo removes the test, keeps the file).
class AddTestCommand : public QUndoCommand {
public:
    AddTestCommand(StudyDocument& doc, TestRecord test);
    void undo() override;
    void redo() override;

private:
    StudyDocument& doc_;
    TestRecord test_;
    bool written_ = false;
};

class SetTitleCommand : public QUndoCommand {
public:
    SetTitleCommand(StudyDocument& doc, std::string before, std::string after);
    void undo() override;
    void redo() override;

private:
    StudyDocument& doc_;
    std::string before_, after_;
};

// One entry of study.results[group] added, replaced or removed (nullopt).
class SetResultEntryCommand : public QUndoCommand {
public:
    using Entry = std::optional<nlohmann::json>;
    SetResultEntryCommand(StudyDocument& doc, std::string group, std::string id, Entry before, Entry after,
                          const QString& text);
    void undo() override;
    void redo() override;

private:
    StudyDocument& doc_;
    std::string group_, id_;
    Entry before_, after_;
};

}  // namespace petiolab::app
