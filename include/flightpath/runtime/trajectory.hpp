// The runtime product (runtime): a path with its arc-length map, an optional timeline, a frame
// track and its keys, immutable, answering "where, facing which way, how fast" at any distance
// or time. What an engine loads from an asset and plays every frame.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <vector>

#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/camera_track.hpp"
#include "flightpath/runtime/frame_track.hpp"
#include "flightpath/runtime/span.hpp"
#include "flightpath/runtime/timeline.hpp"

namespace flightpath {

/// Everything known at one point of a trajectory.
struct TrajectoryState {
  double u = 0.0;              ///< Global curve parameter (segment i covers [i, i + 1]).
  double s = 0.0;              ///< Arc length from the start, world units.
  double time = 0.0;           ///< Seconds (absolute); 0 when the trajectory is not timed.
  double speed = 0.0;          ///< ds/dt, world units per second (0 untimed).
  double acceleration = 0.0;   ///< d²s/dt², tangential, world units per second² (0 untimed).
  double lateral_accel = 0.0;  ///< speed²·curvature, world units per second² (0 untimed).
  double jerk = 0.0;           ///< d³s/dt³, world units per second³ (0 untimed).
  double curvature = 0.0;      ///< 1/world units.
  Vec3 position = Vec3::Zero();
  Vec3 tangent = Vec3::UnitX();  ///< Unit direction of travel.
  /// Local −Z along the tangent, local +Y the frame's up; identity without frames.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  int key_interval = 0;  ///< i with key i at or before s and key i + 1 after it.
  // With a camera track (Trajectory::camera()); zero without one, or where it sets none.
  Vec3 aim = Vec3::Zero();      ///< The point the camera looks at (local −Z points to it).
  double fov = 0.0;             ///< Vertical field of view, degrees.
  double focus_distance = 0.0;  ///< World units.
};

/// A built or loaded trajectory. Immutable; every query is const, noexcept, allocation-free and
/// thread-safe. Distances clamp to [0, L], times to [start_time(), end_time()].
class Trajectory {
 public:
  /// A key of the trajectory: where (u, s) and, when timed, when it is passed.
  struct Key {
    double u = 0.0, s = 0.0, time = 0.0;
  };

  /// A point at the origin, untimed, without frames.
  Trajectory();
  /// Assembles a trajectory (for the builder and the asset loader). `map` must not be null;
  /// `timeline` empty means untimed; `frames` empty means no frames; `keys` sorted by s.
  /// `camera` null means no camera rig: the frames alone orient it.
  Trajectory(std::shared_ptr<const ArcLengthMap> map, Timeline timeline, FrameTrack frames,
             std::vector<Key> keys, std::shared_ptr<const CameraTrack> camera = nullptr);

  const Path& path() const noexcept { return map_->path(); }
  const ArcLengthMap& map() const noexcept { return *map_; }
  const std::shared_ptr<const ArcLengthMap>& shared_map() const noexcept { return map_; }
  const Timeline& timeline() const noexcept { return timeline_; }
  const FrameTrack& frames() const noexcept { return frames_; }
  const std::vector<Key>& keys() const noexcept { return keys_; }
  bool timed() const noexcept { return !timeline_.empty(); }
  /// Orientations are answered: a frame track, or a camera track that aims.
  bool has_frames() const noexcept { return !frames_.empty() || (camera_ && camera_->aims()); }
  /// The camera rig; null without one.
  const std::shared_ptr<const CameraTrack>& camera() const noexcept { return camera_; }
  bool has_aim() const noexcept { return camera_ && camera_->aims(); }
  bool has_fov() const noexcept { return camera_ && camera_->has_fov(); }
  bool has_focus() const noexcept { return camera_ && camera_->has_focus(); }
  double length() const noexcept { return map_->length(); }
  double start_time() const noexcept { return timeline_.start_time(); }
  double end_time() const noexcept { return timeline_.end_time(); }
  double duration() const noexcept { return timeline_.duration(); }

  /// The state at distance s (time from the timeline's inverse when timed).
  TrajectoryState state_at_distance(double s) const noexcept;
  /// The state at time t, seconds (as at distance 0 when untimed).
  TrajectoryState state_at_time(double t) const noexcept;
  Vec3 position_at_time(double t) const noexcept;
  Eigen::Quaterniond orientation_at_time(double t) const noexcept;
  Eigen::Quaterniond orientation_at_distance(double s) const noexcept;
  double distance_at_time(double t) const noexcept { return timeline_.distance_at(t); }
  /// The key interval holding s: i with keys()[i].s ≤ s < keys()[i + 1].s (the last interval at
  /// the end); 0 without keys.
  int key_interval_at_distance(double s) const noexcept;

  /// Search positions carried between sorted queries (a cursor); start from a default one.
  struct Cursor {
    std::size_t interval = 0, node = 0, key = 0, piece = 0, camera = 0;
    /// Frame-node lookups poses_at_times() made by binary search instead of a step of a few
    /// nodes (a work count: sorted times denser than the nodes need none).
    std::size_t node_searches = 0;
  };
  /// state_at_distance with a cursor: O(1) a query for sorted distances. With `with_time` the
  /// caller gives the time whose distance s is (no inverse is taken).
  void fill_state(double s, double time, bool with_time, Cursor* cursor,
                  TrajectoryState* out) const noexcept;
  /// The state at global parameter u (s from the map), with a cursor.
  void fill_state_at_parameter(double u, Cursor* cursor, TrajectoryState* out) const noexcept;
  /// The state at time t (seconds, clamped), with a cursor.
  void fill_state_at_time(double t, Cursor* cursor, TrajectoryState* out) const noexcept;
  /// Only position, orientation and speed at time t, with a cursor: what a player needs each
  /// frame, the same bits as fill_state_at_time gives for them.
  void pose_at_time(double t, Cursor* cursor, Vec3* position, Eigen::Quaterniond* orientation,
                    double* speed) const noexcept;
  /// pose_at_time at each of `times`, the same bits; an empty output span is not written, the
  /// others must have times.size() entries. Sorted times walk in O(1) a query, processed in
  /// blocks stage by stage (the fast path of TrajectorySamplingJob). Does not allocate.
  void poses_at_times(Span<const double> times, Cursor* cursor, Span<Vec3> positions,
                      Span<Eigen::Quaterniond> orientations, Span<double> speeds) const noexcept;

 private:
  void fill_at(double u, double s, double time, bool with_time, Cursor* cursor,
               TrajectoryState* out) const noexcept;
  std::shared_ptr<const ArcLengthMap> map_;
  Timeline timeline_;
  FrameTrack frames_;
  std::vector<Key> keys_;
  std::shared_ptr<const CameraTrack> camera_;
};

/// A batch job over caller-owned spans (ozz style): states at each of `times` (or `distances`,
/// whichever is set; exactly one must be). Output spans left empty are not written; every other
/// one must have the input's size. Sorted inputs are walked in O(1) a query. The caller owns
/// every span; the trajectory is not owned and must outlive the job.
struct TrajectorySamplingJob {
  const Trajectory* trajectory = nullptr;
  Span<const double> times;      ///< Seconds; or
  Span<const double> distances;  ///< world units.
  Span<Vec3> positions;
  Span<Eigen::Quaterniond> orientations;
  Span<double> speeds;
  Span<TrajectoryState> states;  ///< Everything at once.

  /// True when the job can run: a trajectory, one input, every non-empty output of its size.
  bool validate() const noexcept;
  /// Fills the outputs; does nothing and returns false when validate() fails. Does not allocate.
  bool run() const noexcept;
};

}  // namespace flightpath
