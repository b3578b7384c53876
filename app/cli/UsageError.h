#pragma once
// An error in how a command was called (a missing or conflicting option, an
// option value out of range), as opposed to one in the data it read. Both
// print one line; a usage error exits 2, a data or run error 1 (CliMain.h).
#include "core/Error.h"

namespace petiolab::app {

class UsageError : public Error {
public:
    using Error::Error;
};

}  // namespace petiolab::app
