#include "core/CurveCsv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Excerpt.h"
#include "core/TestKindTraits.h"
#include "core/TextEncoding.h"

namespace petiolab {

namespace {

std::string trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\"'");
    if (first == std::string_view::npos) return "";
    const auto last = s.find_last_not_of(" \t\r\"'");
    return std::string(s.substr(first, last - first + 1));
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::vector<std::string> splitFields(const std::string& line, char separator) {
    std::vector<std::string> fields;
    std::string current;
    bool quoted = false;
    for (char c : line) {
        if (c == '"') {
            quoted = !quoted;
        } else if (c == separator && !quoted) {
            fields.push_back(current);
            current.clear();
        } else {
            current += c;
        }
    }
    fields.push_back(current);
    return fields;
}

bool isCommentOrBlank(std::string_view line) {
    const auto first = line.find_first_not_of(" \t\r");
    return first == std::string_view::npos || line[first] == '#';
}

char detectSeparator(const std::string& header) {
    if (header.find('\t') != std::string::npos) return '\t';
    if (header.find(';') != std::string::npos) return ';';
    return ',';
}

// Parses one numeric cell; returns false with a reason when it is not a
// finite number in the file's decimal convention.
bool parseNumber(std::string cell, char decimalMark, double& value, std::string& reason) {
    cell = trim(cell);
    if (cell.empty()) {
        reason = "empty cell, expected a number";
        return false;
    }
    if (decimalMark == ',') {
        if (cell.find('.') != std::string::npos && cell.find(',') != std::string::npos) {
            reason = "'" + excerpt(cell) + "' mixes '.' and ',' (thousands separators are not supported)";
            return false;
        }
        std::replace(cell.begin(), cell.end(), ',', '.');
    }
    const char* begin = cell.data();
    const char* end = cell.data() + cell.size();
    if (*begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end) {
        reason = "expected a number, found '" + excerpt(cell) + "'";
        return false;
    }
    if (!std::isfinite(value)) {
        reason = "'" + excerpt(cell) + "' is not a finite number";
        return false;
    }
    return true;
}

struct QuantityChoice {
    std::vector<std::string> xNames;
    Dimension xDimension;
    std::vector<std::string> yNames;
    Dimension yDimension;
};

QuantityChoice choiceFor(TestKind kind) {
    const TestKindTraits& t = traitsOf(kind);
    return {t.xColumns, t.x.dimension, t.yColumns, t.y.dimension};
}

int findColumn(const CsvTable& table, const std::vector<std::string>& names) {
    for (const auto& name : names) {
        for (std::size_t c = 0; c < table.columns.size(); ++c) {
            if (table.columns[c].quantity == name) return static_cast<int>(c);
        }
    }
    return -1;
}

std::string quoteList(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

}  // namespace

CsvColumn parseColumnHeader(const std::string& rawHeader) {
    CsvColumn col;
    col.header = trim(rawHeader);
    std::string h = col.header;
    // "Angle (°)" / "Torque [N·m]"
    if (!h.empty() && (h.back() == ')' || h.back() == ']')) {
        const char open = h.back() == ')' ? '(' : '[';
        const auto pos = h.rfind(open);
        if (pos != std::string::npos) {
            col.unitText = trim(h.substr(pos + 1, h.size() - pos - 2));
            col.quantity = lower(trim(h.substr(0, pos)));
            return col;
        }
    }
    // "torque_Nmm", "speed_mm_per_s": the longest unit-parsable suffix after '_'.
    for (std::size_t pos = h.find('_'); pos != std::string::npos; pos = h.find('_', pos + 1)) {
        std::string suffix = h.substr(pos + 1);
        for (std::size_t p; (p = suffix.find("_per_")) != std::string::npos;) suffix.replace(p, 5, "/");
        if (suffix.find('_') != std::string::npos) continue;
        if (tryParseUnit(suffix)) {
            col.unitText = suffix;
            col.quantity = lower(h.substr(0, pos));
            std::replace(col.quantity.begin(), col.quantity.end(), '_', ' ');
            return col;
        }
    }
    // "Force N": a trailing word that is a unit.
    const auto space = h.rfind(' ');
    if (space != std::string::npos && tryParseUnit(h.substr(space + 1)) && !h.substr(space + 1).empty()) {
        col.unitText = h.substr(space + 1);
        col.quantity = lower(trim(h.substr(0, space)));
        return col;
    }
    col.quantity = lower(h);
    std::replace(col.quantity.begin(), col.quantity.end(), '_', ' ');
    return col;
}

CsvTable parseCsvTable(const std::string& rawContent, const std::string& file, const CsvReadOptions& options) {
    if (rawContent.size() > options.maxBytes)
        throw Error("file is " + std::to_string(rawContent.size() / (1024 * 1024)) +
                        " MiB, above the limit of " + std::to_string(options.maxBytes / (1024 * 1024)) +
                        " MiB for a curve file",
                    file);
    const std::string content = decodeTextAsUtf8(rawContent, file);

    CsvTable table;
    table.file = file;
    std::istringstream in(content);
    std::string line;
    int lineNo = 0;
    bool haveHeader = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (isCommentOrBlank(line)) continue;
        if (!haveHeader) {
            table.separator = detectSeparator(line);
            for (const auto& cell : splitFields(line, table.separator))
                table.columns.push_back(parseColumnHeader(cell));
            bool anyText = false;
            for (const auto& c : table.columns) {
                double v;
                std::string why;
                if (!parseNumber(c.header, '.', v, why)) anyText = true;
            }
            if (!anyText)
                throw Error("the first line holds numbers; expected a header row naming each column "
                            "with its unit, e.g. 'Angle (°),Torque (N·mm)'",
                            file, lineNo, 1);
            table.values.assign(table.columns.size(), {});
            // In a ';' or tab separated file a ',' anywhere after the header
            // is a decimal comma (the first rows may be whole numbers).
            if (table.separator != ',') {
                const auto rest = content.find('\n', static_cast<std::size_t>(in.tellg()) - 1);
                if (rest != std::string::npos && content.find(',', rest) != std::string::npos)
                    table.decimalMark = ',';
            }
            haveHeader = true;
            continue;
        }
        std::vector<std::string> fields = splitFields(line, table.separator);
        while (fields.size() > table.columns.size() && trim(fields.back()).empty()) fields.pop_back();
        if (fields.size() != table.columns.size()) {
            throw Error("expected " + std::to_string(table.columns.size()) + " fields as in the header, found " +
                            std::to_string(fields.size()),
                        file, lineNo, static_cast<int>(std::min(fields.size(), table.columns.size()) + 1));
        }
        for (std::size_t c = 0; c < fields.size(); ++c) {
            double value = 0.0;
            std::string why;
            if (!parseNumber(fields[c], table.decimalMark, value, why))
                throw Error(why + " in column '" + excerpt(table.columns[c].header) + "'", file, lineNo, static_cast<int>(c + 1));
            table.values[c].push_back(value);
        }
        table.lineOfRow.push_back(lineNo);
    }
    if (!haveHeader) throw Error("file is empty: expected a header row and data rows", file);
    if (table.lineOfRow.empty()) throw Error("no data rows after the header", file, lineNo);
    return table;
}

