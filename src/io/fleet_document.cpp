// The fleet reader: strict_json parses the whole fleet once; each path, with the defaults
// merged in, goes through read_document() (the one reader of path fields), and its error
// pointer is prefixed with the path's place in the fleet (or the default's, when the field
// came from there).
#include "flightpath/io/fleet_document.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <unordered_map>

#include "detail/number_format.hpp"
#include "flightpath/build/limits.hpp"
#include "flightpath/build/plan.hpp"
#include "io/document_detail.hpp"
#include "io/fleet_fields.hpp"
#include "io/strict_json.hpp"

namespace flightpath {
namespace {

using io_detail::pointer_token;
using io_detail::quote;
using nlohmann::json;

}  // namespace

namespace io_detail {

const std::vector<std::string>& fleet_root_keys() {
  static const std::vector<std::string> keys = {"fleet"};
  return keys;
}
const std::vector<std::string>& fleet_keys() {
  static const std::vector<std::string> keys = {"defaults", "paths", "safety", "sampling"};
  return keys;
}
const std::vector<std::string>& fleet_own_keys() {
  static const std::vector<std::string> keys = {"keyframes", "segments", "surface", "id"};
  return keys;
}

const std::vector<SafetyField>& safety_fields() {
  using K = SafetyField::Kind;
  static const std::vector<SafetyField> fields = {
      {"separation", K::kPositive, "Smallest allowed centre-to-centre distance (m).",
       [](SafetyOptions& s, double v) { s.separation = v; }},
      {"tolerance", K::kTolerance,
       "Of the separation: the certified bound and the attained minimum this close.",
       [](SafetyOptions& s, double v) { s.tolerance = v; }},
      {"max_speed_horizontal", K::kPositive, "Largest horizontal speed (m/s).",
       [](SafetyOptions& s, double v) { s.max_speed_horizontal = v; }},
      {"max_speed_up", K::kPositive, "Largest climbing speed (m/s).",
       [](SafetyOptions& s, double v) { s.max_speed_up = v; }},
      {"max_speed_down", K::kPositive, "Largest descending speed (m/s).",
       [](SafetyOptions& s, double v) { s.max_speed_down = v; }},
      {"max_accel", K::kPositive, "Largest magnitude of the acceleration vector (m/s²).",
       [](SafetyOptions& s, double v) { s.max_accel = v; }},
      {"max_altitude", K::kNumber, "Highest allowed z (m).",
       [](SafetyOptions& s, double v) { s.max_altitude = v; }},
      {"min_altitude", K::kNumber, "Lowest allowed z (m), below max_altitude; unset: unchecked.",
       [](SafetyOptions& s, double v) { s.min_altitude = v; }},
      {"geofence", K::kBox, "The box every path must stay inside (min below max on each axis).",
       nullptr},
      {"max_work", K::kCount,
       "The check's work limit: bounds of a cubic path or pair on a time interval, a higher "
       "degree counting more (default 5e7).",
       [](SafetyOptions& s, double v) { s.max_work = static_cast<std::size_t>(v); }},
  };
  return fields;
}

}  // namespace io_detail

namespace {

const std::vector<std::string> kGeofenceKeys = {"min", "max"};

Error invalid(std::string where, std::string message) {
  return Error{ErrorCode::kInvalidInput, std::move(where), std::move(message)};
}

// The first key of `v` not in `keys`, as an error; none when all are known.
std::optional<Error> unknown_key(const json& v, const std::vector<std::string>& keys,
                                 const std::string& at) {
  for (const auto& item : v.items()) {
    const std::string& key = item.key();
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    std::string message = "unknown key " + quote(key);
    std::string best;
    std::size_t best_distance = 3;
    for (const std::string& k : keys) {
      const std::size_t d = io_detail::edit_distance(key.substr(0, 64), k, best_distance);
      if (d < best_distance) best_distance = d, best = k;
    }
    if (!best.empty()) {
      message += " (did you mean \"" + best + "\"?)";
    } else {
      message += "; expected one of";
      for (const std::string& k : keys) message += " \"" + k + "\"";
    }
    return invalid(at + "/" + pointer_token(key), message);
  }
  return std::nullopt;
}

std::string describe(const json& v) {
  if (v.is_number()) return format_number(v.get<double>());
  if (v.is_string()) return "the string " + quote(v.get_ref<const std::string&>());
  if (v.is_array()) return v.empty() ? "an empty array" : "an array";
  if (v.is_object()) return "an object";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return "null";
}

std::optional<Error> read_number(const json& v, const std::string& at, bool positive, double* out) {
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    return invalid(at, "expected a finite number, got " + describe(v));
  const double d = v.get<double>();
  if (positive && !(d > 0.0)) return invalid(at, "expected a number > 0, got " + describe(v));
  if (std::fabs(d) > kMaxCoordinate)
    return invalid(at, positive ? "expected a number > 0 and at most 1e15, got " + describe(v)
                                : "expected a number from -1e15 to 1e15, got " + describe(v));
  *out = d;
  return std::nullopt;
}

std::optional<Error> read_vec(const json& v, const std::string& at, Vec3* out) {
  if (!v.is_array() || v.size() != 3)
    return invalid(at, "expected an array of 3 numbers [x, y, z], got " + describe(v));
  for (std::size_t k = 0; k < 3; ++k)
    if (auto e =
            read_number(v[k], at + "/" + std::to_string(k), false, &(*out)[static_cast<int>(k)]))
      return e;
  return std::nullopt;
}

std::optional<Error> read_safety(const json& v, SafetyOptions* s) {
  using Kind = io_detail::SafetyField::Kind;
  const std::string at = "/fleet/safety";
  if (!v.is_object()) return invalid(at, "expected an object, got " + describe(v));
  std::vector<std::string> keys;
  for (const io_detail::SafetyField& f : io_detail::safety_fields()) keys.push_back(f.key);
  if (auto e = unknown_key(v, keys, at)) return e;
  for (const io_detail::SafetyField& f : io_detail::safety_fields()) {
    if (!v.contains(f.key)) continue;
    const std::string fat = at + "/" + f.key;
    const json& x = v[f.key];
    if (f.kind == Kind::kBox) {
      if (!x.is_object())
        return invalid(fat, "expected an object {\"min\", \"max\"}, got " + describe(x));
      if (auto e = unknown_key(x, kGeofenceKeys, fat)) return e;
      for (const char* key : {"min", "max"})
        if (!x.contains(key))
          return invalid(fat, std::string("missing required key \"") + key + "\"");
      SafetyOptions::Box box;
      if (auto e = read_vec(x["min"], fat + "/min", &box.min)) return e;
      if (auto e = read_vec(x["max"], fat + "/max", &box.max)) return e;
      for (int k = 0; k < 3; ++k)
        if (!(box.min[k] < box.max[k]))
          return invalid(fat + "/max/" + std::to_string(k),
                         "expected a number above min's (" + format_number(box.min[k]) + "), got " +
                             format_number(box.max[k]));
      s->geofence = box;
      continue;
    }
    double d = 0.0;
    if (auto e = read_number(x, fat, f.kind != Kind::kNumber, &d)) return e;
    if (f.kind == Kind::kCount && !(d >= 1.0 && d == std::floor(d)))
      return invalid(fat, "expected a whole number from 1 to 1e15, got " + describe(x));
    if (f.kind == Kind::kTolerance &&
        (d < io_detail::kToleranceMin || d > io_detail::kToleranceMax))
      return invalid(fat, "expected a number from " + format_number(io_detail::kToleranceMin) +
                              " to " + format_number(io_detail::kToleranceMax) +
                              " (of the separation), got " + describe(x));
    if (f.key == "min_altitude" && !(d < s->max_altitude))
      return invalid(fat, "expected a number below max_altitude (" +
                              format_number(s->max_altitude) + "), got " + format_number(d));
    f.set(*s, d);
  }
  return std::nullopt;
}

// `where` of a path's own error, a pointer in the merged path document, placed in the fleet.
Error place(Error e, std::size_t path, const std::vector<std::string>& inherited) {
  std::string inner = e.where;
  if (inner == "/") inner.clear();
  std::string first = inner.size() > 1 ? inner.substr(1, inner.find('/', 1) - 1) : "";
  const bool from_defaults =
      !first.empty() && std::find(inherited.begin(), inherited.end(), first) != inherited.end();
  if (from_defaults) {
    e.where = (first == "sampling" && inherited.back() == "#fleet-sampling" ? "/fleet"
                                                                            : "/fleet/defaults") +
              inner;
    e.message += " (inherited by path " + std::to_string(path) + ")";
  } else {
    e.where = "/fleet/paths/" + std::to_string(path) + inner;
  }
  return e;
}

Result<FleetDocument> read(std::string_view text, std::string_view source_name,
                           const ReadLimits& limits) {
  json root;
  Error error;
  if (!io_detail::parse_strict(text, source_name, &root, &error)) return error;
  if (!root.is_object())
    return invalid("/", "expected an object {\"fleet\": ...}, got " + describe(root));
  if (auto e = unknown_key(root, io_detail::fleet_root_keys(), "")) return *e;
  if (!root.contains("fleet")) return invalid("/", "missing required key \"fleet\"");
  const json& fleet = root["fleet"];
  if (!fleet.is_object()) return invalid("/fleet", "expected an object, got " + describe(fleet));
  if (auto e = unknown_key(fleet, io_detail::fleet_keys(), "/fleet")) return *e;
  if (!fleet.contains("paths")) return invalid("/fleet", "missing required key \"paths\"");
  FleetDocument doc;
  if (fleet.contains("safety"))
    if (auto e = read_safety(fleet["safety"], &doc.safety)) return *e;
  json defaults = json::object();
  if (fleet.contains("defaults")) {
    defaults = fleet["defaults"];
    if (!defaults.is_object())
      return invalid("/fleet/defaults", "expected an object, got " + describe(defaults));
    for (const auto& item : defaults.items())
      if (const auto& own = io_detail::fleet_own_keys();
          std::find(own.begin(), own.end(), item.key()) != own.end())
        return invalid("/fleet/defaults/" + pointer_token(item.key()),
                       "a path's own field, not a default");
    if (fleet.contains("sampling") && defaults.contains("sampling"))
      return invalid("/fleet/defaults/sampling",
                     "conflicts with the fleet's sampling (/fleet/sampling)");
    // The defaults alone, on a one-key probe document: unknown keys and bad values are found
    // here, with the reader's own messages, before any path inherits them.
    json probe = defaults;
    probe["keyframes"] = json::array({json::array({0, 0, 0})});
    Result<Document> checked = read_document(probe.dump(), source_name, limits);
    if (!checked) {
      Error e = checked.error();
      e.where = "/fleet/defaults" + (e.where == "/" ? std::string() : e.where);
      return e;
    }
  }
  bool fleet_sampling = false;
  if (fleet.contains("sampling")) {
    defaults["sampling"] = fleet["sampling"];
    fleet_sampling = true;
    json probe = json::object(
        {{"keyframes", json::array({json::array({0, 0, 0})})}, {"sampling", fleet["sampling"]}});
    Result<Document> checked = read_document(probe.dump(), source_name, limits);
    if (!checked) {
      Error e = checked.error();
      e.where = "/fleet" + e.where;
      return e;
    }
  }
  const json& paths = fleet["paths"];
  if (!paths.is_array() || paths.empty())
    return invalid("/fleet/paths", "expected an array of at least 1 path, got " + describe(paths));
  std::unordered_map<std::string, std::size_t> ids;
  doc.spec.paths.reserve(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string at = "/fleet/paths/" + std::to_string(i);
    const json& p = paths[i];
    if (!p.is_object())
      return invalid(at, "expected a path object {\"id\", ...}, got " + describe(p));
    if (!p.contains("id")) return invalid(at, "missing required key \"id\"");
    const json& id = p["id"];
    if (!id.is_string() || id.get_ref<const std::string&>().empty())
      return invalid(at + "/id", "expected a non-empty string, got " + describe(id));
    const std::string& name = id.get_ref<const std::string&>();
    const auto [it, fresh] = ids.emplace(name, i);
    if (!fresh)
      return invalid(at + "/id", "duplicate id " + quote(name) + " (also /fleet/paths/" +
                                     std::to_string(it->second) + "/id)");
    json merged = p;
    merged.erase("id");
    std::vector<std::string> inherited;
    for (const auto& item : defaults.items())
      if (!merged.contains(item.key())) {
        merged[item.key()] = item.value();
        inherited.push_back(item.key());
      }
    if (fleet_sampling &&
        std::find(inherited.begin(), inherited.end(), "sampling") != inherited.end())
      inherited.push_back("#fleet-sampling");
    Result<Document> read_path = read_document(merged.dump(), source_name, limits);
    if (!read_path) {
      Error e = read_path.error();
      if (e.code == ErrorCode::kSyntax) return e;
      return place(std::move(e), i, inherited);
    }
    if (read_path.value().kind == DocumentKind::kSurface)
      return invalid(at + "/surface", "a fleet's paths are keyframes or segments documents");
    if (Result<bool> r = check_extents(read_path.value()); !r)
      return place(locate(r.error(), read_path.value()), i, inherited);
    doc.spec.paths.push_back(FleetPathSpec{name, std::move(read_path).value()});
    doc.inherited.push_back(std::move(inherited));
  }
  return doc;
}

}  // namespace

bool looks_like_fleet(std::string_view text) noexcept {
  std::size_t i = 0;
  const auto skip = [&] {
    while (i < text.size() &&
           (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r'))
      ++i;
  };
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  skip();
  if (i >= text.size() || text[i] != '{') return false;
  ++i;
  skip();
  return text.substr(i, 7) == "\"fleet\"";
}

Result<FleetDocument> read_fleet_document(std::string_view text, std::string_view source_name,
                                          const ReadLimits& limits) {
  try {
    return read(text, source_name, limits);
  } catch (const std::bad_alloc&) {
    return Error{ErrorCode::kLimitExceeded, std::string(source_name),
                 "the document needs more memory than is available"};
  } catch (const std::exception& e) {
    return Error{ErrorCode::kInternal, std::string(source_name),
                 std::string("reading the fleet failed: ") + e.what()};
  }
}

Error locate_fleet_error(Error error, const FleetDocument& document, std::size_t path) {
  if (!error.where.empty()) return error;
  if (error.location.kind == Location::Kind::kOption &&
      error.location.name.rfind("safety.", 0) == 0) {
    error.where = "/fleet/safety/" + error.location.name.substr(7);
    return error;
  }
  if (path >= document.spec.paths.size()) {
    error.where = "/fleet/paths";
    return error;
  }
  if (error.location.kind == Location::Kind::kOption && error.location.name == "id") {
    error.where = "/fleet/paths/" + std::to_string(path) + "/id";
    return error;
  }
  const std::vector<std::string>& inherited = document.inherited[path];
  const Document& doc = document.spec.paths[path].document;
  // A build error that an inherited `closed` causes (the path builds open, and fails closed
  // with this error) is the default's, whatever field the builder named.
  if (doc.closed && std::find(inherited.begin(), inherited.end(), "closed") != inherited.end()) {
    Document open = doc;
    open.closed = false;
    const Result<Plan> as_is = build_plan(doc);
    if (!as_is && as_is.error().message == error.message && build_plan(open)) {
      error.where = "/fleet/defaults/closed";
      error.message += " (inherited by path " + std::to_string(path) + ")";
      return error;
    }
  }
  Error located = locate(error, doc);
  if (located.where.empty()) located.where = "/";
  return place(std::move(located), path, inherited);
}

}  // namespace flightpath
