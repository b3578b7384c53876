#include "core/StudyIO.h"

#include <set>

#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"
#include "core/Excerpt.h"
#include "core/JsonReader.h"
#include "core/JsonText.h"
#include "core/TestKindTraits.h"

namespace petiolab {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kDegPerMinToRadPerS = 3.14159265358979323846 / 180.0 / 60.0;

json specimenToJson(const Specimen& s) {
    json j{{"id", s.id}, {"part", s.part}, {"moisture_group", s.moistureGroup}};
    if (s.moisturePct) j["moisture_pct"] = *s.moisturePct;
    if (s.direction != TwistDirection::None) j["direction"] = toString(s.direction);
    if (s.length_m) j["length_mm"] = *s.length_m * 1e3;
    if (!s.notes.empty()) j["notes"] = s.notes;
    return j;
}

Specimen specimenFromJson(const JsonReader& r) {
    Specimen s;
    s.id = r.string("id");
    if (s.id.empty()) r.fail("id", "must not be empty");
    s.part = r.string("part", "");
    s.moistureGroup = r.string("moisture_group", "");
    s.moisturePct = r.optionalNumber("moisture_pct");
    try {
        s.direction = parseTwistDirection(r.string("direction", ""));
    } catch (const Error& e) {
        r.fail("direction", e.message());
    }
    if (auto mm = r.optionalNumber("length_mm")) {
        if (*mm <= 0) r.fail("length_mm", "must be positive");
        s.length_m = *mm * 1e-3;
    }
    s.notes = r.string("notes", "");
    return s;
}

json testToJson(const TestRecord& t) {
    json j{{"id", t.id}, {"specimen", t.specimenId}, {"kind", toString(t.kind)}, {"curve_file", t.curveFile}};
    if (t.rateSi) {
        if (traitsOf(t.kind).angular)
            j["speed_deg_per_min"] = *t.rateSi / kDegPerMinToRadPerS;
        else
            j["speed_mm_per_s"] = *t.rateSi * 1e3;
    }
    if (t.span_m) j["span_mm"] = *t.span_m * 1e3;
    if (t.grip_m) j["grip_mm"] = *t.grip_m * 1e3;
    if (!t.fixture.empty()) j["fixture"] = t.fixture;
    return j;
}

TestRecord testFromJson(const JsonReader& r) {
    TestRecord t;
    t.id = r.string("id");
    t.specimenId = r.string("specimen");
    try {
        t.kind = parseTestKind(r.string("kind"));
    } catch (const Error& e) {
        r.fail("kind", e.message());
    }
    t.curveFile = r.string("curve_file", "");
    if (const std::string why = studyPathProblem(t.curveFile); !t.curveFile.empty() && !why.empty())
        r.fail("curve_file", why);
    if (auto v = r.optionalNumber("speed_deg_per_min")) t.rateSi = *v * kDegPerMinToRadPerS;
    if (auto v = r.optionalNumber("speed_mm_per_s")) t.rateSi = *v * 1e-3;
    if (auto v = r.optionalNumber("span_mm")) t.span_m = *v * 1e-3;
    if (auto v = r.optionalNumber("grip_mm")) {
        if (!(*v > 0.0)) r.fail("grip_mm", "expected a positive length (mm) held in each grip");
        t.grip_m = *v * 1e-3;
    }
    if (r.has("fixture")) {
        const auto& f = r.at("fixture").raw();
        if (!f.is_object()) r.fail("fixture", "expected an object of strings");
        for (auto it = f.begin(); it != f.end(); ++it)
            t.fixture[it.key()] = it->is_string() ? it->get<std::string>() : it->dump();
    }
    return t;
}

json imageToJson(const ImageRecord& i) {
    json j{{"id", i.id}, {"specimen", i.specimenId}, {"file", i.file}};
    if (!i.part.empty()) j["part"] = i.part;
    if (i.pixelSize_m) j["pixel_size_um"] = *i.pixelSize_m * 1e6;
    return j;
}

ImageRecord imageFromJson(const JsonReader& r) {
    ImageRecord i;
    i.id = r.string("id");
    i.specimenId = r.string("specimen", "");
    i.part = r.string("part", "");
    i.file = r.string("file");
    if (const std::string why = studyPathProblem(i.file); !why.empty()) r.fail("file", why);
    if (auto um = r.optionalNumber("pixel_size_um")) {
        if (*um <= 0) r.fail("pixel_size_um", "must be positive");
        i.pixelSize_m = *um * 1e-6;
    }
    return i;
}

json parameterSetToJson(const ParameterSet& p) {
    return json{{"name", p.name}, {"values", p.values}, {"options", p.options}};
}

ParameterSet parameterSetFromJson(const JsonReader& r) {
    ParameterSet p;
    p.name = r.string("name");
    if (r.has("values")) {
        const JsonReader values = r.at("values");
        if (!values.raw().is_object()) r.fail("values", "expected an object of numbers");
        for (auto it = values.raw().begin(); it != values.raw().end(); ++it) p.values[it.key()] = values.number(it.key());
    }
    if (r.has("options")) {
        const JsonReader options = r.at("options");
        if (!options.raw().is_object()) r.fail("options", "expected an object of strings");
        for (auto it = options.raw().begin(); it != options.raw().end(); ++it) p.options[it.key()] = options.string(it.key());
    }
    return p;
}

// The stored results the analysis reads must have the types it expects: a
// K of "x" or a `sections` of [1, 2] used to pass `study check`, and the
// analysis then silently fell back to another K (issue 16).
void checkResults(const JsonReader& results) {
    if (!results.raw().is_object()) results.fail("", "expected an object of results by analysis name");
    if (!results.has("sections")) return;
    const JsonReader sections = results.at("sections");
    if (!sections.raw().is_object())
        results.fail("sections", "expected an object of section results keyed by specimen id or part:NAME");
    for (auto it = sections.raw().begin(); it != sections.raw().end(); ++it) {
        const JsonReader rec = sections.at(it.key());
        if (!rec.raw().is_object()) sections.fail(it.key(), "expected an object (one section result)");
        // K_thin is 0 for a compact section (no centre-line); the others are
        // torsion constants of a real section and must be positive.
        for (const char* key : {"K_mm4", "K_saint_venant_mm4", "K_thin_mm4", "J_mm4", "area_mm2"}) {
            const auto v = rec.optionalNumber(key);
            if (!v) continue;
            const bool zeroAllowed = std::string(key) == "K_thin_mm4";
            if (*v < 0 || (*v == 0 && !zeroAllowed)) rec.fail(key, zeroAllowed ? "must not be negative" : "must be positive");
        }
    }
}

}  // namespace

