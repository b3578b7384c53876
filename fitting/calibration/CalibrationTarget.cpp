#include "fitting/calibration/CalibrationTarget.h"

#include <cmath>
#include <sstream>

#include "core/Error.h"

namespace petiolab::fitting {

std::vector<CalibrationFactor> studyBondFactors() {
    return {
        {"bond_normal_stiffness_N_per_m3", 1.0e9, 5.0e9},
        {"bond_shear_stiffness_N_per_m3", 2.5e9, 7.5e9},
        {"bond_normal_strength_Pa", 1.0e11, 2.0e11},
        {"bond_shear_strength_Pa", 5.0e10, 1.0e11},
        {"bond_disk_scale", 1.0, 1.5},
    };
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
