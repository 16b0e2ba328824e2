// The camera rig's build (build half): a document's `camera` block and per-key aim and lens
// fields, on the camera's built trajectory, become a runtime CameraTrack.
#pragma once

#include <memory>

#include "flightpath/build/document_spec.hpp"
#include "flightpath/runtime/camera_track.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/trajectory.hpp"

namespace flightpath {

/// The camera track of `document` on `camera` (its trajectory, built without a camera): the aim
/// source (fixed point, the curve through the keys' look_at points by the document's tangent
/// strategy, the target's own trajectory, or the look-ahead), the orientation grid (refined
/// until neighbouring view directions are within 0.02 rad and the frame turns by at most 0.1 rad
/// between nodes), the holds where the aim point comes within 1e-6 of the scene's size of the
/// camera, the key roll, and the lens channels. Null when the document sets no camera field.
/// Errors: kInvalidInput with the location of the field (a key's look_at missing when another
/// key has one, a target or look-ahead on an untimed path, a target without timing when the
/// keys have times, "auto" focus without an aim, values beyond the documented limits).
Result<std::shared_ptr<const CameraTrack>> build_camera_track(const Document& document,
                                                              const Trajectory& camera);

}  // namespace flightpath
