// Error formatting.
#include "flightpath/runtime/error.hpp"

namespace flightpath {

std::string Error::to_string() const { return where.empty() ? message : where + ": " + message; }

}  // namespace flightpath
