#include "fitting/calibration/EffectivePropertyMap.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Error.h"
#include "core/SignificantDigits.h"

namespace petiolab::fitting {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kUnbreakable_Pa = 1e12;  // strengths no elastic map run reaches

double feature(const SimulationResult& r, const std::string& name, const std::string& what) {
    const auto it = r.features.find(name);
    if (it == r.features.end() || !std::isfinite(it->second) || !(it->second > 0.0)) {
        std::string why;
        for (const auto& w : r.warnings) why += "; " + w;
        throw Error("effective-property map, " + what + ": the unit specimen's run gives no " + name + why);
    }
    return it->second;
}

double diagnostic(const SimulationResult& r, const std::string& name, double fallback) {
    const auto it = r.diagnostics.find(name);
    return it != r.diagnostics.end() && it->second > 0 ? it->second : fallback;
}

// Log-linear through (a1, y1), (a2, y2), evaluated at a.
double logLinear(double a1, double y1, double a2, double y2, double a) {
    if (!(y1 > 0) || !(y2 > 0) || a1 == a2) return y1;
    const double slope = std::log(y2 / y1) / std::log(a2 / a1);
    return y1 * std::pow(a / a1, slope);
}

// The unit specimen (a cylinder of the study's radius, 20 radii long) and
// what every run of the map shares: its sections, the base and elastic
// parameter sets, and how far each elastic run goes.
struct UnitSpecimen {
    double r = 0.0, d = 0.0;
    double L = 0.0, span = 0.0;
    double A = 0.0, I = 0.0, J = 0.0;
    ParameterSet base, elastic;
    double sn = 0.0;
    double tensionEnd = 0.0, torsionEnd = 0.0, bendingEnd = 0.0;
    std::string preset;
};

UnitSpecimen unitSpecimen(const BondParameterNames& names, const EffectivePropertyMapParams& params) {
    UnitSpecimen u;
    const double r = params.unitRadius_m, d = params.particleDiameter_m;
    u.r = r;
    u.d = d;
    const double L = 20.0 * r, span = L * 5.0 / 7.0;
    u.L = L;
    u.span = span;
    u.A = kPi * r * r;
    u.I = kPi * std::pow(r, 4) / 4.0;
    u.J = 2.0 * u.I;
    u.base = params.base;
    u.base.values[names.particleDiameter] = d;
    u.sn = u.base.get(names.normalStiffness);
    u.preset = params.preset;
    u.elastic = u.base;
    u.elastic.values[names.normalStrength] = kUnbreakable_Pa;
    u.elastic.values[names.shearStrength] = kUnbreakable_Pa;
    // Small strains: 0.3 % axial, about 1 % surface shear, 2 % surface bending strain.
    // Bending to the lab's surface strain: eps = 12 r d / S^2 at midspan.
    u.tensionEnd = 0.003 * L;
    u.torsionEnd = 0.007 * L / r;
    u.bendingEnd = std::clamp(params.bendingStrain, 0.002, 0.1) * span * span / (12.0 * r);
    return u;
}

SimulationRequest request(const UnitSpecimen& u, TestKind kind, double end, const ParameterSet& p) {
    SimulationRequest q;
    q.parameters = p;
    q.specimen.length_m = u.L;
    q.specimen.radius_m = u.r;
    q.specimen.radiusKind = "unit specimen of the effective-property map";
    q.protocol.kind = kind;
    q.protocol.span_m = u.span;
    q.protocol.endDisplacement = end;
    q.preset = u.preset;
    q.seed = 1;
    return q;
}

// Largest bond stresses (normal, shear) of the elastic runs at alpha1,
// for the reference strengths below (linear: stress grows with the strain).
struct ElasticBondStresses {
    double tensionSigma = 0, torsionTau = 0, bendingSigma = 0;
};

// 1. Tension and torsion at two stiffness ratios.
void measureElasticModuli(RunPool& pool, const BondParameterNames& names, const UnitSpecimen& u, EffectivePropertyMap& m,
                          ElasticBondStresses& stresses, Feedback& feedback) {
    const double L = u.L, A = u.A, J = u.J, sn = u.sn, d = u.d;
    std::vector<SimulationRequest> qs;
    for (double alpha : {m.alpha1, m.alpha2}) {
        ParameterSet p = u.elastic;
        p.values[names.shearStiffness] = alpha * sn;
        qs.push_back(request(u, TestKind::Tension, u.tensionEnd, p));
        qs.push_back(request(u, TestKind::Torsion, u.torsionEnd, p));
    }
    feedback.message("effective-property map: elastic tension and torsion of the unit specimen");
    {
        SubFeedback fb(feedback, 0.0, 0.4);
        const auto res = pool.run(qs, fb);
        m.runs += static_cast<int>(res.size());
        for (int k = 0; k < 2; ++k) {
            const SimulationResult& t = res[2 * k];
            const SimulationResult& q = res[2 * k + 1];
            const double gauge = diagnostic(t, SimulationKey::GaugeLength_mm, L * 1e3) * 1e-3;
            const double E = feature(t, "slope_N_per_mm", "tension") * 1e3 * gauge / A;
            const double G = feature(q, "slope_Nmm_per_rad", "torsion") * 1e-3 * diagnostic(q, SimulationKey::GaugeLength_mm, L * 1e3) *
                             1e-3 / J;
            (k == 0 ? m.e1 : m.e2) = E / (sn * d);
            (k == 0 ? m.g1 : m.g2) = G / (sn * d);
            if (k == 0) {
                stresses.tensionSigma = diagnostic(t, SimulationKey::BondNormalStressMax_Pa, 0.0);
                stresses.torsionTau = diagnostic(q, SimulationKey::BondShearStressMax_Pa, 0.0);
            }
        }
    }
}

// 2. Bending at two contact moduli: where it agrees with tension.
void measureContactModulus(RunPool& pool, const BondParameterNames& names, const UnitSpecimen& u, double E0,
                           EffectivePropertyMap& m, ElasticBondStresses& stresses, Feedback& feedback) {
    const double span = u.span, I = u.I;
    m.kappa1 = 0.25;
    m.kappa2 = 1.5;
    std::vector<SimulationRequest> qs;
    for (double kappa : {m.kappa1, m.kappa2}) {
        ParameterSet p = u.elastic;
        p.values[names.contactShearModulus] = kappa * E0 / (2.0 * (1.0 + m.poisson));
        qs.push_back(request(u, TestKind::Bending, u.bendingEnd, p));
    }
    feedback.message("effective-property map: elastic bending at two contact moduli");
    {
        SubFeedback fb(feedback, 0.4, 0.7);
        const auto res = pool.run(qs, fb);
        m.runs += static_cast<int>(res.size());
        const double Eb1 = feature(res[0], "slope_N_per_mm", "bending") * 1e3 * std::pow(span, 3) / (48.0 * I);
        const double Eb2 = feature(res[1], "slope_N_per_mm", "bending") * 1e3 * std::pow(span, 3) / (48.0 * I);
        m.bendingToTension1 = Eb1 / E0;
        m.bendingToTension2 = Eb2 / E0;
        stresses.bendingSigma = diagnostic(res[0], SimulationKey::BondNormalStressMax_Pa, 0.0);
        // Bending's modulus grows with the contact modulus; log-linear to where
        // it equals tension's, kept within a factor 4 of the points tried.
        if (m.bendingToTension2 > m.bendingToTension1 * 1.0001) {
            const double slope = std::log(m.bendingToTension2 / m.bendingToTension1) / std::log(m.kappa2 / m.kappa1);
            m.kappa = m.kappa1 * std::pow(1.0 / m.bendingToTension1, 1.0 / slope);
        } else {
            m.kappa = m.kappa1;
            m.notes.push_back("bending's modulus does not grow with the contact modulus here; kappa kept at 1");
        }
        // Within the two tried: much stiffer contacts rattle, and the spheres'
        // local damping then acts as a spurious force on the specimen (the two
        // ends' reactions part by 20-30 % however slowly it is loaded).
        const double kMin = m.kappa1, kMax = m.kappa2;
        if (m.kappa < kMin || m.kappa > kMax) {
            m.notes.push_back("bending agrees with tension at a contact modulus of " + significantDigits(m.kappa) +
                              " x E, outside the usable [" + significantDigits(kMin) + ", " + significantDigits(kMax) + "]; clamped");
            m.kappa = std::clamp(m.kappa, kMin, kMax);
        }
    }
}

// 3. Each test to failure in its own mode: the other strength out of reach,
// the tested one where the elastic run's most loaded bond would reach it at
// a third of the way (bonds are linear until they break), so the peak
// falls inside the run, not in its start-up.
void measureStrengthRatios(RunPool& pool, const BondParameterNames& names, const UnitSpecimen& u,
                           const EffectivePropertyMapParams& params, double E0, const ElasticBondStresses& stresses,
                           EffectivePropertyMap& m, Feedback& feedback) {
    const double r = u.r, span = u.span, A = u.A;
    const double tensionSigma = stresses.tensionSigma, torsionTau = stresses.torsionTau,
                 bendingSigma = stresses.bendingSigma;
    const double bendingElastic = 0.3 * r;  // for the failure run's reach below
    const double reach = 10.0;  // failure runs go 10x as far as the elastic ones
    const double E0contact = m.kappa * E0 / (2.0 * (1.0 + m.poisson));
    auto failureSet = [&](double sigma, double tau) {
        ParameterSet p = u.base;
        p.values[names.normalStrength] = sigma;
        p.values[names.shearStrength] = tau;
        p.values[names.contactShearModulus] = E0contact;
        return p;
    };
    // Without bond stresses from the simulator: a failure-strain guess.
    const double guess = params.referenceStrain * E0;
    const double sigmaT = tensionSigma > 0 ? tensionSigma * reach / 3.0 : guess;
    const double tauQ = torsionTau > 0 ? torsionTau * reach / 3.0 : 0.7 * guess;
    // The bending run's bond stress was read at bendingEnd, the failure run reaches reach x bendingElastic.
    const double sigmaB = bendingSigma > 0 ? bendingSigma * reach * bendingElastic / u.bendingEnd / 3.0 : guess;
    const std::vector<SimulationRequest> qs = {
        request(u, TestKind::Tension, reach * u.tensionEnd, failureSet(sigmaT, kUnbreakable_Pa)),
        request(u, TestKind::Torsion, reach * u.torsionEnd, failureSet(kUnbreakable_Pa, tauQ)),
        request(u, TestKind::Bending, reach * bendingElastic, failureSet(sigmaB, kUnbreakable_Pa))};
    feedback.message("effective-property map: tension, torsion and bending to failure");
    {
        SubFeedback fb(feedback, 0.7, 1.0);
        const auto res = pool.run(qs, fb);
        m.runs += static_cast<int>(res.size());
        const char* kinds[] = {"tension", "torsion", "bending"};
        const char* peaks[] = {"peak_force_N", "peak_torque_Nmm", "peak_force_N"};
        double* ratio[] = {&m.st, &m.sq, &m.sb};
        const double toStress[] = {1.0 / A / sigmaT, 1e-3 * 2.0 / (kPi * std::pow(r, 3)) / tauQ,
                                   span / (kPi * std::pow(r, 3)) / sigmaB};
        for (int k = 0; k < 3; ++k) {
            // A run that cannot give its peak (not quasi-static even slowed
            // down) leaves the ratio at 1 and says so: the calibration's
            // strength stage still finds the strength, from a rougher start.
            const auto it = res[k].features.find(peaks[k]);
            const auto b = res[k].features.find(SimulationKey::BrokenBondFraction);
            if (it == res[k].features.end() || !(it->second > 0.0)) {
                *ratio[k] = 1.0;
                std::string why;
                for (const auto& w : res[k].warnings) why = w;
                m.notes.push_back(std::string(kinds[k]) + " to failure gave no peak (" + why +
                                  "); its strength ratio is taken as 1");
                continue;
            }
            *ratio[k] = it->second * toStress[k];
            if (b == res[k].features.end() || !(b->second > 0.0))
                m.notes.push_back(std::string(kinds[k]) + " to failure broke no bond: its strength ratio is a lower bound");
        }
    }
}

}  // namespace

