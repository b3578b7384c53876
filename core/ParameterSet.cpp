#include "core/ParameterSet.h"

#include "core/Error.h"
#include "core/Excerpt.h"

namespace petiolab {

double ParameterSet::get(const std::string& key) const {
    auto it = values.find(key);
    if (it == values.end())
        throw Error("parameter '" + excerpt(key) + "' missing from parameter set '" + excerpt(name) + "'");
    return it->second;
}

double ParameterSet::get(const std::string& key, double fallback) const {
    auto it = values.find(key);
    return it == values.end() ? fallback : it->second;
}

}  // namespace petiolab
