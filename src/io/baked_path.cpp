// Baked paths: save by hand-written streaming of the tables, load with nlohmann_json.
#include "flightpath/io/baked_path.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "detail/number_format.hpp"
#include "flightpath/build/limits.hpp"
#include "io/strict_json.hpp"

namespace flightpath {

namespace {

// Shortest round-trip form, except that a negative zero is written "-0.0": a JSON reader takes
// "-0" for the integer 0 and would lose the sign bit.
void append_exact(std::string& s, double v) {
  if (v == 0.0 && std::signbit(v))
    s += "-0.0";
  else
    append_number(s, v);
}

// The document's head, segments and intervals: all a version 1 document holds.
void append_path_and_map(std::string& s, const ArcLengthMap& map, int version) {
  const Path& path = map.path();
  s += "{\"flightpath_baked\":" + std::to_string(version) +
       ",\"degree\":" + std::to_string(ArcLengthMap::kDegree) + ",\"closed\":";
  s += path.closed() ? "true" : "false";
  s += ",\"length\":";
  append_exact(s, map.length());
  s += ",\n\"segments\":[";
  for (int i = 0; i < path.segment_count(); ++i) {
    s += i ? ",\n[" : "\n[";
    const auto& pts = path.segment(i).control_points();
    for (size_t k = 0; k < pts.size(); ++k) {
      s += k ? ",[" : "[";
      append_exact(s, pts[k].x());
      s += ',';
      append_exact(s, pts[k].y());
      s += ',';
      append_exact(s, pts[k].z());
      s += ']';
    }
    s += ']';
  }
  // Each interval: [s_start, inv_half_width, segment, c0, ..., c_degree].
  s += "],\n\"intervals\":[";
  const auto& intervals = map.intervals();
  for (size_t j = 0; j < intervals.size(); ++j) {
    const ArcLengthMap::Interval& iv = intervals[j];
    s += j ? ",\n[" : "\n[";
    append_exact(s, iv.s_start);
    s += ',';
    append_exact(s, iv.inv_half_width);
    s += ',' + std::to_string(iv.segment);
    for (double c : iv.coefficients) {
      s += ',';
      append_exact(s, c);
    }
    s += ']';
  }
  s += ']';
}

void append_numbers(std::string& s, std::initializer_list<double> values) {
  s += '[';
  bool first = true;
  for (double v : values) {
    if (!first) s += ',';
    first = false;
    append_exact(s, v);
  }
  s += ']';
}

constexpr const char* kFrameModes[] = {"none", "frenet", "rmf", "up", "bank"};
constexpr const char* kSamplingModes[] = {"parameter", "arclength", "time"};

}  // namespace

std::string save_baked_path(const ArcLengthMap& map) {
  std::string s;
  append_path_and_map(s, map, 1);
  s += "}\n";
  return s;
}

std::string save_baked_trajectory(const TrajectoryAsset& asset) {
  const Trajectory& tr = *asset.trajectory;
  std::string s;
  append_path_and_map(s, tr.map(), 2);
  s += ",\n\"keys\":[";
  for (size_t k = 0; k < tr.keys().size(); ++k) {
    const Trajectory::Key& key = tr.keys()[k];
    s += k ? ",\n" : "\n";
    append_numbers(s, {key.u, key.s, key.time});
  }
  s += ']';
  if (tr.timed()) {
    // Each piece: [t_start, dt, c0, ..., c4].
    s += ",\n\"timeline\":[";
    const auto& pieces = tr.timeline().pieces();
    for (size_t i = 0; i < pieces.size(); ++i) {
      const Timeline::Piece& p = pieces[i];
      s += i ? ",\n" : "\n";
      append_numbers(s, {p.t_start, p.dt, p.c[0], p.c[1], p.c[2], p.c[3], p.c[4]});
    }
    s += ']';
  }
  if (!tr.frames().empty()) {
    // Each node: [s, position, tangent, normal, twist, twist_slope, orientation x y z w].
    s += ",\n\"frames\":{\"mode\":\"";
    s += kFrameModes[static_cast<int>(tr.frames().mode())];
    s += "\",\"nodes\":[";
    const auto& nodes = tr.frames().nodes();
    for (size_t j = 0; j < nodes.size(); ++j) {
      const FrameTrack::Node& n = nodes[j];
      s += j ? ",\n" : "\n";
      const Eigen::Quaterniond& q = n.orientation;
      append_numbers(s, {n.s, n.position.x(), n.position.y(), n.position.z(), n.tangent.x(),
                         n.tangent.y(), n.tangent.z(), n.normal.x(), n.normal.y(), n.normal.z(),
                         n.twist, n.twist_slope, q.x(), q.y(), q.z(), q.w()});
    }
    s += "]}";
  }
  if (!asset.strategy.empty()) s += ",\n\"strategy\":\"" + asset.strategy + "\"";
  const TrajectoryAsset::Sampling& sm = asset.sampling;
  s += ",\n\"sampling\":{\"mode\":\"";
  s += kSamplingModes[sm.mode <= 2 ? sm.mode : 0];
  s += "\",\"per_segment\":" + std::to_string(sm.per_segment);
  if (sm.count) s += ",\"count\":" + std::to_string(*sm.count);
  if (sm.spacing) {
    s += ",\"spacing\":";
    append_exact(s, *sm.spacing);
  }
  if (sm.fps) {
    s += ",\"fps\":";
    append_exact(s, *sm.fps);
  }
  s += "}}\n";
  return s;
}

bool is_baked_document(std::string_view text) noexcept {
  // One linear scan of the top level's member names, strings skipped by their escapes, so that
  // a baked file whose members a JSON tool reordered (sorted keys) is still read as one.
  constexpr std::string_view kKey = "flightpath_baked";
  size_t depth = 0;
  bool expect_name = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      const size_t start = ++i;
      while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
      if (i >= text.size()) return false;
      if (depth == 1 && expect_name && text.substr(start, i - start) == kKey) return true;
      expect_name = false;
    } else if (c == '{' || c == '[') {
      if (depth == 0 && c != '{') return false;
      ++depth;
      expect_name = depth == 1;
    } else if (c == '}' || c == ']') {
      if (depth <= 1) return false;
      --depth;
    } else if (c == ',') {
      expect_name = depth == 1;
    } else if (depth == 0 && c != ' ' && c != '\t' && c != '\n' && c != '\r') {
      return false;
    }
  }
  return false;
}

