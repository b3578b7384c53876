#include "app/workflow/AnalysisTables.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <sstream>

#include "app/workflow/StudyAnalysis.h"
#include "core/AtomicFile.h"
#include "core/TestKindTraits.h"

namespace petiolab::app {

using nlohmann::json;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string num(double v, int digits = 6) {
    if (!std::isfinite(v)) return "";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

std::string opt(const std::optional<double>& v, double scale = 1.0, int digits = 6) {
    return v ? num(*v * scale, digits) : "";
}

// CSV cell: quoted when it holds a separator, quote or newline.
std::string cell(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& w : v) s += (s.empty() ? "" : " | ") + w;
    return s;
}

std::string modelName(const fitting::CurveFeatures& c) {
    if (!c.models || !c.models->best()) return "";
    return c.models->best()->name;
}

}  // namespace

json testAnalysisToJson(const TestAnalysis& t) {
    json j{{"test", t.testId},       {"specimen", t.specimenId}, {"kind", toString(t.kind)},
           {"part", t.part},         {"moisture_group", t.moistureGroup}, {"direction", t.direction}};
    if (t.torsion) j["features"] = *t.torsion;
    if (t.force) j["features"] = *t.force;
    if (t.K_m4) {
        j["K_mm4"] = *t.K_m4 * 1e12;
        j["K_source"] = toString(t.kSource);
    }
    if (t.G_Pa) j["G_MPa"] = *t.G_Pa * 1e-6;
    j["warnings"] = t.warnings;
    if (!t.error.empty()) j["error"] = t.error;
    return j;
}

json analysisToJson(const StudyAnalysisResult& r) {
    json j;
    j["tests"] = json::array();
    for (const auto& t : r.tests) j["tests"].push_back(testAnalysisToJson(t));
    j["groups"] = json::array();
    for (const auto& g : r.groups) {
        json row{{"quantity", g.quantity}, {"test_kind", g.testKind}, {"part", g.part},
                 {"moisture_group", g.moistureGroup}, {"direction", g.direction}, {"n", g.n}};
        row["mean"] = std::isfinite(g.mean) ? json(g.mean) : json(nullptr);
        row["sd"] = std::isfinite(g.sd) ? json(g.sd) : json(nullptr);
        row["ci95_low"] = std::isfinite(g.ciLow) ? json(g.ciLow) : json(nullptr);
        row["ci95_high"] = std::isfinite(g.ciHigh) ? json(g.ciHigh) : json(nullptr);
        j["groups"].push_back(row);
    }
    j["anova"] = json::array();
    for (const auto& a : r.anovas) {
        json row{{"quantity", a.quantity}, {"design", a.design}};
        if (a.error.empty()) row["table"] = a.table;
        else row["error"] = a.error;
        j["anova"].push_back(row);
    }
    j["sections"] = r.sections;
    j["warnings"] = r.warnings;
    return j;
}

std::string torsionTestsCsv(const StudyAnalysisResult& r) {
    std::ostringstream o;
    o << "test,specimen,part,moisture_group,direction,slope_Nmm_per_rad,slope_se_Nmm_per_rad,linear_r2,"
         "linear_from_deg,linear_to_deg,peak_torque_Nmm,angle_at_peak_deg,failure_angle_deg,work_to_peak_Nmm,"
         "model,warnings,error\n";
    for (const auto& t : r.tests) {
        if (!traitsOf(t.kind).angular) continue;
        o << cell(t.testId) << "," << cell(t.specimenId) << "," << cell(t.part) << "," << cell(t.moistureGroup) << ","
          << cell(t.direction) << ",";
        if (t.torsion) {
            const auto& c = t.torsion->curve;
            o << num(c.linear.fit.slope * 1e3) << "," << num(c.linear.fit.slopeSe * 1e3) << "," << num(c.linear.fit.r2)
              << "," << num(c.linear.from * kRadToDeg) << "," << num(c.linear.to * kRadToDeg) << ","
              << num(c.peakY * 1e3) << "," << num(c.peakX * kRadToDeg) << ","
              << opt(t.torsion->failureAngle_rad(), kRadToDeg) << "," << num(c.workToPeak * 1e3) << ","
              << cell(modelName(c)) << ",";
        } else {
            o << ",,,,,,,,,,";
        }
        o << cell(joined(t.warnings)) << "," << cell(t.error) << "\n";
    }
    return o.str();
}

