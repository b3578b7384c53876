#include "app/cli/SimulateCommand.h"

#include "app/cli/OptionChecks.h"
#include "app/cli/UsageError.h"
#include <algorithm>
#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonReader.h"
#include "core/SignificantDigits.h"
#include "core/TestKindTraits.h"
#include "app/workflow/simulation/LabSimulationRequest.h"
#include "sim/DemRun.h"
#include "sim/ModelParameters.h"
#include "sim/VirtualTest.h"

namespace petiolab::app {

namespace {

struct SimulateOptions {
    std::string test = "bending";
    std::string paramsFile;
    std::string preset;
    double radius_mm = 0.0;
    std::string sectionFile;
    double length_mm = 0.0;  // 0: the test's own specimen (core/TestKindTraits)
    double resolution_mm = 0.0;
    double speed = 0.0;
    double span_mm = LabSimulationRequest{}.span_mm;
    double grip_mm = 0.0;  // 0 = a seventh of the length, at most 10 mm
    double end = 0.0;
    std::string direction = "left";
    double speedup = 0.0;
    double ramp = -1.0;  // one natural period of the loading
    double massScale = 0.0;
    std::string quality = "default";
    std::string packing;
    std::string fixtures = "analytic";
    std::uint64_t seed = 1;
    int threads = 1;
    long vtkEvery = 0;
    std::string out;
    bool json = false;
};

// Section file: {"polygon_mm": [[y, z], ...]} (the outline, any orientation).
std::vector<std::pair<double, double>> readSection(const std::string& file) {
    const nlohmann::json j = parseJsonText(readTextFile(file), file);
    const JsonReader r(j, file);
    const char* key = r.has("polygon_mm") ? "polygon_mm" : (r.has("outline_mm") ? "outline_mm" : nullptr);
    if (!key) r.fail("polygon_mm", "expected a list of [y, z] points in mm");
    std::vector<std::pair<double, double>> pts;
    for (const auto& p : j.at(key)) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            r.fail(key, "every point must be [y, z] in mm");
        pts.emplace_back(p[0].get<double>() * 1e-3, p[1].get<double>() * 1e-3);
    }
    return pts;
}

void runSimulate(const SimulateOptions& o, CliContext& ctx) {
    if (o.paramsFile.empty() == o.preset.empty())
        throw UsageError("give exactly one of --params FILE.json or --preset NAME");
    if (o.radius_mm > 0 && !o.sectionFile.empty()) throw UsageError("give either --radius-mm or --section, not both");
    if (o.vtkEvery > 0 && o.out.empty()) throw UsageError("--vtk-every needs --out DIR");

    LabSimulationRequest q;
    q.parameters = o.paramsFile.empty() ? sim::loadPreset(o.preset) : sim::readParameterSetFile(o.paramsFile);
    q.test = parseTestKind(o.test);
    if (!o.sectionFile.empty()) q.sectionPolygon_m = readSection(o.sectionFile);
    q.radius_mm = o.radius_mm;
    q.length_mm = o.length_mm;
    q.span_mm = o.span_mm;
    q.grip_mm = o.grip_mm;
    q.speed = o.speed;  // in the unit of the study's speed for the test (the request's default)
    q.end = o.end;      // mm, or ° for torsion
    q.direction = traitsOf(q.test).angular ? parseTwistDirection(o.direction) : TwistDirection::None;

    sim::DemRunSettings& s = q.settings;
    s.preset = o.quality;
    s.diameter_m = o.resolution_mm * 1e-3;
    s.speedup = o.speedup;
    s.rampFraction = o.ramp;
    s.massScale = o.massScale;
    s.packing = o.packing;
    s.fixtures = o.fixtures;
    s.seed = o.seed;
    s.threads = o.threads;
    s.outDir = o.out;
    s.vtkEvery = o.vtkEvery;

    ctx.feedback.setLabel("simulate " + o.test);
    const LabSimulationOutcome run = runLabSimulation(q, ctx.feedback);
    const sim::DemRunReport& r = run.report;
    for (const auto& w : r.test.warnings) ctx.feedback.warning(w);
    // The features `petiolab calibrate` compares with the lab: the lab's curve
    // analysis of the simulated curve (smoothed peak, detected linear window).
    // The solver's own features above are quick reads (raw maximum, a fixed
    // window); on a noisy curve the two peaks differ.
    const SimulatedRunAnalysis& lab = run.lab;
    if (o.json) {
        ctx.out << simulatedRunSummaryJson(r, run.run.geometry, run.run.protocol, q.parameters.name, lab) << "\n";
        return;
    }
    ctx.out << o.test << ": " << r.info.particles << " spheres, " << r.info.bonds << " bonds, time step "
            << r.diagnostics.at("time_step_s") << " s, " << static_cast<long>(r.diagnostics.at("steps"))
            << " steps, speed-up " << r.speedup << ", " << r.wall_s << " s wall\n";
    for (const auto& [k, v] : r.test.features) ctx.out << "  " << k << " = " << v << "\n";
    if (lab.ok) {
        ctx.out << "  the lab's curve analysis of this curve (what petiolab calibrate compares):\n";
        for (const auto& [k, v] : lab.features)
            if (!r.test.features.count(k) || r.test.features.at(k) != v) ctx.out << "    " << k << " = " << v << "\n";
    } else {
        ctx.out << "  the lab's curve analysis could not read this curve: " << lab.why << "\n";
    }
    ctx.out << "  quasi-static: " << (r.test.quasiStatic ? "yes" : "no") << " (kinetic/work "
            << r.diagnostics.at("kinetic_to_external_work_ratio") << ", end imbalance "
            << r.diagnostics.at("end_force_imbalance_ratio") << ")\n";
    for (const auto& f : r.files)
        if (f.find(".vtp") == std::string::npos) ctx.out << "  wrote " << f << "\n";
}

// "0.05 mm/s (tension), 360 °/min (torsion), ...": the study's speeds, from
// their one source (core/TestKindTraits).
std::string studySpeeds() {
    std::string text;
    for (const TestKind k : allTestKinds()) {
        const LabQuantity& v = traitsOf(k).studySpeed;
        text += (text.empty() ? "" : ", ") + significantDigits(v.value, 3) + " " + v.unit + " (" + toString(k) + ")";
    }
    return text;
}

// "70 mm (tension, torsion, bending), 2 section diameters (compression)":
// the kinds that share a default length named together.
std::string defaultLengths() {
    std::vector<std::pair<std::string, std::string>> groups;  // (length, kinds)
    for (const TestKind k : allTestKinds()) {
        const TestKindTraits& t = traitsOf(k);
        const std::string length = t.defaultLengthInDiameters > 0
                                       ? significantDigits(t.defaultLengthInDiameters, 3) + " section diameters"
                                       : significantDigits(t.defaultLength_mm, 3) + " mm";
        auto same = std::find_if(groups.begin(), groups.end(), [&length](const auto& g) { return g.first == length; });
        if (same == groups.end()) groups.emplace_back(length, toString(k));
        else same->second += ", " + toString(k);
    }
    std::string text;
    for (const auto& [length, kinds] : groups) text += (text.empty() ? "" : ", ") + length + " (" + kinds + ")";
    return text;
}

}  // namespace

