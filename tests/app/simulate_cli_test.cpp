// `petiolab simulate --json` reports, beside the solver's own quick features,
// the lab's curve analysis of the simulated curve (what `petiolab calibrate`
// compares with the measured curves). The user-facing promise checked here:
// those features equal what `petiolab curve` reports for the curve file the
// same run wrote (to the CSV's 9 significant digits), and the smoothed peak of
// the lab analysis never exceeds the raw maximum the solver reports.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/CliContext.h"
#include "app/cli/CliFeedback.h"
#include "app/cli/CurveCommand.h"
#include "app/cli/SimulateCommand.h"
#include "core/Error.h"

using namespace petiolab::app;

namespace {

std::string run(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    CliFeedback feedback(err, true);
    CliContext ctx{out, err, feedback};
    CLI::App app{"petiolab"};
    app.require_subcommand(1);
    addSimulateCommand(app, ctx);
    addCurveCommand(app, ctx);
    std::vector<const char*> argv{"petiolab"};
    for (const auto& a : args) argv.push_back(a.c_str());
    app.parse(static_cast<int>(argv.size()), argv.data());
    return out.str();
}

}  // namespace

TEST(SimulateCli, LabAnalysisFeaturesEqualTheCurveCommandOnTheWrittenCurve) {
    const auto dir = std::filesystem::temp_directory_path() / "petiolab_simulate_cli";
    std::filesystem::remove_all(dir);
    const auto sim = nlohmann::json::parse(run({"simulate", "--test", "bending", "--preset", "study-calibrated",
                                                "--quality", "coarse", "--length-mm", "20", "--radius-mm", "2",
                                                "--span-mm", "14", "--end", "1", "--out", dir.string(), "--json"}));
    ASSERT_TRUE(sim.contains("lab_analysis_features")) << sim.dump(2);
    const auto& lab = sim["lab_analysis_features"];
    const auto curve = nlohmann::json::parse(
        run({"curve", (dir / "bending_curve.csv").string(), "--kind", "bending", "--json"}));
    for (const char* key : {"peak_force_N", "displacement_at_peak_mm", "stiffness_N_per_mm"}) {
        const double a = lab.at(key).get<double>(), b = curve.at(key).get<double>();
        EXPECT_NEAR(a, b, 1e-6 * std::abs(b)) << key;
    }
    EXPECT_LE(lab.at("peak_force_N").get<double>(), sim["features"]["peak_force_N"].get<double>() * (1 + 1e-12));
    std::filesystem::remove_all(dir);
}
