#pragma once
#include <CLI/CLI.hpp>

#include "app/cli/CliContext.h"

namespace petiolab::app {

// `petiolab gap-benchmark --cases N --seed S ...`: the diagnosis checked blind
// on generated studies whose effect it is not told (GapBenchmarkWorkflow.h):
// the confusion matrix, top-1 and top-2 accuracy, false alarms, mean held-out
// shrink, wall time and run count; resumable.
void addGapBenchmarkCommand(CLI::App& app, CliContext& context);

}  // namespace petiolab::app
