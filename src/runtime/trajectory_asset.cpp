// Loading binary trajectory assets: every size checked before it is read, every table checked
// for the invariants its queries rely on.
#include "flightpath/runtime/trajectory_asset.hpp"

#include <cmath>
#include <cstring>

#include "detail/fpb_format.hpp"

namespace flightpath {
namespace {

using detail::fpb::Reader;

Error bad(const std::string& section, const std::string& what) {
  return Error(ErrorCode::kInvalidInput, section, what);
}

// Coordinates and times within the tool's documented extents (|x| ≤ 1e15), so that evaluating
// a loaded table cannot overflow.
constexpr double kMaxExtent = 1e15;
bool finite(const Vec3& v) { return v.allFinite() && v.lpNorm<Eigen::Infinity>() <= kMaxExtent; }

Vec3 read_vec3(Reader& r) {
  const double x = r.f64(), y = r.f64(), z = r.f64();
  return Vec3(x, y, z);
}

struct SectionRef {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  bool present = false;
};

}  // namespace

bool is_trajectory_asset(Span<const unsigned char> bytes) noexcept {
  return bytes.size() >= sizeof detail::fpb::kMagic &&
         std::memcmp(bytes.data(), detail::fpb::kMagic, sizeof detail::fpb::kMagic) == 0;
}

Result<TrajectoryAsset> load_trajectory_asset(Span<const unsigned char> bytes) {
  namespace fpb = detail::fpb;
  if (!is_trajectory_asset(bytes))
    return bad("header", "not a flightpath asset (no FLIGHTPB magic)");
  if (bytes.size() < fpb::kHeaderSize) return bad("header", "truncated");
  Reader header(bytes.data() + 8, fpb::kHeaderSize - 8);
  const std::uint32_t version = header.u32(), sections = header.u32();
  const std::uint64_t file_size = header.u64(), sum = header.u64();
  if (version != fpb::kVersion)
    return bad("header", "version " + std::to_string(version) + " is not supported (expected " +
                             std::to_string(fpb::kVersion) + ")");
  if (file_size != bytes.size())
    return bad("header", "the file is " + std::to_string(bytes.size()) +
                             " bytes, its header says " + std::to_string(file_size) +
                             " (truncated or padded)");
  if (fpb::checksum(bytes.data() + fpb::kHeaderSize, bytes.size() - fpb::kHeaderSize) != sum)
    return bad("header", "checksum mismatch (the file is corrupted)");
  if (sections > fpb::kMaxSections ||
      fpb::kHeaderSize + std::size_t{sections} * fpb::kTableEntrySize > bytes.size())
    return bad("header", "section table out of bounds");
  SectionRef table[fpb::kMaxSections + 1];
  Reader entries(bytes.data() + fpb::kHeaderSize, std::size_t{sections} * fpb::kTableEntrySize);
  for (std::uint32_t i = 0; i < sections; ++i) {
    const std::uint32_t id = entries.u32();
    entries.u32();
    const std::uint64_t offset = entries.u64(), size = entries.u64();
    if (id == 0 || id > fpb::kMeta) continue;  // Unknown sections are skipped (newer writers).
    if (table[id].present) return bad("header", "section " + std::to_string(id) + " twice");
    if (offset > bytes.size() || size > bytes.size() - offset)
      return bad("header", "section " + std::to_string(id) + " out of bounds");
    table[id] = {bytes.data() + offset, static_cast<std::size_t>(size), true};
  }
  for (std::uint32_t id : {fpb::kPath, fpb::kMap, fpb::kKeys})
    if (!table[id].present) return bad("header", "section " + std::to_string(id) + " missing");

  // PATH: segments sharing end points.
  Reader pr(table[fpb::kPath].data, table[fpb::kPath].size);
  const bool closed = pr.u32() != 0;
  const std::uint32_t segment_count = pr.u32();
  if (!pr.ok() || segment_count == 0 || segment_count > pr.left() / 8)
    return bad("path", "bad segment count");
  std::vector<BezierCurve> curves;
  curves.reserve(segment_count);
  for (std::uint32_t i = 0; i < segment_count; ++i) {
    const std::uint32_t degree = pr.u32();
    if (!pr.ok() || degree > 255 || (std::size_t{degree} + 1) * 24 > pr.left())
      return bad("path", "segment " + std::to_string(i) + ": bad degree or truncated");
    std::vector<Vec3> points(degree + 1);
    for (Vec3& p : points) {
      p = read_vec3(pr);
      if (!finite(p))
        return bad("path", "segment " + std::to_string(i) + ": a point is not finite");
    }
    if (i > 0 && points.front() != curves.back().control_points().back())
      return bad("path", "segment " + std::to_string(i) + " does not start where the last ends");
    curves.emplace_back(std::move(points));
  }
  if (!pr.ok() || pr.left() != 0) return bad("path", "wrong size");
  if (closed && curves.front().control_points().front() != curves.back().control_points().back())
    return bad("path", "a closed path must end where it starts");
  auto path = std::make_shared<const Path>(std::move(curves), closed);

  // MAP: intervals in order, covering [0, L], each inside its segment.
  Reader mr(table[fpb::kMap].data, table[fpb::kMap].size);
  const double length = mr.f64();
  const std::uint64_t interval_count = mr.u64();
  constexpr std::size_t kIntervalBytes = 8 * 2 + 8 + 8 * (ArcLengthMap::kDegree + 1);
  if (!mr.ok() || !(std::isfinite(length) && length >= 0 && length <= 1e18) ||
      interval_count != mr.left() / kIntervalBytes || mr.left() % kIntervalBytes != 0)
    return bad("map", "bad length or interval count");
  if ((length > 0) != (interval_count > 0)) return bad("map", "intervals do not match the length");
  std::vector<ArcLengthMap::Interval> intervals(static_cast<std::size_t>(interval_count));
  const double tol = 1e-9 * std::max(length, 1e-300);
  for (std::size_t j = 0; j < intervals.size(); ++j) {
    ArcLengthMap::Interval& iv = intervals[j];
    iv.s_start = mr.f64();
    iv.inv_half_width = mr.f64();
    iv.segment = mr.i32();
    mr.u32();
    bool ok = std::isfinite(iv.s_start) && std::isfinite(iv.inv_half_width) &&
              iv.inv_half_width > 0 && iv.segment >= 0 &&
              iv.segment < static_cast<std::int32_t>(segment_count);
    for (double& c : iv.coefficients) {
      c = mr.f64();
      ok = ok && std::isfinite(c) && std::abs(c) <= 1e6;
    }
    if (!ok) return bad("map", "interval " + std::to_string(j) + ": not finite or out of range");
    const double expected_start =
        j == 0 ? 0.0 : intervals[j - 1].s_start + 2.0 / intervals[j - 1].inv_half_width;
    if (std::abs(iv.s_start - expected_start) > tol ||
        (j > 0 && iv.segment < intervals[j - 1].segment))
      return bad("map", "interval " + std::to_string(j) + " does not follow the one before");
    // t(x) at both ends of the interval lies in its segment.
    double at_start = 0, at_end = 0, sign = 1;
    for (std::size_t k = 0; k < iv.coefficients.size(); ++k, sign = -sign) {
      at_start += sign * iv.coefficients[k];
      at_end += iv.coefficients[k];
    }
    if (!(at_start >= -1e-9 && at_start <= 1 + 1e-9 && at_end >= -1e-9 && at_end <= 1 + 1e-9 &&
          at_end >= at_start - 1e-9))
      return bad("map", "interval " + std::to_string(j) + " leaves its segment");
  }
  if (!intervals.empty() &&
      std::abs(intervals.back().s_start + 2.0 / intervals.back().inv_half_width - length) > tol)
    return bad("map", "the intervals do not end at the length");
  auto map = std::make_shared<const ArcLengthMap>(path, length, std::move(intervals));

  // TIME: contiguous pieces.
  Timeline timeline;
  if (table[fpb::kTime].present) {
    Reader tr(table[fpb::kTime].data, table[fpb::kTime].size);
    const std::uint64_t count = tr.u64();
    if (!tr.ok() || count == 0 || count != tr.left() / 56 || tr.left() % 56 != 0)
      return bad("timeline", "bad piece count");
    std::vector<Timeline::Piece> pieces(static_cast<std::size_t>(count));
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      Timeline::Piece& p = pieces[i];
      p.t_start = tr.f64();
      p.dt = tr.f64();
      bool ok = std::isfinite(p.t_start) && std::abs(p.t_start) <= kMaxExtent &&
                std::isfinite(p.dt) && p.dt >= 1e-12 && p.dt <= kMaxExtent;
      for (double& c : p.c) {
        c = tr.f64();
        ok = ok && std::isfinite(c) && std::abs(c) <= 1e16;
      }
      if (!ok) return bad("timeline", "piece " + std::to_string(i) + ": not finite");
      if (i > 0) {
        const Timeline::Piece& q = pieces[i - 1];
        const double end = q.t_start + q.dt;
        if (std::abs(p.t_start - end) > 1e-9 * std::max(1.0, std::abs(end)))
          return bad("timeline", "piece " + std::to_string(i) + " does not follow the one before");
      }
    }
    timeline = Timeline(std::move(pieces));
  }

