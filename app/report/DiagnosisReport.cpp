#include "app/report/DiagnosisReport.h"

#include <cmath>
#include <set>

#include "app/report/GapHeatMapFigure.h"
#include "app/report/HeldOutCurvesFigure.h"
#include "app/report/ShrinkFigure.h"
#include "core/AtomicFile.h"
#include "core/Error.h"

namespace petiolab::app {

namespace {

double number(const nlohmann::json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::optional<nlohmann::json> loadDiagnosis(const Study& study) {
    const auto file = study.folder / "diagnosis" / "diagnosis.json";
    if (study.folder.empty() || !std::filesystem::is_regular_file(file)) return std::nullopt;
    try {
        nlohmann::json j = nlohmann::json::parse(readFile(file));
        if (!j.is_object() || !j.contains("verdict")) throw Error("expected an object with a verdict");
        return j;
    } catch (const nlohmann::json::exception& e) {
        throw Error(std::string("not valid JSON: ") + e.what(), file.string());
    } catch (const Error& e) {
        throw Error(e.message(), file.string());
    }
}

ReportTable diagnosisRankingTable(const nlohmann::json& d) {
    ReportTable t;
    t.title = "Effects ranked (" + d.value("ranking_method", std::string("screening")) + ")";
    t.headers = {"effect", "held-out shrink (%)", "explained share (%)", "magnitude (x typical)", "± (x typical)",
                 "p adjusted", "beats the scatter", "note"};
    for (const auto& e : d.value("ranking", nlohmann::json::array())) {
        const bool testable = e.value("testable", true);
        std::string shrink = "not refitted";
        const nlohmann::json interval = e.value("held_out_interval", nlohmann::json::array());
        if (e.value("refitted", false) && interval.is_array() && interval.size() == 2 && interval[0].is_number() &&
            interval[1].is_number())
            shrink = formatNumber(100.0 * number(e, "held_out_shrink"), 3) + " (" +
                     formatNumber(100.0 * interval[0].get<double>(), 3) + " to " +
                     formatNumber(100.0 * interval[1].get<double>(), 3) + ")";
        t.rows.push_back({e.value("effect", std::string()), shrink,
                          testable ? formatNumber(100.0 * number(e, "explained_share"), 3) : "–",
                          testable ? formatNumber(number(e, "magnitude_of_typical"), 3) : "–",
                          testable ? formatNumber(number(e, "magnitude_se"), 2) : "–",
                          testable ? formatNumber(number(e, "p_adjusted"), 2) : "–",
                          e.value("beats_scatter", false) ? "yes" : "no", e.value("note", std::string())});
    }
    return t;
}

ReportTable diagnosisLimitsTable(const nlohmann::json& d) {
    ReportTable t;
    t.title = "What these tests cannot tell";
    t.headers = {"effect(s)", "why"};
    for (const auto& n : d.value("not_testable", nlohmann::json::array()))
        t.rows.push_back({n.value("effect", std::string()), "not testable: " + n.value("why", std::string())});
    for (const auto& p : d.value("not_separable", nlohmann::json::array()))
        t.rows.push_back({p.value("a", std::string()) + " and " + p.value("b", std::string()),
                          "not separable: their signatures point the same way (cosine " +
                              formatNumber(number(p, "cosine"), 3) + ")"});
    return t;
}

ReportTable diagnosisShrinkTable(const nlohmann::json& d) {
    ReportTable t;
    const nlohmann::json s = d.value("shrink_summary", nlohmann::json::object());
    t.title = "Held-out shrink with " + (s.contains("effect") && s["effect"].is_string() ? s["effect"].get<std::string>()
                                                                                          : std::string("no effect"));
    t.headers = {"group", "feature", "fold held out", "gap before", "gap after", "before (SE)", "after (SE)"};
    for (const auto& r : d.value("shrink", nlohmann::json::array())) {
        // A log cell's gap as a percentage of the lab's value; else in the feature's unit.
        const bool log = r.value("scale", std::string()) == "log";
        auto gap = [&](const char* key) {
            const double g = number(r, key);
            return log ? formatNumber(100.0 * (std::exp(g) - 1.0), 3) + " %" : formatNumber(g, 3);
        };
        std::string feature = r.value("feature", std::string());
        if (const std::string c = r.value("contrast", std::string()); !c.empty()) feature += " [" + c + "]";
        t.rows.push_back({r.value("test", std::string()), feature, r.value("fold", std::string()), gap("gap_before"),
                          gap("gap_after"), formatNumber(number(r, "z_before"), 3), formatNumber(number(r, "z_after"), 3)});
    }
    return t;
}

namespace {

// The control beside the shrink: the base parameters refitted alone.
std::string controlSentence(const nlohmann::json& d) {
    const auto c = d.find("shrink_control");
    if (c == d.end() || !c->is_object() || !c->contains("held_out") || !(*c)["held_out"].is_object()) return "";
    const nlohmann::json& h = (*c)["held_out"];
    const nlohmann::json interval = h.value("interval", nlohmann::json::array());
    if (!interval.is_array() || interval.size() != 2 || !interval[0].is_number() || !interval[1].is_number()) return "";
    return " Refitted alone, without any effect, the base parameters shrink it by " +
           formatNumber(100.0 * number(h, "shrink"), 3) + " % (" + formatNumber(100.0 * interval[0].get<double>(), 3) +
           " to " + formatNumber(100.0 * interval[1].get<double>(), 3) + " %): a verdict must do better than that.";
}

}  // namespace

std::string diagnosisShrinkSentence(const nlohmann::json& d) {
    const nlohmann::json s = d.value("shrink_summary", nlohmann::json::object());
    if (!s.is_object() || !s.contains("held_out"))
        return "No held-out shrink was measured" +
               (s.is_object() && s.contains("note") && s["note"].is_string() ? ": " + s["note"].get<std::string>() + "."
                                                                              : std::string("."));
    const nlohmann::json& h = s["held_out"];
    const nlohmann::json interval = h.value("interval", nlohmann::json::array());
    const std::string effect = s.value("effect", std::string());
    return "With " + effect + (s.value("is_verdict", false) ? " (the verdict)" : " (a candidate that is not the verdict)") +
           " refitted on the other tests, the gap on the " + std::to_string(h.value("cells", 0)) +
           " held-out cells (squared gaps over their standard errors, capped at 10) goes from " + formatNumber(number(h, "loss_before"), 3) +
           " to " + formatNumber(number(h, "loss_after"), 3) + ": a shrink of " +
           formatNumber(100.0 * number(h, "shrink"), 3) + " %" +
           (interval.is_array() && interval.size() == 2 && interval[0].is_number() && interval[1].is_number()
                ? " (" + formatNumber(100.0 * interval[0].get<double>(), 3) + " to " +
                      formatNumber(100.0 * interval[1].get<double>(), 3) + " %, bootstrap over the held-out specimens)"
                : std::string()) +
           "." + controlSentence(d);
}

void addDiagnosisSection(ReportDocument& doc, const nlohmann::json& d) {
    doc.heading("Sim-to-real gap diagnosis");
    const nlohmann::json gap = d.value("gap_map", nlohmann::json::object());
    doc.paragraph("Verdict: " + d.value("verdict", std::string("none")) + ". The gap map compares " +
                  std::to_string(gap.value("cells", nlohmann::json::array()).size()) +
                  " cells (test kind x specimen group x curve feature, and the contrasts the design allows); " +
                  std::to_string(gap.value("discrepant", 0)) + " of the " + std::to_string(gap.value("tested", 0)) +
                  " testable ones differ from the lab by more than the scatter at a false discovery rate of " +
                  formatNumber(100.0 * gap.value("false_discovery_rate", 0.05), 2) +
                  " % (Benjamini-Hochberg). The ranking is a screening from local sensitivities. " +
                  diagnosisShrinkSentence(d));
    doc.figure("Gap map: standardised gap of every cell (model minus lab over its standard error)",
               [gap](QCustomPlot& plot) { drawGapHeatMap(plot, gap, "Gap map"); }, 900, 640);
    doc.table(diagnosisRankingTable(d));
    if (!d.value("shrink", nlohmann::json::array()).empty()) {
        doc.figure("Held-out shrink: each held-out cell's gap before and after the effect, over its standard error",
                   [d](QCustomPlot& plot) { drawShrinkFigure(plot, d, "Held-out shrink"); }, 900, 640);
        doc.table(diagnosisShrinkTable(d));
    }
    // One held-out group per test kind: the lab's curve, the calibrated
    // model's and the model refitted with the effect without that group.
    std::set<std::string> kinds;
    for (const auto& e : d.value("held_out_curves", nlohmann::json::array()))
        if (e.is_object() && kinds.insert(e.value("kind", std::string())).second)
            doc.figure("Held-out " + e.value("kind", std::string("test")) + ": " + heldOutCurveLabel(e) +
                           ", measured vs calibrated vs refitted with " + e.value("effect", std::string("the effect")),
                       [e](QCustomPlot& plot) { drawHeldOutCurves(plot, e); }, 900, 560);
    doc.table(diagnosisLimitsTable(d));
}

}  // namespace petiolab::app
