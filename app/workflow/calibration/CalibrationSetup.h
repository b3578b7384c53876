#pragma once
// What a user asks a calibration for, in the words of `petiolab calibrate`'s
// options: the CLI fills one from its command line and the Calibration page
// from its fields, and both turn it into the workflow's options with
// calibrationOptions, so the two check and read it alike (issue 15). Every
// default is written here once: an empty field is the CLI's default.
#include <cstdint>
#include <string>
#include <vector>

#include "app/workflow/calibration/CalibrationWorkflow.h"

namespace petiolab::app {

struct CalibrationSetup {
    std::string targets;          // "<test>.<feature>[:weight],..."; empty: the study's joint targets
    std::string ranges = "data";  // data | study | name:low:high,... (SI)
    std::string factors;          // names among an explicit --ranges list; empty: all of them
    std::string holdout = "auto";  // auto | none | kinds, <test>.<feature> or a group field=value, comma separated
    std::string base = CalibrationWorkflowOptions::kDefaultBasePreset;  // preset with every other parameter
    std::string preset = "coarse";  // resolution preset
    int replicates = 1;
    int jobs = 0;                 // 0: the machine's cores
    std::uint64_t seed = 1;
    double radius_mm = 0.0;       // 0: the study's sections
    std::string packing;          // empty: the resolution preset's
    bool identifiability = true;
};

// Checks the setup (names the field that is wrong) and loads the base preset.
CalibrationWorkflowOptions calibrationOptions(const CalibrationSetup& setup);
// The same with the base parameters given instead of loaded from `setup.base`
// (a stand-in simulator's own set).
CalibrationWorkflowOptions calibrationOptions(const CalibrationSetup& setup, ParameterSet base);

}  // namespace petiolab::app
