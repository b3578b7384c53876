#include "fitting/diagnosis/GapMap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <gsl/gsl_cdf.h>

#include "core/Error.h"
#include "fitting/stats/FalseDiscoveryRate.h"

namespace petiolab::fitting {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Moments {
    int n = 0;
    double mean = 0.0;
    double ss = 0.0;  // sum of squares about the mean
};

Moments moments(const std::vector<double>& v) {
    Moments m;
    m.n = static_cast<int>(v.size());
    if (v.empty()) return m;
    for (double x : v) m.mean += x;
    m.mean /= m.n;
    for (double x : v) m.ss += (x - m.mean) * (x - m.mean);
    return m;
}

std::string kindFeature(const GapSample& s) { return s.group.kind + "\n" + s.feature; }

// A group's place in the lab's design without one of its keys, so groups that
// differ only in that key can be paired.
std::string keyWithout(const GapSample& s, const std::string& left) {
    const GapGroup& g = s.group;
    return kindFeature(s) + "\n" + (left == "part" ? "" : g.part) + "\n" +
           (left == "moisture" ? "" : g.moistureGroup) + "\n" + (left == "direction" ? "" : g.direction) + "\n" +
           (left == "speed" ? "" : g.speed);
}

// The values of a sample on its cell's scale.
struct Scaled {
    const GapSample* sample = nullptr;
    Moments lab, model;
};

// The t test of `cell.gap` against the variance a (lab, df dfA) + b (model,
// df dfB), Welch-Satterthwaite; a component with no degrees of freedom is
// left out (its scatter is unknown, noted by the caller).
void welchTest(GapCell& cell, double a, double dfA, double b, double dfB) {
    if (!(dfA > 0)) a = 0.0;
    if (!(dfB > 0)) b = 0.0;
    const double v = a + b;
    cell.standardError = std::sqrt(v);
    if (!(dfA > 0)) {
        cell.p = cell.t = cell.degreesOfFreedom = kNaN;
        cell.note = "not testable: no group of this kind has two tests, so the lab's scatter is unknown";
        return;
    }
    if (!(v > 0)) {
        // Replicates that agree to the last digit: only an exact match is no gap.
        cell.degreesOfFreedom = dfA + dfB;
        cell.t = cell.gap == 0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), cell.gap);
        cell.p = cell.gap == 0 ? 1.0 : 0.0;
        cell.note = "the lab's replicates and the model's seeds show no scatter";
        return;
    }
    double denominator = 0.0;
    if (a > 0) denominator += a * a / dfA;
    if (b > 0) denominator += b * b / dfB;
    cell.degreesOfFreedom = v * v / denominator;
    cell.t = cell.gap / cell.standardError;
    cell.p = std::min(1.0, 2.0 * gsl_cdf_tdist_Q(std::abs(cell.t), cell.degreesOfFreedom));
}

GapCell cellOf(const GapSample& s, const PooledScatter& pooled) {
    GapCell c;
    c.group = s.group;
    c.feature = s.feature;
    c.phase = s.phase;
    c.scale = pooled.scale;
    return c;
}

std::string csvText(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
}

std::string csvNumber(double v) {
    if (!std::isfinite(v)) return "";
    std::ostringstream o;
    o.precision(10);
    o << v;
    return o.str();
}

}  // namespace

std::string GapGroup::label() const {
    std::string s = kind;
    for (const std::string* part : {&this->part, &moistureGroup, &direction, &speed})
        if (!part->empty()) s += " " + *part;
    return s;
}

std::string featureUnit(const std::string& feature) {
    static const std::vector<std::pair<std::string, std::string>> suffixes = {
        {"_Nmm_per_rad", "N·mm/rad"}, {"_N_per_mm", "N/mm"}, {"_Nmm", "N·mm"}, {"_mJ", "mJ"}, {"_MPa", "MPa"},
        {"_mm", "mm"},                {"_deg", "°"},         {"_N", "N"},     {"_fraction", "1"}};
    for (const auto& [suffix, unit] : suffixes)
        if (feature.size() > suffix.size() && feature.compare(feature.size() - suffix.size(), suffix.size(), suffix) == 0)
            return unit;
    return "";
}

