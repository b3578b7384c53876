#include "core/JsonReader.h"

#include <cmath>
#include <cstdint>

#include "core/Error.h"
#include "core/Excerpt.h"

namespace petiolab {

namespace {
// "a string \"x\"", "an array", ...: what was found, for "expected X, found Y".
std::string found(const nlohmann::json& v) {
    switch (v.type()) {
        case nlohmann::json::value_t::string: return "the string " + quotedExcerpt(v.get_ref<const std::string&>());
        case nlohmann::json::value_t::array: return "an array";
        case nlohmann::json::value_t::object: return "an object";
        case nlohmann::json::value_t::boolean: return v.get<bool>() ? "true" : "false";
        case nlohmann::json::value_t::null: return "null";
        default: return excerpt(v.dump());
    }
}
}  // namespace

JsonReader::JsonReader(const nlohmann::json& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {}

std::string JsonReader::pathOf(const std::string& key) const {
    if (path_.empty()) return key;
    if (!key.empty() && key[0] == '[') return path_ + key;
    return path_ + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& what) const {
    throw Error(pathOf(key) + ": " + what, file_);
}

bool JsonReader::has(const std::string& key) const {
    return node_.is_object() && node_.contains(key) && !node_.at(key).is_null();
}

JsonReader JsonReader::at(const std::string& key) const {
    if (!node_.is_object()) fail("", "expected an object, found " + found(node_));
    if (!node_.contains(key)) fail(key, "missing");
    return JsonReader(node_.at(key), file_, pathOf(key));
}

JsonReader JsonReader::at(std::size_t index) const {
    if (!node_.is_array()) fail("", "expected an array, found " + found(node_));
    if (index >= node_.size()) fail("[" + std::to_string(index) + "]", "index out of range");
    return JsonReader(node_.at(index), file_, pathOf("[" + std::to_string(index) + "]"));
}

std::size_t JsonReader::size() const {
    if (!node_.is_array() && !node_.is_object()) fail("", "expected an array or an object");
    return node_.size();
}

std::string JsonReader::string(const std::string& key) const {
    const JsonReader child = at(key);
    if (!child.node_.is_string()) fail(key, "expected a string, found " + found(child.node_));
    return child.node_.get<std::string>();
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
}

double JsonReader::number(const std::string& key) const {
    const JsonReader child = at(key);
    if (!child.node_.is_number()) fail(key, "expected a number, found " + found(child.node_));
    const double v = child.node_.get<double>();
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    return v;
}

std::optional<double> JsonReader::optionalNumber(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    return number(key);
}

int JsonReader::integer(const std::string& key) const {
    const JsonReader child = at(key);
    if (!child.node_.is_number_integer()) fail(key, "expected an integer, found " + found(child.node_));
    // An unsigned 2^63 or a 64-bit value is an integer too, but not an int.
    if (child.node_.is_number_unsigned() ? child.node_.get<std::uint64_t>() > 2147483647u
                                         : (child.node_.get<std::int64_t>() > 2147483647 ||
                                            child.node_.get<std::int64_t>() < -2147483647 - 1))
        fail(key, "integer out of range: " + excerpt(child.node_.dump()));
    return child.node_.get<int>();
}

nlohmann::json parseJsonText(const std::string& text, const std::string& file) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is 1-based position of the failing byte; turn it into line/column.
        int line = 1, column = 1;
        for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        std::string what = e.what();
        const auto pos = what.find("syntax error");
        // nlohmann quotes the whole token it was reading ("last read: '...'"):
        // a 10 MB string would be echoed whole.
        throw Error("invalid JSON: " + excerpt(pos == std::string::npos ? what : what.substr(pos), 160), file, line,
                    column);
    } catch (const nlohmann::json::exception& e) {
        // out_of_range.406 ("number overflow parsing '1e999'") and the like:
        // not a syntax error, but the file is still what is wrong.
        std::string what = e.what();
        const auto close = what.find("] ");
        if (close != std::string::npos) what = what.substr(close + 2);
        // Point at the token it names ('1e999'), when it can be found.
        int line = 0, column = 0;
        const auto q1 = what.find('\''), q2 = q1 == std::string::npos ? q1 : what.find('\'', q1 + 1);
        if (q2 != std::string::npos && q2 > q1 + 1) {
            const auto at = text.find(what.substr(q1 + 1, q2 - q1 - 1));
            if (at != std::string::npos) {
                line = 1;
                column = 1;
                for (std::size_t i = 0; i < at; ++i) {
                    if (text[i] == '\n') {
                        ++line;
                        column = 1;
                    } else {
                        ++column;
                    }
                }
            }
        }
        throw Error("invalid JSON: " + excerpt(what, 160), file, line, column);
    }
}

}  // namespace petiolab
