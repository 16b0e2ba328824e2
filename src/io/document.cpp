// The input document reader: nlohmann_json parses (its exceptions are caught here, at the
// library boundary); every member is then checked with its JSON pointer, so that an error names
// the place, the expectation and the finding.
#include "flightpath/io/document.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>

#include "detail/number_format.hpp"

namespace flightpath {
namespace {

using nlohmann::json;

// Levenshtein distance, for "did you mean" on unknown keys.
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// JSON pointer escaping (RFC 6901): ~ becomes ~0 and / becomes ~1.
std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::string: {
      std::string s = v.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 40) + "...";
      return "the string " + json(s).dump();
    }
    case json::value_t::array:
      return "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " element" : " elements");
    case json::value_t::object:
      return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: {
      const double d = v.get<double>();
      if (!std::isfinite(d)) return "a number out of the double range";
      return format_number(d);
    }
    default:
      return "an unsupported value";
  }
}

class Reader {
 public:
  explicit Reader(const ReadLimits& limits) : limits_(limits) {}

  const Error& error() const { return error_; }

  bool fail(const std::string& where, const std::string& message,
            ErrorCode code = ErrorCode::kInvalidInput) {
    error_ = Error{code, where.empty() ? "/" : where, message};
    return false;
  }

  bool expect_object(const json& v, const std::string& where) {
    if (v.is_object()) return true;
    return fail(where, "expected an object, got " + describe(v));
  }

  bool check_keys(const json& obj, const std::string& where,
                  std::initializer_list<std::string_view> allowed) {
    for (const auto& item : obj.items()) {
      const std::string& key = item.key();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string message = "unknown key \"" + key + "\"";
      std::string_view best;
      size_t best_distance = 3;
      for (std::string_view candidate : allowed) {
        const size_t d = edit_distance(key, candidate);
        if (d < best_distance) best_distance = d, best = candidate;
      }
      if (!best.empty())
        message += " (did you mean \"" + std::string(best) + "\"?)";
      else {
        message += "; expected one of";
        for (std::string_view candidate : allowed) message += " \"" + std::string(candidate) + "\"";
      }
      return fail(where + "/" + pointer_token(key), message);
    }
    return true;
  }