std::string GapCell::gapUnit() const {
    const std::string base = scale == "log" ? "log ratio" : featureUnit(feature);
    return contrast == "moisture_trend" ? base + " per % moisture" : base;
}

namespace {

void checkSamples(const std::vector<GapSample>& samples, const GapMapOptions& options) {
    if (!(options.falseDiscoveryRate > 0 && options.falseDiscoveryRate < 1))
        throw Error("gap map: the false discovery rate must lie in (0, 1)");
    for (const auto& s : samples)
        for (const auto* values : {&s.lab, &s.model})
            for (double v : *values)
                if (!std::isfinite(v))
                    throw Error("gap map: " + s.group.label() + " " + s.feature + " holds a value that is not finite");
}

// The scale of each kind x feature: log when every value is positive.
std::map<std::string, bool> logScales(const std::vector<GapSample>& samples) {
    std::map<std::string, bool> logScale;
    for (const auto& s : samples) {
        auto [it, fresh] = logScale.emplace(kindFeature(s), s.phase != "toe");
        (void)fresh;
        for (const auto* values : {&s.lab, &s.model})
            for (double v : *values)
                if (!(v > 0)) it->second = false;
    }
    return logScale;
}

std::vector<Scaled> onTheirScales(const std::vector<GapSample>& samples, const std::map<std::string, bool>& logScale) {
    std::vector<Scaled> scaled;
    for (const auto& s : samples) {
        const bool log = logScale.at(kindFeature(s));
        auto onScale = [log](std::vector<double> v) {
            if (log)
                for (double& x : v) x = std::log(x);
            return v;
        };
        scaled.push_back({&s, moments(onScale(s.lab)), moments(onScale(s.model))});
    }
    return scaled;
}

// Scatter pooled within the groups of each kind x feature, in the order the
// kinds x features first appear (map.scatter).
std::map<std::string, PooledScatter> pooledScatter(const std::vector<Scaled>& scaled,
                                                   const std::map<std::string, bool>& logScale, GapMap& map) {
    std::map<std::string, PooledScatter> pooled;
    std::vector<std::string> order;
    for (const auto& sc : scaled) {
        const std::string key = kindFeature(*sc.sample);
        auto [it, fresh] = pooled.emplace(key, PooledScatter{});
        PooledScatter& p = it->second;
        if (fresh) {
            order.push_back(key);
            p.kind = sc.sample->group.kind;
            p.feature = sc.sample->feature;
            p.scale = logScale.at(key) ? "log" : "linear";
        }
        if (sc.lab.n > 1) {
            p.labSd += sc.lab.ss;  // sums first, divided below
            p.labDf += sc.lab.n - 1;
        }
        if (sc.model.n > 1) {
            p.modelSd += sc.model.ss;
            p.modelDf += sc.model.n - 1;
        }
    }
    for (auto& [key, p] : pooled) {
        p.labSd = p.labDf > 0 ? std::sqrt(p.labSd / p.labDf) : kNaN;
        p.modelSd = p.modelDf > 0 ? std::sqrt(p.modelSd / p.modelDf) : kNaN;
    }
    for (const auto& key : order) map.scatter.push_back(pooled.at(key));
    return pooled;
}

double variance(double sd, double df) { return df > 0 ? sd * sd : 0.0; }

// One cell per group: the model's mean against the lab's.
void addGroupCells(const std::vector<Scaled>& scaled, const std::map<std::string, PooledScatter>& pooled, GapMap& map) {
    for (const auto& sc : scaled) {
        const PooledScatter& p = pooled.at(kindFeature(*sc.sample));
        GapCell c = cellOf(*sc.sample, p);
        c.labCount = sc.lab.n;
        c.modelCount = sc.model.n;
        const bool log = c.scale == "log";
        c.labMean = log ? std::exp(sc.lab.mean) : sc.lab.mean;
        c.modelMean = log ? std::exp(sc.model.mean) : sc.model.mean;
        c.modelOnScale = sc.model.n ? sc.model.mean : kNaN;
        if (sc.lab.n == 0 || sc.model.n == 0) {
            c.labMean = sc.lab.n ? c.labMean : kNaN;
            c.modelMean = sc.model.n ? c.modelMean : kNaN;
            c.gap = c.gapPercent = c.standardError = c.degreesOfFreedom = c.t = c.p = kNaN;
            c.note = sc.model.n == 0 ? "not testable: the model's runs gave no value" : "not testable: no lab value";
        } else {
            c.gap = sc.model.mean - sc.lab.mean;
            c.gapPercent = log ? 100.0 * std::expm1(c.gap) : kNaN;
            welchTest(c, variance(p.labSd, p.labDf) / sc.lab.n, p.labDf, variance(p.modelSd, p.modelDf) / sc.model.n,
                      p.modelDf);
        }
        map.cells.push_back(c);
    }
}

// Contrast of two groups (a - b on the scale): left against right, fast
// against slow.
void addPairCell(const Scaled& a, const Scaled& b, const std::string& contrast,
                 const std::map<std::string, PooledScatter>& pooled, GapMap& map) {
    const PooledScatter& p = pooled.at(kindFeature(*a.sample));
    GapCell c = cellOf(*a.sample, p);
    c.contrast = contrast;
    if (contrast == "left_vs_right") c.group.direction = a.sample->group.direction + " vs " + b.sample->group.direction;
    else c.group.speed = a.sample->group.speed + " vs " + b.sample->group.speed;
    c.labCount = a.lab.n + b.lab.n;
    c.modelCount = a.model.n + b.model.n;
    c.labMean = a.lab.mean - b.lab.mean;
    c.modelMean = a.model.mean - b.model.mean;
    c.modelOnScale = c.modelMean;
    c.gap = c.modelMean - c.labMean;
    c.gapPercent = kNaN;
    welchTest(c, variance(p.labSd, p.labDf) * (1.0 / a.lab.n + 1.0 / b.lab.n), p.labDf,
              variance(p.modelSd, p.modelDf) * (1.0 / a.model.n + 1.0 / b.model.n), p.modelDf);
    map.cells.push_back(c);
}

bool usable(const Scaled& s) { return s.lab.n > 0 && s.model.n > 0; }

void addDirectionContrasts(const std::vector<Scaled>& scaled, const std::map<std::string, PooledScatter>& pooled,
                           GapMap& map) {
    std::map<std::string, std::vector<const Scaled*>> byDirection;
    for (const auto& sc : scaled)
        if (usable(sc) && !sc.sample->group.direction.empty()) byDirection[keyWithout(*sc.sample, "direction")].push_back(&sc);
    for (const auto& [key, group] : byDirection) {
        const Scaled *left = nullptr, *right = nullptr;
        for (const Scaled* s : group) (s->sample->group.direction == "left" ? left : right) = s;
        if (left && right && left != right) addPairCell(*left, *right, "left_vs_right", pooled, map);
    }
}

void addSpeedContrasts(const std::vector<Scaled>& scaled, const std::map<std::string, PooledScatter>& pooled,
                       GapMap& map) {
    std::map<std::string, std::vector<const Scaled*>> bySpeed;
    for (const auto& sc : scaled)
        if (usable(sc) && sc.sample->group.speedSi > 0) bySpeed[keyWithout(*sc.sample, "speed")].push_back(&sc);
    for (auto& [key, group] : bySpeed) {
        const auto [slow, fast] = std::minmax_element(group.begin(), group.end(), [](const Scaled* a, const Scaled* b) {
            return a->sample->group.speedSi < b->sample->group.speedSi;
        });
        if ((*fast)->sample->group.speedSi > (*slow)->sample->group.speedSi)
            addPairCell(**fast, **slow, "fast_vs_slow", pooled, map);
    }
}

// The least-squares slope over the tests (or seeds) of the moisture groups,
// every one at its group's moisture content (`sxx` its Sxx).
double moistureSlope(const std::vector<const Scaled*>& group, bool lab, double& sxx) {
    double n = 0, mx = 0, my = 0;
    for (const Scaled* s : group) {
        const Moments& m = lab ? s->lab : s->model;
        n += m.n;
        mx += m.n * s->sample->group.moisturePct;
        my += m.n * m.mean;
    }
    mx /= n;
    my /= n;
    double sxy = 0;
    sxx = 0;
    for (const Scaled* s : group) {
        const Moments& m = lab ? s->lab : s->model;
        const double dx = s->sample->group.moisturePct - mx;
        sxx += m.n * dx * dx;
        sxy += m.n * dx * (m.mean - my);
    }
    return sxy / sxx;
}

// The moisture trend of each kind x feature x other keys: the model's slope
// against the lab's, its variance the pooled scatter over Sxx.
void addMoistureTrends(const std::vector<Scaled>& scaled, const std::map<std::string, PooledScatter>& pooled,
                       GapMap& map) {
    std::map<std::string, std::vector<const Scaled*>> byMoisture;
    for (const auto& sc : scaled)
        if (usable(sc) && std::isfinite(sc.sample->group.moisturePct))
            byMoisture[keyWithout(*sc.sample, "moisture")].push_back(&sc);
    for (const auto& entry : byMoisture) {
        const std::vector<const Scaled*>& group = entry.second;
        std::set<double> levels;
        for (const Scaled* s : group) levels.insert(s->sample->group.moisturePct);
        if (levels.size() < 2) continue;
        const PooledScatter& p = pooled.at(kindFeature(*group.front()->sample));
        GapCell c = cellOf(*group.front()->sample, p);
        c.contrast = "moisture_trend";
        c.group.moistureGroup = "trend";
        c.group.moisturePct = kNaN;
        for (const Scaled* s : group) {
            c.labCount += s->lab.n;
            c.modelCount += s->model.n;
        }
        double sxxLab = 0, sxxModel = 0;
        c.labMean = moistureSlope(group, true, sxxLab);
        c.modelMean = moistureSlope(group, false, sxxModel);
        c.modelOnScale = c.modelMean;
        c.gap = c.modelMean - c.labMean;
        c.gapPercent = kNaN;
        welchTest(c, variance(p.labSd, p.labDf) / sxxLab, p.labDf, variance(p.modelSd, p.modelDf) / sxxModel, p.modelDf);
        map.cells.push_back(c);
    }
}

// Benjamini-Hochberg over every tested cell.
void flagDiscrepancies(GapMap& map, const GapMapOptions& options) {
    std::vector<double> pv;
    for (const auto& c : map.cells) pv.push_back(c.p);
    const std::vector<double> q = benjaminiHochbergAdjusted(pv);
    for (std::size_t i = 0; i < map.cells.size(); ++i) {
        GapCell& c = map.cells[i];
        c.q = q[i];
        c.discrepant = std::isfinite(c.q) && c.q <= options.falseDiscoveryRate;
        map.tested += std::isfinite(c.p) ? 1 : 0;
        map.discrepant += c.discrepant ? 1 : 0;
    }
}

}  // namespace

