#pragma once
// Validators for every numeric command-line option (issue 16): finite, sign,
// range. CLI11's own PositiveNumber and Range let "nan" through (every
// comparison with NaN is false) and the commands then replaced the value with
// a default. A violation is a usage error like an unknown option: one line,
// "petiolab: error: --radius-mm: ...", exit 2 (see CliMain.h).
#include <string>

#include <CLI/CLI.hpp>

namespace petiolab::app::checks {

CLI::Validator finite();                          // any finite number
CLI::Validator positive();                        // finite, > 0
CLI::Validator nonNegative();                     // finite, >= 0
CLI::Validator atLeast(double low);               // finite, >= low
CLI::Validator between(double low, double high);  // finite, in [low, high]
CLI::Validator openBetween(double low, double high);  // finite, in (low, high)
CLI::Validator integerBetween(long long low, long long high);  // an integer in [low, high]

// The number in `text` (whole text, C locale), or why it is not one.
bool parseFinite(const std::string& text, double& value, std::string& why);

}  // namespace petiolab::app::checks
