// Fuzz target: the design file reader (fitting/doe/DesignData.h) with the
// response column "y", then the design check and a linear fit of what it
// read. Only petiolab::Error may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/Error.h"
#include "fitting/doe/DesignCheck.h"
#include "fitting/doe/DesignData.h"
#include "fitting/doe/ModelSpec.h"
#include "fitting/doe/RegressionFit.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        petiolab::fitting::DesignFileParams p;
        p.response = "y";
        const auto d = petiolab::fitting::DesignData::parse(text, "design.csv", p);
        (void)petiolab::fitting::DesignCheck::of(d);
        const auto model = petiolab::fitting::ModelSpec::parse("linear", d.factorNames);
        (void)petiolab::fitting::RegressionFit::fit(model, d.coded, d.response, {0.95, 1e-10});
    } catch (const petiolab::Error&) {
    }
    return 0;
}
