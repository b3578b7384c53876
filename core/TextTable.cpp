#include "core/TextTable.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Excerpt.h"
#include "core/TextEncoding.h"

namespace petiolab {

namespace {

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::string cur;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c == '"') {
            if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
                cur += '"';
                ++i;
            } else {
                quoted = !quoted;
            }
        } else if (c == sep && !quoted) {
            out.push_back(trim(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(trim(cur));
    return out;
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::optional<std::size_t> TextTable::column(const std::string& name) const {
    const std::string key = lower(trim(name));
    for (std::size_t i = 0; i < header.size(); ++i)
        if (lower(header[i]) == key) return i;
    return std::nullopt;
}

double TextTable::number(std::size_t row, std::size_t col) const {
    std::string cell = rows.at(row).at(col);
    if (separator != ',')
        for (char& c : cell)
            if (c == ',') c = '.';
    double v = 0.0;
    const char* b = cell.data();
    const char* e = cell.data() + cell.size();
    if (b != e && *b == '+') ++b;
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (cell.empty() || ec != std::errc() || ptr != e || !std::isfinite(v))
        throw Error("column '" + excerpt(header[col]) + "': expected a number, found '" + excerpt(rows[row][col]) + "'", file,
                    lineOfRow[row], static_cast<int>(col + 1));
    return v;
}

TextTable parseTextTable(const std::string& raw, const std::string& file) {
    const std::string content = decodeTextAsUtf8(raw, file);
    TextTable t;
    t.file = file;
    std::istringstream in(content);
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string trimmed = trim(line);
        if (trimmed.empty() || trimmed[0] == '#') continue;
        if (t.header.empty()) {
            t.separator = line.find('\t') != std::string::npos ? '\t'
                          : line.find(';') != std::string::npos ? ';'
                                                                 : ',';
            t.header = split(line, t.separator);
            for (std::size_t i = 0; i < t.header.size(); ++i)
                if (t.header[i].empty())
                    throw Error("empty column name in the header", file, lineNo, static_cast<int>(i + 1));
            continue;
        }
        auto fields = split(line, t.separator);
        while (fields.size() > t.header.size() && fields.back().empty()) fields.pop_back();
        if (fields.size() != t.header.size())
            throw Error("expected " + std::to_string(t.header.size()) + " fields as in the header, found " +
                            std::to_string(fields.size()),
                        file, lineNo);
        t.rows.push_back(std::move(fields));
        t.lineOfRow.push_back(lineNo);
    }
    if (t.header.empty()) throw Error("file is empty: expected a header row", file);
    return t;
}

TextTable readTextTable(const std::filesystem::path& path) { return parseTextTable(readTextFile(path), path.string()); }

}  // namespace petiolab
