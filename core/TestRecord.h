#pragma once
#include <map>
#include <optional>
#include <string>

#include "core/Curve.h"

namespace petiolab {

// The kinds of lab test; what each measures is in core/TestKindTraits.
enum class TestKind { Tension, Torsion, Bending, Compression };

std::string toString(TestKind k);
TestKind parseTestKind(const std::string& text);  // throws Error

// One mechanical test of one specimen.
struct TestRecord {
    std::string id;           // unique within the study
    std::string specimenId;
    TestKind kind = TestKind::Torsion;
    std::string curveFile;    // relative to the study folder (curves/...)
    Curve curve;              // loaded on demand; empty until then
    std::optional<double> rateSi;  // m/s for tension/bending, rad/s for torsion
    std::optional<double> span_m;  // three-point bending span
    // Tension and torsion: the length held in each grip, so the model clamps
    // what the lab's grips held and its free length is the lab's.
    std::optional<double> grip_m;
    std::map<std::string, std::string> fixture;  // free-form fixture data
};

}  // namespace petiolab
