#pragma once
// Quoting user content in error messages: at most ~80 characters, cut at a
// UTF-8 character boundary, control characters escaped, and the full length
// said. A 10 MB token used to be echoed whole (issue 16); a message is read
// by a person and must stay one line.
#include <cstddef>
#include <string>
#include <string_view>

namespace petiolab {

constexpr std::size_t kExcerptChars = 80;

// "abc" → "abc"; a longer text → its first maxChars characters + "… (N bytes)".
// Newlines, tabs and other control bytes become \n, \t, \xNN.
std::string excerpt(std::string_view text, std::size_t maxChars = kExcerptChars);

// excerpt() in double quotes (not "quoted": std::quoted would win by ADL).
std::string quotedExcerpt(std::string_view text, std::size_t maxChars = kExcerptChars);

}  // namespace petiolab
