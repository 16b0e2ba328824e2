// Baked paths (build half): a built path with its arc-length map, saved as JSON so that an
// engine loads it and evaluates at constant speed with no Ceres at run time.
#pragma once

#include <string>
#include <string_view>

#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/error.hpp"

namespace flightpath {

/// The baked document {"flightpath_baked": 1, "closed", "length", "segments", "intervals"};
/// every number in shortest round-trip form, so loading gives back the same bits.
std::string save_baked_path(const ArcLengthMap& map);

/// Loads a baked document. Errors: kSyntax (not JSON), kInvalidInput (wrong shape, with the JSON
/// pointer of the first wrong member).
Result<ArcLengthMap> load_baked_path(std::string_view text, std::string_view source_name);

}  // namespace flightpath
