#include "sim/HertzMindlinLaw.h"

#include <cmath>

namespace petiolab::sim {

double HertzMindlinLaw::storedEnergy(const PairCoefficients& c, double overlap, double radius,
                                     const ContactHistory& h) const {
    if (overlap <= 0.0) return 0.0;
    const double sqrtRd = std::sqrt(radius * overlap);
    const double normal = (8.0 / 15.0) * c.effectiveYoungs_Pa * sqrtRd * overlap * overlap;
    const double st = 8.0 * c.effectiveShear_Pa * sqrtRd;
    return normal + (st > 0.0 ? h.shear.squaredNorm() / (2.0 * st) : 0.0);
}

}  // namespace petiolab::sim
