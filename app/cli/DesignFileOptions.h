#pragma once
// Options shared by the commands that analyse a design file (rsm, optimise,
// steepest): the file, the response, factor selection, coding and model, and
// the load + fit they all start with.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/cli/CliContext.h"
#include "core/CommaList.h"  // splitList, used with these options
#include "fitting/doe/DesignCheck.h"
#include "fitting/doe/DesignData.h"
#include "fitting/doe/RegressionFit.h"

namespace petiolab::app {

struct DesignFileOptions {
    std::filesystem::path file;
    std::string response;
    std::string factors;   // comma-separated; empty = all non-bookkeeping columns
    std::string ignore;    // comma-separated columns to leave out (other responses)
    std::string coding;    // name:low:high,...
    std::string model;     // linear | 2fi | quadratic | "terms"
    std::optional<double> statedAlpha;
    double confidence = 0.95;
    bool json = false;
};

// Adds the shared options; `defaultModel` is the command's usual model.
void addDesignFileOptions(CLI::App& cmd, DesignFileOptions& o, const std::string& defaultModel);

struct LoadedDesign {
    fitting::DesignData data;
    fitting::DesignCheck check;
    fitting::RegressionFit fit;
};

// Loads, checks (warnings go to ctx.feedback) and fits. Throws Error.
LoadedDesign loadAndFit(const DesignFileOptions& o, CliContext& ctx);

}  // namespace petiolab::app
