#pragma once
// Time-step limits. The Rayleigh step is the time a Rayleigh wave takes to
// cross one sphere (Li, Xu & Thornton 2005, Powder Technol. 160; the form EDEM
// reports): dt_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766). The bond limit is
// the central-difference stability limit 2/omega_max of the bonded lattice,
// with omega_max^2 bounded (Gershgorin) by 2 sum(k)/m for translation and
// 2 sum(k_t r^2 + k_rot)/I for rotation over the bonds of each sphere.
#include "sim/DemWorld.h"

namespace petiolab::sim {

double rayleighTimeStep(double radius, double density, double shearModulus, double poisson);

// Over the intact bonds of the world.
double bondCriticalTimeStep(const DemWorld& world);

}  // namespace petiolab::sim
