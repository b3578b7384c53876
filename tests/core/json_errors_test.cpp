// Error messages of the JSON reader (issue 16): a number that overflows a
// double ('1e999') names the file, line and column like a syntax error does
// (it was a raw "[json.exception.out_of_range.406]"); quoted content is cut to
// about 80 characters (a 10 MB token was echoed whole); an integer beyond int
// is refused, not wrapped.
#include <gtest/gtest.h>

#include <string>

#include "core/Error.h"
#include "core/Excerpt.h"
#include "core/JsonReader.h"

using namespace petiolab;

namespace {

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(JsonErrors, NumberOverflowNamesFileLineAndColumn) {
    const std::string e = errorOf([] { parseJsonText("{\n  \"schema_version\": 1,\n  \"x\": 1e999\n}", "study.json"); });
    EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
    EXPECT_NE(e.find("study.json:3:8"), std::string::npos) << e;
    EXPECT_NE(e.find("1e999"), std::string::npos) << e;
}

TEST(JsonErrors, LongTokensAreCut) {
    const std::string big(10'000'000, 'a');
    const std::string e = errorOf([&] { parseJsonText("{\"k\": " + big + "}", "big.json"); });
    EXPECT_LT(e.size(), 400u) << e.substr(0, 400);
    EXPECT_NE(e.find("big.json:1:"), std::string::npos);

    const nlohmann::json j = {{"k", std::string(5000, 'z')}};
    const std::string t = errorOf([&] { JsonReader(j, "f.json").number("k"); });
    EXPECT_LT(t.size(), 250u) << t;
    EXPECT_NE(t.find("expected a number, found the string \"zzz"), std::string::npos) << t;
    EXPECT_NE(t.find("(5000 bytes)"), std::string::npos) << t;
}

TEST(JsonErrors, IntegerBeyondIntIsRefused) {
    const nlohmann::json j = nlohmann::json::parse(R"({"v": 9223372036854775808, "w": -3000000000, "ok": 7})");
    const JsonReader r(j, "f.json");
    EXPECT_NE(errorOf([&] { r.integer("v"); }).find("out of range"), std::string::npos);
    EXPECT_NE(errorOf([&] { r.integer("w"); }).find("out of range"), std::string::npos);
    EXPECT_EQ(r.integer("ok"), 7);
}

TEST(Excerpt, CutsAtCharacterBoundariesAndEscapesControls) {
    EXPECT_EQ(excerpt("short"), "short");
    EXPECT_EQ(excerpt("a\nb\tc\x01"), "a\\nb\\tc\\x01");
    // 100 two-byte characters cut to 80 characters, never inside one.
    std::string mu;
    for (int i = 0; i < 100; ++i) mu += "µ";
    const std::string e = excerpt(mu);
    EXPECT_EQ(e.substr(0, 160), mu.substr(0, 160));
    EXPECT_EQ(e.substr(160), "… (200 bytes)");
}

}  // namespace
