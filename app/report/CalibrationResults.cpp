#include "app/report/CalibrationResults.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "app/workflow/calibration/CalibrationWorkflow.h"
#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"
#include "core/TestKindTraits.h"

namespace petiolab::app {

namespace {

using nlohmann::json;

const char* kDesigns[] = {"screening", "steepest", "ccd", "confirmation"};

std::vector<std::string> splitComma(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream ss(line);
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

double toNumber(const std::string& s) {
    if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
    try {
        std::size_t used = 0;
        const double v = std::stod(s, &used);
        return used == s.size() ? v : std::numeric_limits<double>::quiet_NaN();
    } catch (const std::exception&) {
        return std::numeric_limits<double>::quiet_NaN();
    }
}

TestKind kindOfLabel(const std::string& test) {
    for (TestKind k : allTestKinds())
        if (test == traitsOf(k).name) return k;
    return TestKind::Bending;  // a label of an older file: drawn as a force test
}

const Curve* firstCurveOf(const Study& study, TestKind kind) {
    for (const auto& t : study.tests)
        if (t.kind == kind && !t.curve.empty()) return &t.curve;
    return nullptr;
}

bool sameValues(const json& a, const std::map<std::string, double>& b) {
    if (!a.is_object() || a.size() != b.size()) return false;
    for (const auto& [k, v] : b) {
        if (!a.contains(k) || !a[k].is_number()) return false;
        const double x = a[k].get<double>();
        if (std::abs(x - v) > 1e-12 * std::max(std::abs(x), std::abs(v))) return false;
    }
    return true;
}

Axis axisFromJson(const json& j) {
    Axis a;
    a.quantity = j.value("quantity", "");
    a.dimension = static_cast<Dimension>(j.value("dimension", 0));
    a.labUnit = j.value("lab_unit", "");
    return a;
}

}  // namespace

int CalibrationStageTable::column(const std::string& n) const {
    const auto it = std::find(columns.begin(), columns.end(), n);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

const CalibrationStageTable* CalibrationResults::stage(const std::string& name) const {
    for (const auto& s : stages)
        if (s.name == name) return &s;
    return nullptr;
}

std::vector<std::string> CalibrationResults::stageNames() const {
    std::vector<std::string> names;
    for (const auto& st : json.value("stages", json::array())) names.push_back(st.value("name", ""));
    return names;
}

const nlohmann::json& CalibrationResults::stageJson(const std::string& name) const {
    static const nlohmann::json empty = nlohmann::json::object();
    if (json.contains("stages"))
        for (const auto& st : json["stages"])
            if (st.value("name", "") == name) return st;
    return empty;
}

std::vector<std::string> CalibrationResults::targetIds(const std::string& stage) const {
    std::vector<std::string> ids;
    const auto& st = stageJson(stage);
    if (st.contains("screening") && st["screening"].contains("targets"))
        for (const auto& [id, fit] : st["screening"]["targets"].items()) ids.push_back(id);
    return ids;
}

std::vector<std::string> CalibrationResults::significantFactors(const std::string& stage) const {
    const auto& st = stageJson(stage);
    if (!st.contains("significant_factors")) return {};
    return st["significant_factors"].get<std::vector<std::string>>();
}

const nlohmann::json* CalibrationResults::fit(const std::string& stage, const std::string& design,
                                              const std::string& targetId) const {
    const auto& st = stageJson(stage);
    if (!st.contains(design) || !st[design].contains("targets")) return nullptr;
    const auto& t = st[design]["targets"];
    return t.contains(targetId) ? &t[targetId] : nullptr;
}

const nlohmann::json* CalibrationResults::lenth(const std::string& stage, const std::string& targetId) const {
    const nlohmann::json* f = fit(stage, "screening", targetId);
    return f && f->contains("lenth") ? &(*f)["lenth"] : nullptr;
}

CalibrationStageTable parseStageCsv(const std::string& name, const std::string& csv, const std::string& file) {
    CalibrationStageTable t;
    t.name = name;
    std::istringstream in(csv);
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        auto cells = splitComma(line);
        if (t.columns.empty()) {
            t.columns = std::move(cells);
            continue;
        }
        if (cells.size() != t.columns.size())
            throw Error(file + ":" + std::to_string(lineNo) + ": " + std::to_string(cells.size()) + " cells, the header has " +
                        std::to_string(t.columns.size()));
        std::vector<double> v;
        for (const auto& c : cells) v.push_back(toNumber(c));
        t.text.push_back(std::move(cells));
        t.values.push_back(std::move(v));
    }
    if (t.columns.empty()) throw Error(file + ": empty stage table (no header)");
    return t;
}

CalibrationResults loadCalibrationResults(const std::filesystem::path& folder) {
    CalibrationResults r;
    r.folder = folder;
    const auto jsonFile = folder / "calibration.json";
    try {
        r.json = json::parse(readFile(jsonFile));
    } catch (const json::exception& e) {
        throw Error(jsonFile.string() + ": not valid JSON (" + e.what() + ")");
    }
    if (!r.json.is_object() || !r.json.contains("stages"))
        throw Error(jsonFile.string() + ": not a calibration result (no \"stages\"; a calibration from before "
                                        "PetioLab's staged calibration: run `petiolab calibrate` again)");
    for (const auto& name : r.stageNames())
        for (const char* d : kDesigns) {
            const std::string table = name + "_" + d;
            const auto file = folder / (table + ".csv");
            r.stages.push_back(parseStageCsv(table, readFile(file), file.string()));
        }
    {
        const auto file = folder / "confirmation.csv";
        r.stages.push_back(parseStageCsv("confirmation", readFile(file), file.string()));
    }
    std::error_code ec;
    const auto summary = folder / "summary.txt";
    if (std::filesystem::exists(summary, ec)) r.summary = readFile(summary);
    return r;
}

std::optional<std::filesystem::path> calibrationFolderOf(const Study& study) {
    const auto folder = study.folder / "calibration";
    std::error_code ec;
    if (std::filesystem::exists(folder / "calibration.json", ec)) return folder;
    return std::nullopt;
}

CalibrationResults calibrationResultsOf(const CalibrationWorkflowResult& w, const std::string& summaryText) {
    CalibrationResults r;
    // Through the texts the files hold: the JSON round trip drops nothing the
    // tables show, and the CSV text is exactly what the stage CSVs contain.
    r.json = json::parse(w.toJson().dump());
    const auto& cal = w.main.result;
    for (std::size_t i = 0; i < cal.stages.size(); ++i) {
        const fitting::CalibrationStage* designs[] = {&cal.stages[i].screening, &cal.stages[i].steepest,
                                                      &cal.stages[i].ccd, &cal.stages[i].confirmation};
        for (int d = 0; d < 4; ++d) {
            const std::string table = cal.stageNames[i] + "_" + kDesigns[d];
            r.stages.push_back(parseStageCsv(table, designs[d]->toCsv(), table));
        }
    }
    r.stages.push_back(parseStageCsv("confirmation", cal.confirmation.toCsv(), "confirmation"));
    r.summary = summaryText;
    // Held-out predictions: each fold's first run of each held-out test.
    for (const auto& f : w.folds) {
        std::set<std::string> seen;
        std::size_t k = 0;
        for (const auto& row : f.prediction.rows) {
            if (!seen.insert(row.test).second) continue;
            if (k >= f.prediction.simulated.size()) break;
            CalibrationOverlay o;
            o.test = row.test;
            o.role = "validation";
            for (const auto& t : w.heldOut)
                if (t.test == row.test && t.measuredCurve && o.measured.x.empty()) o.measured = *t.measuredCurve;
            o.simulated = f.prediction.simulated[k++].curve;
            r.overlays.push_back(std::move(o));
        }
    }
    for (std::size_t i = 0; i < cal.confirmationRuns.size() && i < cal.confirmationTests.size(); ++i) {
        CalibrationOverlay o;
        o.test = cal.confirmationTests[i];
        o.role = "calibration target";
        for (const auto& t : w.main.targets)
            if (t.test == o.test && t.measuredCurve && o.measured.x.empty()) o.measured = *t.measuredCurve;
        o.simulated = cal.confirmationRuns[i].curve;
        r.overlays.push_back(std::move(o));
    }
    return r;
}

void attachOverlaysFromCache(CalibrationResults& r, const Study& study) {
    r.overlays.clear();
    if (r.folder.empty() || !r.json.contains("optimum")) return;
    std::set<std::string> heldOutTests, calibratedTests;
    for (const auto& v : r.json.value("validation", json::array())) heldOutTests.insert(v.value("test", ""));
    for (const auto& t : r.json.value("targets", json::array())) {
        const std::string id = t.value("id", "");
        calibratedTests.insert(id.substr(0, id.find('.')));
    }
    // The calibration writes the curves it compared into calibration/curves/:
    // <test>_predicted.csv (a held-out test, from its fold) and
    // <test>_simulated.csv (a calibration target, at the optimum).
    std::set<int> fromFiles;
    std::error_code fec;
    for (const auto* tests : {&heldOutTests, &calibratedTests})
        for (const auto& test : *tests) {
            const bool held = tests == &heldOutTests;
            const auto sim = r.folder / "curves" / (test + (held ? "_predicted.csv" : "_simulated.csv"));
            if (!std::filesystem::exists(sim, fec)) continue;
            try {
                CalibrationOverlay o;
                o.test = test;
                o.role = held ? "validation" : "calibration target";
                o.simulated = readCurveCsv(sim, kindOfLabel(test));
                const auto meas = r.folder / "curves" / (test + "_measured.csv");
                if (std::filesystem::exists(meas, fec)) o.measured = readCurveCsv(meas, kindOfLabel(test));
                else if (const Curve* m = firstCurveOf(study, kindOfLabel(test))) o.measured = *m;
                if (!held) fromFiles.insert(static_cast<int>(kindOfLabel(test)));
                r.overlays.push_back(std::move(o));
            } catch (const Error&) {
                continue;  // a calibration target falls back to the run cache below
            }
        }
    const auto optimum = r.json["optimum"].value("values", json::object()).get<std::map<std::string, double>>();
    const auto cache = r.folder / "cache";
    std::error_code ec;
    const auto sortOverlays = [&r] {
        std::sort(r.overlays.begin(), r.overlays.end(), [](const CalibrationOverlay& a, const CalibrationOverlay& b) {
            return a.role != b.role ? a.role > b.role : a.test < b.test;  // validation first
        });
    };
    if (!std::filesystem::is_directory(cache, ec)) return sortOverlays();
    // A calibration target without its curve file: the run at the optimum in
    // the cache. Sorted file names: the same entry is picked every time.
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(cache, ec))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::set<int> done = fromFiles;
    for (const auto& f : files) {
        try {
            const json entry = json::parse(readFile(f));
            const json key = json::parse(entry.at("key").get<std::string>());
            if (!sameValues(key.at("parameters").at("values"), optimum)) continue;
            const int kind = key.at("protocol").at("kind").get<int>();
            if (done.count(kind)) continue;
            std::string test;
            for (const auto& name : {"tension", "torsion", "bending"})
                if (static_cast<int>(kindOfLabel(name)) == kind) test = name;
            if (!calibratedTests.count(test)) continue;
            const json& c = entry.at("result").at("curve");
            CalibrationOverlay o;
            o.test = test;
            o.role = "calibration target";
            o.simulated.xAxis = axisFromJson(c.at("x_axis"));
            o.simulated.yAxis = axisFromJson(c.at("y_axis"));
            o.simulated.x = c.at("x").get<std::vector<double>>();
            o.simulated.y = c.at("y").get<std::vector<double>>();
            if (const Curve* m = firstCurveOf(study, kindOfLabel(test))) o.measured = *m;
            done.insert(kind);
            r.overlays.push_back(std::move(o));
        } catch (const std::exception&) {
            continue;  // an unreadable cache entry is the cache's business (it reruns it), not an overlay
        }
    }
    sortOverlays();
}

}  // namespace petiolab::app
