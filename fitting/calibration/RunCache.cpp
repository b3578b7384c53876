#include "fitting/calibration/RunCache.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"

namespace petiolab::fitting {

namespace {

using nlohmann::json;

std::string hex16(std::uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

// Doubles as exact bit patterns' shortest round-trip text: nlohmann prints
// doubles with enough digits to round-trip, so equal inputs give equal keys.
json axisJson(const Axis& a) {
    return {{"quantity", a.quantity}, {"dimension", static_cast<int>(a.dimension)}, {"lab_unit", a.labUnit}};
}

Axis axisFrom(const json& j) {
    Axis a;
    a.quantity = j.at("quantity").get<std::string>();
    a.dimension = static_cast<Dimension>(j.at("dimension").get<int>());
    a.labUnit = j.at("lab_unit").get<std::string>();
    return a;
}

json resultJson(const SimulationResult& r) {
    json j;
    j["curve"] = {{"x_axis", axisJson(r.curve.xAxis)}, {"y_axis", axisJson(r.curve.yAxis)},
                  {"x", r.curve.x}, {"y", r.curve.y}};
    j["features"] = r.features;
    j["diagnostics"] = r.diagnostics;
    j["warnings"] = r.warnings;
    j["quasi_static"] = r.quasiStatic;
    return j;
}

SimulationResult resultFrom(const json& j) {
    SimulationResult r;
    const json& c = j.at("curve");
    r.curve.xAxis = axisFrom(c.at("x_axis"));
    r.curve.yAxis = axisFrom(c.at("y_axis"));
    r.curve.x = c.at("x").get<std::vector<double>>();
    r.curve.y = c.at("y").get<std::vector<double>>();
    r.features = j.at("features").get<std::map<std::string, double>>();
    r.diagnostics = j.at("diagnostics").get<std::map<std::string, double>>();
    r.warnings = j.at("warnings").get<std::vector<std::string>>();
    r.quasiStatic = j.value("quasi_static", true);
    return r;
}

}  // namespace

std::uint64_t fnv1a64(const std::string& text) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string runKeyText(const SimulationRequest& q, const std::string& solverVersion) {
    json j;
    j["solver"] = solverVersion;
    j["parameters"] = {{"values", q.parameters.values}, {"options", q.parameters.options}};
    json poly = json::array();
    for (const auto& [y, z] : q.specimen.sectionPolygon_m) poly.push_back({y, z});
    j["specimen"] = {{"length_m", q.specimen.length_m}, {"radius_m", q.specimen.radius_m},
                     {"polygon_m", poly}, {"radius_kind", q.specimen.radiusKind}};
    j["protocol"] = {{"kind", static_cast<int>(q.protocol.kind)}, {"rate", q.protocol.rateSi},
                     {"direction", static_cast<int>(q.protocol.direction)}, {"span_m", q.protocol.span_m},
                     {"end", q.protocol.endDisplacement}};
    // Only when given, so the keys of runs from before grips were recorded stay valid.
    if (q.protocol.grip_m > 0.0) j["protocol"]["grip_m"] = q.protocol.grip_m;
    if (q.protocol.extendUntilPeak > 1.0) j["protocol"]["extend_until_peak"] = q.protocol.extendUntilPeak;
    if (q.protocol.moisturePct >= 0.0) j["protocol"]["moisture_pct"] = q.protocol.moisturePct;
    j["seed"] = q.seed;
    j["preset"] = q.preset;
    return j.dump();  // std::map keys: sorted, so the text is canonical
}

std::filesystem::path RunCache::entryPath(const std::string& keyText) const {
    return folder_ / (hex16(fnv1a64(keyText)) + ".json");
}

std::optional<SimulationResult> RunCache::load(const std::string& keyText, std::string* problem) const {
    const auto path = entryPath(keyText);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return std::nullopt;
    auto fail = [&](const std::string& why) -> std::optional<SimulationResult> {
        if (problem) *problem = path.string() + ": " + why + "; the run is repeated";
        return std::nullopt;
    };
    try {
        const json j = json::parse(readFile(path));
        if (j.at("key").get<std::string>() != keyText) return fail("entry belongs to another input (hash collision)");
        const json& payload = j.at("result");
        if (hex16(fnv1a64(payload.dump())) != j.at("checksum").get<std::string>())
            return fail("checksum mismatch (corrupted entry)");
        return resultFrom(payload);
    } catch (const std::exception& e) {
        return fail(std::string("unreadable entry (") + e.what() + ")");
    }
}

void RunCache::store(const std::string& keyText, const SimulationResult& result) const {
    std::filesystem::create_directories(folder_);
    const json payload = resultJson(result);
    json j;
    j["key"] = keyText;
    j["checksum"] = hex16(fnv1a64(payload.dump()));
    j["result"] = payload;
    writeFileAtomically(entryPath(keyText), j.dump());
}

}  // namespace petiolab::fitting
