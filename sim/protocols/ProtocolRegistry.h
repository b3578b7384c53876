#pragma once
// The virtual tests by name, like the laws (LawRegistry.h): each protocol's
// file defines it and a factory; ProtocolRegistry.cpp lists the factories.
#include <memory>
#include <string>
#include <vector>

#include "sim/protocols/Protocol.h"

namespace petiolab::sim {

std::unique_ptr<Protocol> makeProtocol(TestKind kind);
std::unique_ptr<Protocol> makeProtocol(const std::string& name);  // throws Error for an unknown name
std::vector<std::string> protocolNames();

}  // namespace petiolab::sim
