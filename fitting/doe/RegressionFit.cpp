#include "fitting/doe/RegressionFit.h"

#include <cmath>
#include <limits>

#include <gsl/gsl_cdf.h>

#include "core/Error.h"
#include "fitting/stats/SampleSummary.h"

namespace petiolab::fitting {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What compute() cannot fit: a bad confidence level, names that do not match
// the columns, a non-finite response, fewer runs than coefficients.
void checkRegressionInputs(int n, int p, const Eigen::VectorXd& y, const std::vector<std::string>& names,
                           const RegressionParams& params) {
    if (!(params.confidence > 0.0 && params.confidence < 1.0))
        throw Error("the confidence level must lie between 0 and 1");
    if (static_cast<int>(names.size()) != p - 1) throw Error("one name per model term is needed");
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(y(i)))
            throw Error("the response of run " + std::to_string(i + 1) + " is NaN or infinite");
    if (n < p)
        throw Error("the model has " + std::to_string(p) + " coefficients (" + std::to_string(p - 1) +
                    " terms and the intercept) but the design only " + std::to_string(n) +
                    " runs; drop terms or add runs");
    if (n < 2) throw Error("at least two runs are needed");
}

// The q non-intercept columns of X centred on their means and scaled to unit length.
struct ScaledColumns {
    Eigen::RowVectorXd means;
    Eigen::RowVectorXd scales;
    Eigen::MatrixXd Z;
};

ScaledColumns centreAndScale(const Eigen::MatrixXd& X, const std::vector<std::string>& names, int n, int q) {
    ScaledColumns s;
    s.means = Eigen::RowVectorXd::Zero(q);
    s.scales = Eigen::RowVectorXd::Ones(q);
    s.Z.resize(n, q);
    Eigen::RowVectorXd& means = s.means;
    Eigen::RowVectorXd& scales = s.scales;
    Eigen::MatrixXd& Z = s.Z;
    for (int j = 0; j < q; ++j) {
        means(j) = X.col(j + 1).mean();
        Z.col(j) = X.col(j + 1).array() - means(j);
        scales(j) = Z.col(j).norm();
        const double size = std::max(1.0, X.col(j + 1).cwiseAbs().maxCoeff());
        if (!(scales(j) > 1e-12 * size * std::sqrt(static_cast<double>(n))))
            throw Error("term '" + names[static_cast<std::size_t>(j)] +
                        "' is constant over all runs (a factor never changes level); it cannot be estimated");
        Z.col(j) /= scales(j);
    }
    return s;
}

// Least squares of the centred response on the scaled columns.
struct ScaledSolution {
    Eigen::VectorXd betaZ;
    Eigen::MatrixXd Rinv;
    Eigen::VectorXd leverage;
    Eigen::VectorXd qty;
    Eigen::VectorXd resid;
};

ScaledSolution solveScaled(const Eigen::MatrixXd& Z, const Eigen::VectorXd& yc, const std::vector<std::string>& names,
                           int n, int q, const RegressionParams& params) {
    ScaledSolution s;
    s.betaZ = Eigen::VectorXd::Zero(q);
    s.Rinv = Eigen::MatrixXd::Zero(q, q);
    s.leverage = Eigen::VectorXd::Constant(n, 1.0 / n);
    s.qty = Eigen::VectorXd::Zero(q);
    s.resid = yc;
    if (q > 0) {
        Eigen::ColPivHouseholderQR<Eigen::MatrixXd> pivoted(Z);
        pivoted.setThreshold(params.rankTolerance);
        if (pivoted.rank() < q) {
            // The pivots beyond the rank are the terms the others already explain.
            const auto perm = pivoted.colsPermutation().indices();
            std::string aliased;
            for (int r = static_cast<int>(pivoted.rank()); r < q; ++r)
                aliased += (aliased.empty() ? "'" : ", '") + names[static_cast<std::size_t>(perm(r))] + "'";
            throw Error("singular design: " + aliased +
                        " cannot be separated from the other terms (aliased or linearly dependent); "
                        "drop the term or use a design that supports it");
        }
        Eigen::HouseholderQR<Eigen::MatrixXd> qr(Z);
        const Eigen::MatrixXd Qthin = qr.householderQ() * Eigen::MatrixXd::Identity(n, q);
        const Eigen::MatrixXd R = qr.matrixQR().topRows(q).triangularView<Eigen::Upper>();
        s.qty = Qthin.transpose() * yc;
        s.betaZ = R.triangularView<Eigen::Upper>().solve(s.qty);
        s.Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(q, q));
        s.resid = yc - Z * s.betaZ;
        s.leverage += Qthin.rowwise().squaredNorm();
    }
    return s;
}

