#include "app/cli/DoeCommand.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include <cmath>
#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

#include "app/cli/DesignFileOptions.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "fitting/doe/BoxBehnken.h"
#include "fitting/doe/CentralComposite.h"
#include "fitting/doe/PlackettBurman.h"
#include "fitting/doe/TwoLevelFactorial.h"

namespace petiolab::app {

namespace {

struct DoeCliOptions {
    std::string type;
    int factors = 0;
    int runs = 0;
    std::string alpha = "rotatable";
    std::string variant = "circumscribed";
    int center = -1;  // -1: the design's usual number
    std::string names;
    std::vector<double> low;
    std::vector<double> high;
    std::string generators;
    int resolution = 0;
    bool foldOver = false;
    std::uint64_t seed = 0;
    std::filesystem::path csv;
    bool json = false;
};

int log2Exact(int n) {
    int p = 0;
    while ((1 << p) < n) ++p;
    return (1 << p) == n ? p : -1;
}

// A full 2^k cube of 25 factors has 33 million runs: refuse it before the
// design is built instead of filling the memory.
constexpr int kMaxCubeExponent = 20;
void checkCubeSize(int factors, int fraction) {
    if (factors - fraction > kMaxCubeExponent)
        throw UsageError("a 2^" + std::to_string(factors - fraction) + " cube has " +
                         std::to_string(1LL << (factors - fraction)) + " runs; the limit is 2^" +
                         std::to_string(kMaxCubeExponent) + ": give --runs or --generators for a fraction");
}

fitting::Design build(const DoeCliOptions& o) {
    if (o.factors < 1) throw UsageError("--factors must be at least 1");
    if (o.type == "pb") {
        fitting::PlackettBurmanParams p;
        p.factors = o.factors;
        p.runs = o.runs;
        if (p.runs == 0)  // smallest tabulated design that holds the factors
            for (int n : {8, 12, 16, 20, 24})
                if (n > o.factors) {
                    p.runs = n;
                    break;
                }
        if (p.runs == 0) throw Error("Plackett-Burman designs here hold at most 23 factors");
        p.centerPoints = std::max(0, o.center);
        p.foldOver = o.foldOver;
        return fitting::plackettBurman(p);
    }
    if (o.type == "factorial") {
        fitting::TwoLevelFactorialParams p;
        p.factors = o.factors;
        if (o.runs > 0) {
            const int base = log2Exact(o.runs);
            if (base < 0 || base > o.factors)
                throw Error("--runs for a two-level factorial must be a power of two up to 2^" +
                            std::to_string(o.factors) + ", not " + std::to_string(o.runs));
            p.fraction = o.factors - base;
        }
        p.generators = splitList(o.generators);
        if (!p.generators.empty() && o.runs == 0) p.fraction = static_cast<int>(p.generators.size());
        p.minResolution = o.resolution;
        p.centerPoints = std::max(0, o.center);
        checkCubeSize(o.factors, p.fraction);
        return fitting::twoLevelFactorial(p);
    }
    if (o.type == "ccd") {
        fitting::CentralCompositeParams p;
        p.factors = o.factors;
        fitting::parseCcdAlpha(o.alpha, p);
        if (o.variant == "inscribed") p.variant = fitting::CcdVariant::Inscribed;
        else if (o.variant == "face") p.variant = fitting::CcdVariant::FaceCentred;
        p.centerPoints = o.center >= 0 ? o.center : 6;
        if (o.runs > 0) {
            const int base = log2Exact(o.runs - 2 * o.factors - p.centerPoints);
            if (base < 0) throw Error("--runs does not match a CCD of 2^(k-p) + 2k + centre runs");
            p.fraction = o.factors - base;
        }
        checkCubeSize(o.factors, p.fraction);
        return fitting::centralComposite(p);
    }
    if (o.type == "bbd") {
        fitting::BoxBehnkenParams p;
        p.factors = o.factors;
        p.centerPoints = o.center >= 0 ? o.center : 3;
        return fitting::boxBehnken(p);
    }
    throw Error("design type '" + o.type + "': expected pb, factorial, ccd or bbd");
}

}  // namespace

void addDoeCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<DoeCliOptions>();
    auto* cmd = app.add_subcommand("doe", "Generate a design: Plackett-Burman, factorial, central composite, Box-Behnken");
    cmd->add_option("type", o->type, "pb, factorial, ccd or bbd")->required()->check(CLI::IsMember({"pb", "factorial", "ccd", "bbd"}));
    cmd->add_option("--factors", o->factors, "Number of factors")->required()->check(checks::integerBetween(1, 30));
    cmd->add_option("--runs", o->runs, "Runs (pb: 8/12/16/20/24; factorial: 2^(k-p) for a fraction)")
        ->check(checks::integerBetween(0, 1 << 20));
    cmd->add_option("--alpha", o->alpha, "CCD axial distance: rotatable, orthogonal, face, spherical or a number")
        ->capture_default_str();
    cmd->add_option("--variant", o->variant, "CCD: circumscribed, inscribed or face")
        ->check(CLI::IsMember({"circumscribed", "inscribed", "face"}))
        ->capture_default_str();
    cmd->add_option("--center", o->center, "Centre points (default: ccd 6, bbd 3, others 0)")
        ->check(checks::integerBetween(0, 10000));
    cmd->add_option("--names", o->names, "Factor names, comma-separated");
    cmd->add_option("--low", o->low, "Actual low levels, comma-separated")->delimiter(',')->check(checks::finite());
    cmd->add_option("--high", o->high, "Actual high levels, comma-separated")->delimiter(',')->check(checks::finite());
    cmd->add_option("--generators", o->generators, "Fraction generators, e.g. E=ABCD,F=ABC");
    cmd->add_option("--resolution", o->resolution, "Refuse a fraction below this resolution")
        ->check(checks::integerBetween(0, 30));
    cmd->add_flag("--foldover", o->foldOver, "Plackett-Burman: append the fold-over");
    cmd->add_option("--seed", o->seed, "Randomise the run order with this seed (0: standard order)");
    cmd->add_option("--csv", o->csv, "Write the design to this CSV file (run order)");
    cmd->add_flag("--json", o->json, "Print the design as JSON on stdout");
    cmd->callback([o, &ctx] {
        fitting::Design d = build(*o);
        d.setFactors(splitList(o->names), o->low, o->high);
        if (o->seed != 0) d.randomise(o->seed);
        if (!o->csv.empty()) {
            writeFileAtomically(o->csv, d.toCsv());
            ctx.feedback.message("wrote " + std::to_string(d.runs()) + " runs to " + o->csv.string());
        }
        if (o->json) ctx.out << nlohmann::json(d).dump(2) << "\n";
        else if (o->csv.empty()) ctx.out << d.toCsv();
    });
}

}  // namespace petiolab::app
