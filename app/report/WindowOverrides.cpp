#include "app/report/WindowOverrides.h"

#include <cmath>

#include "core/Error.h"
#include "core/TestKindTraits.h"

namespace petiolab::app {

namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

const TestRecord* findTest(const Study& study, const std::string& id) {
    for (const auto& t : study.tests)
        if (t.id == id) return &t;
    return nullptr;
}

}  // namespace

WindowOverrideMap readWindowOverrides(const Study& study) {
    WindowOverrideMap map;
    if (!study.results.is_object() || !study.results.contains("window_overrides")) return map;
    const auto& j = study.results["window_overrides"];
    const std::string where = (study.folder / "study.json").string() + ": results.window_overrides";
    if (!j.is_object()) throw Error(where + " must be an object of test id -> window");
    for (const auto& [id, w] : j.items()) {
        const TestRecord* t = findTest(study, id);
        if (t == nullptr) throw Error(where + "." + id + " names no test of the study");
        const bool torsion = traitsOf(t->kind).angular;
        const char* fromKey = torsion ? "from_deg" : "from_mm";
        const char* toKey = torsion ? "to_deg" : "to_mm";
        if (!w.is_object() || !w.contains(fromKey) || !w.contains(toKey) || !w[fromKey].is_number() ||
            !w[toKey].is_number())
            throw Error(where + "." + id + " needs numbers " + fromKey + " and " + toKey);
        const double k = torsion ? kRadPerDeg : 1e-3;
        map[id] = {w[fromKey].get<double>() * k, w[toKey].get<double>() * k};
    }
    return map;
}

void writeWindowOverrides(Study& study, const WindowOverrideMap& overrides) {
    if (!study.results.is_object()) study.results = nlohmann::json::object();
    if (overrides.empty()) {
        study.results.erase("window_overrides");
        return;
    }
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [id, w] : overrides) {
        const TestRecord* t = findTest(study, id);
        const bool torsion = t == nullptr || traitsOf(t->kind).angular;
        const double k = torsion ? 1.0 / kRadPerDeg : 1e3;
        j[id] = torsion ? nlohmann::json{{"from_deg", w.first * k}, {"to_deg", w.second * k}}
                        : nlohmann::json{{"from_mm", w.first * k}, {"to_mm", w.second * k}};
    }
    study.results["window_overrides"] = j;
}

}  // namespace petiolab::app
