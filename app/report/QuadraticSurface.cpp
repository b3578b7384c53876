#include "app/report/QuadraticSurface.h"

#include <cmath>

#include "core/Error.h"
#include "fitting/doe/ModelSpec.h"

namespace petiolab::app {

QuadraticSurface::QuadraticSurface(const nlohmann::json& fit, std::vector<fitting::FactorCoding> coding)
    : coding_(std::move(coding)) {
    std::vector<std::string> names;
    for (const auto& c : coding_) names.push_back(c.name);
    if (!fit.contains("terms")) throw Error("response surface: the fit has no terms");
    for (const auto& t : fit["terms"]) {
        const std::string name = t.value("name", "");
        const double coef = t.contains("coef") && t["coef"].is_number() ? t["coef"].get<double>() : 0.0;
        if (name == "Intercept") {
            intercept_ = coef;
            continue;
        }
        // One term at a time: the JSON's order is the fit's, whatever it is.
        const fitting::ModelSpec one = fitting::ModelSpec::parse(name, names);
        if (one.termCount() != 1) throw Error("response surface: cannot read the term '" + name + "'");
        terms_.push_back({one.terms().front().powers, coef});
    }
}

double QuadraticSurface::predictCoded(const Eigen::VectorXd& x) const {
    double y = intercept_;
    for (const auto& t : terms_) {
        double v = t.coef;
        for (std::size_t i = 0; i < t.powers.size(); ++i)
            if (t.powers[i] != 0) v *= std::pow(x(static_cast<Eigen::Index>(i)), t.powers[i]);
        y += v;
    }
    return y;
}

}  // namespace petiolab::app