// Back to the original columns: the coefficients and (X'X)^-1 from the
// scaled solution and (Z'Z)^-1.
void backToOriginalColumns(const ScaledColumns& s, const Eigen::VectorXd& betaZ, const Eigen::MatrixXd& ZtZinv,
                           double yMean, int n, int p, int q, Eigen::VectorXd& beta, Eigen::MatrixXd& unscaled) {
    const Eigen::RowVectorXd& means = s.means;
    const Eigen::RowVectorXd& scales = s.scales;
    beta.resize(p);
    for (int j = 0; j < q; ++j) beta(j + 1) = betaZ(j) / scales(j);
    beta(0) = yMean - (q > 0 ? (means * beta.tail(q))(0) : 0.0);
    unscaled.resize(p, p);
    if (q > 0) {
        const Eigen::MatrixXd V = scales.cwiseInverse().asDiagonal() * ZtZinv * scales.cwiseInverse().asDiagonal();
        const Eigen::VectorXd Vm = V * means.transpose();
        unscaled.bottomRightCorner(q, q) = V;
        unscaled.block(1, 0, q, 1) = -Vm;
        unscaled.block(0, 1, 1, q) = -Vm.transpose();
        unscaled(0, 0) = 1.0 / n + means.dot(Vm);
    } else {
        unscaled(0, 0) = 1.0 / n;
    }
}

std::vector<CoefficientRow> coefficientRows(const Eigen::VectorXd& beta, const Eigen::MatrixXd& covariance,
                                            const Eigen::MatrixXd& ZtZinv, const std::vector<std::string>& names, int p,
                                            int df, double confidence) {
    const double tCrit = df > 0 ? studentTCritical(confidence, df) : kNaN;
    std::vector<CoefficientRow> rows;
    for (int j = 0; j < p; ++j) {
        CoefficientRow r;
        r.name = j == 0 ? "Intercept" : names[static_cast<std::size_t>(j - 1)];
        r.coef = beta(j);
        r.se = df > 0 ? std::sqrt(covariance(j, j)) : kNaN;
        r.t = df > 0 ? r.coef / r.se : kNaN;
        r.p = df > 0 ? 2.0 * gsl_cdf_tdist_Q(std::fabs(r.t), df) : kNaN;
        r.ciLow = r.coef - tCrit * r.se;
        r.ciHigh = r.coef + tCrit * r.se;
        // Z has unit columns, so diag((Z'Z)^-1) is the variance inflation.
        r.vif = j == 0 ? kNaN : ZtZinv(j - 1, j - 1);
        rows.push_back(r);
    }
    return rows;
}

// Per-run diagnostics, PRESS and the adequate precision.
struct RunSummary {
    std::vector<RunDiagnostics> diagnostics;
    double press = 0.0;
    double adeqPrecision = 0.0;
};

RunSummary diagnoseRuns(const Eigen::VectorXd& y, const Eigen::VectorXd& resid, const Eigen::VectorXd& leverage, int n,
                        int p, int df, double msE) {
    RunSummary s;
    double fmin = std::numeric_limits<double>::infinity(), fmax = -fmin;
    for (int i = 0; i < n; ++i) {
        RunDiagnostics d;
        d.run = i + 1;
        d.observed = y(i);
        d.residual = resid(i);
        d.fitted = y(i) - resid(i);
        d.leverage = leverage(i);
        const double oneMinusH = 1.0 - d.leverage;
        const bool usable = df > 0 && oneMinusH > 1e-12;
        d.studentised = usable ? d.residual / std::sqrt(msE * oneMinusH) : kNaN;
        const double r2i = d.studentised * d.studentised;
        d.externallyStudentised = usable && df > 1 && df - r2i > 0 ? d.studentised * std::sqrt((df - 1) / (df - r2i)) : kNaN;
        d.cooksDistance = usable ? r2i * d.leverage / (p * oneMinusH) : kNaN;
        s.press += oneMinusH > 1e-12 ? std::pow(d.residual / oneMinusH, 2) : std::numeric_limits<double>::infinity();
        fmin = std::min(fmin, d.fitted);
        fmax = std::max(fmax, d.fitted);
        s.diagnostics.push_back(d);
    }
    // Design-Expert's adequate precision: the predicted range over the
    // average standard error of prediction at the design points, sqrt(p MSE / n).
    s.adeqPrecision = df > 0 ? (fmax - fmin) / std::sqrt(p * msE / n) : kNaN;
    return s;
}

}  // namespace

nlohmann::json jsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

double RegressionFit::sigma() const { return std::sqrt(mse()); }

double RegressionFit::adjR2() const {
    if (dfResidual() <= 0) return kNaN;
    return 1.0 - (sse_ / dfResidual()) / (sst_ / (n_ - 1));
}

RegressionFit RegressionFit::fit(const ModelSpec& model, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                                 const RegressionParams& params) {
    if (coded.rows() != y.size())
        throw Error("the design has " + std::to_string(coded.rows()) + " runs but the response has " +
                    std::to_string(y.size()) + " values");
    if (!coded.allFinite()) throw Error("the design holds a NaN or infinite factor level");
    RegressionFit f;
    f.model_ = model;
    f.coded_ = coded;
    std::vector<std::string> names;
    for (const auto& t : model.terms()) names.push_back(t.name);
    f.y_ = y;
    f.compute(model.modelMatrix(coded), names, params);
    return f;
}

