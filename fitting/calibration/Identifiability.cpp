#include "fitting/calibration/Identifiability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <Eigen/SVD>

#include "core/Error.h"
#include "core/SignificantDigits.h"

namespace petiolab::fitting {

namespace {

constexpr int kSensitivityStage = 30;
constexpr double kZ95 = 1.959964;

std::vector<std::string> testsOf(const std::vector<CalibrationTarget>& targets) {
    std::vector<std::string> tests;
    for (const auto& t : targets)
        if (std::find(tests.begin(), tests.end(), t.test) == tests.end()) tests.push_back(t.test);
    return tests;
}

std::string listed(const std::vector<std::string>& items) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? (i + 1 == items.size() ? " and " : ", ") : "") + items[i];
    return s;
}

double relativeError(const CalibrationTarget& t, const IdentifiabilityParams& p) {
    const double r = t.relativeStandardError > 0 ? t.relativeStandardError : p.defaultRelativeError;
    return std::max(r, 1e-3);
}

// Covariance of ln p from weighted rows: V diag(1 / s^2) V^T, with the
// singular values floored so an unseen direction gets a huge variance.
Eigen::MatrixXd covariance(const Eigen::MatrixXd& weighted, Eigen::VectorXd* singular = nullptr) {
    if (weighted.rows() == 0) {  // no row with a value: nothing is seen
        if (singular) *singular = Eigen::VectorXd::Zero(weighted.cols());
        return Eigen::MatrixXd::Identity(weighted.cols(), weighted.cols()) * 1e24;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(weighted, Eigen::ComputeFullV);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(weighted.cols());
    s.head(svd.singularValues().size()) = svd.singularValues();
    if (singular) *singular = s;
    const double smax = s.size() ? s.maxCoeff() : 0.0;
    const double floor = std::max(1e-6 * smax, 1e-12);
    Eigen::VectorXd inv(s.size());
    for (int k = 0; k < s.size(); ++k) inv(k) = 1.0 / std::pow(std::max(s(k), floor), 2);
    return svd.matrixV() * inv.asDiagonal() * svd.matrixV().transpose();
}

// The sensitivity matrix with what the report's steps share: which rows have
// a value, and the algebra on the complete target rows.
struct SensitivityAlgebra {
    const Eigen::MatrixXd& S;
    const std::vector<CalibrationTarget>& targets;
    const std::vector<CalibrationTarget>& candidates;
    const IdentifiabilityParams& p;
    int nt, nc, np;
    std::vector<int> targetRows{};  // complete target rows, in S's numbering
    std::vector<CalibrationTarget> complete{};
    std::vector<std::string> candidatesWithoutAValue{};
    int nw = 0;
    Eigen::MatrixXd W{};  // the complete target rows, each over its relative error
    Eigen::MatrixXd C{};  // covariance of ln p from W

    // Completeness is judged on the calibrated columns; a held column's missing
    // entries only leave those rows out of that column's own comparison.
    bool hasValue(int i) const { return S.row(i).head(np).allFinite(); }
};

// A row with a value missing at the optimum or at a step (a run that gave
// no feature) says nothing about the parameters: it is left out, and named,
// rather than read as "this feature does not respond" (a zero would call a
// parameter undetermined that the feature does determine).
void findCompleteRows(SensitivityAlgebra& a, IdentifiabilityReport& r) {
    const int nt = a.nt, nc = a.nc;
    for (int i = 0; i < nt + nc; ++i) {
        if (a.hasValue(i)) {
            if (i < nt) a.targetRows.push_back(i);
        } else {
            r.rowsWithoutAValue.push_back(r.rows[static_cast<std::size_t>(i)]);
        }
    }
    for (int i = 0; i < nc; ++i)
        if (!a.hasValue(nt + i) && std::find(a.candidatesWithoutAValue.begin(), a.candidatesWithoutAValue.end(),
                                             a.candidates[i].test) == a.candidatesWithoutAValue.end())
            a.candidatesWithoutAValue.push_back(a.candidates[i].test);
    for (int i : a.targetRows) a.complete.push_back(a.targets[static_cast<std::size_t>(i)]);
}

// The weighted rows, their covariance, singular values, rank and condition number.
void weighCompleteRows(SensitivityAlgebra& a, IdentifiabilityReport& r) {
    const int np = a.np;
    a.nw = static_cast<int>(a.targetRows.size());
    const int nw = a.nw;
    a.W.resize(nw, np);
    for (int k = 0; k < nw; ++k) a.W.row(k) = a.S.row(a.targetRows[k]).head(np) / relativeError(a.complete[k], a.p);
    Eigen::VectorXd sv;
    a.C = covariance(a.W, &sv);
    r.singularValues.assign(sv.data(), sv.data() + sv.size());
    const double smax = sv.size() ? sv.maxCoeff() : 0.0;
    for (int k = 0; k < sv.size(); ++k)
        if (sv(k) > 1e-3 * smax && sv(k) > 0) ++r.rank;
    r.conditionNumber = sv.size() && sv.minCoeff() > 0 ? smax / sv.minCoeff() : std::numeric_limits<double>::infinity();
}

// Which test, added, would determine parameter j: its candidate rows appended.
std::vector<std::string> testsThatWouldDetermine(const SensitivityAlgebra& a, int j, double limit) {
    const int nt = a.nt, nc = a.nc, np = a.np, nw = a.nw;
    std::vector<std::string> wouldDo;
    for (const auto& test : testsOf(a.candidates)) {
        std::vector<int> rows;
        for (int i = 0; i < nc; ++i)
            if (a.candidates[i].test == test && a.hasValue(nt + i)) rows.push_back(nt + i);
        if (rows.empty()) continue;
        Eigen::MatrixXd A(nw + static_cast<int>(rows.size()), np);
        A.topRows(nw) = a.W;
        for (std::size_t k = 0; k < rows.size(); ++k)
            A.row(nw + static_cast<int>(k)) = a.S.row(rows[k]).head(np) / a.p.defaultRelativeError;
        if (std::sqrt(std::max(covariance(A)(j, j), 0.0)) <= limit) wouldDo.push_back(test);
    }
    return wouldDo;
}

// When no test would determine parameter j: what it trades off against, and
// what is not known.
void noteNoTestWouldDetermine(const SensitivityAlgebra& a, int j, ParameterIdentifiability& q) {
    const int np = a.np;
    const Eigen::MatrixXd& C = a.C;
    int partner = -1;
    double best = 0.0;
    for (int k = 0; k < np; ++k) {
        if (k == j) continue;
        const double c = C(j, k) / std::sqrt(std::max(C(j, j) * C(k, k), 1e-300));
        if (std::abs(c) > best) {
            best = std::abs(c);
            partner = k;
        }
    }
    if (partner >= 0 && best > 0.9)
        q.note += "; only its combination with " + a.p.parameters[partner] + " is (correlation " + significantDigits(best) +
                  ")";
    if (!a.candidates.empty() && a.candidatesWithoutAValue.size() < testsOf(a.candidates).size())
        q.note += "; no other test kind would determine it either";
    if (!a.candidatesWithoutAValue.empty())
        q.note += "; whether " + listed(a.candidatesWithoutAValue) + " would is unknown (a run gave no value)";
}

// Calibrated parameter j: its interval, and when the targets do not determine
// it, why and what would.
ParameterIdentifiability calibratedParameter(const SensitivityAlgebra& a, int j, const ParameterSet& optimum,
                                             const std::vector<std::string>& targetTests, const std::string& leftOut,
                                             double limit) {
    const int nw = a.nw;
    const Eigen::MatrixXd& W = a.W;
    const Eigen::MatrixXd& C = a.C;
    ParameterIdentifiability q;
    q.name = a.p.parameters[j];
    q.value = optimum.get(q.name);
    const double se = std::sqrt(std::max(C(j, j), 0.0));
    q.ciLow = q.value * std::exp(-kZ95 * se);
    q.ciHigh = q.value * std::exp(kZ95 * se);
    q.determined = se <= limit;
    if (!q.determined) {
        const std::vector<std::string> wouldDo = testsThatWouldDetermine(a, j, limit);
        q.note = q.name + ": not determined by the " + (targetTests.empty() ? std::string("(no)") : listed(targetTests)) +
                 " targets";
        if (nw > 0 && W.col(j).norm() < 1e-6 * std::max(1.0, W.norm())) q.note += " (none of them responds to it)";
        if (!leftOut.empty()) q.note += " (left out, as a run gave no value: " + leftOut + ")";
        if (!wouldDo.empty()) {
            q.note += "; add " + listed(wouldDo);
        } else {
            noteNoTestWouldDetermine(a, j, q);
        }
        q.note += "; 95 % interval [" + significantDigits(q.ciLow) + ", " + significantDigits(q.ciHigh) + "]";
    }
    return q;
}

// Held parameter h: whether the targets see it, and what they cannot tell it from.
ParameterIdentifiability heldParameter(const SensitivityAlgebra& a, int h, const ParameterSet& optimum) {
    const int np = a.np, nw = a.nw;
    const Eigen::MatrixXd& S = a.S;
    const Eigen::MatrixXd& W = a.W;
    ParameterIdentifiability q;
    q.name = a.p.held[h];
    q.value = optimum.get(q.name);
    q.calibrated = false;
    Eigen::VectorXd col(nw);
    for (int k = 0; k < nw; ++k) {
        const double v = S(a.targetRows[k], np + h);
        col(k) = std::isfinite(v) ? v / relativeError(a.complete[k], a.p) : 0.0;  // unknown: no evidence either way
    }
    int partner = -1;
    double best = 0.0;
    for (int k = 0; k < np; ++k) {
        const double denom = col.norm() * W.col(k).norm();
        const double c = denom > 0 ? std::abs(col.dot(W.col(k))) / denom : 0.0;
        if (c > best) {
            best = c;
            partner = k;
        }
    }
    q.determined = false;
    q.note = q.name + ": held at " + significantDigits(q.value);
    bool seen = false;
    for (int k = 0; k < nw; ++k) seen = seen || std::isfinite(S(a.targetRows[k], np + h));
    if (!seen) q.note += "; its effect is unknown (the runs at its step gave no value)";
    else if (col.norm() < 1e-9) q.note += "; the targets do not respond to it";
    else if (partner >= 0 && best > 0.95)
        q.note += "; the targets cannot tell it from " + a.p.parameters[partner] + " (their effects are " +
                  significantDigits(100.0 * best) + " % parallel), so it is not calibrated";
    else if (partner >= 0)
        q.note += "; its effect differs from every calibrated parameter's (at most " + significantDigits(100.0 * best) +
                  " % parallel, to " + a.p.parameters[partner] + "): the targets could calibrate it too";
    return q;
}

}  // namespace