BondParameterNames BondParameterNames::of(const Simulator& simulator) {
    BondParameterNames n;
    const std::vector<std::pair<const char*, std::string*>> wanted = {
        {ParameterRole::BondNormalStiffness, &n.normalStiffness},   {ParameterRole::BondShearStiffness, &n.shearStiffness},
        {ParameterRole::BondNormalStrength, &n.normalStrength},     {ParameterRole::BondShearStrength, &n.shearStrength},
        {ParameterRole::BondRadiusScale, &n.radiusScale},           {ParameterRole::ContactShearModulus, &n.contactShearModulus},
        {ParameterRole::PoissonRatio, &n.poissonRatio},             {ParameterRole::ParticleDiameter, &n.particleDiameter}};
    const auto specs = simulator.parameterSpecs();
    for (const auto& [role, field] : wanted) {
        for (const auto& s : specs)
            if (s.role == role) *field = s.name;
        if (field->empty())
            throw Error("calibration: the simulator '" + simulator.version() + "' declares no parameter of role '" +
                        role + "' (a bonded-particle model is expected)");
    }
    return n;
}

double EffectivePropertyMap::e(double alpha) const { return logLinear(alpha1, e1, alpha2, e2, alpha); }
double EffectivePropertyMap::g(double alpha) const { return logLinear(alpha1, g1, alpha2, g2, alpha); }