GapMap buildGapMap(const std::vector<GapSample>& samples, const GapMapOptions& options) {
    checkSamples(samples, options);
    const std::map<std::string, bool> logScale = logScales(samples);
    const std::vector<Scaled> scaled = onTheirScales(samples, logScale);
    GapMap map;
    map.falseDiscoveryRate = options.falseDiscoveryRate;
    const std::map<std::string, PooledScatter> pooled = pooledScatter(scaled, logScale, map);
    addGroupCells(scaled, pooled, map);
    addDirectionContrasts(scaled, pooled, map);
    addSpeedContrasts(scaled, pooled, map);
    addMoistureTrends(scaled, pooled, map);
    flagDiscrepancies(map, options);
    return map;
}

nlohmann::json GapMap::toJson() const {
    nlohmann::json cellsJson = nlohmann::json::array();
    auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    for (const auto& c : cells) {
        nlohmann::json j = {{"kind", c.group.kind},
                            {"part", c.group.part},
                            {"moisture_group", c.group.moistureGroup},
                            {"direction", c.group.direction},
                            {"speed", c.group.speed},
                            {"moisture_pct", number(c.group.moisturePct)},
                            {"feature", c.feature},
                            {"phase", c.phase},
                            {"contrast", c.contrast},
                            {"scale", c.scale},
                            {"unit", c.contrast.empty() ? featureUnit(c.feature) : c.gapUnit()},
                            {"lab_n", c.labCount},
                            {"lab_mean", number(c.labMean)},
                            {"model_n", c.modelCount},
                            {"model_mean", number(c.modelMean)},
                            {"gap", number(c.gap)},
                            {"gap_unit", c.gapUnit()},
                            {"gap_percent", number(c.gapPercent)},
                            {"standard_error", number(c.standardError)},
                            {"df", number(c.degreesOfFreedom)},
                            {"t", number(c.t)},
                            {"p", number(c.p)},
                            {"q", number(c.q)},
                            {"discrepant", c.discrepant}};
        if (!c.note.empty()) j["note"] = c.note;
        cellsJson.push_back(j);
    }
    nlohmann::json scatterJson = nlohmann::json::array();
    for (const auto& s : scatter)
        scatterJson.push_back({{"kind", s.kind},
                               {"feature", s.feature},
                               {"scale", s.scale},
                               {"lab_sd", number(s.labSd)},
                               {"lab_df", s.labDf},
                               {"model_sd", number(s.modelSd)},
                               {"model_df", s.modelDf}});
    return {{"false_discovery_rate", falseDiscoveryRate}, {"tested", tested},        {"discrepant", discrepant},
            {"cells", cellsJson},                        {"pooled_scatter", scatterJson}};
}

