#include "app/report/CalibrationTables.h"

#include <cmath>

namespace petiolab::app {

namespace {

using nlohmann::json;

std::string field(const json& row, const char* key, int digits = 4) {
    return row.contains(key) ? jsonCell(row[key], digits) : "–";
}

// The study's R_k is published for tension only (DESIGN.md section 1).
std::string studyRk(const std::string& test) { return test == "tension" ? "0.97" : "–"; }

}  // namespace

std::string jsonCell(const json& v, int digits) {
    if (v.is_null()) return "–";
    if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
    if (v.is_number_integer()) return std::to_string(v.get<long long>());
    if (v.is_number()) return formatNumber(v.get<double>(), digits);
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

std::string shortFactorName(const std::string& column) {
    // The study's symbols (DESIGN.md, Table 3), with the unit the value is in.
    static const std::pair<const char*, const char*> symbols[] = {
        {"bond_normal_stiffness_N_per_m3", "S_n (N/m³)"}, {"bond_shear_stiffness_N_per_m3", "S_t (N/m³)"},
        {"bond_normal_strength_Pa", "σ_max (Pa)"},        {"bond_shear_strength_Pa", "τ_max (Pa)"},
        {"bond_disk_scale", "R_B/r (–)"},                 {"shear_modulus_Pa", "G_contact (Pa)"}};
    const std::string suffix = "_coded";
    const bool coded = column.size() > suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0;
    const std::string base = coded ? column.substr(0, column.size() - suffix.size()) : column;
    for (const auto& [name, symbol] : symbols)
        if (base == name) {
            const std::string sym = symbol;
            return coded ? sym.substr(0, sym.find(' ')) + " coded" : sym;
        }
    if (column == "error_percent") return "error %";
    return column;
}

ReportTable calibrationStageTable(const CalibrationStageTable& s, const std::string& title) {
    ReportTable t;
    t.title = title;
    for (const auto& c : s.columns) t.headers.push_back(shortFactorName(c));
    for (std::size_t r = 0; r < s.text.size(); ++r) {
        std::vector<std::string> row;
        for (std::size_t c = 0; c < s.columns.size(); ++c) {
            const std::string& name = s.columns[c];
            // Identifiers are printed as written (a 64-bit seed is no double).
            if (name == "point" || name == "replicate" || name == "seed") row.push_back(s.text[r][c]);
            else row.push_back(formatNumber(s.values[r][c]));
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

ReportTable calibrationAnovaTable(const CalibrationResults& r, const std::string& stage, const std::string& design,
                                  const std::string& id) {
    ReportTable t;
    t.title = "ANOVA, " + stage + " stage, " + design + " (" + id + ")";
    t.headers = {"source", "SS", "df", "MS", "F", "p"};
    const json* f = r.fit(stage, design, id);
    if (!f || !f->contains("anova")) {
        t.rows.push_back({"no ANOVA in the results", "", "", "", "", ""});
        return t;
    }
    for (const auto& row : (*f)["anova"])
        t.rows.push_back({field(row, "source"), field(row, "ss"), field(row, "df"), field(row, "ms"), field(row, "F"),
                          field(row, "p")});
    return t;
}

ReportTable calibrationCoefficientTable(const CalibrationResults& r, const std::string& stage, const std::string& design,
                                        const std::string& id) {
    ReportTable t;
    t.headers = {"term", "coefficient (coded)", "SE", "t", "p", "VIF"};
    const json* f = r.fit(stage, design, id);
    const std::string what = stage + " stage, " + design + " (" + id + ")";
    if (!f) {
        t.title = "Coefficients, " + what;
        return t;
    }
    t.title = "Coefficients, " + what + ": R² " + field(*f, "r2") + ", adj. R² " + field(*f, "adj_r2") +
              ", pred. R² " + field(*f, "pred_r2") + ", σ " + field(*f, "sigma");
    for (const auto& row : f->value("terms", json::array()))
        t.rows.push_back({field(row, "name"), field(row, "coef"), field(row, "se"), field(row, "t"), field(row, "p"),
                          field(row, "vif")});
    return t;
}

ReportTable lenthTable(const CalibrationResults& r, const std::string& stage, const std::string& id) {
    ReportTable t;
    t.headers = {"factor", "effect", "|effect|", "t ratio", "> ME", "> SME", "Pareto rank"};
    const json* l = r.lenth(stage, id);
    if (!l) {
        t.title = "Lenth's method: not available for " + id + " (" + stage + " stage)";
        return t;
    }
    t.title = "Screening effects, Lenth's method (" + stage + " stage, " + id + "): PSE " + field(*l, "pse") +
              ", ME " + field(*l, "me") + ", SME " + field(*l, "sme") + ", α " + field(*l, "alpha");
    for (const auto& e : (*l)["effects"])
        t.rows.push_back({field(e, "name"), field(e, "effect"), formatNumber(std::abs(e.value("effect", 0.0))),
                          field(e, "t_ratio"), field(e, "exceeds_me"), field(e, "exceeds_sme"), field(e, "pareto_rank")});
    return t;
}

ReportTable steepestPathTable(const CalibrationResults& r, const std::string& stage) {
    ReportTable t;
    const json& st = r.stageJson(stage);
    t.title = "Steepest path on the relative error (" + stage + " stage)";
    t.headers = {"step", "error %", "best"};
    if (!st.contains("steepest") || !st["steepest"].contains("steps")) return t;
    const json& s = st["steepest"];
    if (s.value("best_step_outside_screening_range", false))
        t.title += ": its best step lies outside the screening range";
    const int best = s.value("best_step", -1);
    std::vector<std::string> names;
    if (!s["steps"].empty())
        for (const auto& [k, v] : s["steps"][0]["actual"].items()) names.push_back(k);
    for (const auto& n : names) t.headers.insert(t.headers.end() - 2, shortFactorName(n));
    for (const auto& step : s["steps"]) {
        std::vector<std::string> row{field(step, "step")};
        for (const auto& n : names) row.push_back(jsonCell(step["actual"][n]));
        row.push_back(field(step, "error_percent"));
        row.push_back(step.value("step", -2) == best ? "◀ best" : "");
        t.rows.push_back(std::move(row));
    }
    return t;
}

ReportTable optimumTable(const CalibrationResults& r) {
    ReportTable t;
    t.title = "Calibrated parameters";
    t.headers = {"factor", "calibrated (SI)", "set by", "start (SI)", "CCD low (SI)", "CCD high (SI)", "95 % interval",
                 "determined"};
    if (!r.json.contains("optimum")) return t;
    const json& values = r.json["optimum"]["values"];
    const json start = r.json.contains("start") ? r.json["start"].value("start", json::object()) : json::object();
    std::map<std::string, const json*> ident;
    if (r.json.contains("identifiability"))
        for (const auto& p : r.json["identifiability"]["parameters"]) ident[p.value("name", "")] = &p;
    for (const auto& stage : r.stageNames()) {
        const json& st = r.stageJson(stage);
        std::map<std::string, std::pair<double, double>> ccd;
        for (const auto& c : st.value("ccd_factors", json::array()))
            ccd[c.value("name", "")] = {c.value("low", 0.0), c.value("high", 0.0)};
        std::vector<std::string> factors;
        if (st.contains("screening") && st["screening"].contains("design"))
            for (const auto& f : st["screening"]["design"]["factors"]) factors.push_back(f.value("name", ""));
        for (const auto& f : factors) {
            std::vector<std::string> row{shortFactorName(f), values.contains(f) ? jsonCell(values[f]) : "–"};
            const auto c = ccd.find(f);
            row.push_back(c != ccd.end() ? stage + " CCD" : stage + " steepest path (not in the CCD)");
            row.push_back(start.contains(f) ? jsonCell(start[f]) : "–");
            row.push_back(c != ccd.end() ? formatNumber(c->second.first) : "–");
            row.push_back(c != ccd.end() ? formatNumber(c->second.second) : "–");
            if (ident.count(f) && ident[f]->contains("ci95")) {
                const auto& ci = (*ident[f])["ci95"];
                row.push_back("[" + jsonCell(ci[0], 3) + ", " + jsonCell(ci[1], 3) + "]");
                row.push_back(ident[f]->value("determined", false) ? "yes" : "NO");
            } else {
                row.insert(row.end(), {"–", "–"});
            }
            t.rows.push_back(std::move(row));
        }
    }
    return t;
}

ReportTable solutionsTable(const CalibrationResults& r, const std::string& stage) {
    ReportTable t;
    const json& st = r.stageJson(stage);
    t.title = "Optimiser solutions, " + stage + " stage (ranked; log-scale factors in log10)";
    t.headers = {"rank"};
    std::vector<std::string> names;
    for (const auto& c : st.value("ccd_coding", json::array())) names.push_back(c.value("name", ""));
    for (const auto& n : names) t.headers.push_back(shortFactorName(n) + " coded");
    for (const auto& n : names) t.headers.push_back(shortFactorName(n));
    for (const char* h : {"predicted", "desirability", "distance from centre", "on boundary"}) t.headers.push_back(h);
    if (!st.contains("solutions")) return t;
    int rank = 1;
    for (const auto& s : st["solutions"].value("solutions", json::array())) {
        std::vector<std::string> row{std::to_string(rank++)};
        for (const auto& c : s["coded"]) row.push_back(jsonCell(c));
        for (const auto& a : s["actual"]) row.push_back(jsonCell(a));
        row.push_back(field(s, "predicted"));
        row.push_back(field(s, "desirability"));
        row.push_back(field(s, "distance_from_centre"));
        row.push_back(field(s, "on_boundary"));
        t.rows.push_back(std::move(row));
    }
    return t;
}

ReportTable confirmationTable(const CalibrationResults& r) {
    ReportTable t;
    t.title = "Calibration targets: confirmation run at the optimum";
    t.headers = {"target", "measured", "± SE %", "n", "weight", "simulated", "R_f %"};
    if (!r.json.contains("confirmation")) return t;
    const json& c = r.json["confirmation"];
    for (const auto& target : r.json.value("targets", json::array())) {
        const std::string id = target.value("id", "");
        t.rows.push_back({id, field(target, "measured"),
                          formatNumber(100.0 * target.value("relative_standard_error", 0.0), 3),
                          field(target, "replicates"), field(target, "weight", 3),
                          c["simulated"].contains(id) ? jsonCell(c["simulated"][id]) : "–",
                          c["relative_error_percent"].contains(id) ? jsonCell(c["relative_error_percent"][id], 3) : "–"});
    }
    return t;
}

ReportTable validationTable(const CalibrationResults& r) {
    ReportTable t;
    t.title = "Validation, " + r.json.value("validation_kind", std::string("held-out tests")) +
              "; beside the study's own errors (Zhang et al. 2025)";
    t.headers = {"held out", "test", "feature", "measured", "predicted", "R_f %", "R_k", "study R_f %", "study R_k",
                 "verdict"};
    for (const auto& v : r.json.value("validation", json::array())) {
        const std::string test = v.value("test", "");
        std::string verdict = "no published error";
        if (v.contains("beats_study") && v["beats_study"].is_boolean())
            verdict = v["beats_study"].get<bool>() ? "we beat the study" : "WE DO NOT BEAT THE STUDY";
        t.rows.push_back({field(v, "held_out"), test, field(v, "feature"), field(v, "measured"), field(v, "simulated"),
                          field(v, "R_f_percent", 3), field(v, "R_k", 3), field(v, "study_R_f_percent"), studyRk(test),
                          verdict});
    }
    return t;
}

ReportTable startTable(const CalibrationResults& r) {
    ReportTable t;
    t.title = "Where the calibration started";
    t.headers = {"quantity", "value", "from"};
    if (r.json.contains("start")) {
        const json& s = r.json["start"];
        const json src = s.value("sources", json::object());
        auto row = [&](const char* name, const char* key, const char* source) {
            t.rows.push_back({name, field(s, key, 4), src.contains(source) ? jsonCell(src[source]) : "–"});
        };
        row("E (MPa)", "youngs_modulus_MPa", "E");
        row("G (MPa)", "shear_modulus_MPa", "G");
        row("tensile strength (MPa)", "tensile_strength_MPa", "sigma");
        row("shear strength (MPa)", "shear_strength_MPa", "tau");
        for (const auto& n : s.value("notes", json::array())) t.rows.push_back({"note", jsonCell(n), ""});
    }
    if (r.json.contains("effective_property_map")) {
        const json& m = r.json["effective_property_map"];
        t.rows.push_back({"packing: E / (S_n d) at S_t/S_n", jsonCell(m["E_per_Sn_d"]), jsonCell(m["alpha"])});
        t.rows.push_back({"packing: G / (S_n d)", jsonCell(m["G_per_Sn_d"]), "effective-property map"});
        t.rows.push_back({"packing: contact modulus / E", field(m, "contact_modulus_ratio", 3),
                          "where bending agrees with tension"});
        t.rows.push_back({"packing: bending / tensile strength", field(m, "bending_to_tensile_strength", 3),
                          "a continuum's is 1"});
        for (const auto& n : m.value("notes", json::array())) t.rows.push_back({"map note", jsonCell(n), ""});
    }
    t.rows.push_back({"particle size (mm)", field(r.json, "particle_diameter_mm", 4), "the study's mean section"});
    // Bound to a local: items() of value()'s temporary would dangle.
    const json sections = r.json.value("sections", json::object());
    for (const auto& [kind, sec] : sections.items())
        t.rows.push_back({kind + " model radius (mm)", field(sec, "radius_mm", 4), sec.value("source", std::string())});
    return t;
}

ReportTable identifiabilityTable(const CalibrationResults& r) {
    ReportTable t;
    t.headers = {"parameter", "value", "95 % interval", "determined", "why / what would determine it"};
    if (!r.json.contains("identifiability")) {
        t.title = "Identifiability: not computed (--no-identifiability)";
        return t;
    }
    const json& id = r.json["identifiability"];
    t.title = "Identifiability at the optimum: rank " + field(id, "rank") + " of " +
              std::to_string(id.value("singular_values", json::array()).size()) + ", condition number " +
              field(id, "condition_number", 3);
    for (const auto& p : id["parameters"]) {
        std::string ci = "–";
        if (p.contains("ci95")) ci = "[" + jsonCell(p["ci95"][0], 3) + ", " + jsonCell(p["ci95"][1], 3) + "]";
        t.rows.push_back({shortFactorName(p.value("name", "")), field(p, "value"), ci,
                          p.value("calibrated", true) ? (p.value("determined", false) ? "yes" : "NO") : "held",
                          p.value("note", std::string())});
    }
    for (const auto& f : r.json.value("folds", json::array()))
        for (const auto& u : f.value("undetermined", json::array()))
            t.rows.push_back({"without " + f.value("held_out", std::string()), "", "", "NO", jsonCell(u)});
    return t;
}

ReportTable curveShapeTable(const CalibrationResults& r) {
    ReportTable t;
    t.title = "Curve shape at the optimum (median over the lab's curves)";
    t.headers = {"test", "R_k", "curve distance %", "curves", "verdict"};
    for (const auto& s : r.json.value("curve_shape", json::array()))
        t.rows.push_back({field(s, "test"), field(s, "R_k", 3), formatNumber(100.0 * s.value("curve_distance", 0.0), 3),
                          field(s, "curves_compared"),
                          s.value("pass", false) ? "pass" : "FAIL: " + s.value("reason", std::string())});
    return t;
}

}  // namespace petiolab::app
