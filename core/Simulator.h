#pragma once
// The seam between fitting/ (calibration, diagnosis) and sim/ (the DEM solver):
// parameters, specimen and protocol in; curve and features out. fitting/ only
// ever sees this interface (DESIGN.md section 2).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/Curve.h"
#include "core/Feedback.h"
#include "core/ParameterSet.h"
#include "core/Specimen.h"
#include "core/TestKindTraits.h"
#include "core/TestRecord.h"

namespace petiolab {

// The specimen geometry a simulation is built from.
struct SpecimenGeometry {
    double length_m = studyLength_m();  // the study's petiole (core/TestKindTraits)
    // Either a circle (radius_m > 0) or a polygon section (y, z in metres,
    // centred on the centroid), e.g. the outline of the real U.
    double radius_m = 0.0;
    std::vector<std::pair<double, double>> sectionPolygon_m;
    std::string radiusKind;  // "equal-area", "equal-J", "r_eq" (DESIGN.md): said in results
};

struct SimulationProtocol {
    TestKind kind = TestKind::Bending;
    double rateSi = 0.0;     // m/s or rad/s as in the lab
    TwistDirection direction = TwistDirection::None;
    double span_m = studySpan_m();  // bending span: the study's (core/TestKindTraits)
    double endDisplacement = 0.0;  // stop after this much (m or rad); 0 = protocol default
    double grip_m = 0.0;     // tension, torsion: length held in each grip; 0 = the simulator's own
    // Above 1: a run whose analysed curve still peaks at its end (no failure
    // yet) is run again, longer, up to this multiple of endDisplacement, so a
    // compared peak is the curve's maximum and not where the run was cut
    // (fitting::LabFeatureSimulator does it). 1 = the extent is final, e.g.
    // for runs meant to stay elastic.
    double extendUntilPeak = 1.0;
    // The specimen's own record: its moisture content (%) as tested; < 0 =
    // not recorded. Only an effect of moisture reads it.
    double moisturePct = -1.0;
};

struct SimulationRequest {
    ParameterSet parameters;
    SpecimenGeometry specimen;
    SimulationProtocol protocol;
    std::uint64_t seed = 1;
    int threads = 1;
    std::string preset = "default";  // resolution/speed-up preset: coarse, default, fine
};

struct SimulationResult {
    Curve curve;                                // in the lab's axes (SI)
    std::map<std::string, double> features;     // e.g. "peak_force_N", SI-free names carry units
    std::map<std::string, double> diagnostics;  // time step, speed-up, counts, wall time
    std::vector<std::string> warnings;          // e.g. "not quasi-static"
    // False when the run failed its quasi-static check (even after the
    // simulator's own reruns): its curve is kept for a look, but it carries no
    // curve features, because inertia made them (an inertial spike is never a peak).
    bool quasiStatic = true;
};

// A model parameter a simulator declares, so fitting/ finds it by its role
// instead of spelling a solver's field name (the calibration's start, ranges
// and identifiability need to know which parameter is a bond stiffness).
struct ParameterSpec {
    std::string name;         // ParameterSet key, e.g. "bond_normal_stiffness_N_per_m3"
    std::string role;         // one of ParameterRole below, or empty
    std::string unit;         // SI unit of the value ("N/m^3", "Pa", "1")
    double low = 0.0;         // plausible range (SI)
    double high = 0.0;
    double nullValue = 0.0;   // the value that switches the parameter's effect off, where one exists
    std::string description;
    // For a parameter of an unmodelled effect (issue 13): the effect's name,
    // and a typical value where the effect is present, at which the diagnosis
    // screens it; a parameter that only shapes the effect (a reference rate)
    // has its null value there. Empty / 0 for the base parameters.
    std::string effect;
    double typical = 0.0;
};

// The roles a calibration looks for (ParameterSpec::role).
namespace ParameterRole {
inline constexpr const char* BondNormalStiffness = "bond_normal_stiffness";  // N/m^3, sets E
inline constexpr const char* BondShearStiffness = "bond_shear_stiffness";    // N/m^3, sets G with the above
inline constexpr const char* BondNormalStrength = "bond_normal_strength";    // Pa, tensile / bending failure
inline constexpr const char* BondShearStrength = "bond_shear_strength";      // Pa, shear / twist failure
inline constexpr const char* BondRadiusScale = "bond_radius_scale";          // 1, bond radius / sphere radius
inline constexpr const char* ContactShearModulus = "contact_shear_modulus";  // Pa, of the spheres' contacts
inline constexpr const char* ParticleDiameter = "particle_diameter";         // m, 0 = the preset's
inline constexpr const char* PoissonRatio = "poisson_ratio";                 // 1, of the tissue
}  // namespace ParameterRole

// Names of the results a calibration reads from any simulator, so sim/ and
// fitting/ spell them once (a renamed key would otherwise fail only at run time).
namespace SimulationKey {
inline constexpr const char* GaugeLength_mm = "gauge_length_mm";                 // diagnostic: the formulas' length
inline constexpr const char* BondNormalStressMax_Pa = "bond_normal_stress_max_Pa";  // diagnostic, at the end
inline constexpr const char* BondShearStressMax_Pa = "bond_shear_stress_max_Pa";    // diagnostic, at the end
inline constexpr const char* BrokenBondFraction = "broken_bond_fraction";        // feature
inline constexpr const char* ExtendedEnd = "extended_end";                        // diagnostic: end reached / end asked (> 1 when extended until the peak)
}  // namespace SimulationKey

class Simulator {
public:
    virtual ~Simulator() = default;
    virtual SimulationResult run(const SimulationRequest& request, Feedback& feedback) = 0;
    // Part of every cache key: a new solver version invalidates cached runs.
    virtual std::string version() const = 0;
    // False when the request's seed changes nothing (e.g. a lattice packing):
    // runs that differ only by seed are then one run, simulated once.
    virtual bool dependsOnSeed(const SimulationRequest&) const { return true; }
    // The parameters it reads, with their roles and plausible ranges.
    virtual std::vector<ParameterSpec> parameterSpecs() const { return {}; }
};

}  // namespace petiolab
