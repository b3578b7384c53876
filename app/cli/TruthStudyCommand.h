#pragma once
#include <CLI/CLI.hpp>

#include "app/cli/CliContext.h"

namespace petiolab::app {

// `petiolab truth-study --out DIR [--radius-mm R --youngs-mpa E ...]`: writes a
// study made from a continuum-mechanics truth (beam and shaft theory, brittle,
// homogeneous; app/workflow/sample/ContinuumTruthStudy.h), for checking a
// calibration on data the DEM did not make.
void addTruthStudyCommand(CLI::App& app, CliContext& context);

}  // namespace petiolab::app
