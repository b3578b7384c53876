#include "sim/protocols/ProtocolRegistry.h"

#include "core/Error.h"
#include "core/Excerpt.h"

namespace petiolab::sim {

// Each defined in its own file.
std::unique_ptr<Protocol> makeTensionProtocol();
std::unique_ptr<Protocol> makeTorsionProtocol();
std::unique_ptr<Protocol> makeBendingProtocol();
std::unique_ptr<Protocol> makeCompressionProtocol();

namespace {

struct Entry {
    TestKind kind;
    std::unique_ptr<Protocol> (*make)();
};

const Entry kProtocols[] = {
    {TestKind::Tension, makeTensionProtocol},
    {TestKind::Torsion, makeTorsionProtocol},
    {TestKind::Bending, makeBendingProtocol},
    {TestKind::Compression, makeCompressionProtocol},
};

}  // namespace

std::unique_ptr<Protocol> makeProtocol(TestKind kind) {
    for (const Entry& e : kProtocols)
        if (e.kind == kind) return e.make();
    throw Error("no virtual test for '" + std::string(traitsOf(kind).name) + "'");
}

std::unique_ptr<Protocol> makeProtocol(const std::string& name) {
    for (const Entry& e : kProtocols)
        if (name == traitsOf(e.kind).name) return e.make();
    throw Error("unknown virtual test '" + excerpt(name) + "' (known: " + testKindChoices() + ")");
}

std::vector<std::string> protocolNames() {
    std::vector<std::string> names;
    for (const Entry& e : kProtocols) names.emplace_back(traitsOf(e.kind).name);
    return names;
}

}  // namespace petiolab::sim
