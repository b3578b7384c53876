// petiolab: the headless front end. Exit codes and messages: CliMain.h.
#include <csignal>
#include <cstdlib>
#include <iostream>

#include <unistd.h>

#include "app/cli/CliMain.h"

namespace {

petiolab::Feedback* g_feedbackForSignal = nullptr;  // only read by the signal handler

extern "C" void onInterrupt(int) {
    // Cooperative: long jobs poll isCancelled() and unwind, writing nothing
    // half-done (all outputs are atomic). A second Ctrl-C (or SIGTERM) ends
    // the process.
    if (g_feedbackForSignal != nullptr && !g_feedbackForSignal->isCancelled()) {
        g_feedbackForSignal->cancel();
        return;
    }
    std::_Exit(petiolab::app::kExitCancelled);
}

}  // namespace

int main(int argc, char** argv) {
    petiolab::app::CliFeedback feedback(std::cerr, false, isatty(STDERR_FILENO) != 0);
    petiolab::app::CliContext context{std::cout, std::cerr, feedback};
    g_feedbackForSignal = &feedback;
    std::signal(SIGINT, onInterrupt);
    // A batch scheduler or `kill` ends a job with SIGTERM first: the same
    // cooperative cancel, so a benchmark or calibration stopped that way
    // keeps every finished file and writes nothing half-done.
    std::signal(SIGTERM, onInterrupt);
    return petiolab::app::runCli(argc, argv, context);
}
