// Fuzz target: `study import` (app/workflow/StudyImporter.h) on a fuzzed
// specimen table beside two real curve files (t.csv, b.csv) it may name; the
// study is written in the scratch folder and removed after each input. Only
// petiolab::Error may come out, and a refused table leaves no study.json.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/workflow/StudyImporter.h"
#include "core/Error.h"
#include "fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace fs = std::filesystem;
    using petiolab::fuzz::writeScratch;
    static const bool curves = [] {
        writeScratch("lab/t.csv", "Angle (°),Torque (N·mm)\n0,0\n1,0.1\n2,0.2\n");
        writeScratch("lab/b.csv", "Deflection (mm),Force (N)\n0,0\n1,2\n2,3\n");
        return true;
    }();
    (void)curves;
    const fs::path table = writeScratch("lab/table.csv", std::string(reinterpret_cast<const char*>(data), size));
    const fs::path out = petiolab::fuzz::scratch() / "study";
    std::error_code ec;
    fs::remove_all(out, ec);
    try {
        (void)petiolab::app::importStudyTable({table, out, "", false});
    } catch (const petiolab::Error&) {
        if (fs::exists(out / "study.json")) std::abort();  // a refused import must write no study
    }
    fs::remove_all(out, ec);
    return 0;
}
