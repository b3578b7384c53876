#pragma once
// Every file PetioLab writes goes through here: the content is written to a
// temporary file beside the target, flushed, then renamed over it, so a crash
// or a cancelled run never leaves a half-written file (DESIGN.md section 3).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace petiolab {

void writeFileAtomically(const std::filesystem::path& target, std::string_view content);

// Limits on what is read whole into memory (issue 16: /dev/zero read without
// end, a FIFO blocked). Text tables and JSON: 256 MiB (a 2-million-row curve
// CSV is about 40 MB); anything else, images included: 2 GiB.
constexpr std::uintmax_t kMaxTextFileBytes = 256ull << 20;
constexpr std::uintmax_t kMaxFileBytes = 2048ull << 20;

// Throws Error naming the file unless it is a regular file (symlinks are
// followed): "file not found", "expected a file, found a folder", "not a
// regular file (a device, FIFO or socket)".
void requireRegularFile(const std::filesystem::path& path);

// Reads a whole regular file of at most maxBytes; throws Error naming the file
// when it cannot be read or is larger.
std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes = kMaxFileBytes);

// readFile() with the limit for text tables and JSON.
std::string readTextFile(const std::filesystem::path& path);

}  // namespace petiolab