double EffectivePropertyMap::alphaForShearRatio(double ratio) const {
    // G/E rises with alpha (stiffer shear springs); bisect in log alpha.
    double lo = std::min(alpha1, alpha2) / 8.0, hi = std::max(alpha1, alpha2) * 8.0;
    auto f = [&](double a) { return g(a) / e(a) - ratio; };
    if (f(lo) >= 0) return lo;
    if (f(hi) <= 0) return hi;
    for (int i = 0; i < 60; ++i) {
        const double mid = std::sqrt(lo * hi);
        (f(mid) < 0 ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
}

nlohmann::json EffectivePropertyMap::toJson() const {
    return {{"alpha", {alpha1, alpha2}},
            {"E_per_Sn_d", {e1, e2}},
            {"G_per_Sn_d", {g1, g2}},
            {"contact_modulus_ratio_tried", {kappa1, kappa2}},
            {"bending_to_tension_modulus", {bendingToTension1, bendingToTension2}},
            {"contact_modulus_ratio", kappa},
            {"tensile_strength_per_bond_normal_strength", st},
            {"shear_strength_per_bond_shear_strength", sq},
            {"bending_strength_per_bond_normal_strength", sb},
            {"bending_to_tensile_strength", bendingToTensileStrength()},
            {"runs", runs},
            {"notes", notes}};
}

EffectivePropertyMap measureEffectiveProperties(RunPool& pool, const BondParameterNames& names,
                                                const EffectivePropertyMapParams& params, Feedback& feedback) {
    const double r = params.unitRadius_m, d = params.particleDiameter_m;
    if (!(r > 0.0) || !(d > 0.0)) throw Error("effective-property map: needs a specimen radius and a particle size");
    EffectivePropertyMap m;
    const UnitSpecimen u = unitSpecimen(names, params);
    m.poisson = u.base.values.count(names.poissonRatio) ? u.base.get(names.poissonRatio) : 0.27;
    m.alpha1 = u.base.get(names.shearStiffness) / u.sn;
    m.alpha2 = 0.5 * m.alpha1;

    ElasticBondStresses stresses;
    measureElasticModuli(pool, names, u, m, stresses, feedback);
    const double E0 = m.e1 * u.sn * d;
    measureContactModulus(pool, names, u, E0, m, stresses, feedback);
    measureStrengthRatios(pool, names, u, params, E0, stresses, m, feedback);
    feedback.setProgress(1.0);
    return m;
}

}  // namespace petiolab::fitting