json toJson(const Study& study) {
    json j;
    j["schema_version"] = kStudySchemaVersion;
    j["generator"] = std::string("PetioLab ") + PETIOLAB_VERSION;
    j["title"] = study.title;
    j["specimens"] = json::array();
    for (const auto& s : study.specimens) j["specimens"].push_back(specimenToJson(s));
    j["tests"] = json::array();
    for (const auto& t : study.tests) j["tests"].push_back(testToJson(t));
    j["images"] = json::array();
    for (const auto& i : study.images) j["images"].push_back(imageToJson(i));
    j["parameter_sets"] = json::array();
    for (const auto& p : study.parameterSets) j["parameter_sets"].push_back(parameterSetToJson(p));
    j["results"] = study.results;
    return j;
}

Study studyFromJson(const json& j, const std::string& file) {
    const JsonReader r(j, file);
    if (!j.is_object()) throw Error("expected a JSON object at the top level", file, 1, 1);
    const int version = r.integer("schema_version");
    if (version > kStudySchemaVersion)
        throw Error("written by a newer PetioLab (schema version " + std::to_string(version) +
                        "; this one reads up to " + std::to_string(kStudySchemaVersion) +
                        "): update PetioLab to open it; the file was not changed",
                    file);
    if (version < 1) r.fail("schema_version", "must be 1 or more");

    Study study;
    study.title = r.string("title", "");
    std::set<std::string> ids;
    if (r.has("specimens")) {
        const JsonReader list = r.at("specimens");
        for (std::size_t i = 0; i < list.size(); ++i) {
            Specimen s = specimenFromJson(list.at(i));
            if (!ids.insert(s.id).second) list.at(i).fail("id", "duplicate specimen id '" + excerpt(s.id) + "'");
            study.specimens.push_back(std::move(s));
        }
    }
    std::set<std::string> testIds;
    if (r.has("tests")) {
        const JsonReader list = r.at("tests");
        for (std::size_t i = 0; i < list.size(); ++i) {
            TestRecord t = testFromJson(list.at(i));
            if (!ids.count(t.specimenId))
                list.at(i).fail("specimen", "refers to unknown specimen '" + excerpt(t.specimenId) + "'");
            if (!testIds.insert(t.id).second) list.at(i).fail("id", "duplicate test id '" + excerpt(t.id) + "'");
            study.tests.push_back(std::move(t));
        }
    }
    if (r.has("images")) {
        const JsonReader list = r.at("images");
        for (std::size_t i = 0; i < list.size(); ++i) study.images.push_back(imageFromJson(list.at(i)));
    }
    if (r.has("parameter_sets")) {
        const JsonReader list = r.at("parameter_sets");
        for (std::size_t i = 0; i < list.size(); ++i) study.parameterSets.push_back(parameterSetFromJson(list.at(i)));
    }
    if (r.has("results")) {
        checkResults(r.at("results"));
        study.results = j.at("results");
    }
    return study;
}