void addSimulateCommand(CLI::App& app, CliContext& ctx) {
    auto o = std::make_shared<SimulateOptions>();
    auto* cmd = app.add_subcommand("simulate", "Run a virtual " + testKindChoices() + " test with the DEM solver");
    cmd->add_option("--test", o->test, testKindChoices())->required();
    cmd->add_option("--params", o->paramsFile, "Parameter set JSON {name, values, options}");
    cmd->add_option("--preset", o->preset, "Shipped parameter preset (resources/presets), e.g. study-calibrated");
    cmd->add_option("--radius-mm", o->radius_mm,
                    "Radius of the circular model section (mm; default " +
                        significantDigits(LabSimulationRequest::kDefaultRadius_mm, 3) + ")")
        ->check(checks::positive());
    cmd->add_option("--section", o->sectionFile, "Section JSON {\"polygon_mm\": [[y, z], ...]} instead of a circle");
    cmd->add_option("--length-mm", o->length_mm, "Specimen length (mm; default " + defaultLengths() + ")")
        ->check(checks::positive());
    cmd->add_option("--resolution-mm", o->resolution_mm, "Particle diameter (mm; default from --quality)")
        ->check(checks::positive());
    cmd->add_option("--speed", o->speed, "Lab loading speed, in the unit of the study's speed for the test; "
                                         "default the study's " + studySpeeds())
        ->check(checks::positive());
    cmd->add_option("--span-mm", o->span_mm, "Bending span (mm)")->check(checks::positive())->capture_default_str();
    cmd->add_option("--grip-mm", o->grip_mm,
                    "Tension, torsion: length held in each grip (mm; default a seventh of the length, at most 10 mm)")
        ->check(checks::positive());
    cmd->add_option("--end", o->end, "Stop after this displacement (mm) or angle (deg)")
        ->check(checks::positive());
    cmd->add_option("--direction", o->direction, "Torsion direction: left | right")->capture_default_str();
    cmd->add_option("--speedup", o->speedup,
                    "Simulated / lab speed (default: the loading lasts the --quality preset's number of natural "
                    "periods; a run that is not quasi-static is then rerun at half the speed-up)")
        ->check(checks::positive());
    cmd->add_option("--ramp", o->ramp,
                    "Fraction of the loading over which the clamp or indenter speeds up from rest (0 = jump start; "
                    "default: one natural period of the specimen)")
        ->check(checks::between(0.0, 0.95));
    cmd->add_option("--mass-scale", o->massScale, "Mass scaling factor (>= 1)")->check(checks::atLeast(1.0));
    cmd->add_option("--quality", o->quality, "Resolution preset: coarse | default | fine")->capture_default_str();
    cmd->add_option("--packing", o->packing, "hcp | sc | random (default hcp)");
    cmd->add_option("--fixtures", o->fixtures, "Bending supports and indenter: analytic | mesh (triangle-mesh cylinders)")
        ->capture_default_str();
    cmd->add_option("--seed", o->seed, "Seed of the random packing")->capture_default_str();
    cmd->add_option("--threads", o->threads, "OpenMP threads")
        ->check(checks::integerBetween(1, 1024))
        ->capture_default_str();
    cmd->add_option("--vtk-every", o->vtkEvery, "Write a VTK frame every N steps (needs --out)")
        ->check(checks::integerBetween(0, 1000000000));
    cmd->add_option("--out", o->out, "Folder for the curve CSV, summary JSON, bond breaks and VTK");
    cmd->add_flag("--json", o->json, "Print the summary JSON on stdout");
    cmd->callback([o, &ctx] { runSimulate(*o, ctx); });
}

}  // namespace petiolab::app
