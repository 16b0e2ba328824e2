// Error formatting.
#include "flightpath/runtime/error.hpp"

namespace flightpath {

std::string Location::to_string() const {
  switch (kind) {
    case Kind::kKey:
      return "key " + std::to_string(index) + (name.empty() ? "" : " " + name);
    case Kind::kSegment:
      return "segment " + std::to_string(index);
    case Kind::kOption:
      return "option " + name;
    case Kind::kNone:
      break;
  }
  return {};
}

std::string Error::to_string() const {
  const std::string place = where.empty() ? location.to_string() : where;
  return place.empty() ? message : place + ": " + message;
}

}  // namespace flightpath
