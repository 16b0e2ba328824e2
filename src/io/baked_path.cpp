// Baked paths: save by hand-written streaming of the tables, load with nlohmann_json.
#include "flightpath/io/baked_path.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "detail/number_format.hpp"
#include "flightpath/build/limits.hpp"

namespace flightpath {

std::string save_baked_path(const ArcLengthMap& map) {
  const Path& path = map.path();
  std::string s = "{\"flightpath_baked\":1,\"degree\":" + std::to_string(ArcLengthMap::kDegree) +
                  ",\"closed\":";
  s += path.closed() ? "true" : "false";
  s += ",\"length\":";
  append_number(s, map.length());
  s += ",\n\"segments\":[";
  for (int i = 0; i < path.segment_count(); ++i) {
    s += i ? ",\n[" : "\n[";
    const auto& pts = path.segment(i).control_points();
    for (size_t k = 0; k < pts.size(); ++k) {
      if (k) s += ',';
      s += format_vec(pts[k]);
    }
    s += ']';
  }
  // Each interval: [s_start, inv_half_width, segment, c0, ..., c_degree].
  s += "],\n\"intervals\":[";
  const auto& intervals = map.intervals();
  for (size_t j = 0; j < intervals.size(); ++j) {
    const ArcLengthMap::Interval& iv = intervals[j];
    s += j ? ",\n[" : "\n[";
    append_number(s, iv.s_start);
    s += ',';
    append_number(s, iv.inv_half_width);
    s += ',' + std::to_string(iv.segment);
    for (double c : iv.coefficients) {
      s += ',';
      append_number(s, c);
    }
    s += ']';
  }
  s += "]}\n";
  return s;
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

Result<ArcLengthMap> parse_baked(const json& root) {
  if (!root.is_object() || member(root, "flightpath_baked") != 1)
    return bad("/flightpath_baked", "expected 1 (a baked flightpath document)");
  if (member(root, "degree") != ArcLengthMap::kDegree)
    return bad("/degree", "expected " + std::to_string(ArcLengthMap::kDegree) +
                              " (the map's polynomial degree in this version)");
  double length = 0.0;
  if (!finite_number(member(root, "length"), &length) || length < 0.0)
    return bad("/length", "expected a finite number ≥ 0");
  const json& closed_value = member(root, "closed");
  if (!closed_value.is_null() && !closed_value.is_boolean())
    return bad("/closed", "expected true or false");
  const bool closed = closed_value.is_boolean() && closed_value.get<bool>();
  const json& segs = member(root, "segments");
  if (!segs.is_array() || segs.empty()) return bad("/segments", "expected a non-empty array");
  std::vector<BezierCurve> curves;
  curves.reserve(segs.size());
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
          !(x.cwiseAbs().maxCoeff() <= kMaxCoordinate))
        return bad(at + "/" + std::to_string(k),
                   "expected 3 finite numbers within ±" + format_number(kMaxCoordinate));
      pts.push_back(x);
    }
    if (i > 0) {  // Consecutive segments share end points, as the reader requires.
      const Vec3& end = curves.back().control_points().back();
      const double scale = std::max(1.0, end.cwiseAbs().maxCoeff());
      if ((pts.front() - end).cwiseAbs().maxCoeff() > 1e-12 * scale)
        return bad(at + "/0", "expected the previous segment's end point " + format_vec(end));
    }
    curves.emplace_back(std::move(pts));
  }
  const int segment_count = static_cast<int>(curves.size());
  auto path = std::make_shared<const Path>(std::move(curves), closed);
  const json& ivs = member(root, "intervals");
  if (!ivs.is_array()) return bad("/intervals", "expected an array");
  if (length > 0.0 && ivs.empty())
    return bad("/intervals", "expected intervals covering [0, length]");
  if (length == 0.0 && !ivs.empty()) return bad("/intervals", "expected none on a zero length");
  std::vector<ArcLengthMap::Interval> intervals(ivs.size());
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
  return ArcLengthMap(std::move(path), length, std::move(intervals));
}

}  // namespace

Result<ArcLengthMap> load_baked_path(std::string_view text, std::string_view source_name) {
  constexpr size_t kMaxDepth = 8;  // A baked document nests 4 deep.
  if (nesting_depth(text) > kMaxDepth)
    return Error{ErrorCode::kInvalidInput, "/",
                 "nesting deeper than " + std::to_string(kMaxDepth) + " levels"};
  try {
    json root = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded())
      return Error{ErrorCode::kSyntax, std::string(source_name), "not a JSON document"};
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

}  // namespace flightpath
