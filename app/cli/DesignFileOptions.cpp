#include "app/cli/DesignFileOptions.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include <algorithm>
#include <cmath>
#include <sstream>

#include "fitting/doe/FactorCoding.h"
#include "fitting/doe/ModelSpec.h"

namespace petiolab::app {

namespace {
constexpr double kMaxResponseMagnitude = 1e150;
}  // namespace

void addDesignFileOptions(CLI::App& cmd, DesignFileOptions& o, const std::string& defaultModel) {
    o.model = defaultModel;
    cmd.add_option("data", o.file, "Design file: CSV with a header naming factors and responses")->required();
    cmd.add_option("--response", o.response, "Response column to analyse")->required();
    cmd.add_option("--factors", o.factors, "Factor columns, comma-separated (default: all but the response and "
                                           "std_order/run_order/*_coded)");
    cmd.add_option("--ignore", o.ignore, "Columns to leave out of the factors, e.g. other responses");
    cmd.add_option("--coding", o.coding, "Factor codings name:low:high,... (default: inferred from the levels)");
    cmd.add_option("--model", o.model,
                   "auto, linear, 2fi, quadratic or an explicit term list \"A + B + A:B + A^2\" (auto: quadratic "
                   "when every factor has 3+ levels, else linear)")
        ->capture_default_str();
    cmd.add_option("--alpha-stated", o.statedAlpha, "Axial distance the design claims; checked against the data")
        ->check(checks::positive());
    cmd.add_flag("--json", o.json, "Machine-readable output on stdout");
}

LoadedDesign loadAndFit(const DesignFileOptions& o, CliContext& ctx) {
    fitting::DesignFileParams p;
    p.response = o.response;
    p.factors = splitList(o.factors);
    p.ignore = splitList(o.ignore);
    if (!o.coding.empty()) p.coding = fitting::FactorCoding::parseList(o.coding);
    fitting::DesignData data = fitting::DesignData::load(o.file, p);
    // Sums of squares of responses beyond 1e150 overflow a double: the fit
    // then "succeeds" with an all-null ANOVA (issue 16). Refuse, naming the
    // column, and say what to do.
    for (Eigen::Index i = 0; i < data.response.size(); ++i)
        if (!(std::abs(data.response(i)) <= kMaxResponseMagnitude)) {
            std::ostringstream v;
            v << data.response(i);
            throw Error("response '" + data.responseName + "' holds " + v.str() + " (run " + std::to_string(i + 1) +
                            "): values beyond 1e150 overflow the sums of squares; rescale the column (other units)",
                        o.file.string());
        }
    fitting::DesignCheckParams cp;
    cp.statedAlpha = o.statedAlpha;
    fitting::DesignCheck check = fitting::DesignCheck::of(data, cp);
    for (const auto& w : check.warnings) ctx.feedback.warning(w);
    for (std::size_t j = 0; j < data.coding.size(); ++j)
        if (data.codingInferred[j])
            ctx.feedback.message("factor '" + data.coding[j].name + "' coded with low " +
                                 std::to_string(data.coding[j].low) + " and high " +
                                 std::to_string(data.coding[j].high) + " (inferred; set with --coding)");
    std::string modelText = o.model;
    if (modelText == "auto") {
        // Two-level factors cannot carry pure quadratics: screening designs get
        // the main-effects model, response-surface designs the full quadratic.
        bool threeLevels = true;
        for (Eigen::Index j = 0; j < data.coded.cols(); ++j) {
            std::vector<double> levels(data.coded.col(j).data(), data.coded.col(j).data() + data.coded.rows());
            std::sort(levels.begin(), levels.end());
            levels.erase(std::unique(levels.begin(), levels.end(),
                                     [](double a, double b) { return std::fabs(a - b) < 1e-9; }),
                         levels.end());
            if (levels.size() < 3) threeLevels = false;
        }
        const auto k = static_cast<int>(data.factorNames.size());
        modelText = threeLevels && data.coded.rows() > (k + 1) * (k + 2) / 2 ? "quadratic" : "linear";
        ctx.feedback.message("model: " + modelText + " (set with --model)");
    }
    const fitting::ModelSpec model = fitting::ModelSpec::parse(modelText, data.factorNames);
    fitting::RegressionFit fit = fitting::RegressionFit::fit(model, data.coded, data.response, {o.confidence, 1e-10});
    return {std::move(data), std::move(check), std::move(fit)};
}

}  // namespace petiolab::app
