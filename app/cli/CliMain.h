#pragma once
// The whole command line run, minus the process (signals, std streams), so the
// tests see the exit codes the user sees. Exit codes, listed in README.md:
//   0    success (also --help and --version)
//   1    the input data or the run failed: a file, its line and column, or the
//        computation (out of memory, a limit exceeded) named on stderr
//   2    usage: unknown command or option, a missing, malformed or out-of-range
//        option value
//   130  cancelled (Ctrl-C); files written before it are intact
// Every failure prints one line on stderr: "petiolab: error: ...".
#include "app/cli/CliContext.h"

namespace petiolab::app {

constexpr int kExitOk = 0, kExitFailed = 1, kExitUsage = 2, kExitCancelled = 130;

int runCli(int argc, const char* const* argv, CliContext& context);

}  // namespace petiolab::app
