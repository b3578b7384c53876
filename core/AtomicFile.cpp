#include "core/AtomicFile.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "core/Error.h"

namespace petiolab {

namespace fs = std::filesystem;

void writeFileAtomically(const fs::path& target, std::string_view content) {
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error("cannot create folder: " + ec.message(), dir.string());

    // A random suffix keeps two concurrent writers of the same target apart.
    std::random_device rd;
    const fs::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd()));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw Error("cannot open for writing", tmp.string());
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        out.flush();
        if (!out) {
            out.close();
            fs::remove(tmp, ec);
            throw Error("write failed (disk full?)", target.string());
        }
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw Error("cannot replace file: " + ec.message(), target.string());
    }
}

void requireRegularFile(const fs::path& path) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);  // follows symlinks
    if (ec || !fs::exists(st)) throw Error("file not found", path.string());
    if (fs::is_directory(st)) throw Error("expected a file, found a folder", path.string());
    if (!fs::is_regular_file(st))
        throw Error("not a regular file (a device, FIFO or socket): only regular files are read", path.string());
}

namespace {
std::string mebibytes(std::uintmax_t bytes) {
    std::ostringstream s;
    s.precision(3);
    s << static_cast<double>(bytes) / (1024.0 * 1024.0) << " MiB";
    return s.str();
}
}  // namespace

std::string readFile(const fs::path& path, std::uintmax_t maxBytes) {
    requireRegularFile(path);
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > maxBytes)
        throw Error("the file is " + mebibytes(size) + ", over the limit of " + mebibytes(maxBytes) +
                        " for this kind of file",
                    path.string());
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open for reading", path.string());
    // Read at most maxBytes + 1 whatever the size said: a file that grows
    // while it is read stops at the limit too.
    std::string out;
    out.resize(static_cast<std::size_t>(std::min<std::uintmax_t>(ec ? 0 : size, maxBytes)));
    in.read(out.data(), static_cast<std::streamsize>(out.size()));
    out.resize(static_cast<std::size_t>(in.gcount()));
    char buf[65536];
    while (in) {
        in.read(buf, sizeof buf);
        out.append(buf, static_cast<std::size_t>(in.gcount()));
        if (out.size() > maxBytes)
            throw Error("the file is over the limit of " + mebibytes(maxBytes) + " for this kind of file",
                        path.string());
    }
    if (in.bad()) throw Error("read failed", path.string());
    return out;
}

std::string readTextFile(const fs::path& path) { return readFile(path, kMaxTextFileBytes); }

}  // namespace petiolab