  // FRAM: nodes sorted in s within [0, L], unit vectors.
  FrameTrack frames;
  if (table[fpb::kFrames].present) {
    Reader fr(table[fpb::kFrames].data, table[fpb::kFrames].size);
    const std::uint32_t mode = fr.u32();
    fr.u32();
    const std::uint64_t count = fr.u64();
    if (!fr.ok() || mode > 4 || count != fr.left() / 128 || fr.left() % 128 != 0)
      return bad("frames", "bad mode or node count");
    std::vector<FrameTrack::Node> nodes(static_cast<std::size_t>(count));
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      FrameTrack::Node& n = nodes[j];
      n.s = fr.f64();
      n.position = read_vec3(fr);
      n.tangent = read_vec3(fr);
      n.normal = read_vec3(fr);
      n.twist = fr.f64();
      n.twist_slope = fr.f64();
      const double x = fr.f64(), y = fr.f64(), z = fr.f64(), w = fr.f64();
      n.orientation = Eigen::Quaterniond(w, x, y, z);
      const bool ok =
          std::isfinite(n.s) && n.s >= 0 && n.s <= length + tol && finite(n.position) &&
          finite(n.tangent) && finite(n.normal) && std::isfinite(n.twist) &&
          std::isfinite(n.twist_slope) && n.orientation.coeffs().allFinite() &&
          std::abs(n.tangent.norm() - 1) < 1e-9 && std::abs(n.normal.norm() - 1) < 1e-9 &&
          std::abs(n.orientation.norm() - 1) < 1e-9 && (j == 0 || n.s >= nodes[j - 1].s);
      if (!ok)
        return bad("frames",
                   "node " + std::to_string(j) + ": not finite, not unit or out of order");
    }
    frames = FrameTrack(static_cast<FrameTrack::Mode>(mode), std::move(nodes));
  }

  // KEYS: sorted in s.
  Reader kr(table[fpb::kKeys].data, table[fpb::kKeys].size);
  const std::uint64_t key_count = kr.u64();
  if (!kr.ok() || key_count != kr.left() / 24 || kr.left() % 24 != 0)
    return bad("keys", "bad key count");
  std::vector<Trajectory::Key> keys(static_cast<std::size_t>(key_count));
  for (std::size_t i = 0; i < keys.size(); ++i) {
    keys[i].u = kr.f64();
    keys[i].s = kr.f64();
    keys[i].time = kr.f64();
    if (!(std::isfinite(keys[i].u) && std::isfinite(keys[i].s) && std::isfinite(keys[i].time)) ||
        (i > 0 && keys[i].s < keys[i - 1].s))
      return bad("keys", "key " + std::to_string(i) + ": not finite or out of order");
  }

  TrajectoryAsset asset;
  if (table[fpb::kMeta].present) {
    Reader r(table[fpb::kMeta].data, table[fpb::kMeta].size);
    const std::uint32_t name_length = r.u32();
    if (name_length > 64) return bad("meta", "strategy name too long");
    asset.strategy = r.bytes(name_length);
    asset.sampling.mode = r.u32();
    asset.sampling.per_segment = r.u32();
    const std::uint32_t flags = r.u32();
    r.u32();
    const std::int64_t count = r.i64();
    const double spacing = r.f64(), fps = r.f64();
    if (!r.ok() || asset.sampling.mode > 2 || asset.sampling.per_segment == 0)
      return bad("meta", "bad sampling");
    if (flags & 1) asset.sampling.count = count;
    if (flags & 2) asset.sampling.spacing = spacing;
    if (flags & 4) asset.sampling.fps = fps;
    if ((asset.sampling.count && *asset.sampling.count < 1) ||
        (asset.sampling.spacing &&
         !(*asset.sampling.spacing > 0 && std::isfinite(*asset.sampling.spacing))) ||
        (asset.sampling.fps && !(*asset.sampling.fps > 0 && std::isfinite(*asset.sampling.fps))))
      return bad("meta", "bad sampling");
  }
  asset.trajectory = std::make_shared<const Trajectory>(std::move(map), std::move(timeline),
                                                        std::move(frames), std::move(keys));
  return asset;
}

}  // namespace flightpath