IdentifiabilityReport analyseSensitivity(const Eigen::MatrixXd& S, const std::vector<CalibrationTarget>& targets,
                                         const std::vector<CalibrationTarget>& candidates, const ParameterSet& optimum,
                                         const IdentifiabilityParams& p) {
    const int nt = static_cast<int>(targets.size()), nc = static_cast<int>(candidates.size());
    const int np = static_cast<int>(p.parameters.size()), nh = static_cast<int>(p.held.size());
    if (S.rows() != nt + nc || S.cols() != np + nh) throw Error("identifiability: the sensitivity matrix has the wrong shape");
    IdentifiabilityReport r;
    for (const auto& t : targets) r.rows.push_back(t.id());
    for (const auto& t : candidates) r.rows.push_back(t.id() + " (candidate)");
    r.columns = p.parameters;
    r.columns.insert(r.columns.end(), p.held.begin(), p.held.end());
    r.sensitivity = S;

    SensitivityAlgebra a{S, targets, candidates, p, nt, nc, np};
    findCompleteRows(a, r);
    weighCompleteRows(a, r);

    const std::vector<std::string> targetTests = testsOf(a.complete);
    std::string leftOut;
    for (int i = 0; i < nt; ++i)
        if (!a.hasValue(i)) leftOut += (leftOut.empty() ? "" : ", ") + targets[static_cast<std::size_t>(i)].id();
    const double limit = std::log(p.determinedWithin) / kZ95;  // largest SE of ln p still "determined"
    for (int j = 0; j < np; ++j) r.parameters.push_back(calibratedParameter(a, j, optimum, targetTests, leftOut, limit));
    for (int h = 0; h < nh; ++h) r.parameters.push_back(heldParameter(a, h, optimum));
    return r;
}

