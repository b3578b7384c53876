// Fuzz target: run-cache entries (fitting/calibration/RunCache.h). A cache
// folder travels with a study, so its entries are input like any other. The
// fuzzed bytes are stored as an entry for a fixed key; when they parse as JSON
// with a "result", the entry is also stored with the right key and checksum,
// so that the result reader behind the checksum is reached. load() must
// report a bad entry, never throw or crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "core/AtomicFile.h"
#include "fitting/calibration/RunCache.h"
#include "fuzz/FuzzSupport.h"

namespace {
std::string hex16(std::uint64_t v) {
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
    return b;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const petiolab::fitting::RunCache cache(petiolab::fuzz::scratch() / "cache");
    const std::string key = "fuzz-key";
    std::filesystem::create_directories(cache.folder());
    std::string problem;
    petiolab::writeFileAtomically(cache.entryPath(key), text);
    (void)cache.load(key, &problem);
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_object() && j.contains("result")) {
        nlohmann::json entry = j;
        entry["key"] = key;
        entry["checksum"] = hex16(petiolab::fitting::fnv1a64(j["result"].dump()));
        petiolab::writeFileAtomically(cache.entryPath(key), entry.dump());
        (void)cache.load(key, &problem);
    }
    return 0;
}
