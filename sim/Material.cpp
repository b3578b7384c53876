#include "sim/Material.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Error.h"

namespace petiolab::sim {

double dampingBeta(double restitution) {
    if (!(restitution > 0.0 && restitution <= 1.0)) {
        if (restitution <= 0.0 && restitution > -1e-12) restitution = 1e-6;
        else throw Error("coefficient of restitution must lie in (0, 1], got " + std::to_string(restitution));
    }
    if (restitution >= 1.0) return 0.0;
    const double l = std::log(restitution);
    return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

int MaterialTable::add(const Material& material) {
    if (!(material.youngsModulus_Pa > 0.0) || !(material.density_kg_per_m3 > 0.0) || material.poisson <= -1.0 ||
        material.poisson >= 0.5)
        throw Error("material '" + material.name + "' needs E > 0, density > 0 and -1 < Poisson < 0.5");
    const int old = count();
    const int n = old + 1;
    std::vector<InteractionCoefficients> inter(static_cast<std::size_t>(n * n));
    std::vector<double> kn(static_cast<std::size_t>(n * n), 0.0), kt(static_cast<std::size_t>(n * n), 0.0);
    for (int a = 0; a < old; ++a)
        for (int b = 0; b < old; ++b) {
            inter[static_cast<std::size_t>(a * n + b)] = interactions_[static_cast<std::size_t>(a * old + b)];
            kn[static_cast<std::size_t>(a * n + b)] = linearKn_[static_cast<std::size_t>(a * old + b)];
            kt[static_cast<std::size_t>(a * n + b)] = linearKt_[static_cast<std::size_t>(a * old + b)];
        }
    materials_.push_back(material);
    interactions_ = std::move(inter);
    linearKn_ = std::move(kn);
    linearKt_ = std::move(kt);
    pairs_.assign(static_cast<std::size_t>(n * n), PairCoefficients{});
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) refresh(a, b);
    return old;
}

const Material& MaterialTable::material(int id) const {
    if (id < 0 || id >= count()) throw Error("unknown material id " + std::to_string(id));
    return materials_[static_cast<std::size_t>(id)];
}

int MaterialTable::find(const std::string& name) const {
    for (int i = 0; i < count(); ++i)
        if (materials_[static_cast<std::size_t>(i)].name == name) return i;
    return -1;
}

void MaterialTable::setInteraction(int a, int b, const InteractionCoefficients& c) {
    material(a);
    material(b);
    if (c.friction < 0.0 || c.rollingFriction < 0.0) throw Error("friction coefficients must be >= 0");
    dampingBeta(c.restitution);  // validates
    interactions_[static_cast<std::size_t>(a * count() + b)] = c;
    interactions_[static_cast<std::size_t>(b * count() + a)] = c;
    refresh(a, b);
    refresh(b, a);
}

void MaterialTable::setLinearStiffness(int a, int b, double kn, double kt) {
    material(a);
    material(b);
    for (auto idx : {a * count() + b, b * count() + a}) {
        linearKn_[static_cast<std::size_t>(idx)] = kn;
        linearKt_[static_cast<std::size_t>(idx)] = kt;
    }
    refresh(a, b);
    refresh(b, a);
}

void MaterialTable::refresh(int a, int b) {
    const Material& ma = materials_[static_cast<std::size_t>(a)];
    const Material& mb = materials_[static_cast<std::size_t>(b)];
    const auto idx = static_cast<std::size_t>(a * count() + b);
    const InteractionCoefficients& c = interactions_[idx];
    PairCoefficients& p = pairs_[idx];
    p.effectiveYoungs_Pa = 1.0 / ((1.0 - ma.poisson * ma.poisson) / ma.youngsModulus_Pa +
                                  (1.0 - mb.poisson * mb.poisson) / mb.youngsModulus_Pa);
    p.effectiveShear_Pa = 1.0 / (2.0 * (2.0 - ma.poisson) * (1.0 + ma.poisson) / ma.youngsModulus_Pa +
                                 2.0 * (2.0 - mb.poisson) * (1.0 + mb.poisson) / mb.youngsModulus_Pa);
    p.shearToNormalStiffnessRoot = std::sqrt(4.0 * p.effectiveShear_Pa / p.effectiveYoungs_Pa);
    p.restitution = c.restitution;
    p.beta = dampingBeta(c.restitution);
    p.friction = c.friction;
    p.rollingFriction = c.rollingFriction;
    p.linearNormalStiffness_N_per_m = linearKn_[idx];
    p.linearTangentialStiffness_N_per_m = linearKt_[idx];
}

}  // namespace petiolab::sim