IdentifiabilityReport identifiability(RunPool& pool, const ParameterSet& optimum, const IdentifiabilityParams& p,
                                      Feedback& feedback) {
    std::vector<CalibrationTarget> all = p.targets;
    all.insert(all.end(), p.candidates.begin(), p.candidates.end());
    if (all.empty()) throw Error("identifiability: no targets");
    std::vector<std::map<std::string, double>> points{{}};  // the optimum itself, then one step per column
    std::vector<std::string> columns = p.parameters;
    columns.insert(columns.end(), p.held.begin(), p.held.end());
    for (const auto& name : columns) {
        const double v = optimum.get(name);
        if (!(v > 0.0)) throw Error("identifiability: parameter " + name + " must be positive (it is " + significantDigits(v) + ")");
        points.push_back({{name, v * std::exp(p.logStep)}});
    }
    feedback.message("identifiability: " + std::to_string(columns.size()) + " parameters x " +
                     std::to_string(testsOf(all).size()) + " tests");
    const CalibrationStage s = evaluateAtOneSeed(pool, optimum, all, p.preset, p.seed, kSensitivityStage, points, feedback);
    // NaN where a run gave no value (or no positive one, with no log ratio):
    // analyseSensitivity leaves that row out.
    Eigen::MatrixXd S = Eigen::MatrixXd::Constant(static_cast<int>(all.size()), static_cast<int>(columns.size()),
                                                  std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < all.size(); ++i) {
        const auto v0 = s.runs[0].values.find(all[i].id());
        const double y0 = v0 == s.runs[0].values.end() ? std::numeric_limits<double>::quiet_NaN() : v0->second;
        for (std::size_t j = 0; j < columns.size(); ++j) {
            const auto v = s.runs[j + 1].values.find(all[i].id());
            const double y = v == s.runs[j + 1].values.end() ? std::numeric_limits<double>::quiet_NaN() : v->second;
            if (y0 > 0 && y > 0) S(static_cast<int>(i), static_cast<int>(j)) = std::log(y / y0) / p.logStep;
        }
    }
    std::vector<CalibrationTarget> targets = p.targets, candidates = p.candidates;
    IdentifiabilityReport r = analyseSensitivity(S, targets, candidates, optimum, p);
    r.runs = static_cast<int>(s.runs.size() * testsOf(all).size());
    for (const auto& id : r.rowsWithoutAValue)
        feedback.warning("identifiability: " + id + " was not given by every run; its row is left out of the report");
    return r;
}

