#include "core/SignificantDigits.h"

#include <sstream>

namespace petiolab {

std::string significantDigits(double value, int digits) {
    std::ostringstream os;
    os.precision(digits);
    os << value;
    return os.str();
}

}  // namespace petiolab
