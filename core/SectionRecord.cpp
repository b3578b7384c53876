#include "core/SectionRecord.h"

#include <cmath>

namespace petiolab {

namespace {

// A finite, positive number under `key` in `unitToSi` units, else nothing.
std::optional<double> positive(const nlohmann::json& rec, const char* key, double unitToSi) {
    const auto it = rec.find(key);
    if (it == rec.end() || !it->is_number()) return std::nullopt;
    const double v = it->get<double>();
    if (!std::isfinite(v) || v <= 0) return std::nullopt;
    return v * unitToSi;
}

constexpr double kMm = 1e-3, kMm2 = 1e-6, kMm4 = 1e-12;

}  // namespace

std::optional<double> SectionRecord::area() const {
    if (area_m2) return area_m2;
    if (U_m && t_m) return *U_m * *t_m;
    return std::nullopt;
}

SectionRecord sectionRecordFromJson(const nlohmann::json& rec) {
    SectionRecord s;
    if (!rec.is_object()) return s;
    s.K_m4 = positive(rec, "K_mm4", kMm4);
    s.K_saintVenant_m4 = positive(rec, "K_saint_venant_mm4", kMm4);
    s.K_thinWall_m4 = positive(rec, "K_thin_mm4", kMm4);
    s.J_m4 = positive(rec, "J_mm4", kMm4);
    s.area_m2 = positive(rec, "area_mm2", kMm2);
    s.U_m = positive(rec, "U_mm", kMm);
    s.t_m = positive(rec, "t_mm", kMm);
    if (const auto id = rec.find("image_id"); id != rec.end() && id->is_string()) s.imageId = id->get<std::string>();
    return s;
}

std::map<std::string, SectionRecord> storedSectionRecords(const Study& study) {
    std::map<std::string, SectionRecord> out;
    const auto sections = study.results.find("sections");
    if (sections == study.results.end() || !sections->is_object()) return out;
    for (auto it = sections->begin(); it != sections->end(); ++it) out.emplace(it.key(), sectionRecordFromJson(*it));
    return out;
}

std::optional<SectionRecord> storedSectionRecord(const Study& study, const std::string& key) {
    const auto sections = study.results.find("sections");
    if (sections == study.results.end() || !sections->is_object()) return std::nullopt;
    const auto it = sections->find(key);
    if (it == sections->end()) return std::nullopt;
    return sectionRecordFromJson(*it);
}

}  // namespace petiolab
