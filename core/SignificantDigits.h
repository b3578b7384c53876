#pragma once
// A number for a message or a summary line, to a few significant digits
// (printf's %g): 0.104, 3.8e+12. One helper instead of a local ostringstream
// in every file that explains something to the user.
#include <string>

namespace petiolab {

std::string significantDigits(double value, int digits = 3);

}  // namespace petiolab