std::string studyPathProblem(const std::string& relative) {
    if (relative.empty()) return "empty path";
    if (relative.find('\0') != std::string::npos) return "the path holds a NUL character";
    const fs::path p(relative);
    if (p.is_absolute() || p.has_root_name() || p.has_root_directory())
        return "path " + quotedExcerpt(relative) + " must be relative to the study folder (a study is confined to its folder)";
    const fs::path normal = p.lexically_normal();
    if (normal.empty() || normal == "." || *normal.begin() == "..")
        return "path " + quotedExcerpt(relative) + " leaves the study folder (a study is confined to its folder)";
    return "";
}

namespace {
// True when `inner` (canonical) is `outer` (canonical) or lies below it.
bool within(const fs::path& inner, const fs::path& outer) {
    auto i = inner.begin();
    for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
        if (i == inner.end() || *i != *o) return false;
    return true;
}
}  // namespace

fs::path studyFile(const fs::path& folder, const std::string& relative, const std::string& where) {
    const std::string prefix = where.empty() ? std::string() : where + ": ";
    if (const std::string why = studyPathProblem(relative); !why.empty()) throw Error(prefix + why);
    const fs::path path = folder / relative;
    // Resolve symlinks (of the file and of every folder on the way): a link
    // inside the study to /etc/passwd is outside it.
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(folder.empty() ? fs::path(".") : folder, ec);
    const fs::path resolved = ec ? fs::path() : fs::weakly_canonical(path, ec);
    if (ec || !within(resolved, root))
        throw Error(prefix + "path " + quotedExcerpt(relative) +
                    " resolves outside the study folder (through a symbolic link); a study is confined to its folder");
    return path;
}

Study loadStudy(const fs::path& folder, bool loadCurves) {
    const fs::path file = folder / "study.json";
    const std::string text = readTextFile(file);
    Study study = studyFromJson(parseJsonText(text, file.string()), file.string());
    study.folder = folder;
    for (std::size_t i = 0; i < study.tests.size(); ++i) {
        auto& t = study.tests[i];
        if (t.curveFile.empty()) continue;
        const fs::path curve =
            studyFile(folder, t.curveFile, file.string() + ": tests[" + std::to_string(i) + "].curve_file");
        if (loadCurves) t.curve = readCurveCsv(curve, t.kind);
    }
    for (std::size_t i = 0; i < study.images.size(); ++i)
        studyFile(folder, study.images[i].file, file.string() + ": images[" + std::to_string(i) + "].file");
    return study;
}

void saveStudy(const Study& study) {
    if (study.folder.empty()) throw Error("study has no folder to be saved in");
    const fs::path file = study.folder / "study.json";
    writeFileAtomically(file, jsonText(toJson(study), 2, file.string()) + "\n");
}

}  // namespace petiolab
