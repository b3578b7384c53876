#include "core/Units.h"

#include <array>
#include <cmath>
#include <numbers>

#include "core/Error.h"
#include "core/Excerpt.h"

namespace petiolab {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct UnitEntry {
    const char* spelling;
    const char* canonical;
    Dimension dimension;
    double toSI;
};

// Every accepted spelling, with its exact factor to SI. "·" is U+00B7, "⋅" is
// U+22C5; µ is U+00B5 (micro sign) and μ is U+03BC (Greek mu): both occur.
const std::array kUnits = {
    UnitEntry{"", "1", Dimension::Dimensionless, 1.0},
    UnitEntry{"-", "1", Dimension::Dimensionless, 1.0},
    UnitEntry{"1", "1", Dimension::Dimensionless, 1.0},
    UnitEntry{"%", "%", Dimension::Dimensionless, 0.01},
    UnitEntry{"pct", "%", Dimension::Dimensionless, 0.01},
    // length
    UnitEntry{"m", "m", Dimension::Length, 1.0},
    UnitEntry{"cm", "cm", Dimension::Length, 1e-2},
    UnitEntry{"mm", "mm", Dimension::Length, 1e-3},
    UnitEntry{"um", "µm", Dimension::Length, 1e-6},
    UnitEntry{"\xC2\xB5m", "µm", Dimension::Length, 1e-6},
    UnitEntry{"\xCE\xBCm", "µm", Dimension::Length, 1e-6},
    UnitEntry{"micron", "µm", Dimension::Length, 1e-6},
    UnitEntry{"nm", "nm", Dimension::Length, 1e-9},
    // angle
    UnitEntry{"rad", "rad", Dimension::Angle, 1.0},
    UnitEntry{"\xC2\xB0", "°", Dimension::Angle, kDeg},
    UnitEntry{"deg", "°", Dimension::Angle, kDeg},
    UnitEntry{"degree", "°", Dimension::Angle, kDeg},
    UnitEntry{"degrees", "°", Dimension::Angle, kDeg},
    UnitEntry{"rev", "rev", Dimension::Angle, 2.0 * std::numbers::pi},
    // force
    UnitEntry{"N", "N", Dimension::Force, 1.0},
    UnitEntry{"mN", "mN", Dimension::Force, 1e-3},
    UnitEntry{"kN", "kN", Dimension::Force, 1e3},
    // torque (spellings are normalised first, see normalise())
    UnitEntry{"N*m", "N·m", Dimension::Torque, 1.0},
    UnitEntry{"N*mm", "N·mm", Dimension::Torque, 1e-3},
    UnitEntry{"mN*m", "mN·m", Dimension::Torque, 1e-3},
    UnitEntry{"mN*mm", "mN·mm", Dimension::Torque, 1e-6},
    UnitEntry{"kN*m", "kN·m", Dimension::Torque, 1e3},
    UnitEntry{"Nm", "N·m", Dimension::Torque, 1.0},
    UnitEntry{"Nmm", "N·mm", Dimension::Torque, 1e-3},
    UnitEntry{"mNm", "mN·m", Dimension::Torque, 1e-3},
    // time
    UnitEntry{"s", "s", Dimension::Time, 1.0},
    UnitEntry{"sec", "s", Dimension::Time, 1.0},
    UnitEntry{"ms", "ms", Dimension::Time, 1e-3},
    UnitEntry{"min", "min", Dimension::Time, 60.0},
    UnitEntry{"h", "h", Dimension::Time, 3600.0},
    // stress
    UnitEntry{"Pa", "Pa", Dimension::Stress, 1.0},
    UnitEntry{"kPa", "kPa", Dimension::Stress, 1e3},
    UnitEntry{"MPa", "MPa", Dimension::Stress, 1e6},
    UnitEntry{"GPa", "GPa", Dimension::Stress, 1e9},
    UnitEntry{"N/mm^2", "MPa", Dimension::Stress, 1e6},
    UnitEntry{"N/m^2", "Pa", Dimension::Stress, 1.0},
    // stiffness
    UnitEntry{"N/m", "N/m", Dimension::Stiffness, 1.0},
    UnitEntry{"N/mm", "N/mm", Dimension::Stiffness, 1e3},
    UnitEntry{"N/m^3", "N/m³", Dimension::StiffnessPerArea, 1.0},
    UnitEntry{"N/mm^3", "N/mm³", Dimension::StiffnessPerArea, 1e9},
    UnitEntry{"N*m/rad", "N·m/rad", Dimension::TorsionalStiffness, 1.0},
    UnitEntry{"N*mm/rad", "N·mm/rad", Dimension::TorsionalStiffness, 1e-3},
    UnitEntry{"N*mm/deg", "N·mm/°", Dimension::TorsionalStiffness, 1e-3 / kDeg},
    // velocity
    UnitEntry{"m/s", "m/s", Dimension::Velocity, 1.0},
    UnitEntry{"mm/s", "mm/s", Dimension::Velocity, 1e-3},
    UnitEntry{"mm/min", "mm/min", Dimension::Velocity, 1e-3 / 60.0},
    UnitEntry{"rad/s", "rad/s", Dimension::AngularVelocity, 1.0},
    UnitEntry{"deg/s", "°/s", Dimension::AngularVelocity, kDeg},
    UnitEntry{"deg/min", "°/min", Dimension::AngularVelocity, kDeg / 60.0},
    UnitEntry{"rpm", "rpm", Dimension::AngularVelocity, 2.0 * std::numbers::pi / 60.0},
    // geometry
    UnitEntry{"m^2", "m²", Dimension::Area, 1.0},
    UnitEntry{"mm^2", "mm²", Dimension::Area, 1e-6},
    UnitEntry{"m^4", "m⁴", Dimension::SecondMoment, 1.0},
    UnitEntry{"mm^4", "mm⁴", Dimension::SecondMoment, 1e-12},
    UnitEntry{"kg/m^3", "kg/m³", Dimension::Density, 1.0},
    UnitEntry{"g/cm^3", "g/cm³", Dimension::Density, 1e3},
};

void replaceAll(std::string& s, std::string_view from, std::string_view to) {
    for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size())
        s.replace(pos, from.size(), to);
}

