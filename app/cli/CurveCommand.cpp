#include "app/cli/CurveCommand.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/CurveCsv.h"
#include "core/Error.h"
#include "core/TestKindTraits.h"
#include "fitting/curves/CurveAnalysis.h"

namespace petiolab::app {

namespace {

struct CurveCliOptions {
    std::filesystem::path file;
    std::string kind;
    bool json = false;
    bool noModels = false;
    std::optional<double> lengthMm;
    std::optional<double> kMm4;
    std::string kLabel = "user";
    std::optional<double> windowFrom;
    std::optional<double> windowTo;
    double dropFraction = 0.3;
};

std::string number(const nlohmann::json& v, int precision = 5) {
    if (!v.is_number()) return "-";
    std::ostringstream s;
    s << std::setprecision(precision) << v.get<double>();
    return s.str();
}

void row(std::ostream& out, const std::string& name, const std::string& value, const std::string& unit) {
    out << "  " << std::left << std::setw(26) << name << std::right << std::setw(14) << value << " " << unit
        << "\n";
}

void printModel(std::ostream& out, const nlohmann::json& m, const std::string& slopeKey,
                const std::string& slopeUnit) {
    if (m.is_null()) return;
    if (!m.at("name").is_string()) {
        out << "model: none (" << m.value("reason", "") << ")\n";
        return;
    }
    out << "model: " << m.at("name").get<std::string>() << "  " << m.value("formula", "") << "\n";
    out << "  chosen because " << m.value("reason", "") << "\n";
    out << "  " << std::left << std::setw(34) << "parameter" << std::right << std::setw(12) << "value"
        << std::setw(12) << "SE" << std::setw(26) << "95 % CI" << "\n";
    // In model order (JSON objects are sorted by key).
    std::vector<std::pair<std::size_t, std::string>> order;
    for (const auto& [key, p] : m.at("parameters").items()) order.emplace_back(p.value("index", 0u), key);
    std::sort(order.begin(), order.end());
    for (const auto& [index, key] : order) {
        (void)index;
        const auto& p = m.at("parameters").at(key);
        std::ostringstream ci;
        ci << "[" << number(p.at("ci_low")) << ", " << number(p.at("ci_high")) << "]";
        out << "  " << std::left << std::setw(34) << (key + " (" + p.value("unit", "") + ")") << std::right
            << std::setw(12) << number(p.at("value")) << std::setw(12) << number(p.at("se"), 3)
            << std::setw(26) << ci.str() << "\n";
    }
    out << "  AIC " << number(m.at("AIC"), 6) << "  AICc " << number(m.at("AICc"), 6) << "  BIC "
        << number(m.at("BIC"), 6) << "  initial slope " << number(m.at(slopeKey)) << " " << slopeUnit << "\n";
    for (const auto& c : m.at("candidates"))
        if (c.at("name") != m.at("name"))
            out << "  also fitted: " << c.at("name").get<std::string>() << " (AICc " << number(c.at("AICc"), 6)
                << ", weight " << number(c.at("akaike_weight"), 3) << ")\n";
}

void printTorsion(std::ostream& out, const nlohmann::json& j) {
    out << "torsion: " << j.value("file", "") << (j.at("sign") == -1 ? "  (negative torque: magnitudes analysed)" : "")
        << "\n";
    row(out, "slope b", number(j.at("slope_Nmm_per_rad")) + " ± " + number(j.at("slope_se_Nmm_per_rad"), 3),
        "N·mm/rad");
    row(out, "linear window", number(j.at("linear_from_deg"), 4) + " – " + number(j.at("linear_to_deg"), 4),
        std::string("° (") + (j.value("linear_automatic", true) ? "automatic" : "user") + ")");
    row(out, "linear R²", number(j.at("linear_r2"), 6), "");
    row(out, "peak torque", number(j.at("peak_torque_Nmm")), "N·mm");
    row(out, "angle at peak", number(j.at("angle_at_peak_deg"), 4), "°");
    row(out, "failure angle", j.at("failure_angle_deg").is_null() ? "none" : number(j.at("failure_angle_deg"), 4),
        j.at("failure_angle_deg").is_null() ? "(no sharp drop)" : "°");
    if (j.contains("G_MPa"))
        row(out, "G = L b / K", number(j.at("G_MPa")) + " ± " + number(j.at("G_se_MPa"), 3),
            "MPa (K " + number(j.at("K_mm4")) + " mm⁴, " + j.at("K_label").get<std::string>() + ")");
    printModel(out, j.at("model"), "initial_slope_Nmm_per_rad", "N·mm/rad");
}

void printForce(std::ostream& out, const nlohmann::json& j) {
    out << j.at("kind").get<std::string>() << ": " << j.value("file", "") << "\n";
    row(out, "stiffness", number(j.at("stiffness_N_per_mm")) + " ± " + number(j.at("stiffness_se_N_per_mm"), 3),
        "N/mm");
    row(out, "linear window", number(j.at("linear_from_mm"), 4) + " – " + number(j.at("linear_to_mm"), 4),
        std::string("mm (") + (j.value("linear_automatic", true) ? "automatic" : "user") + ")");
    row(out, "linear R²", number(j.at("linear_r2"), 6), "");
    row(out, "peak force", number(j.at("peak_force_N")), "N");
    row(out, "displacement at peak", number(j.at("displacement_at_peak_mm"), 4), "mm");
    row(out, "fracture", j.at("fracture_displacement_mm").is_null() ? "none" : number(j.at("fracture_displacement_mm"), 4),
        j.at("fracture_displacement_mm").is_null() ? "(no sharp drop)" : "mm");
    row(out, "work to peak", number(j.at("work_to_peak_Nmm")), "N·mm");
    printModel(out, j.at("model"), "initial_slope_N_per_mm", "N/mm");
}

}  // namespace

namespace {

std::vector<std::string> kindNames() {
    std::vector<std::string> names;
    for (TestKind k : allTestKinds()) names.emplace_back(traitsOf(k).name);
    return names;
}

}  // namespace

void addCurveCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<CurveCliOptions>();
    auto* cmd = app.add_subcommand("curve", "Analyse one test curve: linear slope, peak, failure, full-curve model fits");
    cmd->add_option("file", o->file, "Curve CSV (header with units, e.g. 'Angle (°)', 'Torque [N·mm]')")
        ->required();
    cmd->add_option("--kind", o->kind, "Test kind: " + testKindChoices())->required()->check(CLI::IsMember(kindNames()));
    cmd->add_flag("--json", o->json, "Print the features as JSON on stdout");
    cmd->add_option("--length-mm", o->lengthMm, "Specimen length L (mm), for G = L b / K (torsion)")
        ->check(checks::positive());
    cmd->add_option("--K-mm4", o->kMm4, "Torsion constant K (mm⁴), for G = L b / K (torsion)")
        ->check(checks::positive());
    cmd->add_option("--K-label", o->kLabel, "Which K was given: user, K_thin, K_saint_venant, J")->capture_default_str();
    cmd->add_option("--window-from", o->windowFrom,
                    "Start of a user linear window: degrees for torsion, mm for tension/bending")
        ->check(checks::finite());
    cmd->add_option("--window-to", o->windowTo, "End of the user linear window (same unit as --window-from)")
        ->check(checks::finite());
    cmd->add_option("--drop-fraction", o->dropFraction, "Failure = a fall of this fraction of the peak")
        ->check(checks::openBetween(0.0, 1.0))
        ->capture_default_str();
    cmd->add_flag("--no-models", o->noModels, "Skip the full-curve model fits");
    cmd->callback([o, &ctx] {
        const TestKind kind = parseTestKind(o->kind);
        if (o->windowFrom.has_value() != o->windowTo.has_value())
            throw UsageError("give both --window-from and --window-to, or neither");
        if (!traitsOf(kind).angular && (o->lengthMm || o->kMm4))
            throw UsageError("--length-mm and --K-mm4 apply to torsion curves only");
        if (o->lengthMm.has_value() != o->kMm4.has_value())
            throw UsageError("the torsional modulus needs both --length-mm and --K-mm4");
        if (!(o->dropFraction > 0 && o->dropFraction < 1)) throw UsageError("--drop-fraction must lie in (0, 1)");

        fitting::CurveAnalysisOptions opts;
        opts.fitModels = !o->noModels;
        opts.dropFraction = o->dropFraction;
        if (o->lengthMm) opts.length_m = *o->lengthMm * 1e-3;
        if (o->kMm4) opts.K_m4 = *o->kMm4 * 1e-12;
        opts.kLabel = o->kLabel;
        if (o->windowFrom) {
            if (traitsOf(kind).angular) {
                opts.angleWindowFrom_rad = *o->windowFrom * std::numbers::pi / 180.0;
                opts.angleWindowTo_rad = *o->windowTo * std::numbers::pi / 180.0;
            } else {
                opts.displacementWindowFrom_m = *o->windowFrom * 1e-3;
                opts.displacementWindowTo_m = *o->windowTo * 1e-3;
            }
        }

        ctx.feedback.setLabel(o->file.filename().string());
        const Curve curve = readCurveCsv(o->file, kind);
        nlohmann::json j;
        if (traitsOf(kind).angular)
            j = fitting::analyseTorsion(curve, opts, ctx.feedback);
        else
            j = fitting::analyseForce(curve, kind, opts, ctx.feedback);
        j["file"] = o->file.string();
        if (o->json) {
            ctx.out << j.dump(2) << "\n";
        } else {
            if (traitsOf(kind).angular)
                printTorsion(ctx.out, j);
            else
                printForce(ctx.out, j);
        }
        for (const auto& w : j.at("warnings")) ctx.feedback.warning(w.get<std::string>());
    });
}

}  // namespace petiolab::app
