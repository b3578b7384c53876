#pragma once
// What each kind of lab test measures and how the lab writes it down: its
// axes and their lab units, whether grips or a span set its free length, and
// the study's loading speed and extent (DESIGN.md section 1). The one table
// of the kinds: the solver's protocols (sim/protocols), the curve analysis,
// the GUI and the report read it instead of listing the kinds themselves.
#include <string>
#include <vector>

#include "core/Curve.h"
#include "core/TestRecord.h"

namespace petiolab {

// A value in the lab's own unit (a core/Units spelling).
struct LabQuantity {
    double value = 0.0;
    const char* unit = "";
    double si() const;  // converted by core/Units
};

struct TestKindTraits {
    TestKind kind;
    const char* name;      // the JSON and CLI spelling
    const char* title;     // for people: "Three-point bending"
    Axis x, y;             // the lab's axes (quantity, dimension, lab unit)
    bool angular;          // x an angle and y a torque (torsion)
    bool gripped;          // clamped at both ends: the grips set the free length
    bool spanned;          // on two supports: the span is the free length
    LabQuantity studySpeed;  // the study's crosshead (or twist) speed
    LabQuantity studyEnd;    // and how far its tests went
    // The default specimen of a virtual test when the user gives no length:
    // the lab's 70 mm petiole, or for compression a short cylinder this many
    // diameters long (L/D = 2, long enough for uniform stress at mid-height,
    // short enough not to buckle).
    double defaultLength_mm;
    double defaultLengthInDiameters;  // > 0: the length is this many diameters
    double studySpan_mm;              // on supports: the study's span (three-point bending 50 mm), else 0
    // The column names a lab's curve CSV may give each axis (lower case,
    // without the unit), in order of preference (core/CurveCsv).
    std::vector<std::string> xColumns, yColumns;
};

const TestKindTraits& traitsOf(TestKind kind);
// The study's specimen (DESIGN.md section 1), for every default that needs
// one: its 70 mm length and its 50 mm three-point span, in metres.
double studyLength_m();
double studySpan_m();
// Every kind, in the order the GUI lists them.
const std::vector<TestKind>& allTestKinds();
// "tension, torsion, bending or compression": for error messages.
std::string testKindChoices();

}  // namespace petiolab
