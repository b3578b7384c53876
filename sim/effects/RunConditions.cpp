#include "sim/effects/RunConditions.h"

#include "sim/protocols/ProtocolRegistry.h"

namespace petiolab::sim {

double labStrainRate(TestKind kind, double labRate, double radius_m, double length_m) {
    if (!(labRate > 0.0) || !(radius_m > 0.0) || !(length_m > 0.0)) return 0.0;
    return makeProtocol(kind)->strainRate(labRate, radius_m, length_m);
}

}  // namespace petiolab::sim