std::string GapMap::toCsv() const {
    std::ostringstream o;
    o << "kind,part,moisture_group,direction,speed,moisture_pct,feature,phase,contrast,scale,lab_n,lab_mean,model_n,"
         "model_mean,gap,gap_unit,gap_percent,standard_error,df,t,p,q,discrepant,note\n";
    for (const auto& c : cells) {
        o << csvText(c.group.kind) << ',' << csvText(c.group.part) << ',' << csvText(c.group.moistureGroup) << ','
          << csvText(c.group.direction) << ',' << csvText(c.group.speed) << ',' << csvNumber(c.group.moisturePct) << ','
          << csvText(c.feature) << ',' << csvText(c.phase) << ',' << csvText(c.contrast) << ',' << c.scale << ','
          << c.labCount << ',' << csvNumber(c.labMean) << ',' << c.modelCount << ',' << csvNumber(c.modelMean) << ','
          << csvNumber(c.gap) << ',' << csvText(c.gapUnit()) << ',' << csvNumber(c.gapPercent) << ','
          << csvNumber(c.standardError) << ',' << csvNumber(c.degreesOfFreedom) << ',' << csvNumber(c.t) << ','
          << csvNumber(c.p) << ',' << csvNumber(c.q) << ',' << (c.discrepant ? "yes" : "no") << ',' << csvText(c.note)
          << '\n';
    }
    return o.str();
}

}  // namespace petiolab::fitting
