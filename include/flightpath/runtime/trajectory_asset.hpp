// Binary trajectory assets (runtime): what an engine loads with flightpath::runtime alone. The
// `fpb` format (written by io's save_trajectory_asset()) holds the segments, the arc-length
// map, the timeline, the frame track and the keys; a load gives back a Trajectory that answers
// every query with the same bits as the one that was saved.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/span.hpp"
#include "flightpath/runtime/trajectory.hpp"

namespace flightpath {

/// A trajectory with what its document asked for beyond it.
struct TrajectoryAsset {
  std::shared_ptr<const Trajectory> trajectory = std::make_shared<const Trajectory>();
  std::string strategy;  ///< The tangent strategy's name; empty for explicit segments.
  /// The document's sampling: mode 0 parameter (per_segment), 1 arc length (count or
  /// spacing), 2 time (fps).
  struct Sampling {
    std::uint32_t mode = 0;
    std::uint32_t per_segment = 20;
    std::optional<std::int64_t> count;
    std::optional<double> spacing, fps;
  } sampling;
};

/// A trajectory as its tables, the form both asset formats (binary fpb and baked JSON) store:
/// what a loader decodes and assemble_trajectory_asset() checks and turns into a Trajectory.
struct TrajectoryTables {
  bool closed = false;
  std::vector<std::vector<Vec3>> segments;  ///< Control points per segment.
  double length = 0.0;
  std::vector<ArcLengthMap::Interval> intervals;
  std::vector<Timeline::Piece> pieces;  ///< Empty: untimed.
  FrameTrack::Mode frame_mode = FrameTrack::Mode::kNone;
  std::vector<FrameTrack::Node> frame_nodes;  ///< Empty: no frames.
  std::vector<Trajectory::Key> keys;
  std::string strategy;
  TrajectoryAsset::Sampling sampling;
  /// The camera rig; absent without one. A look-ahead's `follow` is rebuilt from the tables'
  /// own map and timeline on assembly.
  std::optional<CameraTrack::Parts> camera;
};

/// The tables of an asset (for writers).
TrajectoryTables tables_of(const TrajectoryAsset& asset);

/// The largest |coordinate| of a loaded control point, frame node position or camera point.
/// Above the documents' 10^15 because tangent handles (up to 1000 times a chord, `tangents.scale`)
/// and the curve's overshoot reach beyond the keys; far below overflow (squares stay near 1e40).
inline constexpr double kMaxAssetCoordinate = 1e20;
/// The largest |value| of a loaded length, distance, time or timeline coefficient: a plan's
/// duration is its length over a speed down to 1e-9, beyond the key times' 10^15.
inline constexpr double kMaxAssetMagnitude = 1e40;

/// Checks the tables' invariants and assembles the asset: finite numbers within the extents
/// above (a timeline piece's derivatives c_k·k!/dt^k within 1e60); segments sharing end points
/// (a closed path ending where it starts); intervals in order covering [0, L], each inside its
/// segment with t running from 0 to 1 over it; timeline pieces contiguous; frame nodes sorted in
/// [0, L] with unit vectors; keys sorted in s; a valid sampling; a camera's grid sorted with unit
/// vectors, holds sorted, channels strictly increasing, its aim source present. Errors:
/// kInvalidInput with `where` naming the table ("path", "map", "timeline", "frames", "keys",
/// "meta", "camera") and the message the entry.
Result<TrajectoryAsset> assemble_trajectory_asset(TrajectoryTables tables);

/// True when `bytes` start with the asset's magic number ("FLIGHTPB").
bool is_trajectory_asset(Span<const unsigned char> bytes) noexcept;

/// Loads an asset from bytes the caller owns (not kept). Every count, offset and size is
/// checked against the bytes before it is used, the checksum must match, and the tables must
/// keep their invariants (finite numbers; intervals in order covering [0, L], each inside its
/// segment; contiguous timeline pieces; sorted frame nodes with unit vectors; sorted keys).
/// Errors: kInvalidInput with `where` naming the section (a truncated, corrupted or foreign
/// file), never a crash or a read out of bounds.
Result<TrajectoryAsset> load_trajectory_asset(Span<const unsigned char> bytes);

}  // namespace flightpath
