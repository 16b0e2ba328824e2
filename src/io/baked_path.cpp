// Baked paths: save by hand-written streaming of the tables, load with nlohmann_json.
#include "flightpath/io/baked_path.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "detail/number_format.hpp"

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

}  // namespace

Result<ArcLengthMap> load_baked_path(std::string_view text, std::string_view source_name) {
  json root = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded())
    return Error{ErrorCode::kSyntax, std::string(source_name), "not a JSON document"};
  const auto bad = [](const std::string& where, const std::string& what) {
    return Error{ErrorCode::kInvalidInput, where, what};
  };
  if (!root.is_object() || root.value("flightpath_baked", 0) != 1)
    return bad("/flightpath_baked", "expected 1 (a baked flightpath document)");
  if (root.value("degree", -1) != ArcLengthMap::kDegree)
    return bad("/degree", "expected " + std::to_string(ArcLengthMap::kDegree) +
                              " (the map's polynomial degree in this version)");
  double length = 0.0;
  if (!root.contains("length") || !finite_number(root["length"], &length) || length < 0.0)
    return bad("/length", "expected a finite number ≥ 0");
  const json& segs = root.value("segments", json());
  if (!segs.is_array() || segs.empty()) return bad("/segments", "expected a non-empty array");
  std::vector<BezierCurve> curves;
  for (size_t i = 0; i < segs.size(); ++i) {
    const std::string at = "/segments/" + std::to_string(i);
    if (!segs[i].is_array() || segs[i].empty() || segs[i].size() > kMaxBezierDegree + 1)
      return bad(at, "expected an array of 1 to 256 points");
    std::vector<Vec3> pts;
    for (size_t k = 0; k < segs[i].size(); ++k) {
      const json& p = segs[i][k];
      Vec3 x;
      if (!p.is_array() || p.size() != 3 || !finite_number(p[0], &x[0]) ||
          !finite_number(p[1], &x[1]) || !finite_number(p[2], &x[2]))
        return bad(at + "/" + std::to_string(k), "expected 3 finite numbers");
      pts.push_back(x);
    }
    curves.emplace_back(std::move(pts));
  }
  const bool closed = root.value("closed", false);
  auto path = std::make_shared<const Path>(std::move(curves), closed);
  const json& ivs = root.value("intervals", json());
  if (!ivs.is_array()) return bad("/intervals", "expected an array");
  std::vector<ArcLengthMap::Interval> intervals(ivs.size());
  double previous = -1.0;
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
    if (seg != std::floor(seg) || seg < 0 || seg >= path->segment_count())
      return bad(at + "/2",
                 "expected a segment index below " + std::to_string(path->segment_count()));
    if (!(iv.inv_half_width > 0.0) || iv.s_start < previous || iv.s_start > length)
      return bad(at, "expected intervals sorted by distance with positive width");
    previous = iv.s_start;
    iv.segment = static_cast<std::int32_t>(seg);
  }
  return ArcLengthMap(std::move(path), length, std::move(intervals));
}

}  // namespace flightpath