  bool number(const json& v, const std::string& where, double* out) {
    if (!v.is_number()) return fail(where, "expected a number, got " + describe(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) return fail(where, "expected a finite number, got " + describe(v));
    *out = d;
    return true;
  }

  bool number_in(const json& v, const std::string& where, double lo, double hi, double* out,
                 const char* range) {
    if (!number(v, where, out)) return false;
    if (*out < lo || *out > hi)
      return fail(where, std::string("expected a number ") + range + ", got " + describe(v));
    return true;
  }

  bool integer(const json& v, const std::string& where, long long lo, long long hi, long long* out,
               ErrorCode over = ErrorCode::kInvalidInput) {
    double d;
    if (!number(v, where, &d)) return false;
    if (d != std::floor(d)) return fail(where, "expected a whole number, got " + describe(v));
    if (d < static_cast<double>(lo))
      return fail(where,
                  "expected a whole number ≥ " + std::to_string(lo) + ", got " + describe(v));
    if (d > static_cast<double>(hi))
      return fail(where, "expected a whole number ≤ " + std::to_string(hi) + ", got " + describe(v),
                  over);
    *out = static_cast<long long>(d);
    return true;
  }

  bool boolean(const json& v, const std::string& where, bool* out) {
    if (!v.is_boolean()) return fail(where, "expected true or false, got " + describe(v));
    *out = v.get<bool>();
    return true;
  }

  bool vec3(const json& v, const std::string& where, Vec3* out) {
    if (!v.is_array() || v.size() != 3)
      return fail(where, "expected an array of 3 numbers [x, y, z], got " + describe(v));
    for (int k = 0; k < 3; ++k) {
      double d;
      if (!number(v[static_cast<size_t>(k)], where + "/" + std::to_string(k), &d)) return false;
      (*out)[k] = d;
    }
    return true;
  }

  bool keyframe(const json& v, const std::string& where, Keyframe* key) {
    if (v.is_array()) return vec3(v, where, &key->position);
    if (!v.is_object())
      return fail(where, "expected a keyframe object or a position [x, y, z], got " + describe(v));
    if (!check_keys(v, where,
                    {"position", "time", "roll", "tangent", "tangent_in", "tangent_out", "tension",
                     "continuity", "bias"}))
      return false;
    if (!v.contains("position")) return fail(where, "missing required key \"position\"");
    if (!vec3(v["position"], where + "/position", &key->position)) return false;
    double d;
    if (v.contains("time")) {
      if (!number(v["time"], where + "/time", &d)) return false;
      key->time = d;
    }
    if (v.contains("roll") && !number(v["roll"], where + "/roll", &key->roll)) return false;
    for (auto [name, field] :
         {std::pair{"tangent", &key->tangent}, std::pair{"tangent_in", &key->tangent_in},
          std::pair{"tangent_out", &key->tangent_out}}) {
      if (!v.contains(name)) continue;
      Vec3 t;
      if (!vec3(v[name], where + "/" + name, &t)) return false;
      *field = t;
    }
    for (auto [name, field] :
         {std::pair{"tension", &key->tension}, std::pair{"continuity", &key->continuity},
          std::pair{"bias", &key->bias}}) {
      if (v.contains(name) &&
          !number_in(v[name], where + "/" + name, -1.0, 1.0, field, "from -1 to 1"))
        return false;
    }
    return true;
  }

  bool keyframes(const json& v, const std::string& where, std::vector<Keyframe>* keys) {
    if (!v.is_array()) return fail(where, "expected an array of keyframes, got " + describe(v));
    if (v.empty()) return fail(where, "expected at least 1 keyframe, got an empty array");
    if (v.size() > limits_.max_keyframes)
      return fail(where,
                  "expected at most " + std::to_string(limits_.max_keyframes) + " keyframes, got " +
                      std::to_string(v.size()),
                  ErrorCode::kLimitExceeded);
    keys->resize(v.size());
    for (size_t i = 0; i < v.size(); ++i)
      if (!keyframe(v[i], where + "/" + std::to_string(i), &(*keys)[i])) return false;
    // Keyframe times: all or none, strictly increasing.
    const bool any_time = std::any_of(keys->begin(), keys->end(),
                                      [](const Keyframe& k) { return k.time.has_value(); });
    if (!any_time) return true;
    for (size_t i = 0; i < keys->size(); ++i) {
      const std::string at = where + "/" + std::to_string(i);
      if (!(*keys)[i].time)
        return fail(at, "missing \"time\": when one keyframe has a time, every keyframe must");
      if (i > 0 && !(*(*keys)[i].time > *(*keys)[i - 1].time))
        return fail(at + "/time",
                    "expected a number greater than " + format_number(*(*keys)[i - 1].time) +
                        " (the previous key's time), got " + format_number(*(*keys)[i].time));
    }
    return true;
  }

  bool segments(const json& v, const std::string& where, std::vector<std::vector<Vec3>>* out) {
    if (!v.is_array() || v.empty())
      return fail(where, "expected a non-empty array of segments, got " + describe(v));
    if (v.size() > limits_.max_keyframes)
      return fail(where,
                  "expected at most " + std::to_string(limits_.max_keyframes) + " segments, got " +
                      std::to_string(v.size()),
                  ErrorCode::kLimitExceeded);
    out->resize(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string at = where + "/" + std::to_string(i);
      const json& seg = v[i];
      if (!seg.is_array() || seg.empty() || seg.size() > kMaxBezierDegree + 1)
        return fail(at, "expected an array of 1 to " + std::to_string(kMaxBezierDegree + 1) +
                            " control points, got " + describe(seg));
      auto& points = (*out)[i];
      points.resize(seg.size());
      for (size_t k = 0; k < seg.size(); ++k)
        if (!vec3(seg[k], at + "/" + std::to_string(k), &points[k])) return false;
      if (i > 0) {
        const Vec3& end = (*out)[i - 1].back();
        const double scale = std::max({1.0, end.cwiseAbs().maxCoeff()});
        if ((points.front() - end).cwiseAbs().maxCoeff() > 1e-12 * scale)
          return fail(at + "/0", "expected the previous segment's end point " + format_vec(end) +
                                     " (consecutive segments share end points), got " +
                                     format_vec(points.front()));
      }
    }
    return true;
  }

  bool tangents(const json& v, const std::string& where, TangentOptions* opt) {
    if (v.is_string()) return strategy(v, where, opt);
    if (!v.is_object())
      return fail(where, "expected a strategy name or an object, got " + describe(v));
    if (!check_keys(v, where, {"strategy", "scale", "alpha", "ends"})) return false;
    if (v.contains("strategy") && !strategy(v["strategy"], where + "/strategy", opt)) return false;
    if (v.contains("scale") &&
        !number_in(v["scale"], where + "/scale", 0.0, 1e3, &opt->scale, "from 0 to 1000"))
      return false;
    if (v.contains("alpha") &&
        !number_in(v["alpha"], where + "/alpha", 0.0, 1.0, &opt->alpha, "from 0 to 1"))
      return false;
    if (v.contains("ends")) {
      const json& e = v["ends"];
      if (e == "natural")
        opt->ends = EndCondition::kNatural;
      else if (e == "clamped")
        opt->ends = EndCondition::kClamped;
      else
        return fail(where + "/ends", "expected \"natural\" or \"clamped\", got " + describe(e));
    }
    return true;
  }

  bool strategy(const json& v, const std::string& where, TangentOptions* opt) {
    if (v.is_string()) {
      if (auto s = parse_strategy(v.get<std::string>())) {
        opt->strategy = *s;
        return true;
      }
    }
    std::string names;
    for (TangentStrategy s : all_strategies())
      names += (names.empty() ? "" : ", ") + std::string(strategy_name(s));
    return fail(where, "expected one of " + names + "; got " + describe(v));
  }

  bool sampling(const json& v, const std::string& where, SamplingOptions* opt) {
    if (!expect_object(v, where)) return false;
    if (!check_keys(v, where, {"mode", "count", "spacing", "per_segment", "fps"})) return false;
    if (v.contains("mode")) {
      const json& m = v["mode"];
      if (m == "parameter")
        opt->mode = SamplingOptions::Mode::kParameter;
      else if (m == "arclength")
        opt->mode = SamplingOptions::Mode::kArcLength;
      else if (m == "time")
        opt->mode = SamplingOptions::Mode::kTime;
      else
        return fail(where + "/mode",
                    "expected \"parameter\", \"arclength\" or \"time\", got " + describe(m));
    }
    long long n;
    if (v.contains("per_segment")) {
      if (!integer(v["per_segment"], where + "/per_segment", 1, limits_.max_samples, &n,
                   ErrorCode::kLimitExceeded))
        return false;
      opt->per_segment = static_cast<int>(n);
    }
    if (v.contains("count")) {
      if (!integer(v["count"], where + "/count", 2, limits_.max_samples, &n,
                   ErrorCode::kLimitExceeded))
        return false;
      opt->count = n;
    }
    double d;
    if (v.contains("spacing")) {
      if (!number(v["spacing"], where + "/spacing", &d)) return false;
      if (!(d > 0.0))
        return fail(where + "/spacing", "expected a number > 0, got " + describe(v["spacing"]));
      opt->spacing = d;
    }
    if (v.contains("fps")) {
      if (!number(v["fps"], where + "/fps", &d)) return false;
      if (!(d > 0.0))
        return fail(where + "/fps", "expected a number > 0, got " + describe(v["fps"]));
      opt->fps = d;
    }
    if (opt->count && opt->spacing)
      return fail(where + "/spacing", "give either \"count\" or \"spacing\", not both");
    return true;
  }

  bool positive(const json& v, const std::string& where, double* out) {
    if (!number(v, where, out)) return false;
    if (!(*out > 0.0)) return fail(where, "expected a number > 0, got " + describe(v));
    return true;
  }

  bool timing(const json& v, const std::string& where, TimingOptions* o) {
    if (!expect_object(v, where)) return false;
    if (!check_keys(
            v, where,
            {"speed", "duration", "ease", "ease_time", "ease_fraction", "max_speed", "max_accel"}))
      return false;
    double d;
    for (auto [name, field] :
         {std::pair{"speed", &o->speed}, std::pair{"duration", &o->duration},
          std::pair{"ease_time", &o->ease_time}, std::pair{"max_speed", &o->max_speed},
          std::pair{"max_accel", &o->max_accel}}) {
      if (!v.contains(name)) continue;
      if (!positive(v[name], where + "/" + name, &d)) return false;
      *field = d;
    }
    if (o->speed && o->duration)
      return fail(where + "/duration", "give either \"speed\" or \"duration\", not both");
    if (v.contains("ease_fraction") &&
        !number_in(v["ease_fraction"], where + "/ease_fraction", 1e-6, 0.5, &o->ease_fraction,
                   "above 0 and at most 0.5"))
      return false;
    if (v.contains("ease")) {
      const json& e = v["ease"];
      if (e == "none")
        o->ease = TimingOptions::Ease::kNone;
      else if (e == "in")
        o->ease = TimingOptions::Ease::kIn;
      else if (e == "out")
        o->ease = TimingOptions::Ease::kOut;
      else if (e == "in-out")
        o->ease = TimingOptions::Ease::kInOut;
      else
        return fail(where + "/ease",
                    "expected \"none\", \"in\", \"out\" or \"in-out\", got " + describe(e));
    }
    return true;
  }

  bool frames(const json& v, const std::string& where, FrameOptions* o) {
    if (!expect_object(v, where)) return false;
    if (!check_keys(v, where, {"mode", "up", "max_bank", "gravity"})) return false;
    if (v.contains("mode")) {
      const json& m = v["mode"];
      if (m == "none")
        o->mode = FrameOptions::Mode::kNone;
      else if (m == "frenet")
        o->mode = FrameOptions::Mode::kFrenet;
      else if (m == "rmf")
        o->mode = FrameOptions::Mode::kRmf;
      else if (m == "up")
        o->mode = FrameOptions::Mode::kUp;
      else if (m == "bank")
        o->mode = FrameOptions::Mode::kBank;
      else
        return fail(where + "/mode",
                    "expected \"none\", \"frenet\", \"rmf\", \"up\" or "
                    "\"bank\", got " +
                        describe(m));
    }
    if (v.contains("up")) {
      if (!vec3(v["up"], where + "/up", &o->up)) return false;
      if (o->up.norm() == 0.0) return fail(where + "/up", "expected a non-zero vector");
    }
    if (v.contains("max_bank") && !number_in(v["max_bank"], where + "/max_bank", 0.0, 89.0,
                                             &o->max_bank_degrees, "from 0 to 89 (degrees)"))
      return false;
    if (v.contains("gravity") && !positive(v["gravity"], where + "/gravity", &o->gravity))
      return false;
    return true;
  }

  bool surface(const json& v, const std::string& where, SurfaceSpec* out) {
    if (!expect_object(v, where)) return false;
    if (!check_keys(v, where, {"points", "resolution"})) return false;
    if (!v.contains("points")) return fail(where, "missing required key \"points\"");
    const json& rows = v["points"];
    const std::string at = where + "/points";
    if (!rows.is_array() || rows.empty() || rows.size() > kMaxBezierDegree + 1)
      return fail(at, "expected an array of 1 to " + std::to_string(kMaxBezierDegree + 1) +
                          " rows of control points, got " + describe(rows));
    out->rows = static_cast<int>(rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      const std::string row_at = at + "/" + std::to_string(i);
      const json& row = rows[i];
      if (!row.is_array() || row.empty() || row.size() > kMaxBezierDegree + 1)
        return fail(row_at, "expected an array of 1 to " + std::to_string(kMaxBezierDegree + 1) +
                                " control points, got " + describe(row));
      if (i == 0) out->columns = static_cast<int>(row.size());
      if (row.size() != static_cast<size_t>(out->columns))
        return fail(row_at, "expected " + std::to_string(out->columns) +
                                " control points (the length of row 0), got " +
                                std::to_string(row.size()));
      for (size_t j = 0; j < row.size(); ++j) {
        Vec3 p;
        if (!vec3(row[j], row_at + "/" + std::to_string(j), &p)) return false;
        out->points.push_back(p);
      }
    }
    out->resolution_i = std::max(2, 10 * (out->rows - 1));
    out->resolution_j = std::max(2, 10 * (out->columns - 1));
    if (v.contains("resolution")) {
      const json& r = v["resolution"];
      const std::string rat = where + "/resolution";
      if (!r.is_array() || r.size() != 2)
        return fail(rat, "expected an array of 2 whole numbers [RI, RJ], got " + describe(r));
      long long ri, rj;
      if (!integer(r[0], rat + "/0", 2, limits_.max_surface_resolution, &ri,
                   ErrorCode::kLimitExceeded) ||
          !integer(r[1], rat + "/1", 2, limits_.max_surface_resolution, &rj,
                   ErrorCode::kLimitExceeded))
        return false;
      out->resolution_i = static_cast<int>(ri);
      out->resolution_j = static_cast<int>(rj);
    }
    return true;
  }

  bool document(const json& root, Document* doc) {
    if (root.is_array()) {  // A bare array of positions.
      doc->kind = DocumentKind::kKeyframes;
      return keyframes(root, "", &doc->keyframes);
    }
    if (!root.is_object())
      return fail("", "expected an object or an array of positions, got " + describe(root));
    if (!check_keys(root, "",
                    {"keyframes", "segments", "surface", "closed", "tangents", "timing", "frames",
                     "sampling"}))
      return false;
    const int kinds = static_cast<int>(root.contains("keyframes")) +
                      static_cast<int>(root.contains("segments")) +
                      static_cast<int>(root.contains("surface"));
    if (kinds == 0) return fail("", "missing \"keyframes\" (or \"segments\", or \"surface\")");
    if (kinds > 1)
      return fail("", "expected exactly one of \"keyframes\", \"segments\", \"surface\"");
    if (root.contains("surface")) {
      doc->kind = DocumentKind::kSurface;
      for (const char* other : {"closed", "tangents", "timing", "frames", "sampling"})
        if (root.contains(other))
          return fail(std::string("/") + other, "not used by a surface document");
      return surface(root["surface"], "/surface", &doc->surface);
    }
    if (root.contains("closed") && !boolean(root["closed"], "/closed", &doc->closed)) return false;
    if (root.contains("tangents") && !tangents(root["tangents"], "/tangents", &doc->tangents))
      return false;
    if (root.contains("sampling") && !sampling(root["sampling"], "/sampling", &doc->sampling))
      return false;
    if (root.contains("timing")) {
      doc->timed = true;
      if (!timing(root["timing"], "/timing", &doc->timing)) return false;
    }
    if (root.contains("frames") && !frames(root["frames"], "/frames", &doc->frames)) return false;
    if (root.contains("segments")) {
      doc->kind = DocumentKind::kSegments;
      if (root.contains("tangents"))
        return fail("/tangents", "not used with explicit \"segments\" (their handles are given)");
      return segments(root["segments"], "/segments", &doc->segments);
    }
    doc->kind = DocumentKind::kKeyframes;
    return keyframes(root["keyframes"], "/keyframes", &doc->keyframes);
  }

 private:
  ReadLimits limits_;
  Error error_;
};

// 1-based line and column of the byte at `offset` (nlohmann reports the count of bytes read).
std::pair<size_t, size_t> line_column(std::string_view text, size_t offset) {
  size_t line = 1, column = 1;
  offset = std::min(offset, text.size() + 1);
  for (size_t i = 0; i + 1 < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// nlohmann's messages read "[json.exception.parse_error.101] parse error at line 1, column 2:
// syntax error while parsing value - invalid literal; last read: 'x'"; keep the part after the
// position, which we print in FILE:LINE:COLUMN form ourselves.
std::string syntax_message(const std::string& what) {
  const size_t pos = what.find("syntax error");
  std::string message = pos == std::string::npos ? what : what.substr(pos);
  if (message.size() > 200) message = message.substr(0, 200) + "...";
  return message;
}

}  // namespace

Result<Document> read_document(std::string_view text, std::string_view source_name,
                               const ReadLimits& limits) {
  try {
    // Depth guard: nlohmann's parser is iterative, but bound nesting so that a hostile
    // document cannot make destruction or our checks deep; no valid document nests beyond 6.
    constexpr int kMaxDepth = 64;
    bool too_deep = false;
    json root = json::parse(
        text.begin(), text.end(),
        [&](int d, json::parse_event_t event, json&) {
          if (event == json::parse_event_t::object_start ||
              event == json::parse_event_t::array_start) {
            if (d >= kMaxDepth) too_deep = true;
          }
          return !too_deep;
        },
        /*allow_exceptions=*/true);
    if (too_deep)
      return Error{ErrorCode::kInvalidInput, "/",
                   "nesting deeper than " + std::to_string(kMaxDepth) + " levels"};
    Document doc;
    Reader reader(limits);
    if (!reader.document(root, &doc)) return reader.error();
    return doc;
  } catch (const json::parse_error& e) {
    // At the end of input nlohmann's count stops at the last character; point just past it.
    const bool at_end = std::string(e.what()).find("end of input") != std::string::npos;
    const auto [line, column] = line_column(text, at_end ? text.size() + 1 : e.byte);
    std::ostringstream where;
    where << source_name << ':' << line << ':' << column;
    return Error{ErrorCode::kSyntax, where.str(), syntax_message(e.what())};
  } catch (const json::out_of_range& e) {
    // A number beyond the double range ("number overflow parsing '1e400'"): nlohmann gives no
    // position, so find the literal it quotes.
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    std::string where(source_name);
    if (open != std::string::npos && close > open) {
      const std::string literal = what.substr(open + 1, close - open - 1);
      const size_t at = text.find(literal);
      if (at != std::string_view::npos) {
        const auto [line, column] = line_column(text, at + 1);
        where += ':' + std::to_string(line) + ':' + std::to_string(column);
      }
      return Error{ErrorCode::kInvalidInput, where, "number out of the double range: " + literal};
    }
    return Error{ErrorCode::kInvalidInput, where, "number out of the double range"};
  } catch (const std::exception& e) {
    return Error{ErrorCode::kInvalidInput, "/", std::string("unreadable document: ") + e.what()};
  }
}

}  // namespace flightpath
