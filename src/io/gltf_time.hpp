// glTF's animation times are float32: the rule both glTF writers hold them to.
#pragma once

#include <string>

#include "detail/number_format.hpp"
#include "flightpath/runtime/error.hpp"

namespace flightpath {

// The error for two successive sample times (seconds, or world units for an untimed path)
// that are distinct as doubles but not as float32 values: the animation would lose one sample
// silently (a whole clip at late clocks), so the glTF is refused instead.
inline Error float32_times_collapse(double earlier, double later) {
  return Error{ErrorCode::kInvalidInput, "--format gltf",
               "the sample times " + format_number(earlier) + " and " + format_number(later) +
                   " round to the same float32 value " +
                   format_number(static_cast<double>(static_cast<float>(later))) +
                   " (glTF's time accessor is float32: successive samples must map to distinct "
                   "increasing float32 values; sample less densely or bring the key times "
                   "nearer 0)"};
}

}  // namespace flightpath