std::string forceTestsCsv(const StudyAnalysisResult& r) {
    std::ostringstream o;
    o << "test,specimen,kind,part,moisture_group,stiffness_N_per_mm,stiffness_se_N_per_mm,linear_r2,"
         "peak_force_N,displacement_at_peak_mm,fracture_displacement_mm,work_to_peak_Nmm,model,warnings,error\n";
    for (const auto& t : r.tests) {
        if (traitsOf(t.kind).angular) continue;
        o << cell(t.testId) << "," << cell(t.specimenId) << "," << toString(t.kind) << "," << cell(t.part) << ","
          << cell(t.moistureGroup) << ",";
        if (t.force) {
            const auto& c = t.force->curve;
            o << num(c.linear.fit.slope * 1e-3) << "," << num(c.linear.fit.slopeSe * 1e-3) << "," << num(c.linear.fit.r2)
              << "," << num(c.peakY) << "," << num(c.peakX * 1e3) << ","
              << (c.failure ? num(c.failure->x * 1e3) : std::string()) << "," << num(c.workToPeak * 1e3) << ","
              << cell(modelName(c)) << ",";
        } else {
            o << ",,,,,,,,";
        }
        o << cell(joined(t.warnings)) << "," << cell(t.error) << "\n";
    }
    return o.str();
}

std::string moduliCsv(const StudyAnalysisResult& r) {
    std::ostringstream o;
    o << "test,specimen,part,moisture_group,direction,length_mm,slope_Nmm_per_rad,K_mm4,K_source,G_MPa,G_se_MPa\n";
    for (const auto& t : r.tests) {
        if (!traitsOf(t.kind).angular || !t.torsion || !t.torsion->modulus) continue;
        const auto& m = *t.torsion->modulus;
        o << cell(t.testId) << "," << cell(t.specimenId) << "," << cell(t.part) << "," << cell(t.moistureGroup) << ","
          << cell(t.direction) << "," << num(m.length_m * 1e3) << "," << num(m.slope_Nm_per_rad * 1e3) << ","
          << num(m.K_m4 * 1e12) << "," << cell(m.kLabel) << "," << num(m.G_Pa * 1e-6) << "," << num(m.G_se_Pa * 1e-6)
          << "\n";
    }
    return o.str();
}

std::string groupsCsv(const StudyAnalysisResult& r) {
    std::ostringstream o;
    o << "quantity,test_kind,part,moisture_group,direction,n,mean,sd,ci95_low,ci95_high\n";
    for (const auto& g : r.groups)
        o << g.quantity << "," << g.testKind << "," << cell(g.part) << "," << cell(g.moistureGroup) << ","
          << cell(g.direction) << "," << g.n << "," << num(g.mean) << "," << num(g.sd) << "," << num(g.ciLow) << ","
          << num(g.ciHigh) << "\n";
    return o.str();
}

