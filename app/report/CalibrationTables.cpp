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
        {"bond_disk_scale", "R_B/r (–)"}};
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

ReportTable calibrationAnovaTable(const CalibrationResults& r, const std::string& stage, const std::string& id) {
    ReportTable t;
    t.title = "ANOVA, " + stage + " (" + id + ")";
    t.headers = {"source", "SS", "df", "MS", "F", "p"};
    const json* f = r.fit(stage, id);
    if (!f || !f->contains("anova")) {
        t.rows.push_back({"no ANOVA in the results", "", "", "", "", ""});
        return t;
    }
    for (const auto& row : (*f)["anova"])
        t.rows.push_back({field(row, "source"), field(row, "ss"), field(row, "df"), field(row, "ms"), field(row, "F"),
                          field(row, "p")});
    return t;
}

ReportTable calibrationCoefficientTable(const CalibrationResults& r, const std::string& stage, const std::string& id) {
    ReportTable t;
    t.headers = {"term", "coefficient (coded)", "SE", "t", "p", "VIF"};
    const json* f = r.fit(stage, id);
    if (!f) {
        t.title = "Coefficients, " + stage + " (" + id + ")";
        return t;
    }
    t.title = "Coefficients, " + stage + " (" + id + "): R² " + field(*f, "r2") + ", adj. R² " + field(*f, "adj_r2") +
              ", pred. R² " + field(*f, "pred_r2") + ", σ " + field(*f, "sigma");
    for (const auto& row : f->value("terms", json::array()))
        t.rows.push_back({field(row, "name"), field(row, "coef"), field(row, "se"), field(row, "t"), field(row, "p"),
                          field(row, "vif")});
    return t;
}

ReportTable lenthTable(const CalibrationResults& r, const std::string& id) {
    ReportTable t;
    t.headers = {"factor", "effect", "|effect|", "t ratio", "> ME", "> SME", "Pareto rank"};
    const json* l = r.lenth(id);
    if (!l) {
        t.title = "Lenth's method: not available for " + id;
        return t;
    }
    t.title = "Screening effects, Lenth's method (" + id + "): PSE " + field(*l, "pse") + ", ME " + field(*l, "me") +
              ", SME " + field(*l, "sme") + ", α " + field(*l, "alpha");
    for (const auto& e : (*l)["effects"])
        t.rows.push_back({field(e, "name"), field(e, "effect"), formatNumber(std::abs(e.value("effect", 0.0))),
                          field(e, "t_ratio"), field(e, "exceeds_me"), field(e, "exceeds_sme"), field(e, "pareto_rank")});
    return t;
}

ReportTable steepestPathTable(const CalibrationResults& r) {
    ReportTable t;
    t.title = "Steepest path on the relative error";
    t.headers = {"step", "error %", "best"};
    if (!r.json.contains("steepest") || !r.json["steepest"].contains("steps")) return t;
    const json& s = r.json["steepest"];
    const int best = s.value("best_step", -1);
    std::vector<std::string> names;
    if (!s["steps"].empty())
        for (const auto& [k, v] : s["steps"][0]["actual"].items()) names.push_back(k);
    for (const auto& n : names) t.headers.insert(t.headers.end() - 2, n);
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
    t.headers = {"factor", "calibrated value (SI)", "set by", "coded -1 (SI)", "coded +1 (SI)"};
    if (!r.json.contains("optimum")) return t;
    const json& values = r.json["optimum"]["values"];
    auto codings = [&](const char* key) {
        std::map<std::string, std::pair<double, double>> m;
        for (const auto& c : r.json.value(key, json::array()))
            m[c.value("name", "")] = {c.value("low", 0.0), c.value("high", 0.0)};
        return m;
    };
    const auto ccd = codings("ccd_coding");
    // The strength stage (when no bond broke at the CCD optimum) refits the
    // normal stiffness and both strengths: its values are the final ones.
    const auto strength = codings("strength_coding");
    // The calibration's factors are the screening design's; the rest of the
    // parameter set is the base preset and is not listed.
    std::vector<std::string> factors;
    if (r.json["screening"].contains("design"))
        for (const auto& f : r.json["screening"]["design"]["factors"]) factors.push_back(f.value("name", ""));
    for (const auto& f : factors) {
        std::vector<std::string> row{f, values.contains(f) ? jsonCell(values[f]) : "–"};
        const auto s = strength.find(f);
        const auto c = ccd.find(f);
        if (s != strength.end()) {
            row.insert(row.end(), {"strength stage", formatNumber(s->second.first), formatNumber(s->second.second)});
        } else if (c != ccd.end()) {
            row.insert(row.end(), {"CCD", formatNumber(c->second.first), formatNumber(c->second.second)});
        } else {
            row.insert(row.end(), {"held at its screening mid value", "–", "–"});
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

ReportTable solutionsTable(const CalibrationResults& r) {
    ReportTable t;
    t.title = "Optimiser solutions (ranked)";
    t.headers = {"rank"};
    std::vector<std::string> names;
    for (const auto& c : r.json.value("ccd_coding", json::array())) names.push_back(c.value("name", ""));
    for (const auto& n : names) t.headers.push_back(n + " (coded)");
    for (const auto& n : names) t.headers.push_back(n);
    for (const char* h : {"predicted", "desirability", "distance from centre", "on boundary"}) t.headers.push_back(h);
    if (!r.json.contains("solutions")) return t;
    int rank = 1;
    for (const auto& s : r.json["solutions"].value("solutions", json::array())) {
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
    t.headers = {"target", "measured", "simulated", "R_f %"};
    if (!r.json.contains("confirmation")) return t;
    const json& c = r.json["confirmation"];
    for (const auto& target : r.json.value("targets", json::array())) {
        const std::string id = target.value("id", "");
        t.rows.push_back({id, field(target, "measured"),
                          c["simulated"].contains(id) ? jsonCell(c["simulated"][id]) : "–",
                          c["relative_error_percent"].contains(id) ? jsonCell(c["relative_error_percent"][id], 3) : "–"});
    }
    return t;
}

ReportTable validationTable(const CalibrationResults& r) {
    ReportTable t;
    t.title = "Validation on held-out tests, beside the study's own errors (Zhang et al. 2025)";
    t.headers = {"test", "feature", "measured", "simulated", "R_f %", "R_k", "study R_f %", "study R_k", "verdict"};
    for (const auto& v : r.json.value("validation", json::array())) {
        const std::string test = v.value("test", "");
        std::string verdict = "no published error";
        if (v.contains("beats_study") && v["beats_study"].is_boolean())
            verdict = v["beats_study"].get<bool>() ? "we beat the study" : "WE DO NOT BEAT THE STUDY";
        t.rows.push_back({test, field(v, "feature"), field(v, "measured"), field(v, "simulated"),
                          field(v, "R_f_percent", 3), field(v, "R_k", 3), field(v, "study_R_f_percent"), studyRk(test),
                          verdict});
    }
    return t;
}

}  // namespace petiolab::app