CsvTable readCsvTable(const std::filesystem::path& path, const CsvReadOptions& options) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > options.maxBytes)
        throw Error("file is " + std::to_string(size / (1024 * 1024)) + " MiB, above the limit of " +
                        std::to_string(options.maxBytes / (1024 * 1024)) + " MiB for a curve file",
                    path.string());
    return parseCsvTable(readTextFile(path), path.string(), options);
}

Curve curveFromTable(const CsvTable& table, TestKind kind) {
    const QuantityChoice choice = choiceFor(kind);
    int xc = findColumn(table, choice.xNames);
    int yc = findColumn(table, choice.yNames);
    if ((xc < 0 || yc < 0) && table.columns.size() == 2) {
        // Two unnamed columns: take them in order, their units must still fit.
        xc = 0;
        yc = 1;
    }
    if (xc < 0)
        throw Error("no " + toString(kind) + " abscissa column; expected one named " + quoteList(choice.xNames),
                    table.file, 1);
    if (yc < 0)
        throw Error("no " + toString(kind) + " ordinate column; expected one named " + quoteList(choice.yNames),
                    table.file, 1);

    auto axisOf = [&](int c, Dimension expected) {
        const CsvColumn& col = table.columns[static_cast<std::size_t>(c)];
        if (col.unitText.empty())
            throw Error("column '" + excerpt(col.header) + "' has no unit; write it in the header, e.g. '" + excerpt(col.header) +
                            " (" + (expected == Dimension::Angle ? "°" : expected == Dimension::Torque ? "N·mm" : expected == Dimension::Force ? "N" : "mm") + ")'",
                        table.file, 1, c + 1);
        const auto unit = tryParseUnit(col.unitText);
        if (!unit)
            throw Error("unknown unit '" + excerpt(col.unitText) + "' in column '" + excerpt(col.header) + "'", table.file, 1, c + 1);
        if (unit->dimension != expected)
            throw Error("column '" + excerpt(col.header) + "' is in " + unit->symbol + " (" + dimensionName(unit->dimension) +
                            "), expected a unit of " + dimensionName(expected),
                        table.file, 1, c + 1);
        return std::make_pair(Axis{col.quantity, expected, unit->symbol}, *unit);
    };
    auto [xAxis, xUnit] = axisOf(xc, choice.xDimension);
    auto [yAxis, yUnit] = axisOf(yc, choice.yDimension);

    Curve curve;
    curve.xAxis = xAxis;
    curve.yAxis = yAxis;
    curve.sourceFile = table.file;
    const auto& xs = table.values[static_cast<std::size_t>(xc)];
    const auto& ys = table.values[static_cast<std::size_t>(yc)];
    if (xs.size() < 3)
        throw Error("only " + std::to_string(xs.size()) + " data row(s); a curve needs at least 3", table.file,
                    table.lineOfRow.back());
    curve.x.reserve(xs.size());
    curve.y.reserve(ys.size());
    // The abscissa of a test runs one way. Torsion curves may run to negative
    // angles (left-handed): the direction is the data's first step, so the
    // error lands on the first reversal and says which way was expected (the
    // first and last values used to decide, and a growing column could be
    // told it "runs backwards" when it only fell at its end).
    double direction = 0.0;
    for (std::size_t i = 1; i < xs.size() && direction == 0.0; ++i)
        if (xs[i] != xs[i - 1]) direction = xs[i] > xs[i - 1] ? 1.0 : -1.0;
    if (direction == 0.0) direction = 1.0;
    auto number = [](double v) {
        std::ostringstream s;
        s.precision(10);
        s << v;
        return s.str();
    };
    for (std::size_t i = 0; i < xs.size(); ++i) {
        if (i > 0) {
            const double step = (xs[i] - xs[i - 1]) * direction;
            if (step < 0)
                throw Error("'" + excerpt(table.columns[static_cast<std::size_t>(xc)].header) + "' turns back (" +
                                number(xs[i - 1]) + " then " + number(xs[i]) + ") after " +
                                (direction > 0 ? "growing" : "falling") + " from " + number(xs.front()) +
                                ": expected values that only " + (direction > 0 ? "grow" : "fall"),
                            table.file, table.lineOfRow[i], xc + 1);
            if (step == 0)
                throw Error("'" + excerpt(table.columns[static_cast<std::size_t>(xc)].header) + "' repeats the value " +
                                number(xs[i]) + " of line " + std::to_string(table.lineOfRow[i - 1]) +
                                "; expected values that only " + std::string(direction > 0 ? "grow" : "fall"),
                            table.file, table.lineOfRow[i], xc + 1);
        }
        curve.x.push_back(xUnit.toSi(xs[i]));
        curve.y.push_back(yUnit.toSi(ys[i]));
    }
    return curve;
}

