#pragma once
// Reading and writing a study folder: study.json + curves/*.csv + images/.
#include <filesystem>

#include "core/Study.h"

namespace petiolab {

constexpr int kStudySchemaVersion = 1;

// Loads study.json from folder; curves are loaded too when loadCurves is true.
// Throws Error naming file/line/column for any problem; a study written by a
// newer PetioLab (schema version above kStudySchemaVersion) is refused.
Study loadStudy(const std::filesystem::path& folder, bool loadCurves = true);

// Writes study.json atomically into study.folder (curves are files the study
// refers to; writeCurveCsv() writes one).
void saveStudy(const Study& study);

// A file of the study in `folder` named by `relative` (a curve_file, an image
// file). A study is something labs send each other, so it is confined to its
// folder (issue 16): the path must be relative, must not climb out with "..",
// and must resolve, symlinks included, inside the folder. Throws Error
// naming `where` (e.g. "study.json: tests[3].curve_file") otherwise; the
// file need not exist.
std::filesystem::path studyFile(const std::filesystem::path& folder, const std::string& relative,
                                const std::string& where = "");

// The lexical half of studyFile(): why `relative` is not a path inside a
// study, or "" when it is one.
std::string studyPathProblem(const std::string& relative);

nlohmann::json toJson(const Study& study);
Study studyFromJson(const nlohmann::json& j, const std::string& fileForErrors);

}  // namespace petiolab
