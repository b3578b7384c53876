#pragma once
// Shared by the fuzz targets: a scratch folder per process for the readers
// that take a path (in /dev/shm when there is one, so the disk is not worn),
// and the rule every target checks: a parser may throw petiolab::Error, and
// nothing else. Anything else (another exception, a crash, a sanitizer report,
// a hang) is a finding.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "core/AtomicFile.h"

namespace petiolab::fuzz {

inline const std::filesystem::path& scratch() {
    static const std::filesystem::path dir = [] {
        std::error_code ec;
        const std::filesystem::path base =
            std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm")
                                                          : std::filesystem::temp_directory_path();
        const auto d = base / ("petiolab-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        // Removed when the process ends normally (libFuzzer's exit included).
        std::atexit([] {
            std::error_code e;
            std::filesystem::remove_all(scratch(), e);
        });
        return d;
    }();
    return dir;
}

// Writes bytes to scratch()/name (plainly: the atomic writer's rename is
// not what is being tested) and returns the path.
inline std::filesystem::path writeScratch(const std::string& name, const std::string& bytes) {
    const auto p = scratch() / name;
    std::filesystem::create_directories(p.parent_path());
    writeFileAtomically(p, bytes);
    return p;
}

}  // namespace petiolab::fuzz
