#pragma once
// What a bonded packing is as a continuum, measured once per packing kind and
// resolution by virtual tests of a unit specimen (issue 12): a cylinder as
// many particles across as the study's specimens, 20 radii long, through the
// same simulator (so the runs are cached like any other). Dimensionless, so
// it holds for any specimen of that packing and resolution:
//   E = e(alpha) S_n d,  G = g(alpha) S_n d     alpha = S_t / S_n, d = sphere size
// from tension and torsion slopes at two alphas (log-linear in alpha between
// and beyond); bending's modulus at two contact moduli, giving the contact
// modulus ratio kappa = E_contact / E at which bending and tension agree (soft
// Hertz contacts let the supports and indenter dent the beam, hard ones
// stiffen its compressed side as it bends: one reads soft, the other stiff);
// and, each
// test run to failure in its own mode (the other strength out of reach), the
// specimen's strength per bond strength:
//   sigma_t = s_t sigma_b (tension), tau = s_q tau_b (torsion, at the surface),
//   MOR = s_b sigma_b (bending, at the surface),
// so MOR / sigma_t = s_b / s_t is the packing's own ratio of bending to
// tensile strength (a continuum has 1).
#include <string>

#include <nlohmann/json.hpp>

#include "core/Feedback.h"
#include "core/ParameterSet.h"
#include "fitting/calibration/RunPool.h"

namespace petiolab::fitting {

// The simulator's parameter names for the roles the map and the start need.
struct BondParameterNames {
    std::string normalStiffness, shearStiffness, normalStrength, shearStrength, radiusScale, contactShearModulus,
        poissonRatio, particleDiameter;
    // From Simulator::parameterSpecs(); throws Error naming a missing role.
    static BondParameterNames of(const Simulator& simulator);
};

struct EffectivePropertyMapParams {
    ParameterSet base;          // the model; its particle diameter sets the resolution
    std::string preset = "coarse";
    double particleDiameter_m = 0.0;  // the size the study's runs use
    double unitRadius_m = 0.0;        // the study's specimens' radius (as many particles across)
    double referenceStrain = 0.02;    // a failure strain, only when the simulator reports no bond stresses
    // Surface strain the bending runs reach (the lab's linear range): the
    // spheres' Hertz contacts on the compressed side stiffen a bonded beam as
    // it bends, softer contacts less, so where bending agrees with tension
    // depends on how far it is bent.
    double bendingStrain = 0.02;
};

struct EffectivePropertyMap {
    double alpha1 = 0.0, alpha2 = 0.0;  // S_t / S_n of the two elastic runs
    double e1 = 0.0, e2 = 0.0;          // E / (S_n d) from tension at alpha1, alpha2
    double g1 = 0.0, g2 = 0.0;          // G / (S_n d) from torsion
    double kappa = 1.0;                 // E_contact / E at which bending agrees with tension
    double bendingToTension1 = 0.0;     // E_bending / E_tension at the two contact moduli tried
    double bendingToTension2 = 0.0;
    double kappa1 = 0.0, kappa2 = 0.0;
    double st = 0.0, sq = 0.0, sb = 0.0;  // sigma_t / sigma_b, tau / tau_b, MOR / sigma_b
    double poisson = 0.27;              // the tissue's (contacts)
    int runs = 0;
    std::vector<std::string> notes;

    double e(double alpha) const;       // log-linear in alpha through the two points
    double g(double alpha) const;
    // The alpha at which G / E equals `ratio` (clamped to [alpha1/8, 8 alpha2]).
    double alphaForShearRatio(double ratio) const;
    double bendingToTensileStrength() const { return st > 0 ? sb / st : 0.0; }
    nlohmann::json toJson() const;
};

EffectivePropertyMap measureEffectiveProperties(RunPool& pool, const BondParameterNames& names,
                                                const EffectivePropertyMapParams& params, Feedback& feedback);

}  // namespace petiolab::fitting