Curve readCurveCsv(const std::filesystem::path& path, TestKind kind) {
    return curveFromTable(readCsvTable(path), kind);
}

void writeCurveCsv(const std::filesystem::path& path, const Curve& curve) {
    auto unitFor = [](const Axis& axis) {
        if (!axis.labUnit.empty()) return parseUnit(axis.labUnit);
        switch (axis.dimension) {
            case Dimension::Angle: return parseUnit("°");
            case Dimension::Torque: return parseUnit("N·mm");
            case Dimension::Length: return parseUnit("mm");
            case Dimension::Force: return parseUnit("N");
            default: return Unit{"1", axis.dimension, 1.0};
        }
    };
    auto title = [](std::string q) {
        if (!q.empty()) q[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(q[0])));
        return q;
    };
    const Unit xu = unitFor(curve.xAxis);
    const Unit yu = unitFor(curve.yAxis);
    if (curve.x.size() != curve.y.size()) throw Error("curve has x and y of different lengths", path.string());
    std::string out = title(curve.xAxis.quantity) + " (" + xu.symbol + ")," + title(curve.yAxis.quantity) + " (" +
                      yu.symbol + ")\n";
    std::array<char, 64> buf{};
    for (std::size_t i = 0; i < curve.x.size(); ++i) {
        std::snprintf(buf.data(), buf.size(), "%.9g,%.9g\n", xu.fromSi(curve.x[i]), yu.fromSi(curve.y[i]));
        out += buf.data();
    }
    writeFileAtomically(path, out);
}

}  // namespace petiolab
