#include "imaging/SectionResult.h"

#include <cmath>
#include <sstream>

namespace petiolab::imaging {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Internal lengths are metres when the scale is known, pixels otherwise.
struct Out {
    double len;  // factor to "mm" (or px)
    double l(double v) const { return v * len; }
    double a(double v) const { return v * len * len; }
    double i4(double v) const { return v * len * len * len * len; }
};
Out outUnits(const SectionResult& r) { return Out{r.scaleKnown ? 1e3 : 1.0}; }

nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

void SectionResult::warn(const std::string& text) {
    for (const auto& w : warnings)
        if (w == text) return;
    warnings.push_back(text);
    if (quality == "ok") quality = "warning";
}

void to_json(nlohmann::json& j, const SectionResult& r) {
    const Out u = outUnits(r);
    const auto& g = r.geometry;
    j = nlohmann::json::object();
    j["image"] = r.image;
    j["units"] = r.scaleKnown ? "mm" : "px";
    if (r.scaleKnown) {
        j["pixel_size_um"] = r.scale.isSquare() ? nlohmann::json(r.scale.dx_m * 1e6)
                                                : nlohmann::json::array({r.scale.dx_m * 1e6, r.scale.dy_m * 1e6});
    } else {
        j["pixel_size_um"] = nullptr;
    }
    j["pixel_size_source"] = r.scale.source;
    j["area_mm2"] = u.a(g.area);
    j["centroid_mm"] = {u.l(g.centroid.x), u.l(g.centroid.y)};
    j["Iy_mm4"] = u.i4(g.Iy);
    j["Iz_mm4"] = u.i4(g.Iz);
    j["Iyz_mm4"] = u.i4(g.Iyz);
    j["I1_mm4"] = u.i4(g.I1);
    j["I2_mm4"] = u.i4(g.I2);
    j["principal_angle_deg"] = g.principalAngle * 180.0 / kPi;
    j["J_mm4"] = u.i4(g.J);
    j["r_eq_mm"] = u.l(g.rEq);
    j["r_equal_area_mm"] = u.l(g.rEqualArea);
    j["r_equal_J_mm"] = u.l(g.rEqualJ);
    j["perimeter_mm"] = u.l(g.perimeter);
    j["feret_max_mm"] = u.l(g.feretMax);
    j["feret_min_mm"] = u.l(g.feretMin);
    j["bundle_area_ratio"] = numberOrNull(r.bundleAreaRatio);
    j["bundle_count"] = static_cast<int>(r.bundles.size());
    j["centreline_mm"] = u.l(r.centreline.length);
    j["wall_thickness_mm"] = u.l(r.centreline.thicknessMean);
    j["wall_thickness_sd_mm"] = u.l(r.centreline.thicknessSd);
    j["K_thin_mm4"] = u.i4(r.KThin);
    j["K_saint_venant_mm4"] = r.torsion.solved ? nlohmann::json(u.i4(r.torsion.K)) : nlohmann::json(nullptr);
    j["quality"] = r.quality;
    j["warnings"] = r.warnings;
}

nlohmann::json detailsToJson(const SectionResult& r) {
    const Out u = outUnits(r);
    nlohmann::json bundles = nlohmann::json::array();
    for (const auto& b : r.bundles)
        bundles.push_back({{"label", b.label}, {"area_mm2", u.a(b.area)},
                           {"centroid_px", {b.centroidPx.x, b.centroidPx.y}},
                           {"equivalent_diameter_mm", u.l(b.equivalentDiameter)}});
    nlohmann::json rings = nlohmann::json::array();
    for (const auto& ring : r.radial)
        rings.push_back({{"inner_mm", u.l(ring.inner)}, {"outer_mm", u.l(ring.outer)},
                         {"section_area_mm2", u.a(ring.sectionArea)}, {"bundle_area_mm2", u.a(ring.bundleArea)},
                         {"bundle_area_ratio", ring.ratio}});
    nlohmann::json samples = nlohmann::json::array();
    for (const auto& s : r.centreline.samples)
        samples.push_back({{"px", {s.px.x, s.px.y}}, {"s_mm", u.l(s.s)}, {"thickness_mm", u.l(s.thickness)}});
    return {{"bundles", bundles},
            {"radial_rings", rings},
            {"wall_samples", samples},
            {"data_bar_top_row", r.dataBarTop},
            {"threshold", r.threshold},
            {"section_brighter", r.sectionBrighter},
            {"bundle_threshold", r.bundleThreshold},
            {"bundle_phase_separation_sd", numberOrNull(r.bundlePhaseSeparation)},
            {"bundle_phase_contrast", r.bundlePhaseContrast},
            {"torsion_cells", r.torsion.cells},
            {"torsion_holes", r.torsion.holes},
            {"centreline_endpoints", r.centreline.endpoints}, {"centreline_closed", r.centreline.closed}};
}

namespace {
const char* const kCsvKeys[] = {"image", "units", "pixel_size_um", "pixel_size_source", "area_mm2",
                                "centroid_y_mm", "centroid_z_mm", "Iy_mm4", "Iz_mm4", "Iyz_mm4", "I1_mm4",
                                "I2_mm4", "principal_angle_deg", "J_mm4", "r_eq_mm", "perimeter_mm",
                                "bundle_area_ratio", "bundle_count", "centreline_mm", "wall_thickness_mm",
                                "wall_thickness_sd_mm", "K_thin_mm4", "K_saint_venant_mm4", "quality",
                                "warnings"};

std::string csvQuote(const std::string& s) {
    if (s.find_first_of(",\"\n;") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}
}  // namespace

std::string csvHeader() {
    std::string h;
    for (const char* k : kCsvKeys) h += (h.empty() ? "" : ",") + std::string(k);
    return h + "\n";
}

std::string csvRow(const SectionResult& r) {
    nlohmann::json j = r;
    std::ostringstream row;
    row.precision(10);
    bool first = true;
    for (const char* k : kCsvKeys) {
        if (!first) row << ',';
        first = false;
        const std::string key = k;
        nlohmann::json v;
        if (key == "centroid_y_mm") v = j["centroid_mm"][0];
        else if (key == "centroid_z_mm") v = j["centroid_mm"][1];
        else if (key == "warnings") {
            std::string all;
            for (const auto& w : r.warnings) all += (all.empty() ? "" : "; ") + w;
            row << csvQuote(all);
            continue;
        } else v = j[key];
        if (v.is_null()) continue;
        if (v.is_string()) row << csvQuote(v.get<std::string>());
        else if (v.is_array()) row << csvQuote(v.dump());
        else row << v.dump();
    }
    return row.str() + "\n";
}

}  // namespace petiolab::imaging