std::string analysisSummaryText(const StudyAnalysisResult& r) {
    std::ostringstream o;
    int torsion = 0, force = 0, failed = 0, moduli = 0;
    for (const auto& t : r.tests) {
        (traitsOf(t.kind).angular ? torsion : force)++;
        failed += !t.error.empty();
        moduli += t.G_Pa.has_value();
    }
    o << "PetioLab study analysis\n";
    o << "  tests: " << r.tests.size() << " (" << torsion << " torsion, " << force << " tension/bending), "
      << failed << " could not be analysed, " << moduli << " moduli\n";
    std::set<std::string> kSources;
    for (const auto& t : r.tests)
        if (t.G_Pa) kSources.insert(toString(t.kSource));
    if (!kSources.empty()) {
        o << "  torsion constant K used: ";
        bool first = true;
        for (const auto& k : kSources) o << (first ? "" : ", ") << k, first = false;
        o << "\n";
    }
    char line[256];
    if (!r.sections.empty()) {
        o << "\nSections from the study's SEM images\n";
        std::snprintf(line, sizeof line, "  %-16s %10s %10s %12s %16s %8s  %s\n", "for", "A_mm2", "J_mm4", "K_thin_mm4",
                      "K_sv_mm4", "bundles", "scale from");
        o << line;
        for (auto it = r.sections.begin(); it != r.sections.end(); ++it) {
            const json& s = it.value();
            auto f = [&](const char* k) { return s.contains(k) && s[k].is_number() ? s[k].get<double>() : NAN; };
            std::snprintf(line, sizeof line, "  %-16s %10.4g %10.4g %12.4g %16.4g %7.1f%%  %s\n", it.key().c_str(),
                          f("area_mm2"), f("J_mm4"), f("K_thin_mm4"), f("K_saint_venant_mm4"), 100.0 * f("bundle_area_ratio"),
                          s.value("pixel_size_source", std::string("?")).c_str());
            o << line;
        }
    }
    o << "\nGroup means (mean ± SD, n, 95 % CI)\n";
    for (const auto& g : r.groups) {
        std::snprintf(line, sizeof line, "  %-18s %-8s %-7s %-4s %-6s %9.4g ± %-9.3g n=%-3d [%.4g, %.4g]\n", g.quantity.c_str(),
                      g.testKind.c_str(), g.part.c_str(), g.moistureGroup.c_str(), g.direction.c_str(), g.mean,
                      std::isfinite(g.sd) ? g.sd : 0.0, g.n, g.ciLow, g.ciHigh);
        o << line;
    }
    for (const auto& a : r.anovas) {
        o << "\nTwo-way ANOVA of " << a.quantity << ": " << a.design << "\n";
        if (!a.error.empty()) {
            o << "  not computed: " << a.error << "\n";
            continue;
        }
        if (a.table.contains("method")) o << "  method: " << a.table["method"].get<std::string>() << "\n";
        std::snprintf(line, sizeof line, "  %-22s %12s %5s %12s %9s %10s\n", "source", "SS", "df", "MS", "F", "p");
        o << line;
        for (const auto& row : a.table["rows"]) {
            auto f = [&](const char* k) { return row.contains(k) && row[k].is_number() ? row[k].get<double>() : NAN; };
            std::snprintf(line, sizeof line, "  %-22s %12.5g %5.0f %12.5g %9.4g %10.4g\n",
                          row["source"].get<std::string>().c_str(), f("SS"), f("df"), f("MS"), f("F"), f("p"));
            std::string s = line;
            for (const char* nan : {"nan", "-nan"})
                for (std::size_t p; (p = s.find(nan)) != std::string::npos;) s.replace(p, std::string(nan).size(), std::string(std::string(nan).size(), ' '));
            o << s;
        }
    }
    if (!r.warnings.empty()) {
        o << "\nProblems\n";
        for (const auto& w : r.warnings) o << "  " << w << "\n";
    }
    return o.str();
}

void writeStudyAnalysis(const StudyAnalysisResult& r, const std::filesystem::path& out) {
    // Each file is atomic; the summary is written last, so a folder with a
    // summary.txt of this run holds a complete set.
    writeFileAtomically(out / "torsion_tests.csv", torsionTestsCsv(r));
    writeFileAtomically(out / "force_tests.csv", forceTestsCsv(r));
    writeFileAtomically(out / "moduli.csv", moduliCsv(r));
    writeFileAtomically(out / "groups.csv", groupsCsv(r));
    // One document, held by name: anova.json used to loop over
    // analysisToJson(r)["anova"], a reference into a temporary destroyed
    // before the loop ran (it wrote [] or worse; issue 16).
    const json all = analysisToJson(r);
    writeFileAtomically(out / "anova.json", all.at("anova").dump(2) + "\n");
    writeFileAtomically(out / "analysis.json", all.dump(2) + "\n");
    writeFileAtomically(out / "summary.txt", analysisSummaryText(r));
}

}  // namespace petiolab::app
