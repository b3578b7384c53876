#include "app/cli/RsmCommand.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include <cmath>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/DesignFileOptions.h"
#include "fitting/doe/ActualEquation.h"
#include "fitting/doe/CanonicalAnalysis.h"
#include "fitting/doe/LenthAnalysis.h"
#include "fitting/doe/RegressionAnova.h"

namespace petiolab::app {

namespace {

struct RsmCliOptions {
    DesignFileOptions file;
    std::string ss = "partial";
};

std::string num(double v, int precision = 6) {
    if (!std::isfinite(v)) return "-";
    std::ostringstream s;
    s << std::setprecision(precision) << v;
    return s.str();
}

bool isSecondOrder(const fitting::ModelSpec& m) {
    bool any = false;
    for (const auto& t : m.terms()) {
        if (t.degree() > 2) return false;
        if (t.degree() == 2) any = true;
    }
    return any;
}

void printHuman(std::ostream& out, const LoadedDesign& d, const fitting::RegressionAnova& anova,
                const fitting::LenthAnalysis* lenth, const fitting::CanonicalAnalysis* canonical) {
    const auto& f = d.fit;
    out << "Response " << d.data.responseName << " in " << d.data.file << ": " << f.runs() << " runs, "
        << f.parameters() << " coefficients\n\n";
    out << "ANOVA (" << (anova.type == fitting::SumOfSquares::Sequential ? "sequential" : "partial") << " SS)\n";
    out << std::left << std::setw(16) << "source" << std::right << std::setw(14) << "SS" << std::setw(5) << "df"
        << std::setw(14) << "MS" << std::setw(12) << "F" << std::setw(12) << "p" << "\n";
    for (const auto& r : anova.rows)
        out << std::left << std::setw(16) << r.source << std::right << std::setw(14) << num(r.ss) << std::setw(5)
            << r.df << std::setw(14) << num(r.ms) << std::setw(12) << num(r.F, 5) << std::setw(12) << num(r.p, 4)
            << "\n";
    out << "\nCoefficients (coded units)\n";
    out << std::left << std::setw(16) << "term" << std::right << std::setw(13) << "coef" << std::setw(12) << "SE"
        << std::setw(10) << "t" << std::setw(10) << "p" << std::setw(13) << "CI low" << std::setw(13) << "CI high"
        << std::setw(8) << "VIF" << "\n";
    for (const auto& c : f.coefficients())
        out << std::left << std::setw(16) << c.name << std::right << std::setw(13) << num(c.coef) << std::setw(12)
            << num(c.se, 4) << std::setw(10) << num(c.t, 4) << std::setw(10) << num(c.p, 4) << std::setw(13)
            << num(c.ciLow) << std::setw(13) << num(c.ciHigh) << std::setw(8) << num(c.vif, 3) << "\n";
    out << "\nFinal equation in actual units:\n";
    for (const auto& t : fitting::ActualEquation::of(f, d.data.coding).terms)
        out << "  " << (t.coef < 0 ? "- " : "+ ") << num(std::fabs(t.coef), 8)
            << (t.name == "Intercept" ? "" : " * " + t.name) << "\n";
    out << "\nR2 " << num(f.r2(), 4) << "  adj R2 " << num(f.adjR2(), 4) << "  pred R2 " << num(f.predR2(), 4)
        << "  adeq precision " << num(f.adeqPrecision(), 4) << "  std dev " << num(f.sigma(), 4) << "\n";
    if (lenth) {
        out << "\nLenth (unreplicated): PSE " << num(lenth->pse, 4) << "  ME " << num(lenth->me, 4) << "  SME "
            << num(lenth->sme, 4) << "\n";
        for (const auto& e : lenth->effects)
            out << "  " << std::left << std::setw(14) << e.name << std::right << std::setw(12) << num(e.effect)
                << (e.exceedsSME ? "  > SME" : e.exceedsME ? "  > ME" : "") << "\n";
    }
    if (canonical) {
        out << "\nCanonical analysis: " << fitting::toString(canonical->nature);
        if (canonical->hasStationaryPoint) {
            out << " at coded (";
            for (int i = 0; i < canonical->stationaryPoint.size(); ++i)
                out << (i ? ", " : "") << num(canonical->stationaryPoint(i), 4);
            out << "), actual (";
            for (int i = 0; i < canonical->stationaryPoint.size(); ++i)
                out << (i ? ", " : "") << num(d.data.coding[static_cast<std::size_t>(i)].toActual(canonical->stationaryPoint(i)));
            out << "), predicted " << num(canonical->stationaryResponse) << ", "
                << (canonical->insideRegion ? "inside" : "outside") << " the region";
        }
        out << "\n  eigenvalues:";
        for (int i = 0; i < canonical->eigenvalues.size(); ++i) out << " " << num(canonical->eigenvalues(i), 5);
        out << "\n";
    }
}

}  // namespace

void addRsmCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<RsmCliOptions>();
    auto* cmd = app.add_subcommand("rsm", "Fit a response-surface model to a design file: coefficients, ANOVA, diagnostics");
    addDesignFileOptions(*cmd, o->file, "auto");
    cmd->add_option("--ss", o->ss, "Sums of squares: sequential (Type I) or partial (Type III)")
        ->check(CLI::IsMember({"sequential", "partial"}))
        ->capture_default_str();
    cmd->add_option("--confidence", o->file.confidence, "Confidence level of the coefficient intervals")
        ->check(checks::openBetween(0.0, 1.0))
        ->capture_default_str();
    cmd->callback([o, &ctx] {
        const LoadedDesign d = loadAndFit(o->file, ctx);
        const fitting::RegressionAnova anova =
            fitting::RegressionAnova::of(d.fit, {fitting::parseSumOfSquares(o->ss), 1e-9});
        std::unique_ptr<fitting::LenthAnalysis> lenth;
        if (fitting::LenthAnalysis::applies(d.fit))
            lenth = std::make_unique<fitting::LenthAnalysis>(fitting::LenthAnalysis::ofFit(d.fit));
        std::unique_ptr<fitting::CanonicalAnalysis> canonical;
        if (isSecondOrder(d.fit.model())) {
            fitting::CanonicalParams cp;
            if (d.check.measuredAlpha && *d.check.measuredAlpha > 1.0) cp.boxBound = *d.check.measuredAlpha;
            canonical = std::make_unique<fitting::CanonicalAnalysis>(fitting::CanonicalAnalysis::of(d.fit, cp));
        }
        if (o->file.json) {
            nlohmann::json j = d.fit;
            j["response"] = d.data.responseName;
            j["file"] = d.data.file;
            j["model"] = d.fit.model();
            j["coding"] = d.data.coding;
            j["ss_type"] = o->ss;
            j["anova"] = anova;
            j["actual_equation"] = fitting::ActualEquation::of(d.fit, d.data.coding);
            j["check"] = d.check;
            if (lenth) j["lenth"] = *lenth;
            if (canonical) j["canonical"] = *canonical;
            ctx.out << j.dump(2) << "\n";
        } else {
            printHuman(ctx.out, d, anova, lenth.get(), canonical.get());
        }
    });
}

}  // namespace petiolab::app
