#pragma once
// The open study as the GUI edits it: the data, the analysis options (the
// user's linear windows), the undo stack, the latest analysis result, and
// autosave. Every edit goes through a small QUndoCommand (UndoCommands.h)
// that calls the setters below; analysis re-runs on a worker thread after
// every edit, and analysisChanged() says when the new numbers are in.
#include <filesystem>
#include <memory>
#include <optional>

#include <QObject>
#include <QTimer>
#include <QUndoStack>

#include <nlohmann/json.hpp>

#include "app/report/WindowOverrides.h"
#include "app/workflow/StudyAnalysis.h"
#include "core/Study.h"

namespace petiolab::app {

class JobManager;

class StudyDocument : public QObject {
    Q_OBJECT
public:
    explicit StudyDocument(JobManager& jobs, QObject* parent = nullptr);
    // Disconnects the undo stack first: destroying it emits cleanChanged, which
    // must not reach this half-destroyed document or a window being destroyed.
    ~StudyDocument() override;

    bool isOpen() const { return open_; }
    const Study& study() const { return study_; }
    const std::filesystem::path& folder() const { return study_.folder; }
    QUndoStack& undoStack() { return undo_; }
    bool isModified() const { return recoveredUnsaved_ || !undo_.isClean(); }

    // Throw petiolab::Error (naming file/line) and leave the current study and
    // every file untouched when the folder cannot be read.
    void open(const std::filesystem::path& folder);
    void newStudy(const std::filesystem::path& folder, const std::string& title);
    void save();
    void saveAs(const std::filesystem::path& folder);  // copies curves/ and images/
    void close();

    // Autosave: a copy of study.json beside it (.petiolab-autosave.json),
    // written every interval while there are unsaved changes and removed on
    // save. One left behind after a crash is offered for recovery on open.
    static std::filesystem::path autosavePath(const std::filesystem::path& folder);
    static bool hasRecovery(const std::filesystem::path& folder);
    void openRecovered(const std::filesystem::path& folder);  // the autosave instead of study.json
    void discardRecovery(const std::filesystem::path& folder);
    void setAutosaveInterval(int ms);
    void writeAutosave();

    // Setters used by the undo commands (not for direct use by widgets).
    const WindowOverrideMap& windowOverrides() const { return overrides_; }
    void setWindowOverride(const std::string& testId, std::optional<std::pair<double, double>> window);
    void addTest(const TestRecord& test, bool writeCurveFile);  // writes curves/<file> from test.curve
    void removeTest(const std::string& testId);
    void setTitle(const std::string& title);
    // One entry of study.results[group] (e.g. a simulation run the page
    // recorded); nullopt removes it, and the group when it empties.
    void setResultEntry(const std::string& group, const std::string& id, const std::optional<nlohmann::json>& value);

    StudyAnalysisOptions analysisOptions() const;
    // The latest analysis, or nullptr before the first one finishes.
    std::shared_ptr<const StudyAnalysisResult> analysis() const { return analysis_; }
    const TestAnalysis* testAnalysis(const std::string& testId) const;
    const TestRecord* test(const std::string& testId) const;
    bool analysisPending() const;
    void requestAnalysis();

signals:
    void studyOpened();
    void studyChanged();      // data or options edited
    void analysisChanged();   // analysis() holds new numbers
    void analysisFailed(const QString& error);
    void modifiedChanged(bool modified);

private:
    void adopt(Study study, bool recovered);
    JobManager& jobs_;
    Study study_;
    bool open_ = false;
    bool recoveredUnsaved_ = false;
    WindowOverrideMap overrides_;
    QUndoStack undo_;
    QTimer autosave_;
    std::shared_ptr<const StudyAnalysisResult> analysis_;
    int generation_ = 0;
    int analysisJob_ = 0;
};

}  // namespace petiolab::app
