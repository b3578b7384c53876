#include "app/cli/OptionChecks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "core/Excerpt.h"
#include "core/SignificantDigits.h"

namespace petiolab::app::checks {

namespace {

std::string show(double v) { return significantDigits(v, 12); }

// One validator from a predicate on the parsed number and its description
// ("a number > 0"), used both in the error and in --help.
CLI::Validator numeric(const std::string& description, std::function<bool(double)> ok) {
    return CLI::Validator(
        [description, ok](std::string& text) -> std::string {
            double v = 0;
            std::string why;
            if (!parseFinite(text, v, why)) return "expected " + description + ", got " + why;
            if (!ok(v)) return "expected " + description + ", got " + show(v);
            return "";
        },
        description);
}

}  // namespace

bool parseFinite(const std::string& text, double& value, std::string& why) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    value = std::strtod(begin, &end);
    if (end == begin || *end != '\0') {
        why = quotedExcerpt(text) + " (not a number)";
        return false;
    }
    if (!std::isfinite(value) || errno == ERANGE) {
        // strtod accepts "nan", "inf" and overflows to inf; underflow to 0 is
        // harmless and only flagged when the value is then out of range.
        if (!std::isfinite(value) || std::abs(value) > 1.0) {
            why = quotedExcerpt(text) + " (not a finite number)";
            return false;
        }
    }
    return true;
}

CLI::Validator finite() {
    return numeric("a finite number", [](double) { return true; });
}

CLI::Validator positive() {
    return numeric("a finite number > 0", [](double v) { return v > 0; });
}

CLI::Validator nonNegative() {
    return numeric("a finite number >= 0", [](double v) { return v >= 0; });
}

CLI::Validator atLeast(double low) {
    return numeric("a finite number >= " + show(low), [low](double v) { return v >= low; });
}

CLI::Validator between(double low, double high) {
    return numeric("a number in [" + show(low) + ", " + show(high) + "]",
                   [low, high](double v) { return v >= low && v <= high; });
}

CLI::Validator openBetween(double low, double high) {
    return numeric("a number in (" + show(low) + ", " + show(high) + ")",
                   [low, high](double v) { return v > low && v < high; });
}

CLI::Validator integerBetween(long long low, long long high) {
    const std::string description = "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
    return CLI::Validator(
        [description, low, high](std::string& text) -> std::string {
            const char* begin = text.c_str();
            char* end = nullptr;
            errno = 0;
            const long long v = std::strtoll(begin, &end, 10);
            if (end == begin || *end != '\0') return "expected " + description + ", got " + quotedExcerpt(text);
            if (errno == ERANGE || v < low || v > high) return "expected " + description + ", got " + excerpt(text);
            return "";
        },
        description);
}

}  // namespace petiolab::app::checks
