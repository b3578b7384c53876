#pragma once
// "a,b,,c" -> {"a", "b", "c"}: the lists of the CLI's options (--targets,
// --holdout, --factors, ...) and of the GUI fields that stand for them.
#include <string>
#include <vector>

namespace petiolab {

std::vector<std::string> splitList(const std::string& text);  // empty items dropped
std::string joinList(const std::vector<std::string>& items);   // comma separated

}  // namespace petiolab
