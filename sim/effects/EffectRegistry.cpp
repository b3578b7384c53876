#include "sim/effects/EffectRegistry.h"

#include <functional>

#include "core/Error.h"
#include "sim/effects/AxialGradientEffect.h"
#include "sim/effects/GripComplianceEffect.h"
#include "sim/effects/MoistureEffect.h"
#include "sim/effects/RateEffect.h"
#include "sim/effects/ShellCoreEffect.h"
#include "sim/effects/StrengthScatterEffect.h"

namespace petiolab::sim {

namespace {

using Values = std::map<std::string, double>;

// A parameter's value, `fallback` (its null value) when the set does not name it.
double valueOr(const Values& v, const char* key, double fallback) {
    const auto it = v.find(key);
    return it == v.end() ? fallback : it->second;
}

struct Registered {
    EffectEntry entry;
    std::function<std::unique_ptr<Effect>(const Values&, const RunConditions&)> make;
};

// Each parameter's last two fields: the effect's name (filled in by
// effectCatalogue) and a typical value where the effect is clearly present,
// the magnitude the diagnosis screens it at. For a petiole of r ~ 3 mm
// (tension about 2 N/mm, torsion about 3e-3 N m/rad) the grip compliances
// below take 15 to 20 % off the clamped slopes, and their slips (0.1 mm,
// 0.05 rad) are a few per cent of the way to a tension or torsion peak (about
// 3 mm, 2 rad there), the toe of a seating grip; a coefficient of variation
// of 0.23 (Weibull modulus 5) is a wide scatter of bond strengths; n = 0.05
// changes a response by 12 % per decade of speed; a moisture sensitivity of
// 0.15 per (10 %)^2 takes 14 % off at 10 % from the optimum, 45 % at 20 %.
const std::vector<Registered>& table() {
    static const std::vector<Registered> t = {
        {{"shell_core",
          "a stiffer outer shell over a softer core",
          {{"shell_core_thickness_m", "", "m", 0.0, 2e-3, 0.0, "thickness of the stiffer shell below the surface", "", 1e-3},
           {"shell_core_stiffness_ratio", "", "1", 1.0, 10.0, 1.0, "shell bond stiffness over the core's", "", 3.0}}},
         [](const Values& v, const RunConditions&) -> std::unique_ptr<Effect> {
             const double t = valueOr(v, "shell_core_thickness_m", 0.0);
             const double r = valueOr(v, "shell_core_stiffness_ratio", 1.0);
             auto e = std::make_unique<ShellCoreEffect>(t, r);  // validates
             if (t == 0.0 || r == 1.0) return nullptr;
             return e;
         }},
        {{"axial_gradient",
          "stiffness and strength varying along the specimen",
          {{"axial_gradient_stiffness_ratio", "", "1", 0.25, 4.0, 1.0, "bond stiffness at one end over the other's", "", 2.0},
           {"axial_gradient_strength_ratio", "", "1", 0.25, 4.0, 1.0, "bond strength at one end over the other's", "", 2.0}}},
         [](const Values& v, const RunConditions&) -> std::unique_ptr<Effect> {
             const double k = valueOr(v, "axial_gradient_stiffness_ratio", 1.0);
             const double s = valueOr(v, "axial_gradient_strength_ratio", 1.0);
             auto e = std::make_unique<AxialGradientEffect>(k, s);
             if (k == 1.0 && s == 1.0) return nullptr;
             return e;
         }},
        {{"grip_compliance",
          "compliance of the clamps: a lower apparent stiffness in the clamped tests, none in three-point bending",
          {{"grip_compliance_m_per_N", "", "m/N", 0.0, 1e-3, 0.0, "tension: crosshead travel per newton in the grips", "", 1e-4},
           {"grip_compliance_rad_per_N_m", "", "rad/(N m)", 0.0, 1e3, 0.0, "torsion: grip twist per newton metre", "", 50.0},
           {"grip_slip_m", "", "m", 0.0, 2e-3, 0.0, "tension: slip of the seating grips, taken up as they load", "", 1e-4},
           {"grip_slip_rad", "", "rad", 0.0, 0.5, 0.0, "torsion: slip of the seating grips, taken up as they load", "", 0.05}}},
         [](const Values& v, const RunConditions&) -> std::unique_ptr<Effect> {
             const double t = valueOr(v, "grip_compliance_m_per_N", 0.0);
             const double r = valueOr(v, "grip_compliance_rad_per_N_m", 0.0);
             const double ts = valueOr(v, "grip_slip_m", 0.0);
             const double rs = valueOr(v, "grip_slip_rad", 0.0);
             auto e = std::make_unique<GripComplianceEffect>(t, r, ts, rs);
             if (t == 0.0 && r == 0.0 && ts == 0.0 && rs == 0.0) return nullptr;
             return e;
         }},
        {{"strength_scatter",
          "Weibull-distributed bond strengths: earlier, more gradual failure",
          {{"strength_scatter_cov", "", "1", 0.03, 0.5, 0.0,
            "coefficient of variation of the bond strengths, Weibull-distributed (0 = none; 0.23 is m = 5)", "", 0.23}}},
         [](const Values& v, const RunConditions&) -> std::unique_ptr<Effect> {
             const double cov = valueOr(v, "strength_scatter_cov", 0.0);
             if (cov == 0.0) return nullptr;
             return std::make_unique<StrengthScatterEffect>(cov);
         }},
        {{"rate",
          "bond response scaling with the lab's strain rate (tests at different speeds differ)",
          {{"rate_exponent", "", "1", 0.0, 0.2, 0.0, "n in (lab strain rate / reference)^n on bond stiffness and strength", "", 0.05},
           {"rate_reference_per_s", "", "1/s", 1e-5, 1.0, 1e-3, "strain rate at which the calibrated bonds hold", "", 1e-3}}},
         [](const Values& v, const RunConditions& c) -> std::unique_ptr<Effect> {
             const double n = valueOr(v, "rate_exponent", 0.0);
             const double ref = valueOr(v, "rate_reference_per_s", 1e-3);
             auto e = std::make_unique<RateEffect>(n, ref, c.labStrainRate_per_s);
             if (n == 0.0) return nullptr;
             return e;
         }},
        {{"moisture",
          "bond stiffness and strength depending on the specimen's moisture content, with an optimum",
          {{"moisture_sensitivity", "", "1", 0.0, 2.0, 0.0,
            "a in exp(-a ((moisture - optimum) / 10 %)^2) on bond stiffness and strength", "", 0.15},
           {"moisture_optimum_pct", "", "%", 0.0, 100.0, 70.0, "moisture content of the stiffest tissue", "", 70.0}}},
         [](const Values& v, const RunConditions& c) -> std::unique_ptr<Effect> {
             const double a = valueOr(v, "moisture_sensitivity", 0.0);
             const double opt = valueOr(v, "moisture_optimum_pct", 70.0);
             auto e = std::make_unique<MoistureEffect>(a, opt, c.moisturePct);
             if (a == 0.0) return nullptr;
             return e;
         }},
    };
    return t;
}

}  // namespace

const std::vector<EffectEntry>& effectCatalogue() {
    static const std::vector<EffectEntry> c = [] {
        std::vector<EffectEntry> out;
        for (const auto& r : table()) {
            out.push_back(r.entry);
            for (auto& p : out.back().parameters) p.effect = r.entry.name;
        }
        return out;
    }();
    return c;
}

bool isEffectParameter(const std::string& key) {
    for (const auto& e : effectCatalogue())
        for (const auto& p : e.parameters)
            if (p.name == key) return true;
    return false;
}

std::vector<std::unique_ptr<Effect>> activeEffects(const Values& values, const RunConditions& conditions) {
    for (const auto& [key, v] : values)
        if (!isEffectParameter(key)) throw Error("unknown effect parameter '" + key + "'");
    std::vector<std::unique_ptr<Effect>> out;
    for (const auto& r : table()) {
        bool named = false;
        for (const auto& p : r.entry.parameters) named = named || values.count(p.name);
        if (!named) continue;
        if (auto e = r.make(values, conditions)) out.push_back(std::move(e));
    }
    return out;
}

}  // namespace petiolab::sim