RegressionFit RegressionFit::fitMatrix(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                       const std::vector<std::string>& names, const RegressionParams& params) {
    if (X.rows() != y.size()) throw Error("the model matrix and the response have different numbers of rows");
    if (X.cols() < 1 || !(X.col(0).array() == 1.0).all())
        throw Error("the first model-matrix column must be the intercept (all ones)");
    RegressionFit f;
    f.y_ = y;
    // Runs with identical model rows are replicates (pure error).
    f.coded_ = X.rightCols(X.cols() - 1);
    f.compute(X, names, params);
    return f;
}

void RegressionFit::compute(const Eigen::MatrixXd& X, const std::vector<std::string>& names,
                            const RegressionParams& params) {
    n_ = static_cast<int>(X.rows());
    p_ = static_cast<int>(X.cols());
    confidence_ = params.confidence;
    checkRegressionInputs(n_, p_, y_, names, params);
    const int q = p_ - 1;  // non-intercept columns

    // Centre and scale.
    yMean_ = y_.mean();
    const Eigen::VectorXd yc = y_.array() - yMean_;
    sst_ = yc.squaredNorm();
    if (!(sst_ > 0.0)) throw Error("the response is the same in every run; there is nothing to model");
    const ScaledColumns scaled = centreAndScale(X, names, n_, q);

    const ScaledSolution z = solveScaled(scaled.Z, yc, names, n_, q, params);
    sse_ = z.resid.squaredNorm();

    const Eigen::MatrixXd ZtZinv = z.Rinv * z.Rinv.transpose();
    backToOriginalColumns(scaled, z.betaZ, ZtZinv, yMean_, n_, p_, q, beta_, unscaled_);
    const int df = dfResidual();
    const double msE = mse();
    covariance_ = unscaled_ * msE;

    rows_ = coefficientRows(beta_, covariance_, ZtZinv, names, p_, df, confidence_);

    sequentialSS_.assign(static_cast<std::size_t>(q), 0.0);
    partialSS_.assign(static_cast<std::size_t>(q), 0.0);
    for (int j = 0; j < q; ++j) {
        sequentialSS_[static_cast<std::size_t>(j)] = z.qty(j) * z.qty(j);
        partialSS_[static_cast<std::size_t>(j)] = z.betaZ(j) * z.betaZ(j) / ZtZinv(j, j);
    }

    RunSummary runs = diagnoseRuns(y_, z.resid, z.leverage, n_, p_, df, msE);
    diagnostics_ = std::move(runs.diagnostics);
    press_ = runs.press;
    adeqPrecision_ = runs.adeqPrecision;
}

double RegressionFit::predict(const Eigen::VectorXd& x) const { return (model_.modelRow(x) * beta_)(0); }

Eigen::VectorXd RegressionFit::gradient(const Eigen::VectorXd& x) const {
    const int k = model_.factorCount();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(k);
    for (int t = 0; t < model_.termCount(); ++t) {
        const auto& pw = model_.terms()[static_cast<std::size_t>(t)].powers;
        for (int f = 0; f < k; ++f) {
            if (pw[static_cast<std::size_t>(f)] == 0) continue;
            double v = beta_(t + 1) * pw[static_cast<std::size_t>(f)];
            for (int h = 0; h < k; ++h) {
                const int e = pw[static_cast<std::size_t>(h)] - (h == f ? 1 : 0);
                for (int r = 0; r < e; ++r) v *= x(h);
            }
            g(f) += v;
        }
    }
    return g;
}

void to_json(nlohmann::json& j, const CoefficientRow& r) {
    j = nlohmann::json{{"name", r.name},          {"coef", jsonNumber(r.coef)},   {"se", jsonNumber(r.se)},
                       {"t", jsonNumber(r.t)},    {"p", jsonNumber(r.p)},         {"ci_low", jsonNumber(r.ciLow)},
                       {"ci_high", jsonNumber(r.ciHigh)}, {"vif", jsonNumber(r.vif)}};
}

void to_json(nlohmann::json& j, const RunDiagnostics& d) {
    j = nlohmann::json{{"run", d.run},
                       {"observed", d.observed},
                       {"fitted", d.fitted},
                       {"residual", d.residual},
                       {"leverage", jsonNumber(d.leverage)},
                       {"studentised", jsonNumber(d.studentised)},
                       {"externally_studentised", jsonNumber(d.externallyStudentised)},
                       {"cooks_distance", jsonNumber(d.cooksDistance)}};
}

void to_json(nlohmann::json& j, const RegressionFit& f) {
    j = nlohmann::json::object();
    j["terms"] = f.coefficients();
    j["r2"] = jsonNumber(f.r2());
    j["adj_r2"] = jsonNumber(f.adjR2());
    j["pred_r2"] = jsonNumber(f.predR2());
    j["press"] = jsonNumber(f.press());
    j["adeq_precision"] = jsonNumber(f.adeqPrecision());
    j["sigma"] = jsonNumber(f.sigma());
    j["mean"] = f.meanResponse();
    j["df_residual"] = f.dfResidual();
    j["confidence"] = f.confidence();
    j["diagnostics"] = f.diagnostics();
}

}  // namespace petiolab::fitting
