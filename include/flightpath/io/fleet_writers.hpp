// Writers for whole fleets (io): the SVG preview of every path, top and side views, with the
// closest approach of the fleet marked; glTF with one animated node per path.
#pragma once

#include <iosfwd>

#include "flightpath/build/fleet.hpp"
#include "flightpath/build/fleet_check.hpp"
#include "flightpath/runtime/error.hpp"

namespace flightpath {

/// A self-contained SVG: the top view (x, y) and the side view (x, z) of every path of `fleet`,
/// each a polyline through positions at 256 times of its motion (and every key), in a colour
/// of its own; with `closest` (not null) the two positions of that approach circled in red and
/// labelled with the ids, distance and time; without it, `note` (when not empty) says why not.
void write_fleet_svg(const Fleet& fleet, const Approach* closest, std::ostream& out,
                     const std::string& note = {});

/// glTF 2.0 (a .gltf with its buffer as a base64 data URI): one node per path, named by its id,
/// holding one shared point mesh and animated by a LINEAR translation channel at `fps` frames a
/// second of the fleet's clock (every path over the whole show: before its start and after its
/// end it holds, as the fleet's clock says), +Z up turned to glTF's +Y up ((x, y, z) →
/// (x, z, −y)). Errors: kLimitExceeded beyond `max_samples` frames × paths in total.
Result<bool> write_fleet_gltf(const Fleet& fleet, double fps, long long max_samples,
                              std::ostream& out);

}  // namespace flightpath
