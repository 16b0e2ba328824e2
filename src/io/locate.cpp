// Builder locations turned into JSON pointers of the document the caller wrote.
#include "flightpath/io/document.hpp"

namespace flightpath {

std::string json_pointer(const Location& location, const Document& document) {
  switch (location.kind) {
    case Location::Kind::kKey:
      // A bare array's keys are their positions.
      if (document.bare) return "/" + std::to_string(location.index);
      return "/keyframes/" + std::to_string(location.index) +
             (location.name.empty() ? "" : "/" + location.name);
    case Location::Kind::kSegment:
      if (document.bare) return "/" + std::to_string(location.index);
      return (document.kind == DocumentKind::kSegments ? "/segments/" : "/keyframes/") +
             std::to_string(location.index);
    case Location::Kind::kOption: {
      std::string pointer = "/" + location.name;
      for (char& c : pointer)
        if (c == '.') c = '/';
      return pointer;
    }
    case Location::Kind::kNone:
      break;
  }
  return {};
}

Error locate(Error error, const Document& document) {
  if (error.where.empty()) error.where = json_pointer(error.location, document);
  return error;
}

}  // namespace flightpath
