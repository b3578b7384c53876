#include "fitting/calibration/CalibrationTarget.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.h"

namespace petiolab::fitting {

std::vector<CalibrationFactor> studyBondFactors(const std::vector<ParameterSpec>& specs) {
    // The study's Table 3 by the parameters' roles, so a solver that names its
    // fields differently gets the same ranges.
    namespace R = ParameterRole;
    const std::pair<const char*, std::pair<double, double>> table[] = {
        {R::BondNormalStiffness, {1.0e9, 5.0e9}},  {R::BondShearStiffness, {2.5e9, 7.5e9}},
        {R::BondNormalStrength, {1.0e11, 2.0e11}}, {R::BondShearStrength, {5.0e10, 1.0e11}},
        {R::BondRadiusScale, {1.0, 1.5}},
    };
    std::vector<CalibrationFactor> out;
    for (const auto& entry : table) {
        // A named variable, not a structured binding: Clang 14 (the sanitizer
        // and fuzz builds) refuses to capture a binding in a lambda.
        const std::string role = entry.first;
        const auto it = std::find_if(specs.begin(), specs.end(), [&role](const ParameterSpec& s) { return s.role == role; });
        if (it == specs.end())
            throw Error("the study's ranges (Table 3) need a parameter of role '" + role +
                        "', which the simulator does not declare");
        out.push_back({it->name, entry.second.first, entry.second.second});
    }
    return out;
}

bool isElasticFeature(const std::string& feature) {
    return feature.rfind("slope_", 0) == 0 || feature.rfind("stiffness_", 0) == 0 || feature == "G_MPa";
}

std::vector<CalibrationFactor> parseFactorList(const std::string& text) {
    std::vector<CalibrationFactor> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        if (item.empty()) continue;
        const auto a = item.find(':');
        const auto b = a == std::string::npos ? a : item.find(':', a + 1);
        if (a == std::string::npos || b == std::string::npos)
            throw Error("factor '" + item + "': expected name:low:high");
        CalibrationFactor f;
        f.name = item.substr(0, a);
        try {
            std::size_t used = 0;
            f.low = std::stod(item.substr(a + 1, b - a - 1), &used);
            f.high = std::stod(item.substr(b + 1), &used);
        } catch (const std::exception&) {
            throw Error("factor '" + item + "': low and high must be numbers");
        }
        if (!std::isfinite(f.low) || !std::isfinite(f.high) || !(f.low < f.high))
            throw Error("factor '" + item + "': needs finite low < high");
        out.push_back(f);
    }
    if (out.empty()) throw Error("no factors given");
    return out;
}

}  // namespace petiolab::fitting
