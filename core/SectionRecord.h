#pragma once
// One section result, typed: an analysed SEM image's (imaging's section JSON)
// or a record the lab stored in study.json (results.sections, keyed by
// specimen id or "part:NAME"). The analysis and the calibration read section
// constants through this, not by JSON key (issue 15), so a renamed key fails
// to compile here instead of silently falling back at run time.
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/Study.h"

namespace petiolab {

struct SectionRecord {
    // SI. A value is present only when the record holds a finite, positive
    // number for it (loadStudy refuses mistyped and negative ones); a thin-wall
    // K of 0 is a compact section's "no centre-line", so it is absent too.
    std::optional<double> K_m4;             // K_mm4: the record's torsion constant
    std::optional<double> K_saintVenant_m4;  // K_saint_venant_mm4: of the imaged section
    std::optional<double> K_thinWall_m4;     // K_thin_mm4: thin-wall estimate of the U
    std::optional<double> J_m4;              // J_mm4: polar second moment
    std::optional<double> area_m2;           // area_mm2
    std::optional<double> U_m;               // U_mm: developed length of the thin-wall U
    std::optional<double> t_m;               // t_mm: its wall thickness
    std::string imageId;                     // image_id, when it comes from an image

    // The section area: the record's own, else U × t of the thin-wall U (DESIGN.md).
    std::optional<double> area() const;
};

// Reads one record; anything but an object is an empty record.
SectionRecord sectionRecordFromJson(const nlohmann::json& record);

// The records a study stores under results.sections, by key (none: empty).
std::map<std::string, SectionRecord> storedSectionRecords(const Study& study);
// The one stored under `key` (a specimen id or "part:NAME"), if any: what a
// per-test lookup reads, without parsing every other record.
std::optional<SectionRecord> storedSectionRecord(const Study& study, const std::string& key);

}  // namespace petiolab
