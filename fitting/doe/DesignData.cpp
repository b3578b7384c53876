#include "fitting/doe/DesignData.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"
#include "core/Excerpt.h"

namespace petiolab::fitting {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool isBookkeeping(const std::string& header) {
    const std::string h = lower(header);
    return h == "std_order" || h == "run_order" || h == "std" || h == "run" || h == "order" || h == "block" ||
           h == "std order" || h == "run order" || endsWith(h, "_coded");
}

std::vector<double> distinctLevels(const Eigen::VectorXd& v) {
    std::vector<double> levels(v.data(), v.data() + v.size());
    std::sort(levels.begin(), levels.end());
    const double scale = std::max(1.0, std::max(std::fabs(levels.front()), std::fabs(levels.back())));
    std::vector<double> out;
    for (double x : levels)
        if (out.empty() || x - out.back() > 1e-9 * scale) out.push_back(x);
    return out;
}

}  // namespace

FactorCoding inferCoding(const std::string& name, const Eigen::VectorXd& values) {
    const auto levels = distinctLevels(values);
    const double lo = levels.front(), hi = levels.back();
    auto has = [&](double x) {
        return std::any_of(levels.begin(), levels.end(), [&](double l) { return std::fabs(l - x) < 1e-9; });
    };
    if (std::fabs(lo + hi) < 1e-9 * std::max(1.0, hi) && has(-1.0) && has(1.0) && hi <= 3.0)
        return {name, -1.0, 1.0};
    if (levels.size() == 5) {
        const double c = 0.5 * (lo + hi);
        if (std::fabs(levels[2] - c) < 1e-6 * (hi - lo) && std::fabs(levels[1] + levels[3] - 2 * c) < 1e-6 * (hi - lo))
            return {name, levels[1], levels[3]};
    }
    return {name, lo, hi};
}

DesignData DesignData::parse(const std::string& content, const std::string& file, const DesignFileParams& params) {
    const CsvTable table = parseCsvTable(content, file);
    auto columnOf = [&](const std::string& name) -> int {
        for (std::size_t c = 0; c < table.columns.size(); ++c)
            if (table.columns[c].header == name) return static_cast<int>(c);
        return -1;
    };
    std::string known;
    for (const auto& c : table.columns) known += (known.empty() ? "" : ", ") + c.header;
    if (params.response.empty()) throw Error("no response column named; give one (columns: " + known + ")", file);
    const int rc = columnOf(params.response);
    if (rc < 0)
        throw Error("missing response column '" + excerpt(params.response) + "' (columns: " + known + ")", file, 1);

    DesignData d;
    d.file = file;
    d.responseName = params.response;
    d.lineOfRow = table.lineOfRow;
    const auto n = static_cast<Eigen::Index>(table.lineOfRow.size());
    std::vector<int> factorColumns;
    if (!params.factors.empty()) {
        for (const auto& f : params.factors) {
            const int c = columnOf(f);
            if (c < 0) throw Error("no factor column '" + excerpt(f) + "' (columns: " + known + ")", file, 1);
            if (c == rc) throw Error("'" + excerpt(f) + "' is the response; it cannot also be a factor", file, 1);
            factorColumns.push_back(c);
        }
    } else {
        for (std::size_t c = 0; c < table.columns.size(); ++c) {
            const auto& h = table.columns[c].header;
            if (static_cast<int>(c) == rc || isBookkeeping(h)) continue;
            if (std::find(params.ignore.begin(), params.ignore.end(), h) != params.ignore.end()) continue;
            factorColumns.push_back(static_cast<int>(c));
        }
    }
    if (factorColumns.empty()) throw Error("no factor columns besides the response '" + excerpt(params.response) + "'", file, 1);
    for (const auto& c : params.coding)
        if (std::none_of(factorColumns.begin(), factorColumns.end(),
                         [&](int fc) { return table.columns[static_cast<std::size_t>(fc)].header == c.name; }))
            throw Error("coding given for '" + excerpt(c.name) + "', which is not a factor column (columns: " + known + ")",
                        file);

    const auto k = static_cast<Eigen::Index>(factorColumns.size());
    d.actual.resize(n, k);
    d.coded.resize(n, k);
    d.writtenCoded = Eigen::MatrixXd::Constant(n, k, std::numeric_limits<double>::quiet_NaN());
    d.response.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) d.response(i) = table.values[static_cast<std::size_t>(rc)][static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < k; ++j) {
        const auto c = static_cast<std::size_t>(factorColumns[static_cast<std::size_t>(j)]);
        const std::string& name = table.columns[c].header;
        d.factorNames.push_back(name);
        for (Eigen::Index i = 0; i < n; ++i) d.actual(i, j) = table.values[c][static_cast<std::size_t>(i)];
        const int codedCol = columnOf(name + "_coded");
        if (codedCol >= 0)
            for (Eigen::Index i = 0; i < n; ++i)
                d.writtenCoded(i, j) = table.values[static_cast<std::size_t>(codedCol)][static_cast<std::size_t>(i)];
        if (distinctLevels(d.actual.col(j)).size() < 2)
            throw Error("factor '" + excerpt(name) + "' has the same value in every run; a constant column cannot be analysed "
                        "(leave it out with --factors, or fix the file)",
                        file, 1, static_cast<int>(c + 1));
        FactorCoding coding;
        bool inferred = true;
        for (const auto& given : params.coding)
            if (given.name == name) {
                coding = given;
                inferred = false;
            }
        if (inferred) coding = inferCoding(name, d.actual.col(j));
        coding.validate();
        d.coding.push_back(coding);
        d.codingInferred.push_back(inferred);
        for (Eigen::Index i = 0; i < n; ++i) d.coded(i, j) = coding.toCoded(d.actual(i, j));
    }
    return d;
}

DesignData DesignData::load(const std::filesystem::path& path, const DesignFileParams& params) {
    return parse(readTextFile(path), path.string(), params);
}

}  // namespace petiolab::fitting
