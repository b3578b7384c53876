#include "core/Error.h"

#include "core/Excerpt.h"

namespace petiolab {

namespace {
// A backstop behind the excerpts at each quote: no message, however it was
// built, carries more than a screenful of user content (issue 16: a 10 MB
// line was echoed whole). Messages are one line; longer ones are cut.
constexpr std::size_t kMaxMessageChars = 1000;
std::string bounded(const std::string& m) { return m.size() > kMaxMessageChars ? excerpt(m, kMaxMessageChars) : m; }
}  // namespace

Error::Error(const std::string& message, SourceLocation where)
    : std::runtime_error(format(bounded(message), where)), message_(bounded(message)), where_(std::move(where)) {
    where_.file = bounded(where_.file);
}

Error::Error(const std::string& message, const std::string& file, int line, int column)
    : Error(message, SourceLocation{file, line, column}) {}

std::string Error::format(const std::string& message, const SourceLocation& where) {
    if (where.file.empty() && where.line == 0) return message;
    std::string out = where.file.empty() ? std::string("<input>") : where.file;
    if (where.line > 0) out += ":" + std::to_string(where.line);
    if (where.column > 0) out += ":" + std::to_string(where.column);
    return out + ": " + message;
}

}  // namespace petiolab
