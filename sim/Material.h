#pragma once
// Materials and the coefficients of each material pair (petiole–petiole,
// petiole–rubber clamp, petiole–steel support), as the study's Table 2 gives
// them. Contact laws only ever see the precomputed PairCoefficients.
#include <string>
#include <vector>

namespace petiolab::sim {

struct Material {
    std::string name;
    double youngsModulus_Pa = 3.4e6;
    double poisson = 0.27;
    double density_kg_per_m3 = 862.0;
};

struct InteractionCoefficients {
    double restitution = 0.3;
    double friction = 0.53;         // Coulomb (static) friction coefficient
    double rollingFriction = 0.4;   // dimensionless: torque = mu_r * R * F_n
};

// Everything a contact law needs about one pair of materials.
struct PairCoefficients {
    double effectiveYoungs_Pa = 0.0;  // E* = 1 / ((1-nu1^2)/E1 + (1-nu2^2)/E2)
    double effectiveShear_Pa = 0.0;   // G* = 1 / (2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2)
    double restitution = 1.0;
    double beta = 0.0;                // ln e / sqrt(ln^2 e + pi^2), <= 0
    double shearToNormalStiffnessRoot = 0.0;  // sqrt(S_t / S_n) = sqrt(4 G* / E*) of Hertz-Mindlin
    double friction = 0.0;
    double rollingFriction = 0.0;
    double linearNormalStiffness_N_per_m = 0.0;      // only the linear law uses these
    double linearTangentialStiffness_N_per_m = 0.0;
};

// beta of the damped linear oscillator whose restitution is e (Tsuji et al. 1992;
// the form used by EDEM's Hertz–Mindlin model). e = 0 is clamped to a tiny value.
double dampingBeta(double restitution);

class MaterialTable {
public:
    int add(const Material& material);  // returns its id
    void setInteraction(int a, int b, const InteractionCoefficients& c);
    // Stiffness of the linear spring-dashpot law for this pair (N/m); ignored by Hertz.
    void setLinearStiffness(int a, int b, double kn_N_per_m, double kt_N_per_m);

    int count() const { return static_cast<int>(materials_.size()); }
    const Material& material(int id) const;
    int find(const std::string& name) const;  // -1 when absent
    const PairCoefficients& pair(int a, int b) const { return pairs_[static_cast<std::size_t>(a * count() + b)]; }

private:
    void refresh(int a, int b);
    std::vector<Material> materials_;
    std::vector<InteractionCoefficients> interactions_;
    std::vector<double> linearKn_, linearKt_;
    std::vector<PairCoefficients> pairs_;
};

}  // namespace petiolab::sim