// Brings the many ways of writing a product and an exponent to one form:
// products as '*', exponents as '^n', degree sign as "deg" inside compounds.
std::string normalise(std::string_view text) {
    std::string s(text);
    // trim spaces
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    s = s.substr(first, s.find_last_not_of(" \t") - first + 1);
    replaceAll(s, "\xC2\xB7", "*");      // middle dot
    replaceAll(s, "\xE2\x8B\x85", "*");  // dot operator
    replaceAll(s, "\xE2\x80\xA2", "*");  // bullet
    replaceAll(s, " ", "*");
    replaceAll(s, "\xC2\xB2", "^2");
    replaceAll(s, "\xC2\xB3", "^3");
    replaceAll(s, "\xE2\x81\xB4", "^4");
    // "N.m", "N.mm", "mN.m": a dot between unit letters is a product.
    for (std::size_t i = 1; i + 1 < s.size(); ++i)
        if (s[i] == '.' && std::isalpha(static_cast<unsigned char>(s[i - 1])) &&
            std::isalpha(static_cast<unsigned char>(s[i + 1])))
            s[i] = '*';
    // Exponent without caret: "mm2", "mm4", "m3" at the end of a factor.
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        if ((c == '2' || c == '3' || c == '4') && i > 0 &&
            std::isalpha(static_cast<unsigned char>(s[i - 1])))
            out += '^';
        out += c;
    }
    s = out;
    // degree sign inside compound units
    if (s.size() > 2 && s.find('/') != std::string::npos) {
        replaceAll(s, "\xC2\xB0", "deg");
        replaceAll(s, "degrees", "deg");
        replaceAll(s, "degree", "deg");
    }
    return s;
}

}  // namespace

std::string dimensionName(Dimension d) {
    switch (d) {
        case Dimension::Dimensionless: return "dimensionless";
        case Dimension::Length: return "length";
        case Dimension::Angle: return "angle";
        case Dimension::Force: return "force";
        case Dimension::Torque: return "torque";
        case Dimension::Time: return "time";
        case Dimension::Stress: return "stress";
        case Dimension::StiffnessPerArea: return "stiffness per unit area";
        case Dimension::Stiffness: return "stiffness";
        case Dimension::TorsionalStiffness: return "torsional stiffness";
        case Dimension::Velocity: return "velocity";
        case Dimension::AngularVelocity: return "angular velocity";
        case Dimension::Area: return "area";
        case Dimension::SecondMoment: return "second moment of area";
        case Dimension::Density: return "density";
    }
    return "unknown";
}

std::optional<Unit> tryParseUnit(std::string_view text) {
    const std::string key = normalise(text);
    for (const auto& e : kUnits) {
        if (key == e.spelling) return Unit{e.canonical, e.dimension, e.toSI};
    }
    // Case-insensitive fallback only for spellings that cannot be confused
    // ("DEG", "Rad", "Sec"): never for SI prefixes, where m and M differ by 10⁹.
    std::string lower;
    for (char c : key) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* word : {"deg", "degree", "degrees", "rad", "sec", "rpm", "pct"}) {
        if (lower == word) return tryParseUnit(word);
    }
    return std::nullopt;
}

Unit parseUnit(std::string_view text) {
    if (auto u = tryParseUnit(text)) return *u;
    throw Error("unknown unit '" + excerpt(text) +
                "' (expected e.g. N, N·m, N·mm, mN·m, mm, m, µm, °, rad, s, %, Pa, kPa, MPa)");
}

Unit unitOf(std::string_view canonicalSymbol) { return parseUnit(canonicalSymbol); }

double convert(double value, const Unit& from, const Unit& to) {
    if (from.dimension != to.dimension)
        throw Error("cannot convert " + dimensionName(from.dimension) + " (" + from.symbol + ") to " +
                    dimensionName(to.dimension) + " (" + to.symbol + ")");
    return value * from.toSI / to.toSI;
}

}  // namespace petiolab