namespace {

using nlohmann::json;

bool finite_number(const json& v, double* out) {
  if (!v.is_number()) return false;
  *out = v.get<double>();
  return std::isfinite(*out);
}

// The deepest nesting of arrays and objects in `text`, by one linear scan (strings skipped), so
// that a hostile file cannot nest deep enough to exhaust the stack when its tree is destroyed.
size_t nesting_depth(std::string_view text) {
  size_t depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

// t(x) of an interval at x ∈ [-1, 1] (Horner, lowest degree first).
double interval_t(const ArcLengthMap::Interval& iv, double x) {
  double r = 0.0;
  for (size_t k = iv.coefficients.size(); k-- > 0;) r = r * x + iv.coefficients[k];
  return r;
}

Error bad(const std::string& where, const std::string& what) {
  return Error{ErrorCode::kInvalidInput, where, what};
}

// A member of an object, or null when it is absent (json::value() would throw on a wrong type).
const json& member(const json& object, const char* name) {
  static const json kNull;
  const auto it = object.find(name);
  return it == object.end() ? kNull : *it;
}

// The tables checked and assembled, an invariant's error pointing at its table.
Result<TrajectoryAsset> finish(TrajectoryTables t) {
  Result<TrajectoryAsset> asset = assemble_trajectory_asset(std::move(t));
  if (asset) return asset;
  Error e = asset.error();
  static const std::pair<const char*, const char*> kPointer[] = {
      {"path", "/segments"},       {"map", "/intervals"}, {"timeline", "/timeline"},
      {"frames", "/frames/nodes"}, {"keys", "/keys"},     {"meta", "/sampling"}};
  for (const auto& [table, pointer] : kPointer)
    if (e.where == table) e.where = pointer;
  return e;
}

// An array of exactly `n` finite numbers into out[0..n).
bool numbers(const json& v, size_t n, double* out) {
  if (!v.is_array() || v.size() != n) return false;
  for (size_t k = 0; k < n; ++k)
    if (!finite_number(v[k], &out[k])) return false;
  return true;
}

// A table of rows of `width` finite numbers, each row handed to `take`.
template <typename Take>
Result<bool> rows(const json& table, const std::string& at, size_t width, const char* shape,
                  Take take) {
  if (!table.is_array()) return bad(at, "expected an array");
  std::vector<double> row(width);
  for (size_t i = 0; i < table.size(); ++i)
    if (!numbers(table[i], width, row.data()))
      return bad(at + "/" + std::to_string(i),
                 "expected " + std::to_string(width) + " finite numbers " + shape);
    else
      take(row.data());
  return true;
}

// What version 2 adds: keys, timeline, frames, strategy, sampling.
Result<bool> parse_version_2(const json& root, TrajectoryTables* t) {
  Result<bool> r = rows(member(root, "keys"), "/keys", 3, "[u, s, time]", [&](const double* v) {
    t->keys.push_back({v[0], v[1], v[2]});
  });
  if (!r) return r;
  if (const json& timeline = member(root, "timeline"); !timeline.is_null()) {
    r = rows(timeline, "/timeline", 7, "[t_start, dt, c0..c4]", [&](const double* v) {
      t->pieces.push_back({v[0], v[1], {v[2], v[3], v[4], v[5], v[6]}});
    });
    if (!r) return r;
    if (t->pieces.empty()) return bad("/timeline", "expected at least one piece");
  }
  if (const json& frames = member(root, "frames"); !frames.is_null()) {
    if (!frames.is_object()) return bad("/frames", "expected an object {mode, nodes}");
    const json& mode = member(frames, "mode");
    const auto* found = mode.is_string() ? std::find(std::begin(kFrameModes), std::end(kFrameModes),
                                                     mode.get<std::string>())
                                         : std::end(kFrameModes);
    if (found == std::end(kFrameModes) || found == std::begin(kFrameModes))
      return bad("/frames/mode", "expected \"frenet\", \"rmf\", \"up\" or \"bank\"");
    t->frame_mode = static_cast<FrameTrack::Mode>(found - std::begin(kFrameModes));
    r = rows(member(frames, "nodes"), "/frames/nodes", 16,
             "[s, position, tangent, normal, twist, twist_slope, orientation x y z w]",
             [&](const double* v) {
               FrameTrack::Node n;
               n.s = v[0];
               n.position = Vec3(v[1], v[2], v[3]);
               n.tangent = Vec3(v[4], v[5], v[6]);
               n.normal = Vec3(v[7], v[8], v[9]);
               n.twist = v[10];
               n.twist_slope = v[11];
               n.orientation = Eigen::Quaterniond(v[15], v[12], v[13], v[14]);
               t->frame_nodes.push_back(n);
             });
    if (!r) return r;
    if (t->frame_nodes.empty()) return bad("/frames/nodes", "expected at least one node");
  }
  if (const json& strategy = member(root, "strategy"); !strategy.is_null()) {
    if (!strategy.is_string() || strategy.get<std::string>().size() > 64)
      return bad("/strategy", "expected a tangent strategy's name");
    t->strategy = strategy.get<std::string>();
  }
  if (const json& sampling = member(root, "sampling"); !sampling.is_null()) {
    if (!sampling.is_object()) return bad("/sampling", "expected an object");
    const json& mode = member(sampling, "mode");
    const auto* found = mode.is_string()
                            ? std::find(std::begin(kSamplingModes), std::end(kSamplingModes),
                                        mode.get<std::string>())
                            : std::end(kSamplingModes);
    if (found == std::end(kSamplingModes))
      return bad("/sampling/mode", "expected \"parameter\", \"arclength\" or \"time\"");
    t->sampling.mode = static_cast<std::uint32_t>(found - std::begin(kSamplingModes));
    double v = 0.0;
    const json& per_segment = member(sampling, "per_segment");
    if (!per_segment.is_null()) {
      if (!finite_number(per_segment, &v) || v != std::floor(v) || v < 1 || v > 1e6)
        return bad("/sampling/per_segment", "expected an integer from 1 to 1000000");
      t->sampling.per_segment = static_cast<std::uint32_t>(v);
    }
    if (const json& count = member(sampling, "count"); !count.is_null()) {
      if (!finite_number(count, &v) || v != std::floor(v) || v < 1 || v > 1e15)
        return bad("/sampling/count", "expected a positive integer");
      t->sampling.count = static_cast<std::int64_t>(v);
    }
    if (const json& spacing = member(sampling, "spacing"); !spacing.is_null()) {
      if (!finite_number(spacing, &v) || !(v > 0))
        return bad("/sampling/spacing", "expected a positive number");
      t->sampling.spacing = v;
    }
    if (const json& fps = member(sampling, "fps"); !fps.is_null()) {
      if (!finite_number(fps, &v) || !(v > 0))
        return bad("/sampling/fps", "expected a positive number");
      t->sampling.fps = v;
    }
  }
  return true;
}

// A member name as a JSON pointer token (RFC 6901: ~0 and ~1), cut to 40 characters, bytes
// outside printable ASCII shown as \xHH, so a hostile name cannot garble the one-line error.
std::string pointer_token(const std::string& name) {
  std::string out;
  for (size_t i = 0; i < name.size() && i < 40; ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else if (c < 0x20 || c >= 0x7f) {
      static const char kHex[] = "0123456789ABCDEF";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (name.size() > 40) out += "…";
  return out;
}

// Shape and pointers here; the tables' invariants are assemble_trajectory_asset()'s.
Result<TrajectoryAsset> parse_baked(const json& root) {
  const json& version = member(root, "flightpath_baked");
  if (!root.is_object() || (version != 1 && version != 2))
    return bad("/flightpath_baked", "expected 1 or 2 (a baked flightpath document's version)");
  // Nothing is silently dropped: a member this version does not define is an error.
  static const std::vector<std::string> kVersion1 = {"flightpath_baked", "degree",   "closed",
                                                     "length",           "segments", "intervals"};
  static const std::vector<std::string> kVersion2 = {
      "flightpath_baked", "degree", "closed",   "length",  "segments", "intervals", "keys",
      "timeline",         "frames", "strategy", "sampling"};
  const auto& known = version == 1 ? kVersion1 : kVersion2;
  for (const auto& item : root.items())
    if (std::find(known.begin(), known.end(), item.key()) == known.end())
      return bad("/" + pointer_token(item.key()),
                 "not a member of a version " + version.dump() + " baked document");
  for (const auto& [object, names] :
       {std::pair<const char*, std::vector<std::string>>{"frames", {"mode", "nodes"}},
        {"sampling", {"mode", "per_segment", "count", "spacing", "fps"}}}) {
    const json& o = member(root, object);
    if (!o.is_object()) continue;  // Its shape is checked where it is read.
    for (const auto& item : o.items())
      if (std::find(names.begin(), names.end(), item.key()) == names.end())
        return bad(std::string("/") + object + "/" + pointer_token(item.key()),
                   std::string("not a member of ") + object);
  }
  if (member(root, "degree") != ArcLengthMap::kDegree)
    return bad("/degree", "expected " + std::to_string(ArcLengthMap::kDegree) +
                              " (the map's polynomial degree in this version)");
  double length = 0.0;
  if (!finite_number(member(root, "length"), &length) || length < 0.0)
    return bad("/length", "expected a finite number ≥ 0");
  const json& closed_value = member(root, "closed");
  if (!closed_value.is_null() && !closed_value.is_boolean())
    return bad("/closed", "expected true or false");
  TrajectoryTables t;
  t.closed = closed_value.is_boolean() && closed_value.get<bool>();
  t.length = length;
  const json& segs = member(root, "segments");
  if (!segs.is_array() || segs.empty()) return bad("/segments", "expected a non-empty array");
  t.segments.reserve(segs.size());
  for (size_t i = 0; i < segs.size(); ++i) {
    const std::string at = "/segments/" + std::to_string(i);
    if (!segs[i].is_array() || segs[i].empty() || segs[i].size() > kMaxBezierDegree + 1)
      return bad(at, "expected an array of 1 to 256 points");
    std::vector<Vec3> pts;
    for (size_t k = 0; k < segs[i].size(); ++k) {
      const json& p = segs[i][k];
      Vec3 x;
      if (!p.is_array() || p.size() != 3 || !finite_number(p[0], &x[0]) ||
          !finite_number(p[1], &x[1]) || !finite_number(p[2], &x[2]) ||
          !(x.cwiseAbs().maxCoeff() <= kMaxAssetCoordinate))
        return bad(at + "/" + std::to_string(k),
                   "expected 3 finite numbers within ±" + format_number(kMaxAssetCoordinate));
      pts.push_back(x);
    }
    if (i > 0) {  // Consecutive segments share end points, as the reader requires.
      const Vec3& end = t.segments.back().back();
      const double scale = std::max(1.0, end.cwiseAbs().maxCoeff());
      if ((pts.front() - end).cwiseAbs().maxCoeff() > 1e-12 * scale)
        return bad(at + "/0", "expected the previous segment's end point " + format_vec(end));
      pts.front() = end;
    }
    t.segments.push_back(std::move(pts));
  }
  const int segment_count = static_cast<int>(t.segments.size());
  const json& ivs = member(root, "intervals");
  if (!ivs.is_array()) return bad("/intervals", "expected an array");
  if (length > 0.0 && ivs.empty())
    return bad("/intervals", "expected intervals covering [0, length]");
  if (length == 0.0 && !ivs.empty()) return bad("/intervals", "expected none on a zero length");
  std::vector<ArcLengthMap::Interval>& intervals = t.intervals;
  intervals.resize(ivs.size());
  // The map's invariants: the intervals tile [0, L] in order (each starts where the previous
  // ends), walk the segments in order, and within a segment t(x) runs from 0 at its first
  // interval's start through matching values at every join to 1 at its last interval's end.
  const double gap = 1e-9 * std::max(length, 1e-300);
  constexpr double kJoin = 1e-6;
  for (size_t j = 0; j < ivs.size(); ++j) {
    const std::string at = "/intervals/" + std::to_string(j);
    const json& v = ivs[j];
    ArcLengthMap::Interval& iv = intervals[j];
    double seg = 0.0;
    constexpr size_t kSize = 3 + ArcLengthMap::kDegree + 1;
    if (!v.is_array() || v.size() != kSize || !finite_number(v[0], &iv.s_start) ||
        !finite_number(v[1], &iv.inv_half_width) || !finite_number(v[2], &seg))
      return bad(at, "expected [s_start, inv_half_width, segment, c0.." +
                         std::to_string(ArcLengthMap::kDegree) + "]");
    for (int k = 0; k <= ArcLengthMap::kDegree; ++k)
      if (!finite_number(v[static_cast<size_t>(3 + k)], &iv.coefficients[static_cast<size_t>(k)]))
        return bad(at + "/" + std::to_string(3 + k), "expected a finite number");
    if (seg != std::floor(seg) || seg < 0 || seg >= segment_count)
      return bad(at + "/2", "expected a segment index below " + std::to_string(segment_count));
    iv.segment = static_cast<std::int32_t>(seg);
    if (!(iv.inv_half_width > 0.0) || !std::isfinite(2.0 / iv.inv_half_width))
      return bad(at + "/1", "expected a positive finite inverse half width");
    const double start_t = interval_t(iv, -1.0), end_t = interval_t(iv, 1.0);
    if (j == 0) {
      if (iv.s_start != 0.0) return bad(at + "/0", "expected the first interval to start at 0");
    } else {
      const ArcLengthMap::Interval& prev = intervals[j - 1];
      const double prev_end = prev.s_start + 2.0 / prev.inv_half_width;
      if (!(iv.s_start > prev.s_start) || std::abs(iv.s_start - prev_end) > gap)
        return bad(at + "/0", "expected the start " + format_number(prev_end) +
                                  " (where the previous interval ends)");
      if (iv.segment < prev.segment)
        return bad(at + "/2",
                   "expected segments in order (at least " + std::to_string(prev.segment) + ")");
      if (iv.segment == prev.segment && std::abs(start_t - interval_t(prev, 1.0)) > kJoin)
        return bad(at, "expected t to continue from the previous interval of its segment");
      if (iv.segment != prev.segment && std::abs(interval_t(prev, 1.0) - 1.0) > kJoin)
        return bad("/intervals/" + std::to_string(j - 1),
                   "expected t to reach 1 at the end of its segment");
    }
    if ((j == 0 || iv.segment != intervals[j - 1].segment) && std::abs(start_t) > kJoin)
      return bad(at, "expected t to start at 0 on its segment's first interval");
    if (!(end_t >= start_t)) return bad(at, "expected t to increase along the interval");
  }
  if (!intervals.empty()) {
    const ArcLengthMap::Interval& last = intervals.back();
    const std::string at = "/intervals/" + std::to_string(intervals.size() - 1);
    if (std::abs(last.s_start + 2.0 / last.inv_half_width - length) > gap)
      return bad(at, "expected the last interval to end at the length " + format_number(length));
    if (std::abs(interval_t(last, 1.0) - 1.0) > kJoin)
      return bad(at, "expected t to reach 1 at the end of its segment");
  }
  if (version == 1) {  // Untimed, without frames; its keys are the segment joins.
    Result<TrajectoryAsset> asset = finish(std::move(t));
    if (!asset) return asset;
    const ArcLengthMap& map = asset.value().trajectory->map();
    std::vector<Trajectory::Key> keys;
    for (int k = 0; k <= segment_count; ++k)
      keys.push_back({static_cast<double>(k), k == segment_count ? length : map.distance_at(k)});
    asset.value().trajectory = std::make_shared<const Trajectory>(
        asset.value().trajectory->shared_map(), Timeline(), FrameTrack(), std::move(keys));
    return asset;
  }
  if (Result<bool> r = parse_version_2(root, &t); !r) return r.error();
  return finish(std::move(t));
}

}  // namespace

Result<TrajectoryAsset> load_baked_trajectory(std::string_view text, std::string_view source_name) {
  constexpr size_t kMaxDepth = 8;  // A baked document nests 4 deep.
  if (nesting_depth(text) > kMaxDepth)
    return Error{ErrorCode::kInvalidInput, "/",
                 "nesting deeper than " + std::to_string(kMaxDepth) + " levels"};
  try {
    // As strict as the document reader: a duplicate member is an error, not the last one kept.
    json root;
    Error error;
    if (!io_detail::parse_strict(text, source_name, &root, &error)) return error;
    return parse_baked(root);
  } catch (const std::bad_alloc&) {
    throw;  // Out of memory is the caller's to handle, not a property of the document.
  } catch (const std::exception& e) {
    // No path above throws on any shape of document; nlohmann may still (an unexpected type at a
    // place we did not foresee), and must not take the caller down with it.
    return Error{ErrorCode::kInvalidInput, std::string(source_name),
                 std::string("unreadable baked document: ") + e.what()};
  }
}

Result<ArcLengthMap> load_baked_path(std::string_view text, std::string_view source_name) {
  Result<TrajectoryAsset> asset = load_baked_trajectory(text, source_name);
  if (!asset) return asset.error();
  return asset.value().trajectory->map();
}

}  // namespace flightpath
