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

namespace petiolab::app {

namespace {

using nlohmann::json;

const char* kStageNames[] = {"screening", "steepest", "ccd", "confirmation"};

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
    if (test == "torsion") return TestKind::Torsion;
    if (test == "tension") return TestKind::Tension;
    return TestKind::Bending;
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

std::vector<std::string> CalibrationResults::targetIds() const {
    std::vector<std::string> ids;
    if (json.contains("targets"))
        for (const auto& t : json["targets"])
            // Strength-stage targets have no screening or CCD surface of their own.
            if (t.value("stage", "calibration") != "strength") ids.push_back(t.value("id", ""));
    return ids;
}

std::vector<std::string> CalibrationResults::significantFactors() const {
    if (!json.contains("significant_factors")) return {};
    return json["significant_factors"].get<std::vector<std::string>>();
}

const nlohmann::json* CalibrationResults::fit(const std::string& stageName, const std::string& targetId) const {
    if (!json.contains(stageName) || !json[stageName].contains("targets")) return nullptr;
    const auto& t = json[stageName]["targets"];
    return t.contains(targetId) ? &t[targetId] : nullptr;
}

const nlohmann::json* CalibrationResults::lenth(const std::string& targetId) const {
    const nlohmann::json* f = fit("screening", targetId);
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
    if (!r.json.is_object() || !r.json.contains("screening"))
        throw Error(jsonFile.string() + ": not a calibration result (no \"screening\")");
    for (const char* s : kStageNames) {
        const auto file = folder / (std::string(s) + ".csv");
        r.stages.push_back(parseStageCsv(s, readFile(file), file.string()));
    }
    std::error_code ec;
    // Written only when the strength stage ran (no bond broke at the stiffness optimum).
    for (const char* s : {"strength", "strength_confirmation"}) {
        const auto file = folder / (std::string(s) + ".csv");
        if (std::filesystem::exists(file, ec)) r.stages.push_back(parseStageCsv(s, readFile(file), file.string()));
    }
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
    const fitting::CalibrationStage* stages[] = {&w.calibration.screening, &w.calibration.steepest, &w.calibration.ccd,
                                                 &w.calibration.confirmation};
    for (int i = 0; i < 4; ++i) r.stages.push_back(parseStageCsv(kStageNames[i], stages[i]->toCsv(), kStageNames[i]));
    r.summary = summaryText;
    std::set<std::string> seen;
    std::size_t k = 0;
    for (const auto& t : w.heldOut) {
        if (!seen.insert(t.test).second) continue;
        if (k >= w.validation.simulated.size()) break;
        CalibrationOverlay o;
        o.test = t.test;
        o.role = "validation";
        if (t.measuredCurve) o.measured = *t.measuredCurve;
        o.simulated = w.validation.simulated[k++].curve;
        r.overlays.push_back(std::move(o));
    }
    return r;
}

void attachOverlaysFromCache(CalibrationResults& r, const Study& study) {
    r.overlays.clear();
    if (r.folder.empty() || !r.json.contains("optimum")) return;
    std::set<std::string> heldOutTests, calibratedTests;
    if (r.json.contains("validation"))
        for (const auto& v : r.json["validation"]) heldOutTests.insert(v.value("test", ""));
    for (const auto& id : r.targetIds()) calibratedTests.insert(id.substr(0, id.find('.')));
    // Newer calibrations write the curves they compared into calibration/curves/.
    std::set<int> fromFiles;
    std::error_code fec;
    for (const auto* tests : {&heldOutTests, &calibratedTests})
        for (const auto& test : *tests) {
            const auto sim = r.folder / "curves" / (test + "_simulated.csv");
            if (!std::filesystem::exists(sim, fec)) continue;
            try {
                CalibrationOverlay o;
                o.test = test;
                o.role = tests == &heldOutTests ? "validation" : "calibration target";
                o.simulated = readCurveCsv(sim, kindOfLabel(test));
                const auto meas = r.folder / "curves" / (test + "_measured.csv");
                if (std::filesystem::exists(meas, fec)) o.measured = readCurveCsv(meas, kindOfLabel(test));
                else if (const Curve* m = firstCurveOf(study, kindOfLabel(test))) o.measured = *m;
                fromFiles.insert(static_cast<int>(kindOfLabel(test)));
                r.overlays.push_back(std::move(o));
            } catch (const Error&) {
                continue;  // fall back to the run cache below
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
    // Sorted file names: the same entry is picked every time.
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(cache, ec))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    const std::set<std::string>& heldOut = heldOutTests;
    const std::set<std::string>& calibrated = calibratedTests;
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
            if (!heldOut.count(test) && !calibrated.count(test)) continue;
            const json& c = entry.at("result").at("curve");
            CalibrationOverlay o;
            o.test = test;
            o.role = heldOut.count(test) ? "validation" : "calibration target";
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
