#include "sim/DemRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "core/AtomicFile.h"
#include "core/CurveCsv.h"
#include "core/Error.h"
#include "sim/NaturalPeriod.h"
#include "sim/RunOutputs.h"
#include "sim/effects/EffectRegistry.h"
#include "sim/protocols/ProtocolRegistry.h"

namespace petiolab::sim {

namespace {

// One attempt: a fresh model and test at `speedup` (0 = from the natural period).
struct Attempt {
    DemModel model;
    std::unique_ptr<VirtualTest> test;
    NaturalPeriodEstimate period;
    VirtualTestOptions options;
};

Attempt prepare(const ModelParameters& model, const SpecimenGeometry& geometry, const SimulationProtocol& protocol,
                const DemRunSettings& s, const ResolutionPreset& preset, double speedup) {
    PackingOptions po;
    po.kind = preset.packing;
    po.diameter_m = preset.diameter_m;
    po.seed = s.seed;
    Attempt a;
    // The lab's test, as it ran (effects of the loading conditions read it).
    RunConditions conditions;
    conditions.kind = protocol.kind;
    conditions.moisturePct = protocol.moisturePct;
    const double labRate = protocol.rateSi > 0 ? protocol.rateSi : VirtualTestOptions::defaultLabRate(protocol.kind);
    const std::unique_ptr<Protocol> test = makeProtocol(protocol.kind);
    VirtualTestOptions& vo = a.options;
    vo.kind = protocol.kind;
    vo.labRate = labRate;
    vo.direction = protocol.direction == TwistDirection::None ? TwistDirection::Left : protocol.direction;
    vo.span_m = protocol.span_m;
    vo.setLabGrip(protocol.grip_m);
    // The length the lab's formulas see (checks the grips, span or platens).
    const double freeLength = test->freeLength(geometry.length_m, vo, preset.diameter_m);
    {
        const double radius = geometry.radius_m > 0 ? geometry.radius_m : std::sqrt(sectionFor(geometry)->area() / std::numbers::pi);
        conditions.labStrainRate_per_s = labRate > 0 && radius > 0 ? test->strainRate(labRate, radius, freeLength) : 0.0;
    }
    a.model = buildDemModel(model, geometry, po, preset.massScale, s.threads, preset.inertiaScale, conditions);
    vo.endDisplacement =
        protocol.endDisplacement > 0 ? protocol.endDisplacement : VirtualTestOptions::defaultEndDisplacement(protocol.kind);
    vo.curvePoints = s.curvePoints;
    if (s.fixtures == "mesh") vo.meshFixtures = true;
    else if (!s.fixtures.empty() && s.fixtures != "analytic")
        throw Error("unknown fixtures '" + s.fixtures + "' (known: analytic, mesh)");
    a.period = firstNaturalPeriod(*a.model.world, a.model.info, *test, freeLength);
    // The loading lasts loadingPeriods natural periods; the ramp takes at least
    // one of them, so the start excites the specimen no more than a slow lab
    // start does.
    const double labDuration = vo.endDisplacement / vo.labRate;
    const double periods = s.loadingPeriods > 0 ? s.loadingPeriods : preset.loadingPeriodsFor(protocol.kind);
    const double loading = periods * a.period.period_s;
    vo.speedup = speedup > 0 ? speedup : loading > 0 ? std::max(1.0, labDuration / loading) : 1.0;
    vo.rampFraction = s.rampFraction >= 0 ? s.rampFraction : std::clamp(1.0 / periods, 0.05, 0.5);
    vo.naturalPeriod_s = a.period.period_s;
    for (const auto& e : activeEffects(model.effectValues, conditions)) e->adjustTest(vo);
    a.test = std::make_unique<VirtualTest>(*a.model.world, a.model.info, vo);
    return a;
}

std::string fmt3(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

// The quasi-static figures and the peak of one attempt (rate-convergence rule).
QuasiStaticAttempt measuredAttempt(const VirtualTestResult& t, double speedup) {
    QuasiStaticAttempt q;
    q.speedup = speedup;
    auto diag = [&](const char* key) {
        const auto it = t.diagnostics.find(key);
        return it == t.diagnostics.end() ? 0.0 : it->second;
    };
    q.kineticRatio = diag("kinetic_to_external_work_ratio");
    q.imbalance = diag("end_force_imbalance_ratio");
    q.damageImbalance = diag("end_force_imbalance_after_first_break_ratio");
    if (!t.curve.y.empty()) {
        const auto peak = std::max_element(t.curve.y.begin(), t.curve.y.end());
        q.peak = *peak;
        q.xAtPeak = t.curve.x[static_cast<std::size_t>(peak - t.curve.y.begin())];
    }
    return q;
}

// Runs the test, and reruns it at half the speed-up while it fails the
// quasi-static check, up to the preset's limit; returns the last attempt,
// with rep.test, rep.speedup and the warnings about the reruns filled in.
Attempt runUntilQuasiStatic(const ModelParameters& model, const SpecimenGeometry& geometry,
                            const SimulationProtocol& protocol, const DemRunSettings& s, DemRunReport& rep,
                            std::unique_ptr<VtkSeries>& vtk, std::vector<std::string>& rerunNotes, Feedback& feedback) {
    // A run that fails the quasi-static check is rerun at half the speed-up, up
    // to the preset's limit, unless the user fixed the speed-up: its features
    // would be inertia's, not the specimen's.
    const int reruns = s.speedup > 0 ? 0 : std::max(0, s.quasiStaticReruns >= 0 ? s.quasiStaticReruns
                                                                                : rep.preset.quasiStaticReruns);
    double speedup = s.speedup;
    Attempt a;
    QuasiStaticAttempt previous;
    std::string acceptedNote;
    for (int attempt = 0;; ++attempt) {
        a = prepare(model, geometry, protocol, s, rep.preset, speedup);
        FrameCallback frames;
        if (!s.outDir.empty() && s.vtkEvery > 0) {
            vtk = std::make_unique<VtkSeries>(s.outDir / "vtk");  // a rerun starts the series again
            frames = [&](const DemWorld& w, int) { vtk->addFrame(w); };
        }
        rep.test = a.test->run(feedback, frames, s.vtkEvery, s.onSample);
        rep.speedup = a.options.speedup;
        if (rep.test.quasiStatic) break;
        const QuasiStaticAttempt now = measuredAttempt(rep.test, rep.speedup);
        if (attempt > 0 && fractureImbalanceConverged(previous, now, a.options.quasiStatic)) {
            rep.test.quasiStatic = true;
            rep.test.warnings.pop_back();  // the check's own failure, superseded by:
            acceptedNote = "accepted at speed-up " + fmt3(now.speedup) + ": the end-reaction imbalance after the first broken bond (" +
                           fmt3(previous.damageImbalance) + " at speed-up " + fmt3(previous.speedup) + ", " +
                           fmt3(now.damageImbalance) + " at half of it) did not fall with the loading rate and the peak moved " +
                           fmt3(100.0 * std::abs(now.peak / previous.peak - 1.0)) +
                           " %: it is the fracture's own dynamics, not the loading's";
            break;
        }
        previous = now;
        if (attempt >= reruns) break;
        rerunNotes.push_back("rerun at half the speed-up (" + fmt3(rep.speedup) + " -> " + fmt3(0.5 * rep.speedup) +
                             "): " + rep.test.warnings.back());
        speedup = 0.5 * rep.speedup;
        feedback.message(rerunNotes.back());
    }
    if (!acceptedNote.empty()) rerunNotes.push_back(acceptedNote);
    if (!rerunNotes.empty()) {
        rep.test.warnings.insert(rep.test.warnings.begin(), rerunNotes.begin(), rerunNotes.end());
        if (!rep.test.quasiStatic)
            rep.test.warnings.push_back("still not quasi-static after " + std::to_string(rerunNotes.size()) +
                                        " rerun(s): its features are inertia's, not the specimen's");
    }
    return a;
}

// The run's figures beside the curve's: sizes, steps, energies, the period.
void addRunDiagnostics(DemRunReport& rep, const Attempt& a, const ModelParameters& model, const DemRunSettings& s,
                       const SimulationProtocol& protocol, const SpecimenGeometry& geometry, std::size_t reruns) {
    const DemModel& dm = a.model;
    const VirtualTestOptions& vo = a.options;
    auto& d = rep.diagnostics;
    d = rep.test.diagnostics;
    d["particles"] = dm.info.particles;
    d["bonds"] = dm.info.bonds;
    d["bonds_intact"] = dm.world->intactBondCount();
    d["solid_fraction"] = dm.info.solidFraction;
    d["particle_diameter_mm"] = rep.preset.diameter_m * 1e3;
    d["mass_scale"] = rep.preset.massScale;
    d["rotational_inertia_scale"] = rep.preset.inertiaScale;
    d["local_damping"] = model.localDamping;
    d["rayleigh_step_s"] = dm.rayleighStep_s;
    d["bond_stability_step_s"] = dm.bondStep_s;
    d["threads"] = s.threads;
    d["seed"] = static_cast<double>(s.seed);
    d["wall_time_s"] = rep.wall_s;
    d["quasi_static_reruns"] = static_cast<double>(reruns);
    d["natural_period_s"] = a.period.period_s;
    d["loading_periods"] = a.period.period_s > 0 ? rep.test.diagnostics.at("simulated_time_s") / a.period.period_s : 0.0;
    d["affine_youngs_modulus_Pa"] = a.period.youngs_Pa;
    d["affine_shear_modulus_Pa"] = a.period.shear_Pa;
    d["neighbor_rebuilds"] = dm.world->neighborRebuilds();
    const double steps = rep.test.diagnostics.at("steps");
    d["steps_per_s"] = rep.wall_s > 0 ? steps / rep.wall_s : 0.0;
    d["particle_steps_per_s"] = d["steps_per_s"] * dm.info.particles;
    d["bond_steps_per_s"] = d["steps_per_s"] * dm.info.bonds;
    const EnergyReport e = dm.world->energies();
    d["energy_kinetic_J"] = e.kinetic();
    d["energy_bond_strain_J"] = e.bondStrain;
    d["energy_contact_strain_J"] = e.contactStrain;
    d["energy_external_work_J"] = e.externalWork;
    d["energy_dissipated_J"] = e.externalWork - e.kinetic() - e.bondStrain - e.contactStrain;
    d["memory_bytes_per_particle"] = static_cast<double>(dm.world->memoryBytes()) / std::max(1, dm.info.particles);
    // The length the lab's formulas see: between the clamps (tension, torsion) or the span.
    d[SimulationKey::GaugeLength_mm] = makeProtocol(protocol.kind)->freeLength(geometry.length_m, vo, rep.preset.diameter_m) * 1e3;
}

void addBondStressDiagnostics(const DemWorld& world, std::map<std::string, double>& d) {
    // Stresses the intact bonds carry at the end: the scale on which bond
    // strengths act, so a calibration can choose strength ranges that break
    // bonds (the study's strengths never do, DESIGN.md).
    {
        std::vector<double> sn, st;
        for (const Bond& b : world.bonds())
            if (b.broken == BondBreakMode::None) {
                sn.push_back(bondNormalStress(b, world.bondConstants(b)));
                st.push_back(bondShearStress(b, world.bondConstants(b)));
            }
        auto quantile = [](std::vector<double>& v, double q) {
            if (v.empty()) return 0.0;
            const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
            std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
            return v[k];
        };
        d["bond_normal_stress_p90_Pa"] = quantile(sn, 0.9);
        d["bond_shear_stress_p90_Pa"] = quantile(st, 0.9);
        d[SimulationKey::BondNormalStressMax_Pa] = quantile(sn, 1.0);
        d[SimulationKey::BondShearStressMax_Pa] = quantile(st, 1.0);
    }

}

// The curve, the bond breaks, the VTK series and the summary, in outDir.
void writeRunFiles(DemRunReport& rep, const DemRunSettings& s, const VtkSeries* vtk, const SimulationProtocol& protocol,
                   const SpecimenGeometry& geometry, const std::string& parameterSetName) {
    if (!s.outDir.empty()) {
        const std::string kind = toString(protocol.kind);
        writeCurveCsv(s.outDir / (kind + "_curve.csv"), rep.test.curve);
        rep.files.push_back((s.outDir / (kind + "_curve.csv")).string());
        writeBondBreaksCsv(s.outDir / (kind + "_bond_breaks.csv"), rep.events);
        rep.files.push_back((s.outDir / (kind + "_bond_breaks.csv")).string());
        if (vtk) rep.files.insert(rep.files.end(), vtk->files().begin(), vtk->files().end());
        writeFileAtomically(s.outDir / (kind + "_summary.json"), summaryJson(rep, protocol, geometry, parameterSetName));
        rep.files.push_back((s.outDir / (kind + "_summary.json")).string());
    }
}

}  // namespace

DemRunReport runDemTest(const ParameterSet& parameters, const SpecimenGeometry& geometry,
                        const SimulationProtocol& protocol, const DemRunSettings& s, Feedback& feedback) {
    const auto start = std::chrono::steady_clock::now();
    DemRunReport rep;
    rep.preset = resolutionPreset(s.preset);
    ModelParameters model = ModelParameters::fromParameterSet(parameters);
    // The run's own size (CLI --resolution-mm), the parameter set's, the preset's count.
    rep.preset.diameter_m = s.diameter_m > 0            ? s.diameter_m
                            : model.particleDiameter_m > 0 ? model.particleDiameter_m
                                                           : particleDiameter(rep.preset, geometry);
    if (s.massScale > 0) rep.preset.massScale = s.massScale;

    if (!parameters.values.count("local_damping")) model.localDamping = rep.preset.localDamping;
    // The run's own setting first (CLI --packing), then the parameter set's option.
    if (!s.packing.empty()) rep.preset.packing = parsePackingKind(s.packing);
    else if (!model.packing.empty()) rep.preset.packing = parsePackingKind(model.packing);

    std::unique_ptr<VtkSeries> vtk;
    if (!s.outDir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(s.outDir, ec);
        if (ec) throw Error("cannot create the output folder: " + ec.message(), s.outDir.string());
    }
    std::vector<std::string> rerunNotes;
    Attempt a = runUntilQuasiStatic(model, geometry, protocol, s, rep, vtk, rerunNotes, feedback);
    const DemModel& dm = a.model;
    rep.info = dm.info;
    rep.meshFixtures = a.options.meshFixtures;
    rep.events = dm.world->breakEvents();
    rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    addRunDiagnostics(rep, a, model, s, protocol, geometry, rerunNotes.size());
    addBondStressDiagnostics(*dm.world, rep.diagnostics);
    if (!s.outDir.empty()) writeRunFiles(rep, s, vtk.get(), protocol, geometry, parameters.name);
    return rep;
}

std::string summaryJson(const DemRunReport& r, const SimulationProtocol& p, const SpecimenGeometry& g,
                        const std::string& parameterSetName) {
    nlohmann::json j;
    j["solver"] = "petiolab-dem";
    j["test"] = toString(p.kind);
    if (traitsOf(p.kind).angular)
        j["direction"] = toString(p.direction == TwistDirection::None ? TwistDirection::Left : p.direction);
    j["parameter_set"] = parameterSetName;
    j["preset"] = r.preset.name;
    j["packing"] = toString(r.preset.packing);
    j["specimen"] = {{"length_mm", g.length_m * 1e3},
                     {"radius_mm", g.radius_m * 1e3},
                     {"radius_kind", g.radiusKind.empty() ? "as given" : g.radiusKind},
                     {"section_polygon_vertices", g.sectionPolygon_m.size()},
                     {"section_area_mm2", r.info.sectionArea_m2 * 1e6}};
    if (traitsOf(p.kind).spanned) {
        j["span_mm"] = p.span_m * 1e3;
        j["fixtures"] = r.meshFixtures ? "mesh" : "analytic";
    }
    j["speedup"] = r.speedup;
    j["quasi_static"] = r.test.quasiStatic;
    j["features"] = r.test.features;
    j["diagnostics"] = r.diagnostics;
    j["warnings"] = r.test.warnings;
    int normal = 0, shear = 0;
    for (const auto& e : r.events) (e.mode == BondBreakMode::Normal ? normal : shear)++;
    j["broken_bonds"] = {{"normal", normal}, {"shear", shear}, {"total", normal + shear}};
    j["files"] = r.files;
    return j.dump(2) + "\n";
}

}  // namespace petiolab::sim
