// Fuzz target: study.json (core/StudyIO.h): JSON syntax, the typed reader
// with its paths, the stored section results, and the confinement of every
// curve and image path to the study folder (studyFile on a real folder, so
// the symlink resolution runs too). Only petiolab::Error may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/Error.h"
#include "core/JsonReader.h"
#include "core/StudyIO.h"
#include "fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const petiolab::Study s = petiolab::studyFromJson(petiolab::parseJsonText(text, "study.json"), "study.json");
        const auto folder = petiolab::fuzz::scratch() / "study";
        for (const auto& t : s.tests)
            if (!t.curveFile.empty()) (void)petiolab::studyFile(folder, t.curveFile, t.id);
        for (const auto& i : s.images) (void)petiolab::studyFile(folder, i.file, i.id);
        (void)petiolab::toJson(s).dump();
    } catch (const petiolab::Error&) {
    }
    return 0;
}
