// Baked trajectories (io): a built trajectory saved as JSON, every number in shortest
// round-trip form, so that loading gives back the same bits and an engine (or the tool) plays it
// with no Ceres and nothing rebuilt. The JSON twin of the binary asset (trajectory_asset.hpp).
#pragma once

#include <string>
#include <string_view>

#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/trajectory_asset.hpp"

namespace flightpath {

/// Version 2, the whole trajectory: {"flightpath_baked": 2, "degree", "closed", "length",
/// "segments", "intervals", "keys", "timeline" (when timed), "frames" (with frames),
/// "strategy", "sampling"}. Loading it answers every query with the same bits as `asset`.
std::string save_baked_trajectory(const TrajectoryAsset& asset);

/// Version 1, the path and its arc-length map only: {"flightpath_baked": 1, "degree", "closed",
/// "length", "segments", "intervals"}.
std::string save_baked_path(const ArcLengthMap& map);

/// True when `text` is a JSON object with a top-level member "flightpath_baked" (both savers
/// write it first; a tool that sorts the members may move it). One linear scan, no parse.
bool is_baked_document(std::string_view text) noexcept;

/// Loads a baked document of either version (version 1: untimed, no frames, its keys at the
/// segment joins). Errors: kSyntax (not JSON), kInvalidInput (wrong shape or a table that breaks
/// its invariants, with the JSON pointer of the member).
Result<TrajectoryAsset> load_baked_trajectory(std::string_view text, std::string_view source_name);

/// The arc-length map of a baked document of either version.
Result<ArcLengthMap> load_baked_path(std::string_view text, std::string_view source_name);

}  // namespace flightpath