std::vector<std::string> IdentifiabilityReport::undetermined() const {
    std::vector<std::string> out;
    for (const auto& q : parameters)
        if (q.calibrated && !q.determined) out.push_back(q.note);
    return out;
}

nlohmann::json IdentifiabilityReport::toJson() const {
    nlohmann::json m = nlohmann::json::array();
    for (int i = 0; i < sensitivity.rows(); ++i) {
        std::vector<double> row(sensitivity.cols());
        for (int j = 0; j < sensitivity.cols(); ++j) row[j] = sensitivity(i, j);
        m.push_back(row);
    }
    nlohmann::json ps = nlohmann::json::array();
    for (const auto& q : parameters) {
        nlohmann::json o = {{"name", q.name}, {"value", q.value}, {"calibrated", q.calibrated}, {"determined", q.determined}};
        if (q.calibrated) o["ci95"] = {q.ciLow, q.ciHigh};
        if (!q.note.empty()) o["note"] = q.note;
        ps.push_back(o);
    }
    return {{"rows", rows},
            {"columns", columns},
            {"sensitivity_dlny_dlnp", m},
            {"singular_values", singularValues},
            {"rank", rank},
            {"condition_number", std::isfinite(conditionNumber) ? nlohmann::json(conditionNumber) : nlohmann::json("inf")},
            {"parameters", ps},
            {"rows_without_a_value", rowsWithoutAValue},
            {"runs", runs}};
}

}  // namespace petiolab::fitting
