#pragma once
// The fitted response surface of a calibration (the CCD's quadratic model in
// coded units), rebuilt from the coefficients calibration.json holds, so the
// contour the page and the report draw is the surface the CLI reported.
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "fitting/doe/FactorCoding.h"

namespace petiolab::app {

class QuadraticSurface {
public:
    // fit: a RegressionFit JSON ({"terms": [{"name", "coef"}, ...]}) whose term
    // names use `coding`'s factor names ("a", "a:b", "a^2"). Throws Error
    // naming a term it cannot read.
    QuadraticSurface(const nlohmann::json& fit, std::vector<fitting::FactorCoding> coding);

    int factorCount() const { return static_cast<int>(coding_.size()); }
    const std::vector<fitting::FactorCoding>& coding() const { return coding_; }
    double predictCoded(const Eigen::VectorXd& x) const;

private:
    struct Term {
        std::vector<int> powers;
        double coef = 0.0;
    };
    std::vector<fitting::FactorCoding> coding_;
    double intercept_ = 0.0;
    std::vector<Term> terms_;
};

}  // namespace petiolab::app
