// Fuzz target: the curve CSV reader (core/CurveCsv.h) — separators, decimal
// commas, BOMs, unit headers, comment lines — and the conversion to a curve
// for each test kind. Only petiolab::Error may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/CurveCsv.h"
#include "core/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const petiolab::CsvTable table = petiolab::parseCsvTable(text, "fuzz.csv");
        for (auto kind : {petiolab::TestKind::Torsion, petiolab::TestKind::Tension, petiolab::TestKind::Bending}) {
            try {
                (void)petiolab::curveFromTable(table, kind);
            } catch (const petiolab::Error&) {
            }
        }
    } catch (const petiolab::Error&) {
    }
    return 0;
}
